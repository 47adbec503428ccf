#pragma once
// The allocation problem every allocator in splkit is measured on (bench allocation, SPEC.md 7.5):
// robots with a position, speed, energy-loss factor and battery; tasks at points on the field ("reach
// the goal"); a task nature (criteria matrix over time, energy, distance). Costs of robot i for task j,
// lower is better:
//   time     = (the robot's plan time before it can start) + distance / speed      [s]
//   energy   = distance * energyPerMetre / max(battery, 0.05)                    [J-like units]
//   distance = straight-line metres from where the robot would start
//
// The common yardstick ("the AHP-weighted utility"): scalarCost(i, j) = sum_k w_k c_ijk / scale_k, with
// w the task nature's criteria weights and scale_k the mean of criterion k over all robot-task pairs of
// the instance, so criteria in different units weigh as the nature says. The Hungarian optimum of this
// cost is the reference every allocator's cost ratio is taken against.

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <vector>

namespace splkit::alloc {

inline constexpr int kCriteria = 3;  // time, energy, distance
using Costs = std::array<double, kCriteria>;

struct Robot {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  double speed = 0.25;          // m/s
  double energyPerMetre = 1.0;  // energy-loss factor
  double battery = 1.0;         // 0..1
};

struct Task {
  Eigen::Vector2d target = Eigen::Vector2d::Zero();
  double radius = 0.2;  // reached within this distance
};

struct Instance {
  std::vector<Robot> robots;
  std::vector<Task> tasks;
  Eigen::VectorXd criteriaWeights = Eigen::Vector3d(0.7482, 0.1804, 0.0714);  // SPEC.md 7.1's nature
};

// Costs of `robot` doing `task` starting from `from` after `busySeconds` of earlier plan.
Costs taskCosts(const Robot& robot, const Eigen::Vector2d& from, double busySeconds, const Task& task);
inline Costs taskCosts(const Robot& robot, const Task& task) {
  return taskCosts(robot, robot.position, 0.0, task);
}

// A random instance on the SPL field (9 m x 6 m): positions uniform, speeds 0.15..0.35 m/s, energy factors
// 0.5..2, batteries 0.3..1. Deterministic for a seed.
Instance randomInstance(int robots, int tasks, std::uint64_t seed);

// scale_k: the mean of criterion k over all robot-task pairs (1 where that mean is 0).
inline Eigen::Vector3d criterionScales(const Instance& instance) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  double count = 0;
  for (const Robot& r : instance.robots) {
    for (const Task& t : instance.tasks) {
      const Costs c = taskCosts(r, t);
      for (int k = 0; k < kCriteria; ++k)
        sum(k) += c[static_cast<std::size_t>(k)];
      count += 1;
    }
  }
  Eigen::Vector3d scale = Eigen::Vector3d::Ones();
  for (int k = 0; k < kCriteria; ++k) {
    if (count > 0 && sum(k) > 0) scale(k) = sum(k) / count;
  }
  return scale;
}

// sum_k w_k c_k / scale_k: the common yardstick.
inline double scalarCost(const Costs& c, const Eigen::VectorXd& weights, const Eigen::Vector3d& scales) {
  double v = 0;
  for (int k = 0; k < kCriteria; ++k)
    v += weights(k) * c[static_cast<std::size_t>(k)] / scales(k);
  return v;
}

// robots x tasks matrix of scalarCost (see above; computed with criterionScales).
Eigen::MatrixXd utilityCosts(const Instance& instance);

// assignment[j] = robot doing task j, or -1. At most one task per robot in the static problem.
using Assignment = std::vector<int>;

// Sum of cost(assignment[j], j) over assigned tasks; an unassigned task costs `unassignedPenalty`.
double assignmentCost(const Eigen::MatrixXd& cost, const Assignment& assignment, double unassignedPenalty);

}  // namespace splkit::alloc
