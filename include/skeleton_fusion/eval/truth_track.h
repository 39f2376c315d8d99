// A motion-capture ground-truth track: skeletons stamped in seconds, appended in time order,
// read back at any stamp by linear interpolation between the two samples around it, so that
// an estimate can be scored against the truth at its own stamp although the motion capture
// runs at another rate and phase.
//
// Interpolation is per joint; a joint is valid only when valid in both samples (its
// confidence is then interpolated too). No value is given outside the track's span nor across
// a hole in the capture: when the two samples around the stamp lie more than max_gap apart.
// A stamp equal to a sample's gives that sample as it is.
//
// Memory grows with the track (offline evaluation); lookups are O(log n).
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <vector>

#include "skeleton_fusion/core/skeleton_model.h"

namespace skeleton_fusion::eval {

enum class TruthAppend {
  kAppended,      // after the newest sample
  kReplacedLast,  // same stamp as the newest sample: it takes that sample's place
  kReset,         // stamp before the newest (a bag looping): track cleared, started with it
  kIgnored,       // stamp not finite
};

class TruthTrack {
 public:
  // max_gap: s, the largest spacing of two samples interpolated between (> 0).
  explicit TruthTrack(double max_gap = 0.1);

  TruthAppend append(double stamp, const core::Skeleton& skeleton);
  void clear();
  // Every sample replaced by change(sample), e.g. moved into another frame (a rigid move or a
  // relabelling commutes with the interpolation, so at() then gives the moved truth).
  void transformSamples(const std::function<core::Skeleton(const core::Skeleton&)>& change);

  // The truth at `stamp`, or nullopt outside [startTime(), endTime()] or across a gap.
  std::optional<core::Skeleton> at(double stamp) const;

  bool empty() const { return stamps_.empty(); }
  size_t size() const { return stamps_.size(); }
  // Stamps of the oldest and newest sample; NaN when empty.
  double startTime() const;
  double endTime() const;
  double maxGap() const { return max_gap_; }
  // Times the track was cleared by a stamp going backwards.
  long resets() const { return resets_; }

 private:
  double max_gap_;
  std::vector<double> stamps_;  // strictly increasing
  std::vector<core::Skeleton> samples_;
  long resets_ = 0;
};

}  // namespace skeleton_fusion::eval
