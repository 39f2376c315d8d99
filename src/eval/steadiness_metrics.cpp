#include "skeleton_fusion/eval/steadiness_metrics.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace skeleton_fusion::eval {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double mean(double sum, long count) { return count > 0 ? sum / static_cast<double>(count) : kNaN; }
}  // namespace

void SteadinessAccumulator::BoneLength::add(double length) {
  ++count;
  sum += length;
  const double deviation = length - mean;
  mean += deviation / static_cast<double>(count);
  sum_squared_deviations += deviation * (length - mean);
}

SteadinessAccumulator::SteadinessAccumulator(double max_gap)
    : max_gap_(max_gap), bones_(core::skeletonBones().size()) {
  if (!(max_gap > 0.0) || !std::isfinite(max_gap)) {
    throw std::invalid_argument("max_jitter_gap " + std::to_string(max_gap) +
                                " s must be positive and finite");
  }
}

void SteadinessAccumulator::add(double stamp, const core::Skeleton& skeleton) {
  const auto& bones = core::skeletonBones();
  for (size_t bone = 0; bone < bones.size(); ++bone) {
    const int from = bones[bone][0], to = bones[bone][1];
    if (!skeleton.isValid(from) || !skeleton.isValid(to)) continue;
    bones_[bone].add((skeleton.positions[from] - skeleton.positions[to]).norm());
  }

  if (!std::isfinite(stamp)) {
    previous_.clear();
    return;
  }
  if (previous_.size() == 2) {
    const StampedSkeleton& first = previous_[0];
    const StampedSkeleton& second = previous_[1];
    const double dt1 = second.stamp - first.stamp;
    const double dt2 = stamp - second.stamp;
    const auto usable = [this](double dt) { return dt > 0.0 && dt <= max_gap_; };
    if (usable(dt1) && usable(dt2)) {
      for (int joint = 0; joint < core::kJointCount; ++joint) {
        if (!first.skeleton.isValid(joint) || !second.skeleton.isValid(joint) ||
            !skeleton.isValid(joint)) {
          continue;
        }
        const Eigen::Vector3d velocity1 =
            (second.skeleton.positions[joint] - first.skeleton.positions[joint]) / dt1;
        const Eigen::Vector3d velocity2 =
            (skeleton.positions[joint] - second.skeleton.positions[joint]) / dt2;
        acceleration_sum_[joint] += (2.0 * (velocity2 - velocity1) / (dt1 + dt2)).norm();
        ++acceleration_count_[joint];
      }
    }
    previous_.erase(previous_.begin());
  }
  previous_.push_back({stamp, skeleton});
}

void SteadinessAccumulator::pool(const SteadinessAccumulator& other) {
  for (int joint = 0; joint < core::kJointCount; ++joint) {
    acceleration_sum_[joint] += other.acceleration_sum_[joint];
    acceleration_count_[joint] += other.acceleration_count_[joint];
  }
  for (size_t bone = 0; bone < bones_.size(); ++bone) {
    // Only the count and the squared deviations make the spread; the mean is each part's.
    bones_[bone].count += other.bones_[bone].count;
    bones_[bone].sum += other.bones_[bone].sum;
    bones_[bone].sum_squared_deviations += other.bones_[bone].sum_squared_deviations;
  }
  previous_.clear();
}

SteadinessFigures SteadinessAccumulator::figures() const {
  SteadinessFigures figures;
  double all_sum = 0.0;
  long all_count = 0;
  for (int joint = 0; joint < core::kJointCount; ++joint) {
    figures.joint_jitter[joint] = mean(acceleration_sum_[joint], acceleration_count_[joint]);
    all_sum += acceleration_sum_[joint];
    all_count += acceleration_count_[joint];
  }
  figures.jitter = mean(all_sum, all_count);
  figures.jitter_samples = all_count;

  std::array<double, core::kJointCount> joint_std_sum{};
  std::array<long, core::kJointCount> joint_bones{};
  double std_sum = 0.0;
  long bones_seen = 0;
  const auto& bones = core::skeletonBones();
  for (size_t bone = 0; bone < bones.size(); ++bone) {
    const BoneLength& length = bones_[bone];
    const double spread =
        length.count >= 2
            ? std::sqrt(length.sum_squared_deviations / static_cast<double>(length.count))
            : kNaN;
    figures.bone_mean.push_back(mean(length.sum, length.count));
    figures.bone_std.push_back(spread);
    figures.bone_count.push_back(length.count);
    if (std::isnan(spread)) continue;
    std_sum += spread;
    ++bones_seen;
    for (int end : bones[bone]) {
      joint_std_sum[end] += spread;
      ++joint_bones[end];
    }
  }
  figures.mean_bone_std = mean(std_sum, bones_seen);
  for (int joint = 0; joint < core::kJointCount; ++joint) {
    figures.joint_bone_std[joint] = mean(joint_std_sum[joint], joint_bones[joint]);
  }
  return figures;
}

}  // namespace skeleton_fusion::eval
