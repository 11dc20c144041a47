#pragma once
/// @file Minimum-cost assignment (the Hungarian / Kuhn-Munkres problem) for rectangular
/// cost matrices. The Shelf PCP protocol (FORMAT.md 7) matches predictions to ground truth
/// with it, and tracking can reuse it for detection-to-track matching.

#include <Eigen/Core>
#include <vector>

namespace tcap {

/// Solves min sum_i cost(i, assignment[i]) over one-to-one assignments of rows to columns.
///
/// Any shape is accepted. With rows <= cols every row gets a distinct column; with
/// rows > cols every column gets a distinct row and the remaining rows are left unassigned.
/// This is the same result as padding the matrix to square with zeros and keeping only real
/// pairs, which is what the reference Shelf evaluator does (FORMAT.md 7).
///
/// Runs in O(min(r,c)^2 * max(r,c)) time (shortest augmenting paths with dual potentials,
/// the Jonker-Volgenant style formulation). Costs must be finite; ties are broken
/// deterministically but arbitrarily among optimal assignments.
///
/// @returns one entry per row: the assigned column, or -1 for an unassigned row.
/// @throws std::invalid_argument if a cost is NaN or infinite.
std::vector<int> SolveAssignment(const Eigen::MatrixXd& cost);

/// Total cost of an assignment returned by SolveAssignment (unassigned rows add nothing).
double AssignmentCost(const Eigen::MatrixXd& cost, const std::vector<int>& assignment);

}  // namespace tcap
