// What can be said of a stream without any ground truth (a real recording with no MoCap):
// how steady its skeletons are (steadiness_metrics.h: jitter, bone-length spread per bone) and,
// for a fused stream, how far it lies from each sensor's skeleton.
//
// - Steadiness: per skeleton id (a fusion track, a sensor's user) its own chain of frames, in
//   the stream's order: a frame without that id breaks its chain. The ids' figures are pooled
//   as the accuracy figures pool people (each bone's spread within each id).
// - Distance to a sensor: for each frame of the stream with skeletons, the sensor's frame
//   nearest in time within sync_window (none: the frame is not counted for that sensor); each
//   of the stream's skeletons against the nearest of that frame's skeletons, by the mean
//   distance over the joints valid in both (core::meanJointDistance). The median of these
//   distances over the stream (m), and how many there were.
#pragma once

#include <string>
#include <vector>

#include "skeleton_fusion/eval/identified_skeleton.h"
#include "skeleton_fusion/eval/steadiness_metrics.h"

namespace skeleton_fusion::eval {

struct SensorDistance {
  std::string sensor;
  long count = 0;       // skeletons compared
  double median = 0.0;  // m; NaN when count is 0
};

struct TruthFreeFigures {
  long frames = 0;           // the stream's frames
  long skeleton_frames = 0;  // of those, with at least one skeleton
  SteadinessFigures steadiness;
  std::vector<SensorDistance> to_sensors;  // in the order the sensors were given
};

struct NamedStream {
  std::string name;
  const std::vector<StreamFrame>* frames;
};

// `stream` and each sensor's frames in stamp order (as recorded). Throws std::invalid_argument
// for a sync_window or max_jitter_gap that is not positive and finite.
TruthFreeFigures truthFreeFigures(const std::vector<StreamFrame>& stream,
                                  const std::vector<NamedStream>& sensors, double sync_window,
                                  double max_jitter_gap);

}  // namespace skeleton_fusion::eval
