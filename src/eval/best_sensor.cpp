#include "skeleton_fusion/eval/best_sensor.h"

#include <cmath>
#include <stdexcept>

namespace skeleton_fusion::eval {

std::optional<BestSensorChoice> bestSensor(
    const std::vector<std::optional<core::Skeleton>>& sensors, const core::Skeleton& truth) {
  if (sensors.empty()) {
    throw std::invalid_argument("bestSensor: the frame has 0 sensors; at least one is needed");
  }
  std::optional<BestSensorChoice> best;
  for (size_t sensor = 0; sensor < sensors.size(); ++sensor) {
    if (!sensors[sensor]) continue;
    const double distance = core::meanJointDistance(*sensors[sensor], truth);
    if (std::isnan(distance)) continue;  // no joint in common
    if (!best || distance < best->mean_distance) {
      best = BestSensorChoice{static_cast<int>(sensor), *sensors[sensor], distance};
    }
  }
  return best;
}

std::optional<core::Skeleton> bestSensorSkeleton(
    const std::vector<std::optional<core::Skeleton>>& sensors, const core::Skeleton& truth) {
  std::optional<BestSensorChoice> best = bestSensor(sensors, truth);
  if (!best) return std::nullopt;
  return best->skeleton;
}

}  // namespace skeleton_fusion::eval
