#include "skeleton_fusion/eval/truth_free_figures.h"

#include "skeleton_fusion/eval/percentile.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>

namespace skeleton_fusion::eval {

namespace {
// Index of the frame of `frames` nearest to `stamp` within `window`, or -1.
long nearestFrame(const std::vector<StreamFrame>& frames, double stamp, double window) {
  const auto after = std::lower_bound(frames.begin(), frames.end(), stamp,
                                      [](const StreamFrame& frame, double t) { return frame.stamp < t; });
  long best = -1;
  double best_gap = window;
  for (auto candidate : {after, after == frames.begin() ? frames.end() : after - 1}) {
    if (candidate == frames.end()) continue;
    const double gap = std::abs(candidate->stamp - stamp);
    if (gap <= best_gap) {
      best_gap = gap;
      best = candidate - frames.begin();
    }
  }
  return best;
}
}  // namespace

TruthFreeFigures truthFreeFigures(const std::vector<StreamFrame>& stream,
                                  const std::vector<NamedStream>& sensors, double sync_window,
                                  double max_jitter_gap) {
  if (!(sync_window > 0.0) || !std::isfinite(sync_window)) {
    throw std::invalid_argument("truth-free figures: sync window " + std::to_string(sync_window) +
                                " s must be positive and finite");
  }
  TruthFreeFigures figures;
  std::map<int, SteadinessAccumulator> per_id;
  std::map<int, size_t> last_frame;  // per id, the index of its newest frame
  for (size_t index = 0; index < stream.size(); ++index) {
    const StreamFrame& frame = stream[index];
    ++figures.frames;
    if (!frame.skeletons.empty()) ++figures.skeleton_frames;
    for (const IdentifiedSkeleton& one : frame.skeletons) {
      SteadinessAccumulator& steadiness =
          per_id.try_emplace(one.id, SteadinessAccumulator(max_jitter_gap)).first->second;
      const auto last = last_frame.find(one.id);
      if (last != last_frame.end() && last->second == index) continue;  // a repeated id
      if (last != last_frame.end() && last->second + 1 != index) steadiness.breakChain();
      steadiness.add(frame.stamp, one.skeleton);
      last_frame[one.id] = index;
    }
  }
  SteadinessAccumulator pooled(max_jitter_gap);
  for (const auto& entry : per_id) pooled.pool(entry.second);
  figures.steadiness = pooled.figures();

  for (const NamedStream& sensor : sensors) {
    std::vector<double> distances;
    for (const StreamFrame& frame : stream) {
      if (frame.skeletons.empty()) continue;
      const long nearest = nearestFrame(*sensor.frames, frame.stamp, sync_window);
      if (nearest < 0) continue;
      const StreamFrame& seen = (*sensor.frames)[nearest];
      for (const IdentifiedSkeleton& one : frame.skeletons) {
        double best = std::numeric_limits<double>::infinity();
        for (const IdentifiedSkeleton& other : seen.skeletons) {
          const double distance = core::meanJointDistance(one.skeleton, other.skeleton);
          if (std::isfinite(distance)) best = std::min(best, distance);
        }
        if (std::isfinite(best)) distances.push_back(best);
      }
    }
    figures.to_sensors.push_back({sensor.name, static_cast<long>(distances.size()), median(distances)});
  }
  return figures;
}

}  // namespace skeleton_fusion::eval
