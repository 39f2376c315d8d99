// The last N values of a measure (e.g. the fusion's latency per published frame) and their
// percentiles, for diagnostics: bounded memory, no allocation once full.
#pragma once

#include <cstddef>
#include <vector>

namespace skeleton_fusion::core {

class RecentSamples {
 public:
  explicit RecentSamples(size_t capacity = 512);

  void add(double value);
  void clear();
  size_t count() const { return values_.size(); }
  // The p-th percentile (0..100) of the values held, by linear interpolation between order
  // statistics (numpy's default); NaN when empty.
  double percentile(double p) const;
  double max() const;

 private:
  size_t capacity_;
  size_t next_ = 0;  // slot the next value overwrites once full
  std::vector<double> values_;
  mutable std::vector<double> sorted_;  // scratch of percentile()
};

}  // namespace skeleton_fusion::core
