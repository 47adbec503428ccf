#pragma once
// Minimum-cost assignment of robots (rows) to tasks (columns) for a matrix of any shape: every robot gets
// at most one task, every task at most one robot, and min(rows, cols) pairs are made. This is the
// reference optimum of bench allocation (SPEC.md 7.5).
//
// Shortest augmenting paths with row and column potentials (the Jonker-Volgenant form of the Hungarian
// method): O(k^2 K) for k = min(rows, cols), K = max(rows, cols).

#include <Eigen/Core>

#include "behaviour/allocation/Problem.h"

namespace splkit::alloc {

struct Solution {
  Assignment assignment;  // assignment[task] = robot, or -1 (only when tasks > robots)
  double cost = 0;        // sum of cost(assignment[j], j) over assigned tasks
};

// Throws std::invalid_argument naming the row and column of the first non-finite entry (an impossible
// pair is a large finite cost, not infinity). An empty matrix gives every task -1 and cost 0.
Solution hungarian(const Eigen::MatrixXd& cost);

}  // namespace splkit::alloc
