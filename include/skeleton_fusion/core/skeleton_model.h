// The skeleton model: NiTE's 15 joints, the body's shapes used for silhouette rendering
// (cylinders for limbs, a sphere for the head, a box for the torso) and left/right mirroring.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <string>
#include <vector>

namespace skeleton_fusion::core {

// Joint order of msg/Skeleton.msg (NiTE's set, openni2_tracker's names).
enum Joint : int {
  kHead = 0,
  kNeck,
  kTorso,
  kLeftShoulder,
  kLeftElbow,
  kLeftHand,
  kRightShoulder,
  kRightElbow,
  kRightHand,
  kLeftHip,
  kLeftKnee,
  kLeftFoot,
  kRightHip,
  kRightKnee,
  kRightFoot,
};
constexpr int kJointCount = 15;

// "head", "left_shoulder", ... (the names of openni2_tracker's TF frames).
const std::string& jointName(int joint);
// Index of a joint name, or -1 when the name is not one of the 15.
int jointIndex(const std::string& name);
// The joint with left and right exchanged (head, neck and torso map to themselves).
int mirroredJoint(int joint);

struct Skeleton {
  std::array<Eigen::Vector3d, kJointCount> positions;  // metres
  std::array<double, kJointCount> confidences;          // 0 = not tracked .. 1

  Skeleton();
  // A joint is usable when its confidence is above zero and its position is finite. Inline:
  // the renderer and the dynamic model ask it for every joint of every hypothesis.
  bool isValid(int joint) const {
    return confidences[joint] > 0.0 && positions[joint].allFinite();
  }
  int validJointCount() const;
};

// Exchanges every left_* joint with its right_* twin, positions and confidences: the skeleton
// NiTE would have given had it not assumed a frontal user.
Skeleton mirrored(const Skeleton& skeleton);

// The skeleton with every position mapped through `transform` (e.g. sensor frame -> world).
Skeleton transformed(const Skeleton& skeleton, const Eigen::Isometry3d& transform);

// The skeleton or its mirrored copy, whichever is nearer to `reference` (sum of squared
// distances over the joints valid in both): puts a possibly swapped skeleton back into the
// reference's left/right labelling.
Skeleton orientedLike(const Skeleton& skeleton, const Skeleton& reference);

// Whether `skeleton` is in the left/right labelling of `reference`: nearer to it as it is than
// mirrored (orientedLike() returns it unchanged).
bool labelledLike(const Skeleton& skeleton, const Skeleton& reference);

// Direction the torso faces, a horizontal unit vector in a z-up frame: (left - right) x up,
// from the shoulders and the hips. It follows the skeleton's own labels, so a mirrored skeleton
// faces the opposite way. Zero when the joints needed are missing.
Eigen::Vector3d facingDirection(const Skeleton& skeleton);

// How far both knees are bent forward (m): each knee's offset from its hip-to-foot line,
// horizontal, along facingDirection(); of the two legs the one bent less, and 0 unless both
// bend the same way (or a joint is missing). Knees bend forward, so a clearly negative value
// says the skeleton is mirrored; one leg alone is not trusted (NiTE's knees are noisy).
double kneeFlexion(const Skeleton& skeleton);

// How far the trunk leans forward (m): the neck's horizontal offset from the hips' midpoint,
// along facingDirection(); 0 when a joint is missing. People bend forward far more than they
// lean back (bending to the floor, squatting, reaching), so a trunk leaning far "backward"
// says the skeleton is mirrored.
double trunkLean(const Skeleton& skeleton);

// Mean Euclidean distance between the joints valid in both skeletons (NaN when none is).
double meanJointDistance(const Skeleton& a, const Skeleton& b);

// The bones drawn between joints (for display): 14 pairs, head to feet.
const std::vector<std::array<int, 2>>& skeletonBones();

enum class ShapeKind { kCylinder, kSphere, kBox };

// One solid of the body model.
// kCylinder: axis from joints[0] to joints[1], flat ends, `radius`.
// kSphere:   centred on joints[0], `radius`.
// kBox:      the quadrilateral joints[0..3] (in order around it) grown outwards in its own plane
//            by `lateral_margin` and extruded by +-`radius` along its normal.
struct BodyShape {
  ShapeKind kind;
  std::array<int, 4> joints;
  double radius;
  double lateral_margin;
};

struct BodyRadii {
  double head = 0.10;       // sphere
  double neck = 0.05;
  double torso_half_depth = 0.10;
  double torso_margin = 0.05;  // torso box grown beyond the shoulder and hip joints
  double upper_arm = 0.05;
  double forearm = 0.04;
  double thigh = 0.075;
  double shank = 0.055;
};

// The body as solids, in the paper's spirit ("white cylinders"): 11 shapes.
std::vector<BodyShape> bodyShapes(const BodyRadii& radii = BodyRadii());

}  // namespace skeleton_fusion::core
