#include "skeleton_fusion/eval/scored_frame.h"

#include <limits>

namespace skeleton_fusion::eval {

Labelling labellingOf(const core::Skeleton& estimate, const core::Skeleton& truth, double margin) {
  // NaN distances (no joint in common) compare false: ambiguous.
  const double to_truth = core::meanJointDistance(estimate, truth);
  const double to_mirrored = core::meanJointDistance(estimate, core::mirrored(truth));
  if (to_mirrored + margin < to_truth) return Labelling::kSwapped;
  if (to_truth + margin < to_mirrored) return Labelling::kCorrect;
  return Labelling::kAmbiguous;
}

ScoredFrame scoreFrame(double stamp, const core::Skeleton* estimate, const core::Skeleton& truth,
                       double swap_margin) {
  ScoredFrame frame;
  frame.stamp = stamp;
  frame.present = estimate != nullptr;
  frame.error.fill(std::numeric_limits<double>::quiet_NaN());
  if (!estimate) return frame;
  frame.labelling = labellingOf(*estimate, truth, swap_margin);
  for (int joint = 0; joint < core::kJointCount; ++joint) {
    if (truth.isValid(joint) && estimate->isValid(joint)) {
      frame.error[joint] = (estimate->positions[joint] - truth.positions[joint]).norm();
    }
  }
  return frame;
}

}  // namespace skeleton_fusion::eval
