// One estimate of a row as scored against the truth, kept frame by frame so that rows can be
// compared with each other (common joints, labelling recovery) after each is scored.
//
// Labelling of a frame, from the mean joint distances to the truth d and to the mirrored truth
// d_m (core::meanJointDistance, joints valid in both) and the swap margin m:
//   swapped   d_m + m < d   (the frame criterion of accuracy_metrics.h)
//   correct   d + m < d_m   (clearly in the truth's labelling)
//   ambiguous otherwise: left and right too close to tell (a side view), no joint in common,
//             or no estimate.
#pragma once

#include <array>

#include "skeleton_fusion/core/skeleton_model.h"

namespace skeleton_fusion::eval {

enum class Labelling { kCorrect, kSwapped, kAmbiguous };

Labelling labellingOf(const core::Skeleton& estimate, const core::Skeleton& truth, double margin);

struct ScoredFrame {
  double stamp = 0.0;     // s
  bool present = false;   // the row gave an estimate
  Labelling labelling = Labelling::kAmbiguous;
  // m, per joint; NaN where the truth or the estimate lacks the joint.
  std::array<double, core::kJointCount> error{};
};

// `estimate` null: the row gave nothing at `stamp`.
ScoredFrame scoreFrame(double stamp, const core::Skeleton* estimate, const core::Skeleton& truth,
                       double swap_margin);

}  // namespace skeleton_fusion::eval
