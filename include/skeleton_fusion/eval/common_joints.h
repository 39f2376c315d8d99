// MPJPE over the joints two rows both estimated ("common joints"): a row and a reference
// (the oracle best_sensor) scored over the same joints, since a row that misses the hard
// joints has a lower plain MPJPE for it.
//
// Frames are paired by stamp, one to one and in time order: each frame of the row, in stamp
// order, takes the nearer of the first two reference frames not yet taken that lie within
// max_gap of it (later ones are farther). A pair counts the joints whose error is finite in
// both frames (truth and both estimates have the joint).
#pragma once

#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "skeleton_fusion/eval/scored_frame.h"

namespace skeleton_fusion::eval {

struct CommonJointsFigures {
  std::string reference;       // the reference row's name
  long frames = 0;             // frame pairs
  long count = 0;              // joints counted over the pairs
  double mpjpe = std::numeric_limits<double>::quiet_NaN();            // m, the row's
  double reference_mpjpe = std::numeric_limits<double>::quiet_NaN();  // m, the reference's
};

// Frames in any order. Throws std::invalid_argument for a max_gap that is negative or not finite.
CommonJointsFigures commonJoints(std::vector<ScoredFrame> row, std::vector<ScoredFrame> reference,
                                 const std::string& reference_name, double max_gap);

// Several people's frames (first the row's, second the reference's, per person): frames paired
// within each person as above, the counts and sums pooled over the people.
CommonJointsFigures commonJoints(
    const std::vector<std::pair<std::vector<ScoredFrame>, std::vector<ScoredFrame>>>& people,
    const std::string& reference_name, double max_gap);

}  // namespace skeleton_fusion::eval
