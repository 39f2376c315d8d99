// Scores one estimator (one row of the evaluation) against ground truth, frame by frame:
// the paper's Figure 4 measure (fraction of joint estimates within 50, 100, 150 and 200 mm),
// the error distribution (MPJPE, median, 95th percentile, maximum), left/right swaps, jitter
// and bone-length stability, overall and per joint.
//
// What is counted:
// - A joint is scored when valid in the truth. Invalid in the estimate (or a frame added by
//   addMissing) it is a miss: beyond every threshold, so in the fractions' denominator, but
//   left out of MPJPE, median, p95 and max, which describe the estimates that exist.
// - Percentiles interpolate linearly between order statistics (rank p * (n - 1), numpy's
//   default): errors 10, 20, ..., 100 mm have median 55 mm and p95 95.5 mm.
// - Swaps, frame criterion (AccuracyFigures::swaps of the overall figures): a frame is swapped
//   when meanJointDistance(estimate, mirrored(truth)) + swap_margin <
//   meanJointDistance(estimate, truth), i.e. the estimate is clearly nearer the truth with
//   left and right exchanged. The margin keeps noise from counting swaps when left and right
//   lie close together (a side view).
// - Swaps, joint criterion (per-joint figures): a lateral joint j (mirroredJoint(j) != j),
//   valid in the estimate and with j and its twin valid in the truth, is swapped when
//   |estimate_j - truth_twin| + swap_margin < |estimate_j - truth_j|. Head, neck and torso
//   never swap.
// - Jitter and bone length: as steadiness_metrics.h, over the estimates add() is given
//   (addMissing() breaks the chain of consecutive estimates). Per joint, bone_std is the mean
//   over the bones that end at that joint.
// A figure without data is NaN (fractions when nothing was scored, too).
#pragma once

#include <array>
#include <vector>

#include "skeleton_fusion/core/skeleton_model.h"
#include "skeleton_fusion/eval/steadiness_metrics.h"

namespace skeleton_fusion::eval {

// The paper's Figure 4 thresholds: a joint estimate within each counts (cumulative).
constexpr std::array<double, 4> kErrorThresholds = {0.05, 0.10, 0.15, 0.20};  // metres

struct AccuracyOptions {
  double swap_margin = 0.05;     // m, see the swap criteria above (>= 0)
  double max_jitter_gap = 0.1;   // s, largest spacing of consecutive estimates used for jitter
};

// The figures of one joint or of all joints together. Distances in metres.
struct AccuracyFigures {
  long count = 0;   // truth joints scored, estimated or missed: the fractions' denominator
  long misses = 0;  // of those, the ones without an estimate
  // Fraction of `count` within each of kErrorThresholds (cumulative).
  std::array<double, kErrorThresholds.size()> within{};
  double mpjpe = 0.0;  // mean error over the existing estimates
  double median = 0.0;
  double p95 = 0.0;
  double max = 0.0;
  long swaps = 0;        // overall: swapped frames; per joint: swapped joint estimates
  double jitter = 0.0;   // m/s^2
  double bone_std = 0.0;
};

struct AccuracySummary {
  long frames = 0;          // add() and addMissing() calls
  long missing_frames = 0;  // addMissing() calls
  AccuracyFigures overall;
  std::array<AccuracyFigures, core::kJointCount> per_joint;
  SteadinessFigures steadiness;  // the jitter and bone figures above, and each bone's own
};

class AccuracyAccumulator {
 public:
  explicit AccuracyAccumulator(const AccuracyOptions& options = AccuracyOptions());

  // One frame at `stamp` (s; only jitter uses it) in which the estimator gave `estimate`.
  void add(double stamp, const core::Skeleton& estimate, const core::Skeleton& truth);
  // One frame in which the estimator gave nothing: every true joint is a miss.
  void addMissing(double stamp, const core::Skeleton& truth);

  AccuracySummary summary() const;
  const AccuracyOptions& options() const { return options_; }

 private:
  friend AccuracySummary pooledSummary(const std::vector<AccuracyAccumulator>& parts);

  AccuracyOptions options_;
  long frames_ = 0;
  long missing_frames_ = 0;
  std::array<std::vector<double>, core::kJointCount> errors_;  // existing estimates only
  std::array<long, core::kJointCount> misses_{};
  long swapped_frames_ = 0;
  std::array<long, core::kJointCount> swapped_joints_{};
  SteadinessAccumulator steadiness_;  // jitter and bone lengths of the estimates
};

// The figures of several accumulators' frames together (one per person of a row): errors,
// misses, swaps and jitter samples pooled (a jitter triple never spans two accumulators); each
// bone's spread pooled within the accumulators (the squared deviations from each one's own
// mean, over the total count), so that two people's different bone lengths are not counted as
// instability. One accumulator: exactly its summary(); none: the summary of nothing.
AccuracySummary pooledSummary(const std::vector<AccuracyAccumulator>& parts);

}  // namespace skeleton_fusion::eval
