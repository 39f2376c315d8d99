#include "skeleton_fusion/sim/body_capsules.h"

namespace skeleton_fusion::sim {

using core::Skeleton;

BodyCapsuleRadii BodyCapsuleRadii::scaled(double factor) const {
  BodyCapsuleRadii result = *this;
  for (double* radius : {&result.head, &result.neck, &result.upper_trunk, &result.lower_trunk,
                         &result.shoulder_girdle, &result.trunk_side, &result.pelvis,
                         &result.upper_arm, &result.forearm, &result.hand, &result.thigh,
                         &result.shank, &result.foot}) {
    *radius *= factor;
  }
  return result;
}

std::vector<Capsule> bodyCapsules(const Skeleton& skeleton, const BodyCapsuleRadii& radii) {
  const auto& p = skeleton.positions;
  const Eigen::Vector3d hip_centre = 0.5 * (p[core::kLeftHip] + p[core::kRightHip]);
  // Direction the body faces, for the feet (they point forward from the ankles).
  Eigen::Vector3d forward =
      (p[core::kLeftShoulder] - p[core::kRightShoulder]).cross(Eigen::Vector3d::UnitZ());
  forward.z() = 0.0;
  forward = forward.norm() > 1e-9 ? forward.normalized() : Eigen::Vector3d::UnitX();
  const Eigen::Vector3d head_top_offset = 0.25 * (p[core::kHead] - p[core::kNeck]);

  std::vector<Capsule> capsules = {
      {p[core::kHead] - head_top_offset, p[core::kHead] + 0.3 * head_top_offset, radii.head},
      {p[core::kNeck], p[core::kHead] - head_top_offset, radii.neck},
      {p[core::kNeck], p[core::kTorso], radii.upper_trunk},
      {p[core::kTorso], hip_centre, radii.lower_trunk},
      {p[core::kLeftShoulder], p[core::kRightShoulder], radii.shoulder_girdle},
      {p[core::kLeftShoulder], p[core::kLeftHip], radii.trunk_side},
      {p[core::kRightShoulder], p[core::kRightHip], radii.trunk_side},
      {p[core::kLeftHip], p[core::kRightHip], radii.pelvis},
  };
  for (int side = 0; side < 2; ++side) {
    const int shoulder = side == 0 ? core::kLeftShoulder : core::kRightShoulder;
    const int elbow = side == 0 ? core::kLeftElbow : core::kRightElbow;
    const int hand = side == 0 ? core::kLeftHand : core::kRightHand;
    const int hip = side == 0 ? core::kLeftHip : core::kRightHip;
    const int knee = side == 0 ? core::kLeftKnee : core::kRightKnee;
    const int foot = side == 0 ? core::kLeftFoot : core::kRightFoot;
    const Eigen::Vector3d forearm = p[hand] - p[elbow];
    const Eigen::Vector3d hand_centre =
        p[hand] + (forearm.norm() > 1e-9 ? Eigen::Vector3d(0.08 * forearm.normalized())
                                         : Eigen::Vector3d::Zero());
    capsules.push_back({p[shoulder], p[elbow], radii.upper_arm});
    capsules.push_back({p[elbow], p[hand], radii.forearm});
    capsules.push_back({hand_centre, hand_centre, radii.hand});
    capsules.push_back({p[hip], p[knee], radii.thigh});
    capsules.push_back({p[knee], p[foot], radii.shank});
    capsules.push_back({p[foot], p[foot] + 0.15 * forward, radii.foot});
  }
  return capsules;
}

}  // namespace skeleton_fusion::sim
