#include "eval/hungarian.h"

#include <limits>
#include <stdexcept>

namespace tcap {
namespace {

// Core solver for n <= m (rows <= columns). Rows are inserted one at a time; for each new row
// a Dijkstra-like search over columns, on reduced costs c(i,j) - u(i) - v(j) >= 0, finds the
// cheapest augmenting path to a free column. The potentials u, v keep the reduced costs
// non-negative, so each insertion costs O(n m) and the whole solve O(n^2 m).
std::vector<int> SolveWide(const Eigen::MatrixXd& c) {
  const int n = static_cast<int>(c.rows());
  const int m = static_cast<int>(c.cols());
  const double kInf = std::numeric_limits<double>::infinity();
  // 1-based columns; column 0 is a virtual start column holding the row being inserted.
  std::vector<double> u(n + 1, 0.0), v(m + 1, 0.0);
  std::vector<int> row_of_col(m + 1, 0);  // row (1-based) matched to each column, 0 = free
  std::vector<int> prev_col(m + 1, 0);    // predecessor column on the shortest path tree
  std::vector<double> min_to(m + 1);
  std::vector<char> used(m + 1);
  for (int i = 1; i <= n; ++i) {
    row_of_col[0] = i;
    int j0 = 0;
    std::fill(min_to.begin(), min_to.end(), kInf);
    std::fill(used.begin(), used.end(), 0);
    do {
      used[j0] = 1;
      const int i0 = row_of_col[j0];
      double delta = kInf;
      int j1 = -1;
      for (int j = 1; j <= m; ++j) {
        if (used[j]) continue;
        const double reduced = c(i0 - 1, j - 1) - u[i0] - v[j];
        if (reduced < min_to[j]) min_to[j] = reduced, prev_col[j] = j0;
        if (min_to[j] < delta) delta = min_to[j], j1 = j;
      }
      // j1 is always found: n <= m, so an unused column remains while the path is open.
      for (int j = 0; j <= m; ++j) {
        if (used[j]) {
          u[row_of_col[j]] += delta;
          v[j] -= delta;
        } else {
          min_to[j] -= delta;
        }
      }
      j0 = j1;
    } while (row_of_col[j0] != 0);
    // Flip the matching along the path back to the virtual column.
    do {
      const int j1 = prev_col[j0];
      row_of_col[j0] = row_of_col[j1];
      j0 = j1;
    } while (j0 != 0);
  }
  std::vector<int> assignment(n, -1);
  for (int j = 1; j <= m; ++j)
    if (row_of_col[j] != 0) assignment[row_of_col[j] - 1] = j - 1;
  return assignment;
}

}  // namespace

std::vector<int> SolveAssignment(const Eigen::MatrixXd& cost) {
  if (!cost.allFinite()) throw std::invalid_argument("SolveAssignment: costs must be finite");
  const int rows = static_cast<int>(cost.rows());
  const int cols = static_cast<int>(cost.cols());
  if (rows == 0) return {};
  if (cols == 0) return std::vector<int>(rows, -1);
  if (rows <= cols) return SolveWide(cost);
  // Tall matrix: assign columns to rows on the transpose, then invert the map.
  const std::vector<int> row_of_col = SolveWide(cost.transpose());
  std::vector<int> assignment(rows, -1);
  for (int j = 0; j < cols; ++j) assignment[row_of_col[j]] = j;
  return assignment;
}

double AssignmentCost(const Eigen::MatrixXd& cost, const std::vector<int>& assignment) {
  double total = 0.0;
  for (int i = 0; i < static_cast<int>(assignment.size()); ++i)
    if (assignment[i] >= 0) total += cost(i, assignment[i]);
  return total;
}

}  // namespace tcap
