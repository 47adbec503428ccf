#pragma once
// The simple allocators bench allocation compares with the AHP auction and the Hungarian optimum.

#include <Eigen/Core>

#include "behaviour/allocation/Problem.h"

namespace splkit::alloc {

// "Nearest-robot greedy, one metric": tasks in index order, each takes the free robot nearest to its
// target by straight-line distance only (speed, energy and battery are ignored; ties go to the lower
// robot index). Tasks left when the robots run out get -1.
Assignment nearestGreedy(const Instance& instance);

// Repeatedly assigns the cheapest remaining (robot, task) pair of `cost` (rows = robots, cols = tasks);
// ties go to the lower robot, then the lower task. Throws std::invalid_argument naming the row and column
// of a non-finite entry.
Assignment globalGreedy(const Eigen::MatrixXd& cost);

}  // namespace splkit::alloc
