#include "eval/hungarian.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <random>
#include <set>
#include <stdexcept>

namespace tcap {
namespace {

// Exhaustive minimum over all assignments that match min(rows, cols) pairs: every row picks
// a distinct column or nothing, and exactly min(rows, cols) rows pick one.
void BruteForce(const Eigen::MatrixXd& c, int row, std::vector<bool>& col_used, int pairs, double sum, double& best) {
  const int rows = static_cast<int>(c.rows()), cols = static_cast<int>(c.cols());
  if (row == rows) {
    if (pairs == std::min(rows, cols)) best = std::min(best, sum);
    return;
  }
  if (rows - row > std::min(rows, cols) - pairs) BruteForce(c, row + 1, col_used, pairs, sum, best);  // row left out
  for (int j = 0; j < cols; ++j) {
    if (col_used[j]) continue;
    col_used[j] = true;
    BruteForce(c, row + 1, col_used, pairs + 1, sum + c(row, j), best);
    col_used[j] = false;
  }
}

double BruteForceMin(const Eigen::MatrixXd& c) {
  std::vector<bool> used(c.cols(), false);
  double best = std::numeric_limits<double>::infinity();
  BruteForce(c, 0, used, 0, 0.0, best);
  return best;
}

// The result must be a valid assignment of min(rows, cols) distinct pairs.
void ExpectValid(const Eigen::MatrixXd& c, const std::vector<int>& a) {
  ASSERT_EQ(static_cast<int>(a.size()), c.rows());
  std::set<int> cols;
  int pairs = 0;
  for (int col : a) {
    if (col < 0) {
      EXPECT_EQ(col, -1);
      continue;
    }
    EXPECT_LT(col, c.cols());
    EXPECT_TRUE(cols.insert(col).second) << "column " << col << " assigned twice";
    ++pairs;
  }
  EXPECT_EQ(pairs, std::min(c.rows(), c.cols()));
}

TEST(Hungarian, MatchesBruteForceOnRandomRectangularMatrices) {
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> value(-5.0, 10.0);
  int checked = 0;
  for (int rows = 1; rows <= 6; ++rows) {
    for (int cols = 1; cols <= 6; ++cols) {
      for (int trial = 0; trial < 40; ++trial) {
        Eigen::MatrixXd c(rows, cols);
        for (int i = 0; i < rows; ++i)
          for (int j = 0; j < cols; ++j) c(i, j) = value(rng);
        const std::vector<int> a = SolveAssignment(c);
        ExpectValid(c, a);
        EXPECT_NEAR(AssignmentCost(c, a), BruteForceMin(c), 1e-9) << "rows " << rows << " cols " << cols << "\n" << c;
        ++checked;
      }
    }
  }
  EXPECT_EQ(checked, 36 * 40);
}

TEST(Hungarian, HandlesTiesAndSmallIntegerCosts) {
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> value(0, 2);  // many equal costs: lots of optimal ties
  for (int trial = 0; trial < 300; ++trial) {
    const int rows = 1 + trial % 5, cols = 1 + (trial / 5) % 5;
    Eigen::MatrixXd c(rows, cols);
    for (int i = 0; i < rows; ++i)
      for (int j = 0; j < cols; ++j) c(i, j) = value(rng);
    const std::vector<int> a = SolveAssignment(c);
    ExpectValid(c, a);
    EXPECT_DOUBLE_EQ(AssignmentCost(c, a), BruteForceMin(c));
  }
  const Eigen::MatrixXd flat = Eigen::MatrixXd::Constant(4, 4, 3.0);
  const std::vector<int> a = SolveAssignment(flat);
  ExpectValid(flat, a);
  EXPECT_DOUBLE_EQ(AssignmentCost(flat, a), 12.0);
}

TEST(Hungarian, KnownSquareAndTallCases) {
  Eigen::MatrixXd c(3, 3);
  c << 4, 1, 3,
       2, 0, 5,
       3, 2, 2;
  EXPECT_EQ(SolveAssignment(c), (std::vector<int>{1, 0, 2}));  // cost 1 + 2 + 2 = 5, unique
  Eigen::MatrixXd tall(3, 1);
  tall << 5, 1, 3;
  EXPECT_EQ(SolveAssignment(tall), (std::vector<int>{-1, 0, -1}));
}

TEST(Hungarian, EmptyAndSingleRow) {
  EXPECT_TRUE(SolveAssignment(Eigen::MatrixXd(0, 0)).empty());
  EXPECT_TRUE(SolveAssignment(Eigen::MatrixXd(0, 3)).empty());
  EXPECT_EQ(SolveAssignment(Eigen::MatrixXd(2, 0)), (std::vector<int>{-1, -1}));
  Eigen::MatrixXd row(1, 5);
  row << 3, 2, -1, 7, 0;
  EXPECT_EQ(SolveAssignment(row), (std::vector<int>{2}));
  Eigen::MatrixXd one(1, 1);
  one << 4;
  EXPECT_EQ(SolveAssignment(one), (std::vector<int>{0}));
}

TEST(Hungarian, RejectsNonFiniteCosts) {
  Eigen::MatrixXd c = Eigen::MatrixXd::Zero(2, 2);
  c(1, 0) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(SolveAssignment(c), std::invalid_argument);
}

TEST(Hungarian, LargerMatrixIsLocallyOptimalAndTransposeInvariant) {
  // 40x60 is too big for brute force: check the optimality conditions that are cheap to
  // check (no improving pair swap, no improving move to a free column) and the transpose.
  std::mt19937 rng(99);
  std::uniform_real_distribution<double> value(0.0, 1.0);
  Eigen::MatrixXd c(40, 60);
  for (int i = 0; i < 40; ++i)
    for (int j = 0; j < 60; ++j) c(i, j) = value(rng);
  const std::vector<int> a = SolveAssignment(c);
  ExpectValid(c, a);
  const double cost = AssignmentCost(c, a);
  // No pairwise swap of columns, and no move of a row to a free column, improves an optimum.
  std::vector<bool> used(60, false);
  for (int col : a) used[col] = true;
  for (int i = 0; i < 40; ++i) {
    for (int k = i + 1; k < 40; ++k)
      EXPECT_GE(c(i, a[k]) + c(k, a[i]) + 1e-12, c(i, a[i]) + c(k, a[k]));
    for (int j = 0; j < 60; ++j)
      if (!used[j]) {
        EXPECT_GE(c(i, j) + 1e-12, c(i, a[i]));
      }
  }
  const std::vector<int> t = SolveAssignment(c.transpose());
  EXPECT_NEAR(AssignmentCost(c.transpose(), t), cost, 1e-9);
}

}  // namespace
}  // namespace tcap
