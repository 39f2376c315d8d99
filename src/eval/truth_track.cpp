#include "skeleton_fusion/eval/truth_track.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace skeleton_fusion::eval {

TruthTrack::TruthTrack(double max_gap) : max_gap_(max_gap) {
  if (!(max_gap > 0.0) || !std::isfinite(max_gap)) {
    throw std::invalid_argument("TruthTrack: max_gap " + std::to_string(max_gap) +
                                " s must be positive and finite");
  }
}

TruthAppend TruthTrack::append(double stamp, const core::Skeleton& skeleton) {
  if (!std::isfinite(stamp)) return TruthAppend::kIgnored;
  TruthAppend result = TruthAppend::kAppended;
  if (!stamps_.empty() && stamp == stamps_.back()) {
    samples_.back() = skeleton;
    return TruthAppend::kReplacedLast;
  }
  if (!stamps_.empty() && stamp < stamps_.back()) {
    clear();
    ++resets_;
    result = TruthAppend::kReset;
  }
  stamps_.push_back(stamp);
  samples_.push_back(skeleton);
  return result;
}

void TruthTrack::clear() {
  stamps_.clear();
  samples_.clear();
}

void TruthTrack::transformSamples(
    const std::function<core::Skeleton(const core::Skeleton&)>& change) {
  for (core::Skeleton& sample : samples_) sample = change(sample);
}

double TruthTrack::startTime() const {
  return stamps_.empty() ? std::numeric_limits<double>::quiet_NaN() : stamps_.front();
}

double TruthTrack::endTime() const {
  return stamps_.empty() ? std::numeric_limits<double>::quiet_NaN() : stamps_.back();
}

std::optional<core::Skeleton> TruthTrack::at(double stamp) const {
  // The comparisons are false for a NaN stamp, which therefore falls outside.
  if (stamps_.empty() || !(stamp >= stamps_.front() && stamp <= stamps_.back())) {
    return std::nullopt;
  }
  const size_t after = std::upper_bound(stamps_.begin(), stamps_.end(), stamp) - stamps_.begin();
  const size_t before = after - 1;  // after >= 1 since stamp >= front
  if (stamps_[before] == stamp) return samples_[before];
  // Here before < after < size(): stamp lies strictly between two samples.
  const double spacing = stamps_[after] - stamps_[before];
  if (spacing > max_gap_) return std::nullopt;

  const double weight = (stamp - stamps_[before]) / spacing;
  const core::Skeleton& first = samples_[before];
  const core::Skeleton& second = samples_[after];
  core::Skeleton result;  // every joint invalid until set
  for (int joint = 0; joint < core::kJointCount; ++joint) {
    if (!first.isValid(joint) || !second.isValid(joint)) continue;
    result.positions[joint] =
        (1.0 - weight) * first.positions[joint] + weight * second.positions[joint];
    result.confidences[joint] =
        (1.0 - weight) * first.confidences[joint] + weight * second.confidences[joint];
  }
  return result;
}

}  // namespace skeleton_fusion::eval
