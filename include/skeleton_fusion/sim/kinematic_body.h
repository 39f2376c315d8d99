// A small kinematic model of the human body for the procedural motions (procedural_motion.h):
// anthropometric segment lengths, a pose (pelvis position, heading and joint angles) and the
// forward kinematics that turn it into NiTE's 15 joints. Every joint is placed at a fixed
// distance from its parent, so the bone lengths of a posed skeleton are exactly the
// proportions' lengths whatever the angles. Also the inverse kinematics of a leg (which angles
// put the ankle on a given spot), so that feet can stay planted while the body moves.
//
// Frames: the world is x forward, y left, z up, the floor is z = 0 (REP-103). The body's own
// frame at heading 0 is the same: x out of the chest, y to the body's left, z up.
#pragma once

#include <array>

#include <Eigen/Core>

#include "skeleton_fusion/core/skeleton_model.h"

namespace skeleton_fusion::sim {

// Segment lengths (m) between the joint centres NiTE reports. The constructor derives them from
// the standing height with the segment ratios of Drillis & Contini (1966), as tabulated in
// Winter, "Biomechanics and Motor Control of Human Movement" (4th ed., Fig. 4.1), with H the
// height:
//   ankle 0.039 H, knee 0.285 H, hip (greater trochanter) 0.530 H, shoulder 0.818 H,
//   eye level 0.936 H (taken as the head's centre) above the floor;
//   thigh 0.245 H, shank 0.246 H, upper arm 0.186 H, forearm (elbow to wrist) 0.146 H;
//   shoulder breadth 0.259 H, hip breadth 0.191 H.
// The breadths are the body's outer width; the joint centres lie inside it, so the shoulder
// joints are placed 0.8 x 0.259 H = 0.207 H apart (the deltoids and acromia stand ~4 cm out of
// each joint) and the hip joints 0.55 x 0.191 H = 0.105 H apart (hip joint centres lie ~9 cm
// either side of the mid-line, Harrington et al. 2007).
// Any field may be overwritten after construction (e.g. longer arms); height() and the heights
// below follow, since they are sums of the vertical lengths.
struct BodyProportions {
  double ankle_height;         // floor to ankle joint, foot flat
  double shank;                // knee to ankle
  double thigh;                // hip joint to knee
  double trunk_length;         // midpoint of the hip joints to the neck (the shoulders' line)
  double neck_to_head;         // neck to the centre of the head
  double head_centre_to_top;   // centre of the head to the vertex
  double upper_arm;            // shoulder to elbow
  double forearm;              // elbow to wrist (NiTE's "hand")
  double shoulder_width;       // between the two shoulder joints
  double hip_width;            // between the two hip joints

  static constexpr double kDefaultHeight = 1.75;  // m
  BodyProportions() : BodyProportions(kDefaultHeight) {}
  explicit BodyProportions(double height);

  double height() const;              // floor to vertex, standing straight
  double legLength() const { return thigh + shank; }
  double hipHeight() const { return ankle_height + legLength(); }  // legs fully straight
  // Pelvis height of the relaxed standing pose: the knees are not locked (hip-to-ankle distance
  // kStandingLegExtension of the leg length, ~7 degrees of knee flexion), which keeps every
  // motion away from the straight-knee singularity where the knee would jump.
  double standingPelvisHeight() const;
};

// Hip-to-ankle distance of relaxed standing, as a fraction of the leg length.
constexpr double kStandingLegExtension = 0.998;

enum Side : int { kLeftSide = 0, kRightSide = 1 };
// +1 for the left side, -1 for the right: the sign of the side's y in the body frame.
inline double sideSign(int side) { return side == kLeftSide ? 1.0 : -1.0; }

// Angles (rad) of one limb. At the proximal joint (shoulder or hip), starting from the segment
// hanging straight down: `abduction` swings it sideways away from the body, then `flexion`
// swings it forwards about the body's left-right axis, and `internal_rotation` turns it about its
// own axis (the front of the limb towards the body's mid-line). `bend` is the flexion of the
// middle joint: the elbow bends the forearm forwards, the knee bends the shank backwards (for a
// limb hanging with zero rotation). The angles mean the same on both sides (mirrored).
struct LimbAngles {
  double flexion = 0.0;
  double abduction = 0.0;
  double internal_rotation = 0.0;
  double bend = 0.0;
};

// The whole body. The pelvis frame is upright and turned by `heading`; the legs' angles are
// measured from it. The trunk (a rigid segment from the hips' midpoint to the neck, carrying the
// shoulders and the head) bends forwards about the line through the hip joints and twists about
// its own axis; both keep the torso joint at a fixed distance from the hips.
struct BodyPose {
  Eigen::Vector3d pelvis = Eigen::Vector3d::Zero();  // midpoint of the hip joints, world frame
  double heading = 0.0;            // rad about z; 0 faces +x
  double trunk_flexion = 0.0;      // rad, forward bend of the trunk
  double trunk_twist = 0.0;        // rad, the chest turned to the left
  double head_flexion = 0.0;       // rad, nodding forwards (relative to the trunk)
  double head_tilt = 0.0;          // rad, towards the left shoulder
  std::array<LimbAngles, 2> arms;  // [kLeftSide], [kRightSide]
  std::array<LimbAngles, 2> legs;
};

// Where a body stands: the pelvis above `position` (x, y), facing `heading`.
struct Stance {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  double heading = 0.0;
};

// Horizontal unit vectors ahead of and to the left of a body facing `heading`.
Eigen::Vector2d forwardOf(double heading);
Eigen::Vector2d leftOf(double heading);

// Resting arms: slightly away from the body (the hands clear the thighs) and slightly bent.
constexpr double kRestingArmAbduction = 0.08;  // rad
constexpr double kRestingElbowBend = 0.2;      // rad

// The 15 joints of `pose`, every confidence 1.
core::Skeleton skeletonOf(const BodyPose& pose, const BodyProportions& body);

// World position of the hip joint of `side`.
Eigen::Vector3d hipJoint(const BodyPose& pose, const BodyProportions& body, int side);

// The leg angles of `side` that put its ankle at `ankle` (world frame) given the pose's pelvis
// and heading, with the knee pointing as nearly as it can in the horizontal direction
// `knee_heading` (world, rad; normally where the foot points). A target beyond the leg's reach
// is approached as far as the straight leg goes, one nearer than |thigh - shank| as near as the
// folded leg goes.
LimbAngles legReaching(const BodyPose& pose, const BodyProportions& body, int side,
                       const Eigen::Vector3d& ankle, double knee_heading);

// Sets both legs so that the ankles stand at `ankles`, the feet pointing along `foot_yaws`
// (world headings, rad): each knee points over its foot.
void placeFeet(BodyPose& pose, const BodyProportions& body,
               const std::array<Eigen::Vector3d, 2>& ankles,
               const std::array<double, 2>& foot_yaws);

// Ankle of `side` of a body standing at `stance`: under its hip joint, foot flat.
Eigen::Vector3d standingAnkle(const Stance& stance, const BodyProportions& body, int side);

// Relaxed standing at `stance`: upright, feet under the hips, arms resting.
BodyPose standingPose(const Stance& stance, const BodyProportions& body);

// Every field of the pose blended linearly: a at weight 0, b at weight 1. Angles are blended as
// numbers (headings are not wrapped), so poses must be unwrapped with respect to each other.
BodyPose blended(const BodyPose& a, const BodyPose& b, double weight);

}  // namespace skeleton_fusion::sim
