#include "behaviour/allocation/Problem.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "framework/Random.h"

namespace splkit::alloc {
namespace {

// The field's half extents: SPL field 9 m x 6 m centred at the origin.
constexpr double kHalfLength = 4.5;
constexpr double kHalfWidth = 3.0;
// A nearly flat battery would make energy explode; below this fraction it counts as this fraction.
constexpr double kBatteryFloor = 0.05;

// The instance generator's draws: splitmix64 (framework/Random.h), the same bits on every platform.
class InstanceRandom {
 public:
  explicit InstanceRandom(std::uint64_t seed) : random_(seed) {}
  // An explicit fma: compilers may or may not contract lo + (hi - lo) * u into one (clang does by default,
  // GCC in ISO mode does not), which would change the last bit between builds.
  double uniform(double lo, double hi) { return std::fma(hi - lo, random_.uniform(), lo); }

 private:
  Random random_;
};

void requireFinite(double value, const char* what) {
  if (!std::isfinite(value))
    throw std::invalid_argument(std::string("taskCosts: ") + what + " is not finite");
}

}  // namespace

Costs taskCosts(const Robot& robot, const Eigen::Vector2d& from, double busySeconds, const Task& task) {
  requireFinite(from.x(), "start x");
  requireFinite(from.y(), "start y");
  requireFinite(task.target.x(), "target x");
  requireFinite(task.target.y(), "target y");
  requireFinite(busySeconds, "busySeconds");
  requireFinite(robot.energyPerMetre, "energyPerMetre");
  requireFinite(robot.battery, "battery");
  if (!(robot.speed > 0) || !std::isfinite(robot.speed)) {
    throw std::invalid_argument("taskCosts: speed must be positive and finite, got " +
                                std::to_string(robot.speed));
  }
  const double distance = (task.target - from).norm();
  const double time = busySeconds + distance / robot.speed;
  const double energy = distance * robot.energyPerMetre / std::max(robot.battery, kBatteryFloor);
  return Costs{time, energy, distance};
}

Instance randomInstance(int robots, int tasks, std::uint64_t seed) {
  if (robots < 0 || tasks < 0) {
    throw std::invalid_argument("randomInstance: negative size (robots " + std::to_string(robots) +
                                ", tasks " + std::to_string(tasks) + ")");
  }
  InstanceRandom rng(seed);
  Instance instance;
  instance.robots.resize(static_cast<std::size_t>(robots));
  instance.tasks.resize(static_cast<std::size_t>(tasks));
  // The draw order is part of the contract: a seed names the same instance forever.
  for (Robot& r : instance.robots) {
    const double x = rng.uniform(-kHalfLength, kHalfLength);
    const double y = rng.uniform(-kHalfWidth, kHalfWidth);
    r.position = Eigen::Vector2d(x, y);
    r.speed = rng.uniform(0.15, 0.35);
    r.energyPerMetre = rng.uniform(0.5, 2.0);
    r.battery = rng.uniform(0.3, 1.0);
  }
  for (Task& t : instance.tasks) {
    const double x = rng.uniform(-kHalfLength, kHalfLength);
    const double y = rng.uniform(-kHalfWidth, kHalfWidth);
    t.target = Eigen::Vector2d(x, y);
  }
  return instance;
}

Eigen::MatrixXd utilityCosts(const Instance& instance) {
  if (instance.criteriaWeights.size() != kCriteria) {
    throw std::invalid_argument("utilityCosts: " + std::to_string(instance.criteriaWeights.size()) +
                                " criteria weights, expected " + std::to_string(kCriteria));
  }
  const auto n = static_cast<Eigen::Index>(instance.robots.size());
  const auto m = static_cast<Eigen::Index>(instance.tasks.size());
  Eigen::MatrixXd result(n, m);
  if (n == 0 || m == 0) return result;

  std::vector<Costs> costs(static_cast<std::size_t>(n * m));
  Costs sum{};
  for (Eigen::Index i = 0; i < n; ++i) {
    for (Eigen::Index j = 0; j < m; ++j) {
      const Costs c = taskCosts(instance.robots[static_cast<std::size_t>(i)],
                                instance.tasks[static_cast<std::size_t>(j)]);
      costs[static_cast<std::size_t>(i * m + j)] = c;
      for (int k = 0; k < kCriteria; ++k)
        sum[k] += c[k];
    }
  }
  Costs scale{};
  for (int k = 0; k < kCriteria; ++k) {
    const double mean = sum[k] / static_cast<double>(n * m);
    // Every pair equal to zero on a criterion (all robots already at every target): that criterion
    // contributes nothing whatever the scale, so 1 only has to avoid 0 / 0.
    scale[k] = mean > 0 ? mean : 1.0;
  }
  for (Eigen::Index i = 0; i < n; ++i) {
    for (Eigen::Index j = 0; j < m; ++j) {
      const Costs& c = costs[static_cast<std::size_t>(i * m + j)];
      double v = 0;
      for (int k = 0; k < kCriteria; ++k)
        v += instance.criteriaWeights[k] * c[k] / scale[k];
      result(i, j) = v;
    }
  }
  return result;
}

double assignmentCost(const Eigen::MatrixXd& cost, const Assignment& assignment, double unassignedPenalty) {
  if (static_cast<Eigen::Index>(assignment.size()) != cost.cols()) {
    throw std::invalid_argument("assignmentCost: assignment has " + std::to_string(assignment.size()) +
                                " tasks, cost matrix has " + std::to_string(cost.cols()) + " columns");
  }
  double total = 0;
  for (std::size_t j = 0; j < assignment.size(); ++j) {
    const int robot = assignment[j];
    if (robot == -1) {
      total += unassignedPenalty;
      continue;
    }
    if (robot < 0 || robot >= cost.rows()) {
      throw std::invalid_argument("assignmentCost: task " + std::to_string(j) + " has robot " +
                                  std::to_string(robot) + ", cost matrix has " + std::to_string(cost.rows()) +
                                  " rows");
    }
    total += cost(robot, static_cast<Eigen::Index>(j));
  }
  return total;
}

}  // namespace splkit::alloc
