// Estimates the constant latency between an estimate stream and the ground truth: the shift
// of the truth that best explains the estimates.
//
// Sign convention: latency d means the estimate stamped t shows the pose the truth had at
// t - d. Positive d: the estimate is stamped later than the truth it shows (processing delay,
// a sensor clock running behind). To align, score estimate(t) against truth(t - d), or
// restamp the estimates to t - d.
//
// Search: d on the grid min_latency, min_latency + step, ..., max_latency minimising the mean
// joint error (the sum of the distances of every joint valid in both skeletons, over all
// matched frames, divided by the number of such joints), then a golden-section search in
// [best - step, best + step] (within the range) down to `tolerance`. So that every candidate
// d is scored on the same frames, only estimates whose whole window [t - max_latency,
// t - min_latency] lies inside the truth's span are used; of these, a frame is skipped at a
// given d when the truth has a gap there (TruthTrack::at gives nullopt) or shares no valid
// joint. A d at which fewer than min_matched_frames frames match is not a candidate.
// The error should be unimodal within a step of its grid minimum: keep `step` well below the
// motion's period.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "skeleton_fusion/core/skeleton_model.h"
#include "skeleton_fusion/eval/truth_track.h"

namespace skeleton_fusion::eval {

struct StampedSkeleton {
  double stamp;  // s
  core::Skeleton skeleton;
};

struct LatencySearchParams {
  double min_latency = -0.5;  // s
  double max_latency = 0.5;   // s
  double step = 0.01;         // s, grid spacing
  double tolerance = 1e-4;    // s, width of the bracket the refinement stops at
  long min_matched_frames = 30;

  // Empty when usable, else what is wrong, naming the value.
  std::string validationError() const;
};

struct LatencyEstimate {
  double latency;       // s, see the sign convention above
  double mean_error;    // m, at that latency
  long matched_frames;  // at that latency
};

// nullopt when no latency in the range matches min_matched_frames frames. Throws
// std::invalid_argument for invalid params, no estimates or an empty truth track.
std::optional<LatencyEstimate> estimateLatency(const std::vector<StampedSkeleton>& estimates,
                                               const TruthTrack& truth,
                                               const LatencySearchParams& params =
                                                   LatencySearchParams());

}  // namespace skeleton_fusion::eval
