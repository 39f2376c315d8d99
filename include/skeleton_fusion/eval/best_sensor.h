// The oracle "best sensor" row of the evaluation (as in Masse et al.): in each frame, the
// whole skeleton of the one sensor nearest the ground truth, chosen with knowledge of the
// truth. It bounds what picking one sensor per frame could achieve, for the fusion to beat.
//
// Nearest: smallest core::meanJointDistance to the truth (over the joints valid in both).
// A sensor sharing no valid joint with the truth is not a candidate. The criterion ignores
// how many joints a sensor has: a sensor seeing one joint well beats one seeing all fairly.
// Ties go to the lower sensor index.
#pragma once

#include <optional>
#include <vector>

#include "skeleton_fusion/core/skeleton_model.h"

namespace skeleton_fusion::eval {

struct BestSensorChoice {
  int sensor;               // index into the frame's sensor list
  core::Skeleton skeleton;  // that sensor's skeleton, unchanged
  double mean_distance;     // m, to the truth
};

// sensors: one entry per sensor (K >= 1), nullopt for a sensor without a skeleton this frame.
// nullopt when no sensor is a candidate. Throws std::invalid_argument when `sensors` is empty.
std::optional<BestSensorChoice> bestSensor(
    const std::vector<std::optional<core::Skeleton>>& sensors, const core::Skeleton& truth);

// The chosen skeleton alone.
std::optional<core::Skeleton> bestSensorSkeleton(
    const std::vector<std::optional<core::Skeleton>>& sensors, const core::Skeleton& truth);

}  // namespace skeleton_fusion::eval
