// The candidate skeletons of one frame (the trellis' states): the sensors' skeletons, beyond the
// paper their mirrored copies (NiTE assumes a frontal user and swaps left and right when it
// sees the back), and the Kalman filter's skeleton. Each kind can be switched off.
#pragma once

#include <string>
#include <vector>

#include "skeleton_fusion/core/skeleton_model.h"

namespace skeleton_fusion::core {

enum class HypothesisKind { kSensor = 0, kMirroredSensor = 1, kKalman = 2 };
constexpr int kHypothesisKindCount = 3;
const char* hypothesisKindName(HypothesisKind kind);  // "sensor", "mirrored_sensor", "kalman"

struct Hypothesis {
  HypothesisKind kind = HypothesisKind::kSensor;
  int sensor = -1;  // index of the sensor it comes from; -1 for the Kalman hypothesis
  Skeleton skeleton;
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

// Copies `skeleton` and fills its invalid joints from the valid joints of `fallback`.
Skeleton completedSkeleton(const Skeleton& skeleton, const Skeleton& fallback);

// Appends this frame's hypotheses to `out` (cleared first). sensor_skeletons[k] is null when
// sensor k gave no skeleton; kalman is null when the filter has no estimate. Skeletons without
// any valid joint are left out.
void buildHypotheses(const std::vector<const Skeleton*>& sensor_skeletons, const Skeleton* kalman,
                     const HypothesisOptions& options, std::vector<Hypothesis>* out);

}  // namespace skeleton_fusion::core
