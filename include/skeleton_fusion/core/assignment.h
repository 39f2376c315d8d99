// The assignment problem with gating: rows (e.g. tracks) matched one-to-one to columns (e.g.
// one sensor's skeletons, or ground-truth people) at least total cost, where a pair costing
// more than the gate may not be matched and any row or column may stay unmatched.
//
// Leaving a row and a column both unmatched costs `gate` (half each), so a pair is matched
// exactly when that lowers the total: a pair of cost c < gate is always worth taking unless
// its row or column does better elsewhere. Solved exactly by the Hungarian method (Kuhn 1955;
// Munkres 1957) on the square problem padded with one "unmatched" column per row and one
// "unmatched" row per column, O((R + C)^3): a few microseconds for the 4 x 8 of a busy rig.
#pragma once

#include <vector>

#include <Eigen/Core>

namespace skeleton_fusion::core {

struct AssignmentResult {
  std::vector<int> column_of_row;  // per row: its column, or -1 when unmatched
  std::vector<int> row_of_column;  // per column: its row, or -1 when unmatched
  double total_cost = 0.0;         // matched pairs' costs plus gate / 2 per unmatched row or column
};

// cost: rows x columns; entries that are not finite or exceed `gate` are never matched.
// Throws std::invalid_argument when gate is not finite and positive.
AssignmentResult solveAssignment(const Eigen::MatrixXd& cost, double gate);

}  // namespace skeleton_fusion::core
