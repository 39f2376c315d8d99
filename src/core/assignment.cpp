#include "skeleton_fusion/core/assignment.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "skeleton_fusion/core/number_text.h"

namespace skeleton_fusion::core {

namespace {

// The Hungarian method with row and column potentials on a square matrix (the shortest
// augmenting path form), rows added one at a time. Returns the row of each column.
std::vector<int> hungarian(const Eigen::MatrixXd& a) {
  const int n = static_cast<int>(a.rows());
  const double infinity = std::numeric_limits<double>::infinity();
  // 1-based with a virtual column 0 holding the row being added.
  std::vector<double> row_potential(n + 1, 0.0), column_potential(n + 1, 0.0);
  std::vector<int> row_of(n + 1, 0), previous_column(n + 1, 0);
  for (int row = 1; row <= n; ++row) {
    row_of[0] = row;
    int column = 0;
    std::vector<double> slack(n + 1, infinity);
    std::vector<bool> visited(n + 1, false);
    do {
      visited[column] = true;
      const int current_row = row_of[column];
      double delta = infinity;
      int next_column = 0;
      for (int j = 1; j <= n; ++j) {
        if (visited[j]) continue;
        const double reduced =
            a(current_row - 1, j - 1) - row_potential[current_row] - column_potential[j];
        if (reduced < slack[j]) {
          slack[j] = reduced;
          previous_column[j] = column;
        }
        if (slack[j] < delta) {
          delta = slack[j];
          next_column = j;
        }
      }
      for (int j = 0; j <= n; ++j) {
        if (visited[j]) {
          row_potential[row_of[j]] += delta;
          column_potential[j] -= delta;
        } else {
          slack[j] -= delta;
        }
      }
      column = next_column;
    } while (row_of[column] != 0);
    do {  // augment along the path back to the virtual column
      const int previous = previous_column[column];
      row_of[column] = row_of[previous];
      column = previous;
    } while (column != 0);
  }
  std::vector<int> row_of_column(n);
  for (int j = 1; j <= n; ++j) row_of_column[j - 1] = row_of[j] - 1;
  return row_of_column;
}

}  // namespace

AssignmentResult solveAssignment(const Eigen::MatrixXd& cost, double gate) {
  if (!std::isfinite(gate) || gate <= 0.0) {
    throw std::invalid_argument("assignment gate " + numberText(gate) +
                                " must be finite and positive");
  }
  const int rows = static_cast<int>(cost.rows());
  const int columns = static_cast<int>(cost.cols());
  AssignmentResult result;
  result.column_of_row.assign(rows, -1);
  result.row_of_column.assign(columns, -1);
  result.total_cost = 0.5 * gate * (rows + columns);
  if (rows == 0 || columns == 0) return result;

  auto allowed = [&](int row, int column) {
    const double c = cost(row, column);
    return std::isfinite(c) && c <= gate;
  };
  // Padded square problem: real rows then one "unmatched" row per column; real columns then
  // one "unmatched" column per row. A forbidden entry costs more than leaving everything
  // unmatched, so no optimum uses one.
  const int n = rows + columns;
  double lowest = 0.0;
  for (int i = 0; i < rows; ++i)
    for (int j = 0; j < columns; ++j)
      if (allowed(i, j)) lowest = std::min(lowest, cost(i, j));
  const double forbidden = (n * gate + 1.0) - n * lowest;
  Eigen::MatrixXd padded = Eigen::MatrixXd::Constant(n, n, forbidden);
  for (int i = 0; i < rows; ++i) {
    for (int j = 0; j < columns; ++j)
      if (allowed(i, j)) padded(i, j) = cost(i, j);
    padded(i, columns + i) = 0.5 * gate;
  }
  for (int j = 0; j < columns; ++j) {
    padded(rows + j, j) = 0.5 * gate;
    for (int i = 0; i < rows; ++i) padded(rows + j, columns + i) = 0.0;
  }

  const std::vector<int> row_of_column = hungarian(padded);
  for (int j = 0; j < columns; ++j) {
    const int row = row_of_column[j];
    if (row < rows) {
      result.row_of_column[j] = row;
      result.column_of_row[row] = j;
      result.total_cost += cost(row, j) - gate;
    }
  }
  return result;
}

}  // namespace skeleton_fusion::core
