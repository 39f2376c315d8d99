// Test helper: the mean joint error of estimates against ground truth interpolated at their
// stamps, each skeleton against its nearest person (the evaluation does this properly, with
// every metric).
#pragma once

#include <deque>
#include <vector>

#include "skeleton_fusion/SkeletonArray.h"
#include "skeleton_fusion/ros/conversions.h"

namespace skeleton_fusion::test {

struct TruthError {
  double mean = 0.0;  // m
  int joints = 0;     // joints compared
};

// `truth` in stamp order. Estimates outside the truth's time span are left out.
template <typename EstimatePtr, typename TruthPtr>
TruthError errorAgainstTruth(const std::vector<EstimatePtr>& estimates,
                             const std::deque<TruthPtr>& truth) {
  TruthError result;
  double sum = 0.0;
  size_t next = 1;
  for (const auto& estimate : estimates) {
    if (estimate->skeletons.empty()) continue;
    const ros::Time stamp = estimate->header.stamp;
    while (next < truth.size() && truth[next]->header.stamp < stamp) ++next;
    if (next >= truth.size() || truth[next - 1]->header.stamp > stamp) continue;
    const ros::Time a = truth[next - 1]->header.stamp, b = truth[next]->header.stamp;
    const double w = (b - a).toSec() > 0.0 ? (stamp - a).toSec() / (b - a).toSec() : 0.0;
    // Each estimated skeleton against the person of the truth it is nearest to (by user_id in
    // both samples around its stamp).
    for (const auto& skeleton : estimate->skeletons) {
      const core::Skeleton fused = fromMsg(skeleton);
      double best = -1.0;
      for (const auto& person_a : truth[next - 1]->skeletons) {
        for (const auto& person_b : truth[next]->skeletons) {
          if (person_a.user_id != person_b.user_id) continue;
          const core::Skeleton ta = fromMsg(person_a), tb = fromMsg(person_b);
          double error = 0.0;
          for (int joint = 0; joint < core::kJointCount; ++joint) {
            error += (fused.positions[joint] - ((1.0 - w) * ta.positions[joint] + w * tb.positions[joint])).norm();
          }
          if (best < 0.0 || error < best) best = error;
        }
      }
      if (best < 0.0) continue;
      sum += best;
      result.joints += core::kJointCount;
    }
  }
  if (result.joints > 0) result.mean = sum / result.joints;
  return result;
}

}  // namespace skeleton_fusion::test
