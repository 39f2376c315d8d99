#include "skeleton_fusion/core/hypotheses.h"

namespace skeleton_fusion::core {

const char* hypothesisKindName(HypothesisKind kind) {
  switch (kind) {
    case HypothesisKind::kSensor:
      return "sensor";
    case HypothesisKind::kMirroredSensor:
      return "mirrored_sensor";
    case HypothesisKind::kKalman:
      return "kalman";
  }
  return "unknown";
}

Skeleton completedSkeleton(const Skeleton& skeleton, const Skeleton& fallback) {
  Skeleton completed = skeleton;
  for (int joint = 0; joint < kJointCount; ++joint) {
    if (completed.isValid(joint) || !fallback.isValid(joint)) continue;
    completed.positions[joint] = fallback.positions[joint];
    completed.confidences[joint] = kFilledJointConfidence;
  }
  return completed;
}

void buildHypotheses(const std::vector<const Skeleton*>& sensor_skeletons, const Skeleton* kalman,
                     const HypothesisOptions& options, std::vector<Hypothesis>* out) {
  out->clear();
  const int sensor_count = static_cast<int>(sensor_skeletons.size());
  if (options.sensors) {
    for (int k = 0; k < sensor_count; ++k) {
      const Skeleton* skeleton = sensor_skeletons[k];
      if (skeleton == nullptr || skeleton->validJointCount() == 0) continue;
      out->push_back(Hypothesis{HypothesisKind::kSensor, k, *skeleton});
    }
  }
  if (options.mirrored_sensors) {
    for (int k = 0; k < sensor_count; ++k) {
      const Skeleton* skeleton = sensor_skeletons[k];
      if (skeleton == nullptr || skeleton->validJointCount() == 0) continue;
      out->push_back(Hypothesis{HypothesisKind::kMirroredSensor, k, mirrored(*skeleton)});
    }
  }
  if (options.kalman && kalman != nullptr && kalman->validJointCount() > 0) {
    out->push_back(Hypothesis{HypothesisKind::kKalman, -1, *kalman});
  }
}

}  // namespace skeleton_fusion::core
