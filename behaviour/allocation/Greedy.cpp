#include "behaviour/allocation/Greedy.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace splkit::alloc {

Assignment nearestGreedy(const Instance& instance) {
  Assignment assignment(instance.tasks.size(), -1);
  std::vector<char> busy(instance.robots.size(), 0);
  for (std::size_t j = 0; j < instance.tasks.size(); ++j) {
    int best = -1;
    double bestDistance = 0;
    for (std::size_t i = 0; i < instance.robots.size(); ++i) {
      if (busy[i]) continue;
      const double d = (instance.tasks[j].target - instance.robots[i].position).norm();
      // Strictly less: on a tie the lower index, found first, stays.
      if (best < 0 || d < bestDistance) {
        best = static_cast<int>(i);
        bestDistance = d;
      }
    }
    if (best < 0) break;  // every robot is busy; the remaining tasks stay -1
    assignment[j] = best;
    busy[static_cast<std::size_t>(best)] = 1;
  }
  return assignment;
}

Assignment globalGreedy(const Eigen::MatrixXd& cost) {
  struct Pair {
    double cost;
    int robot;
    int task;
  };
  std::vector<Pair> pairs;
  pairs.reserve(static_cast<std::size_t>(cost.size()));
  for (Eigen::Index i = 0; i < cost.rows(); ++i) {
    for (Eigen::Index j = 0; j < cost.cols(); ++j) {
      if (!std::isfinite(cost(i, j))) {
        throw std::invalid_argument("globalGreedy: cost at row " + std::to_string(i) + ", col " +
                                    std::to_string(j) + " is not finite (" + std::to_string(cost(i, j)) +
                                    ")");
      }
      pairs.push_back({cost(i, j), static_cast<int>(i), static_cast<int>(j)});
    }
  }
  // One sort and a sweep is the same as "take the cheapest remaining pair" over and over: a pair skipped
  // because its robot or task is taken can never become available again.
  std::sort(pairs.begin(), pairs.end(), [](const Pair& a, const Pair& b) {
    if (a.cost != b.cost) return a.cost < b.cost;
    if (a.robot != b.robot) return a.robot < b.robot;
    return a.task < b.task;
  });
  Assignment assignment(static_cast<std::size_t>(cost.cols()), -1);
  std::vector<char> busy(static_cast<std::size_t>(cost.rows()), 0);
  const auto wanted = static_cast<std::size_t>(std::min(cost.rows(), cost.cols()));
  std::size_t made = 0;
  for (const Pair& p : pairs) {
    if (made == wanted) break;
    const auto r = static_cast<std::size_t>(p.robot);
    const auto t = static_cast<std::size_t>(p.task);
    if (busy[r] || assignment[t] >= 0) continue;
    busy[r] = 1;
    assignment[t] = p.robot;
    ++made;
  }
  return assignment;
}

}  // namespace splkit::alloc
