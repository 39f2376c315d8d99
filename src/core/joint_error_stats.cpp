#include "skeleton_fusion/core/joint_error_stats.h"

#include <limits>

namespace skeleton_fusion::core {

void JointErrorStats::add(const Skeleton& estimate, const Skeleton& truth) {
  for (int joint = 0; joint < kJointCount; ++joint) {
    if (!truth.isValid(joint)) continue;
    if (!estimate.isValid(joint)) {
      errors_.push_back(std::numeric_limits<double>::infinity());
      ++misses_;
      continue;
    }
    const double error = (estimate.positions[joint] - truth.positions[joint]).norm();
    errors_.push_back(error);
    sum_ += error;
  }
}

void JointErrorStats::addMissing(const Skeleton& truth) { add(Skeleton(), truth); }

double JointErrorStats::fractionWithin(double threshold) const {
  if (errors_.empty()) return std::numeric_limits<double>::quiet_NaN();
  long within = 0;
  for (double error : errors_) within += error <= threshold ? 1 : 0;
  return static_cast<double>(within) / errors_.size();
}

double JointErrorStats::meanError() const {
  const long measured = count() - misses_;
  return measured > 0 ? sum_ / measured : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace skeleton_fusion::core
