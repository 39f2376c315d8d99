// The candidate skeletons of one frame (the trellis' states): the sensors' skeletons, beyond the
// paper their mirrored copies (NiTE assumes a frontal user and swaps left and right when it
// sees the back), and the Kalman filter's skeleton. Each kind can be switched off.
#pragma once

#include <string>
#include <vector>

#include "skeleton_fusion/core/dynamic_model.h"
#include "skeleton_fusion/core/pinhole_camera.h"
#include "skeleton_fusion/core/skeleton_model.h"

namespace skeleton_fusion::core {

enum class HypothesisKind { kSensor = 0, kMirroredSensor = 1, kKalman = 2 };
constexpr int kHypothesisKindCount = 3;
const char* hypothesisKindName(HypothesisKind kind);  // "sensor", "mirrored_sensor", "kalman"

struct Hypothesis {
  HypothesisKind kind = HypothesisKind::kSensor;
  int sensor = -1;  // index of the sensor it comes from; -1 for the Kalman hypothesis
  Skeleton skeleton;
  JointNoise noise{};  // expected per-axis noise of each joint (m), for the dynamic model
};

struct HypothesisOptions {
  bool sensors = true;
  bool mirrored_sensors = false;
  bool kalman = true;
};

// Joints that a sensor did not give are taken from `fallback` (the previous fused estimate, or
// the mean of the other sensors) with this confidence, so that every hypothesis can be rendered
// and compared joint by joint.
constexpr double kFilledJointConfidence = 0.05;

// Expected noise of a filled joint (m): it is a guess, not a measurement.
constexpr double kFilledJointNoise = 0.10;

// Noise of a depth sensor's joints: Kinect-class depth error grows with the square of the
// distance, so noise_j = jitter_at_2m * (z_j / 2 m)^2 with z_j the joint's depth in that
// sensor; joints invalid in the skeleton get kFilledJointNoise.
JointNoise sensorJointNoise(const Skeleton& skeleton, const PinholeCamera& camera,
                            double jitter_at_2m);

// The noise of a skeleton's mirrored copy: each joint takes its left/right twin's.
JointNoise mirroredNoise(const JointNoise& noise);

// Copies `skeleton` and fills its invalid joints from the valid joints of `fallback`.
Skeleton completedSkeleton(const Skeleton& skeleton, const Skeleton& fallback);

// One sensor's skeleton and its joint noise; skeleton is null when the sensor gave none.
struct SensorSkeleton {
  const Skeleton* skeleton = nullptr;
  JointNoise noise{};
};

// Appends this frame's hypotheses to `out` (cleared first); kalman is null when the filter has
// no estimate. Skeletons without any valid joint are left out. A mirrored hypothesis carries
// its sensor's noise, mirrored with it.
void buildHypotheses(const std::vector<SensorSkeleton>& sensors, const Skeleton* kalman,
                     const JointNoise& kalman_noise, const HypothesisOptions& options,
                     std::vector<Hypothesis>* out);

}  // namespace skeleton_fusion::core
