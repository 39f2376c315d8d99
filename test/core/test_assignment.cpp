// The gated assignment against a hand-solved case and against brute-force enumeration of every
// partial one-to-one matching on random matrices (fixed, printed seed).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

#include "skeleton_fusion/core/assignment.h"

namespace skeleton_fusion::core {
namespace {

// Least total cost over every partial matching of rows [row, rows) to unused columns, with
// gate / 2 per unmatched row or column (the objective assignment.h states).
double bruteForce(const Eigen::MatrixXd& cost, double gate, int row, std::vector<bool>* used) {
  if (row == cost.rows()) {
    int unmatched_columns = 0;
    for (bool u : *used) unmatched_columns += u ? 0 : 1;
    return 0.5 * gate * unmatched_columns;
  }
  double best = 0.5 * gate + bruteForce(cost, gate, row + 1, used);  // row left unmatched
  for (int j = 0; j < cost.cols(); ++j) {
    const double c = cost(row, j);
    if ((*used)[j] || !std::isfinite(c) || c > gate) continue;
    (*used)[j] = true;
    best = std::min(best, c + bruteForce(cost, gate, row + 1, used));
    (*used)[j] = false;
  }
  return best;
}

double costOf(const AssignmentResult& result, const Eigen::MatrixXd& cost, double gate) {
  double total = 0.0;
  for (size_t i = 0; i < result.column_of_row.size(); ++i) {
    const int j = result.column_of_row[i];
    total += j < 0 ? 0.5 * gate : cost(i, j);
  }
  for (int i : result.row_of_column) total += i < 0 ? 0.5 * gate : 0.0;
  return total;
}

TEST(Assignment, HandSolvedCaseTakesTheCheaperPairing) {
  // Greedy would take (0,0) = 1 and then (1,1) = 9; the optimum is (0,1) + (1,0) = 2 + 3.
  Eigen::MatrixXd cost(2, 2);
  cost << 1, 2,
          3, 9;
  const AssignmentResult result = solveAssignment(cost, 10.0);
  EXPECT_EQ(result.column_of_row, (std::vector<int>{1, 0}));
  EXPECT_EQ(result.row_of_column, (std::vector<int>{1, 0}));
  EXPECT_DOUBLE_EQ(result.total_cost, 5.0);
}

TEST(Assignment, PairsOverTheGateStayUnmatched) {
  Eigen::MatrixXd cost(2, 3);
  const double inf = std::numeric_limits<double>::infinity();
  cost << 0.7, 0.1, inf,
          0.6, 0.2, std::nan("");
  // Gate 0.5: only column 1 can be matched, to row 0 (0.1 < 0.2).
  const AssignmentResult result = solveAssignment(cost, 0.5);
  EXPECT_EQ(result.column_of_row, (std::vector<int>{1, -1}));
  EXPECT_EQ(result.row_of_column, (std::vector<int>{-1, 0, -1}));
  EXPECT_DOUBLE_EQ(result.total_cost, 0.1 + 3 * 0.25);
}

TEST(Assignment, EmptySidesAreAllUnmatched) {
  const AssignmentResult no_rows = solveAssignment(Eigen::MatrixXd(0, 3), 2.0);
  EXPECT_EQ(no_rows.row_of_column, (std::vector<int>{-1, -1, -1}));
  EXPECT_DOUBLE_EQ(no_rows.total_cost, 3.0);
  EXPECT_TRUE(solveAssignment(Eigen::MatrixXd(2, 0), 2.0).row_of_column.empty());
}

TEST(Assignment, RefusesAGateThatIsNotPositive) {
  EXPECT_THROW(solveAssignment(Eigen::MatrixXd::Zero(1, 1), 0.0), std::invalid_argument);
  EXPECT_THROW(solveAssignment(Eigen::MatrixXd::Zero(1, 1), std::nan("")), std::invalid_argument);
}

TEST(Assignment, MatchesBruteForceOnRandomMatrices) {
  const unsigned seed = 20261215;
  SCOPED_TRACE("seed " + std::to_string(seed));
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  for (int trial = 0; trial < 400; ++trial) {
    const int rows = trial % 6, columns = (trial / 6) % 6;
    const double gate = 0.2 + uniform(random);
    Eigen::MatrixXd cost(rows, columns);
    for (int i = 0; i < rows; ++i)
      for (int j = 0; j < columns; ++j)
        cost(i, j) = uniform(random) < 0.1 ? std::numeric_limits<double>::infinity()
                                           : uniform(random);
    const AssignmentResult result = solveAssignment(cost, gate);
    std::vector<bool> used(columns, false);
    const double expected = bruteForce(cost, gate, 0, &used);
    ASSERT_NEAR(result.total_cost, expected, 1e-9) << "trial " << trial;
    ASSERT_NEAR(costOf(result, cost, gate), expected, 1e-9) << "trial " << trial;
    for (int i = 0; i < rows; ++i) {
      const int j = result.column_of_row[i];
      if (j < 0) continue;
      ASSERT_EQ(result.row_of_column[j], i);
      ASSERT_LE(cost(i, j), gate);
    }
  }
}

}  // namespace
}  // namespace skeleton_fusion::core
