#include "skeleton_fusion/core/recent_samples.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace skeleton_fusion::core {

RecentSamples::RecentSamples(size_t capacity) : capacity_(capacity) {
  if (capacity == 0) throw std::invalid_argument("RecentSamples: capacity 0 must be at least 1");
  values_.reserve(capacity);
  sorted_.reserve(capacity);
}

void RecentSamples::add(double value) {
  if (values_.size() < capacity_) {
    values_.push_back(value);
  } else {
    values_[next_] = value;
    next_ = (next_ + 1) % capacity_;
  }
}

void RecentSamples::clear() {
  values_.clear();
  next_ = 0;
}

double RecentSamples::percentile(double p) const {
  if (values_.empty()) return std::numeric_limits<double>::quiet_NaN();
  sorted_.assign(values_.begin(), values_.end());
  std::sort(sorted_.begin(), sorted_.end());
  const double rank = std::clamp(p, 0.0, 100.0) / 100.0 * (sorted_.size() - 1);
  const size_t below = static_cast<size_t>(std::floor(rank));
  const size_t above = std::min(below + 1, sorted_.size() - 1);
  return sorted_[below] + (rank - below) * (sorted_[above] - sorted_[below]);
}

double RecentSamples::max() const {
  if (values_.empty()) return std::numeric_limits<double>::quiet_NaN();
  return *std::max_element(values_.begin(), values_.end());
}

}  // namespace skeleton_fusion::core
