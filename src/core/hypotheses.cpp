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

JointNoise mirroredNoise(const JointNoise& noise) {
  JointNoise mirrored_noise;
  for (int joint = 0; joint < kJointCount; ++joint) mirrored_noise[mirroredJoint(joint)] = noise[joint];
  return mirrored_noise;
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

JointNoise sensorJointNoise(const Skeleton& skeleton, const PinholeCamera& camera,
                            double jitter_at_2m) {
  JointNoise noise;
  for (int joint = 0; joint < kJointCount; ++joint) {
    if (!skeleton.isValid(joint)) {
      noise[joint] = kFilledJointNoise;
      continue;
    }
    const double depth = camera.toCamera(skeleton.positions[joint]).z();
    noise[joint] = jitter_at_2m * (depth / 2.0) * (depth / 2.0);
  }
  return noise;
}

void buildHypotheses(const std::vector<SensorSkeleton>& sensors, const Skeleton* kalman,
                     const JointNoise& kalman_noise, const HypothesisOptions& options,
                     std::vector<Hypothesis>* out) {
  out->clear();
  const int sensor_count = static_cast<int>(sensors.size());
  if (options.sensors) {
    for (int k = 0; k < sensor_count; ++k) {
      const Skeleton* skeleton = sensors[k].skeleton;
      if (skeleton == nullptr || skeleton->validJointCount() == 0) continue;
      out->push_back(Hypothesis{HypothesisKind::kSensor, k, *skeleton, sensors[k].noise});
    }
  }
  if (options.mirrored_sensors) {
    for (int k = 0; k < sensor_count; ++k) {
      const Skeleton* skeleton = sensors[k].skeleton;
      if (skeleton == nullptr || skeleton->validJointCount() == 0) continue;
      out->push_back(Hypothesis{HypothesisKind::kMirroredSensor, k, mirrored(*skeleton),
                                mirroredNoise(sensors[k].noise)});
    }
  }
  if (options.kalman && kalman != nullptr && kalman->validJointCount() > 0) {
    out->push_back(Hypothesis{HypothesisKind::kKalman, -1, *kalman, kalman_noise});
  }
}

}  // namespace skeleton_fusion::core
