#include "skeleton_fusion/core/input_plausibility.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace skeleton_fusion::core {

namespace {

void removeJoint(Skeleton* skeleton, int joint) {
  skeleton->positions[joint].setZero();
  skeleton->confidences[joint] = 0.0;
}

}  // namespace

std::vector<FarJoint> refuseFarJoints(Skeleton* skeleton, double max_distance) {
  std::vector<FarJoint> refused;
  for (int joint = 0; joint < kJointCount; ++joint) {
    const Eigen::Vector3d& position = skeleton->positions[joint];
    if (!position.allFinite()) continue;
    const double distance = position.stableNorm();  // 1e200 m does not overflow to inf
    if (distance <= max_distance) continue;
    if (skeleton->confidences[joint] > 0.0) refused.push_back({joint, distance});
    removeJoint(skeleton, joint);
  }
  return refused;
}

std::vector<FarJoint> withholdImplausibleJoints(Skeleton* fused,
                                                const std::vector<Eigen::Vector3d>& sensor_positions,
                                                double max_distance) {
  std::vector<FarJoint> withheld;
  for (int joint = 0; joint < kJointCount; ++joint) {
    if (!(fused->confidences[joint] > 0.0)) continue;
    const Eigen::Vector3d& position = fused->positions[joint];
    double nearest = std::numeric_limits<double>::infinity();
    if (position.allFinite()) {
      for (const Eigen::Vector3d& sensor : sensor_positions) {
        nearest = std::min(nearest, (position - sensor).stableNorm());
      }
    }
    if (nearest <= max_distance) continue;
    withheld.push_back({joint, nearest});
    removeJoint(fused, joint);
  }
  return withheld;
}

std::vector<Eigen::Vector3d> observingSensorPositions(const std::vector<SensorFrame>& frames) {
  std::vector<Eigen::Vector3d> observing, present;
  for (const SensorFrame& frame : frames) {
    // The pose is the sensor's whatever its intrinsics (none for a sensor without masks).
    if (!frame.present) continue;
    present.push_back(frame.camera.position());
    for (const SensorUser& user : frame.users) {
      if (!user.has_skeleton) continue;
      observing.push_back(frame.camera.position());
      break;
    }
  }
  return observing.empty() ? present : observing;
}

std::string describeFarJoints(const std::vector<FarJoint>& joints, double max_distance) {
  std::ostringstream text;
  for (size_t k = 0; k < joints.size(); ++k) {
    text << (k ? ", " : "") << jointName(joints[k].joint) << " at " << joints[k].distance << " m";
  }
  text << " (over " << max_distance << " m)";
  return text.str();
}

}  // namespace skeleton_fusion::core
