#include "skeleton_fusion/eval/accuracy_metrics.h"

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

// Linear interpolation between order statistics at rank p * (n - 1); `sorted` ascending.
double percentile(const std::vector<double>& sorted, double p) {
  if (sorted.empty()) return kNaN;
  const double rank = p * static_cast<double>(sorted.size() - 1);
  const size_t below = static_cast<size_t>(std::floor(rank));
  const size_t above = std::min(below + 1, sorted.size() - 1);
  const double weight = rank - static_cast<double>(below);
  return sorted[below] + weight * (sorted[above] - sorted[below]);
}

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

void AccuracyAccumulator::RunningVariance::add(double value) {
  ++count;
  const double deviation = value - mean;
  mean += deviation / static_cast<double>(count);
  sum_squared_deviations += deviation * (value - mean);
}

double AccuracyAccumulator::RunningVariance::populationStd() const {
  return count >= 2 ? std::sqrt(sum_squared_deviations / static_cast<double>(count)) : kNaN;
}

AccuracyAccumulator::AccuracyAccumulator(const AccuracyOptions& options)
    : options_(options), bone_lengths_(core::skeletonBones().size()) {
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

  const auto& bones = core::skeletonBones();
  for (size_t bone = 0; bone < bones.size(); ++bone) {
    const int from = bones[bone][0], to = bones[bone][1];
    if (!estimate.isValid(from) || !estimate.isValid(to)) continue;
    bone_lengths_[bone].add((estimate.positions[from] - estimate.positions[to]).norm());
  }

  addAcceleration(StampedEstimate{stamp, estimate});
}

void AccuracyAccumulator::addMissing(double stamp, const core::Skeleton& truth) {
  (void)stamp;  // a missing frame only breaks the chain of consecutive estimates
  ++frames_;
  ++missing_frames_;
  for (int joint = 0; joint < core::kJointCount; ++joint) {
    if (truth.isValid(joint)) ++misses_[joint];
  }
  previous_.clear();
}

void AccuracyAccumulator::addAcceleration(const StampedEstimate& newest) {
  if (!std::isfinite(newest.stamp)) {
    previous_.clear();
    return;
  }
  if (previous_.size() == 2) {
    const StampedEstimate& first = previous_[0];
    const StampedEstimate& second = previous_[1];
    const double dt1 = second.stamp - first.stamp;
    const double dt2 = newest.stamp - second.stamp;
    const auto usable = [this](double dt) { return dt > 0.0 && dt <= options_.max_jitter_gap; };
    if (usable(dt1) && usable(dt2)) {
      for (int joint = 0; joint < core::kJointCount; ++joint) {
        if (!first.skeleton.isValid(joint) || !second.skeleton.isValid(joint) ||
            !newest.skeleton.isValid(joint)) {
          continue;
        }
        const Eigen::Vector3d velocity1 =
            (second.skeleton.positions[joint] - first.skeleton.positions[joint]) / dt1;
        const Eigen::Vector3d velocity2 =
            (newest.skeleton.positions[joint] - second.skeleton.positions[joint]) / dt2;
        acceleration_sum_[joint] += (2.0 * (velocity2 - velocity1) / (dt1 + dt2)).norm();
        ++acceleration_count_[joint];
      }
    }
    previous_.erase(previous_.begin());
  }
  previous_.push_back(newest);
}

AccuracySummary AccuracyAccumulator::summary() const {
  AccuracySummary summary;
  summary.frames = frames_;
  summary.missing_frames = missing_frames_;

  std::vector<double> all_errors;
  long all_misses = 0;
  double all_acceleration_sum = 0.0;
  long all_acceleration_count = 0;
  for (int joint = 0; joint < core::kJointCount; ++joint) {
    AccuracyFigures& figures = summary.per_joint[joint];
    std::vector<double> sorted = errors_[joint];
    std::sort(sorted.begin(), sorted.end());
    fillErrorFigures(sorted, misses_[joint], figures);
    figures.swaps = swapped_joints_[joint];
    figures.jitter = mean(acceleration_sum_[joint], acceleration_count_[joint]);

    all_errors.insert(all_errors.end(), sorted.begin(), sorted.end());
    all_misses += misses_[joint];
    all_acceleration_sum += acceleration_sum_[joint];
    all_acceleration_count += acceleration_count_[joint];
  }
  std::sort(all_errors.begin(), all_errors.end());
  fillErrorFigures(all_errors, all_misses, summary.overall);
  summary.overall.swaps = swapped_frames_;
  summary.overall.jitter = mean(all_acceleration_sum, all_acceleration_count);

  // Bone-length spread: overall over all bones, per joint over the bones ending at it.
  std::array<double, core::kJointCount> joint_std_sum{};
  std::array<long, core::kJointCount> joint_bones{};
  double std_sum = 0.0;
  long bones_seen = 0;
  const auto& bones = core::skeletonBones();
  for (size_t bone = 0; bone < bones.size(); ++bone) {
    const double spread = bone_lengths_[bone].populationStd();
    if (std::isnan(spread)) continue;
    std_sum += spread;
    ++bones_seen;
    for (int end : bones[bone]) {
      joint_std_sum[end] += spread;
      ++joint_bones[end];
    }
  }
  summary.overall.bone_std = mean(std_sum, bones_seen);
  for (int joint = 0; joint < core::kJointCount; ++joint) {
    summary.per_joint[joint].bone_std = mean(joint_std_sum[joint], joint_bones[joint]);
  }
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
      pooled.acceleration_sum_[joint] += other.acceleration_sum_[joint];
      pooled.acceleration_count_[joint] += other.acceleration_count_[joint];
    }
    for (size_t bone = 0; bone < pooled.bone_lengths_.size(); ++bone) {
      // Only the count and the squared deviations make the spread; the mean is each part's.
      pooled.bone_lengths_[bone].count += other.bone_lengths_[bone].count;
      pooled.bone_lengths_[bone].sum_squared_deviations +=
          other.bone_lengths_[bone].sum_squared_deviations;
    }
  }
  return pooled.summary();
}

}  // namespace skeleton_fusion::eval
