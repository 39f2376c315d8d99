#include "skeleton_fusion/core/skeleton_model.h"

#include <cmath>
#include <limits>

namespace skeleton_fusion::core {

namespace {
const std::array<std::string, kJointCount> kJointNames = {
    "head",     "neck",       "torso",      "left_shoulder", "left_elbow",
    "left_hand", "right_shoulder", "right_elbow", "right_hand", "left_hip",
    "left_knee", "left_foot",  "right_hip",  "right_knee",    "right_foot"};

const std::array<int, kJointCount> kMirror = {
    kHead,       kNeck,       kTorso,      kRightShoulder, kRightElbow,
    kRightHand,  kLeftShoulder, kLeftElbow, kLeftHand,     kRightHip,
    kRightKnee,  kRightFoot,  kLeftHip,    kLeftKnee,      kLeftFoot};
}  // namespace

const std::string& jointName(int joint) { return kJointNames.at(joint); }

int jointIndex(const std::string& name) {
  for (int joint = 0; joint < kJointCount; ++joint) {
    if (kJointNames[joint] == name) return joint;
  }
  return -1;
}

int mirroredJoint(int joint) { return kMirror.at(joint); }

Skeleton::Skeleton() {
  positions.fill(Eigen::Vector3d::Zero());
  confidences.fill(0.0);
}

int Skeleton::validJointCount() const {
  int count = 0;
  for (int joint = 0; joint < kJointCount; ++joint) count += isValid(joint) ? 1 : 0;
  return count;
}

Skeleton mirrored(const Skeleton& skeleton) {
  Skeleton result;
  for (int joint = 0; joint < kJointCount; ++joint) {
    result.positions[kMirror[joint]] = skeleton.positions[joint];
    result.confidences[kMirror[joint]] = skeleton.confidences[joint];
  }
  return result;
}

Skeleton transformed(const Skeleton& skeleton, const Eigen::Isometry3d& transform) {
  Skeleton result = skeleton;
  for (Eigen::Vector3d& position : result.positions) position = transform * position;
  return result;
}

bool labelledLike(const Skeleton& skeleton, const Skeleton& reference) {
  const Skeleton swapped = mirrored(skeleton);
  double as_is = 0.0, as_swapped = 0.0;
  for (int joint = 0; joint < kJointCount; ++joint) {
    if (!reference.isValid(joint)) continue;
    if (skeleton.isValid(joint)) {
      as_is += (skeleton.positions[joint] - reference.positions[joint]).squaredNorm();
    }
    if (swapped.isValid(joint)) {
      as_swapped += (swapped.positions[joint] - reference.positions[joint]).squaredNorm();
    }
  }
  return !(as_swapped < as_is);
}

Eigen::Vector3d facingDirection(const Skeleton& skeleton) {
  Eigen::Vector3d lateral = Eigen::Vector3d::Zero();  // from the right side to the left
  for (const auto& pair : {std::array<int, 2>{kLeftShoulder, kRightShoulder},
                           std::array<int, 2>{kLeftHip, kRightHip}}) {
    if (skeleton.isValid(pair[0]) && skeleton.isValid(pair[1])) {
      lateral += skeleton.positions[pair[0]] - skeleton.positions[pair[1]];
    }
  }
  Eigen::Vector3d facing = lateral.cross(Eigen::Vector3d::UnitZ());
  facing.z() = 0.0;
  const double norm = facing.norm();
  return norm > 1e-9 ? Eigen::Vector3d(facing / norm) : Eigen::Vector3d::Zero();
}

double kneeFlexion(const Skeleton& skeleton) {
  const Eigen::Vector3d facing = facingDirection(skeleton);
  if (facing.isZero()) return 0.0;
  std::array<double, 2> flexions{};
  int leg_index = 0;
  for (const auto& leg : {std::array<int, 3>{kLeftHip, kLeftKnee, kLeftFoot},
                          std::array<int, 3>{kRightHip, kRightKnee, kRightFoot}}) {
    if (!skeleton.isValid(leg[0]) || !skeleton.isValid(leg[1]) || !skeleton.isValid(leg[2])) return 0.0;
    const Eigen::Vector3d& hip = skeleton.positions[leg[0]];
    const Eigen::Vector3d axis = skeleton.positions[leg[2]] - hip;
    if (axis.squaredNorm() < 1e-6) return 0.0;
    const Eigen::Vector3d to_knee = skeleton.positions[leg[1]] - hip;
    Eigen::Vector3d offset = to_knee - axis * (to_knee.dot(axis) / axis.squaredNorm());
    offset.z() = 0.0;
    flexions[leg_index++] = offset.dot(facing);
  }
  if ((flexions[0] > 0.0) != (flexions[1] > 0.0)) return 0.0;
  return std::abs(flexions[0]) < std::abs(flexions[1]) ? flexions[0] : flexions[1];
}

double trunkLean(const Skeleton& skeleton) {
  const Eigen::Vector3d facing = facingDirection(skeleton);
  if (facing.isZero() || !skeleton.isValid(kNeck) || !skeleton.isValid(kLeftHip) ||
      !skeleton.isValid(kRightHip)) {
    return 0.0;
  }
  Eigen::Vector3d lean = skeleton.positions[kNeck] -
                         0.5 * (skeleton.positions[kLeftHip] + skeleton.positions[kRightHip]);
  lean.z() = 0.0;
  return lean.dot(facing);
}

Skeleton orientedLike(const Skeleton& skeleton, const Skeleton& reference) {
  return labelledLike(skeleton, reference) ? skeleton : mirrored(skeleton);
}

double meanJointDistance(const Skeleton& a, const Skeleton& b) {
  double sum = 0.0;
  int count = 0;
  for (int joint = 0; joint < kJointCount; ++joint) {
    if (!a.isValid(joint) || !b.isValid(joint)) continue;
    sum += (a.positions[joint] - b.positions[joint]).norm();
    ++count;
  }
  return count > 0 ? sum / count : std::numeric_limits<double>::quiet_NaN();
}

const std::vector<std::array<int, 2>>& skeletonBones() {
  static const std::vector<std::array<int, 2>> bones = {
      {kHead, kNeck},          {kNeck, kLeftShoulder},  {kNeck, kRightShoulder},
      {kLeftShoulder, kLeftElbow}, {kLeftElbow, kLeftHand}, {kRightShoulder, kRightElbow},
      {kRightElbow, kRightHand},   {kNeck, kTorso},        {kTorso, kLeftHip},
      {kTorso, kRightHip},     {kLeftHip, kLeftKnee},   {kLeftKnee, kLeftFoot},
      {kRightHip, kRightKnee}, {kRightKnee, kRightFoot}};
  return bones;
}

std::vector<BodyShape> bodyShapes(const BodyRadii& radii) {
  auto cylinder = [](int a, int b, double radius) {
    return BodyShape{ShapeKind::kCylinder, {a, b, -1, -1}, radius, 0.0};
  };
  return {
      BodyShape{ShapeKind::kSphere, {kHead, -1, -1, -1}, radii.head, 0.0},
      cylinder(kNeck, kHead, radii.neck),
      BodyShape{ShapeKind::kBox,
                {kLeftShoulder, kRightShoulder, kRightHip, kLeftHip},
                radii.torso_half_depth,
                radii.torso_margin},
      cylinder(kLeftShoulder, kLeftElbow, radii.upper_arm),
      cylinder(kLeftElbow, kLeftHand, radii.forearm),
      cylinder(kRightShoulder, kRightElbow, radii.upper_arm),
      cylinder(kRightElbow, kRightHand, radii.forearm),
      cylinder(kLeftHip, kLeftKnee, radii.thigh),
      cylinder(kLeftKnee, kLeftFoot, radii.shank),
      cylinder(kRightHip, kRightKnee, radii.thigh),
      cylinder(kRightKnee, kRightFoot, radii.shank),
  };
}

}  // namespace skeleton_fusion::core
