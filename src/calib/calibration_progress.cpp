#include "skeleton_fusion/calib/calibration_progress.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "skeleton_fusion/eval/percentile.h"

namespace skeleton_fusion::calib {

std::string SensorProgress::text() const {
  char line[256];
  if (nearest > 0.0) {
    std::snprintf(line, sizeof line, "%s: %ld/%ld with someone, %ld shared, area %.1f-%.1f m deep, %.0f deg wide",
                  name.c_str(), with_someone, captures, shared_views, nearest, farthest, width_degrees);
  } else {
    std::snprintf(line, sizeof line, "%s: %ld/%ld with someone, %ld shared, nobody confidently seen yet", name.c_str(),
                  with_someone, captures, shared_views);
  }
  return line;
}

std::vector<SensorProgress> calibrationProgress(const std::vector<SensorRecording>& recordings,
                                                const ProgressParams& params) {
  // Each sensor's stamps with someone, ascending (the captures are).
  std::vector<std::vector<double>> seen(recordings.size());
  for (size_t s = 0; s < recordings.size(); ++s) {
    for (const Capture& capture : recordings[s].captures) {
      if (!capture.users.empty()) seen[s].push_back(capture.stamp);
    }
  }
  const auto seen_near = [&](size_t sensor, double stamp) {
    const std::vector<double>& stamps = seen[sensor];
    auto it = std::lower_bound(stamps.begin(), stamps.end(), stamp - params.share_window);
    return it != stamps.end() && *it <= stamp + params.share_window;
  };
  std::vector<SensorProgress> progress;
  for (size_t s = 0; s < recordings.size(); ++s) {
    SensorProgress sensor;
    sensor.name = recordings[s].name;
    sensor.captures = static_cast<long>(recordings[s].captures.size());
    sensor.with_someone = static_cast<long>(seen[s].size());
    for (const double stamp : seen[s]) {
      for (size_t other = 0; other < recordings.size(); ++other) {
        if (other != s && seen_near(other, stamp)) {
          ++sensor.shared_views;
          break;
        }
      }
    }
    std::vector<double> depths, angles;
    for (const Capture& capture : recordings[s].captures) {
      for (const UserSkeleton& user : capture.users) {
        const core::Skeleton torso_only = confidentJoints(user.skeleton, params.min_confidence);
        if (!torso_only.isValid(core::kTorso)) continue;
        const Eigen::Vector3d& torso = torso_only.positions[core::kTorso];
        if (!(torso.z() > 0.0)) continue;
        depths.push_back(torso.z());
        angles.push_back(std::atan2(torso.x(), torso.z()) * 180.0 / M_PI);
      }
    }
    if (!depths.empty()) {
      std::sort(depths.begin(), depths.end());
      std::sort(angles.begin(), angles.end());
      sensor.nearest = eval::percentile(depths, params.percentile);
      sensor.farthest = eval::percentile(depths, 1.0 - params.percentile);
      sensor.width_degrees =
          eval::percentile(angles, 1.0 - params.percentile) - eval::percentile(angles, params.percentile);
    }
    progress.push_back(sensor);
  }
  return progress;
}

}  // namespace skeleton_fusion::calib
