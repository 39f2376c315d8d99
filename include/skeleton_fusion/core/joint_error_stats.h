// Accumulates joint position errors against ground truth: the paper's Figure 4 measure (the
// fraction of joint estimates within 50, 100, 150 and 200 mm) and the mean error (MPJPE).
#pragma once

#include <array>
#include <vector>

#include "skeleton_fusion/core/skeleton_model.h"

namespace skeleton_fusion::core {

constexpr std::array<double, 4> kErrorThresholds = {0.05, 0.10, 0.15, 0.20};  // metres

class JointErrorStats {
 public:
  // Adds one frame. A joint invalid in the estimate counts as an error beyond every threshold
  // (a missed joint is a miss); a joint invalid in the truth is not counted.
  void add(const Skeleton& estimate, const Skeleton& truth);
  // Adds a frame in which the estimator gave nothing: every true joint is a miss.
  void addMissing(const Skeleton& truth);

  long count() const { return static_cast<long>(errors_.size()); }
  // Fraction of joint estimates with error <= threshold (metres).
  double fractionWithin(double threshold) const;
  // Mean error over the estimates that exist (metres); misses are left out of it.
  double meanError() const;
  long misses() const { return misses_; }

 private:
  std::vector<double> errors_;  // metres; +infinity for a miss
  long misses_ = 0;
  double sum_ = 0.0;
};

}  // namespace skeleton_fusion::core
