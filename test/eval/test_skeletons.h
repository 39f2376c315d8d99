// Test helper of the evaluation tests: a hand-made skeleton whose joints are known exactly.
#pragma once

#include <Eigen/Core>

#include "skeleton_fusion/core/skeleton_model.h"

namespace skeleton_fusion::eval::test {

// A T-pose, z up, the person's left towards +x: head at 1.7 m, shoulders +-0.2 m, elbows
// +-0.45 m, hands +-0.7 m at 1.45 m, hips +-0.1 m. Upper arms and forearms are 0.25 m.
inline core::Skeleton tPose() {
  core::Skeleton skeleton;
  const auto set = [&skeleton](int joint, double x, double z) {
    skeleton.positions[joint] = Eigen::Vector3d(x, 0.0, z);
    skeleton.confidences[joint] = 1.0;
  };
  set(core::kHead, 0.0, 1.70);
  set(core::kNeck, 0.0, 1.50);
  set(core::kTorso, 0.0, 1.20);
  for (int side : {+1, -1}) {
    const bool left = side > 0;
    set(left ? core::kLeftShoulder : core::kRightShoulder, side * 0.20, 1.45);
    set(left ? core::kLeftElbow : core::kRightElbow, side * 0.45, 1.45);
    set(left ? core::kLeftHand : core::kRightHand, side * 0.70, 1.45);
    set(left ? core::kLeftHip : core::kRightHip, side * 0.10, 0.95);
    set(left ? core::kLeftKnee : core::kRightKnee, side * 0.10, 0.50);
    set(left ? core::kLeftFoot : core::kRightFoot, side * 0.10, 0.05);
  }
  return skeleton;
}

// Every joint moved by `offset`.
inline core::Skeleton shifted(core::Skeleton skeleton, const Eigen::Vector3d& offset) {
  for (Eigen::Vector3d& position : skeleton.positions) position += offset;
  return skeleton;
}

}  // namespace skeleton_fusion::eval::test
