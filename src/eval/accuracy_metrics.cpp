#include "skeleton_fusion/eval/accuracy_metrics.h"

#include "skeleton_fusion/eval/percentile.h"
#include "skeleton_fusion/eval/scored_frame.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace skeleton_fusion::eval {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double mean(double sum, long count) { return count > 0 ? sum / static_cast<double>(count) : kNaN; }

// Fills the error figures from the sorted existing errors and the miss count.
void fillErrorFigures(const std::vector<double>& sorted, long misses, AccuracyFigures& figures) {
  figures.misses = misses;
  figures.count = static_cast<long>(sorted.size()) + misses;
  for (size_t level = 0; level < kErrorThresholds.size(); ++level) {
    const long within = std::upper_bound(sorted.begin(), sorted.end(),
                                         kErrorThresholds[level]) - sorted.begin();
    figures.within[level] =
        figures.count > 0 ? static_cast<double>(within) / static_cast<double>(figures.count) : kNaN;
  }
  double sum = 0.0;
  for (double error : sorted) sum += error;
  figures.mpjpe = mean(sum, static_cast<long>(sorted.size()));
  figures.median = percentile(sorted, 0.5);
  figures.p95 = percentile(sorted, 0.95);
  figures.max = sorted.empty() ? kNaN : sorted.back();
}

bool isLateral(int joint) { return core::mirroredJoint(joint) != joint; }
}  // namespace

AccuracyAccumulator::AccuracyAccumulator(const AccuracyOptions& options)
    : options_(options), steadiness_(1.0) {
  if (!(options.swap_margin >= 0.0) || !std::isfinite(options.swap_margin)) {
    throw std::invalid_argument("AccuracyAccumulator: swap_margin " +
                                std::to_string(options.swap_margin) +
                                " m must be finite and not negative");
  }
  if (!(options.max_jitter_gap > 0.0) || !std::isfinite(options.max_jitter_gap)) {
    throw std::invalid_argument("AccuracyAccumulator: max_jitter_gap " +
                                std::to_string(options.max_jitter_gap) +
                                " s must be positive and finite");
  }
  steadiness_ = SteadinessAccumulator(options.max_jitter_gap);
}

void AccuracyAccumulator::add(double stamp, const core::Skeleton& estimate,
                              const core::Skeleton& truth) {
  ++frames_;
  for (int joint = 0; joint < core::kJointCount; ++joint) {
    if (!truth.isValid(joint)) continue;
    if (!estimate.isValid(joint)) {
      ++misses_[joint];
      continue;
    }
    const double error = (estimate.positions[joint] - truth.positions[joint]).norm();
    errors_[joint].push_back(error);

    const int twin = core::mirroredJoint(joint);
    if (isLateral(joint) && truth.isValid(twin)) {
      const double to_twin = (estimate.positions[joint] - truth.positions[twin]).norm();
      if (to_twin + options_.swap_margin < error) ++swapped_joints_[joint];
    }
  }

  if (labellingOf(estimate, truth, options_.swap_margin) == Labelling::kSwapped) ++swapped_frames_;

  steadiness_.add(stamp, estimate);
}

void AccuracyAccumulator::addMissing(double stamp, const core::Skeleton& truth) {
  (void)stamp;  // a missing frame only breaks the chain of consecutive estimates
  ++frames_;
  ++missing_frames_;
  for (int joint = 0; joint < core::kJointCount; ++joint) {
    if (truth.isValid(joint)) ++misses_[joint];
  }
  steadiness_.breakChain();
}

AccuracySummary AccuracyAccumulator::summary() const {
  AccuracySummary summary;
  summary.frames = frames_;
  summary.missing_frames = missing_frames_;

  std::vector<double> all_errors;
  long all_misses = 0;
  summary.steadiness = steadiness_.figures();
  for (int joint = 0; joint < core::kJointCount; ++joint) {
    AccuracyFigures& figures = summary.per_joint[joint];
    std::vector<double> sorted = errors_[joint];
    std::sort(sorted.begin(), sorted.end());
    fillErrorFigures(sorted, misses_[joint], figures);
    figures.swaps = swapped_joints_[joint];
    figures.jitter = summary.steadiness.joint_jitter[joint];
    figures.bone_std = summary.steadiness.joint_bone_std[joint];

    all_errors.insert(all_errors.end(), sorted.begin(), sorted.end());
    all_misses += misses_[joint];
  }
  std::sort(all_errors.begin(), all_errors.end());
  fillErrorFigures(all_errors, all_misses, summary.overall);
  summary.overall.swaps = swapped_frames_;
  summary.overall.jitter = summary.steadiness.jitter;
  summary.overall.bone_std = summary.steadiness.mean_bone_std;
  return summary;
}

AccuracySummary pooledSummary(const std::vector<AccuracyAccumulator>& parts) {
  if (parts.empty()) return AccuracyAccumulator().summary();
  AccuracyAccumulator pooled = parts.front();
  for (size_t part = 1; part < parts.size(); ++part) {
    const AccuracyAccumulator& other = parts[part];
    pooled.frames_ += other.frames_;
    pooled.missing_frames_ += other.missing_frames_;
    pooled.swapped_frames_ += other.swapped_frames_;
    for (int joint = 0; joint < core::kJointCount; ++joint) {
      pooled.errors_[joint].insert(pooled.errors_[joint].end(), other.errors_[joint].begin(),
                                   other.errors_[joint].end());
      pooled.misses_[joint] += other.misses_[joint];
      pooled.swapped_joints_[joint] += other.swapped_joints_[joint];
    }
    pooled.steadiness_.pool(other.steadiness_);
  }
  return pooled.summary();
}

}  // namespace skeleton_fusion::eval
