#include "behaviour/allocation/Problem.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>

namespace splkit::alloc {
namespace {

// An independent splitmix64 and the documented draw order, to pin randomInstance bit for bit.
struct Reference {
  std::uint64_t state;
  std::uint64_t next() {
    std::uint64_t z = (state += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
  }
  double uniform(double lo, double hi) {
    return std::fma(hi - lo, static_cast<double>(next() >> 11) * 0x1.0p-53, lo);
  }
};

Robot robot(double x, double y, double speed, double energyPerMetre, double battery) {
  Robot r;
  r.position = Eigen::Vector2d(x, y);
  r.speed = speed;
  r.energyPerMetre = energyPerMetre;
  r.battery = battery;
  return r;
}

Task task(double x, double y) {
  Task t;
  t.target = Eigen::Vector2d(x, y);
  return t;
}

TEST(Problem, TaskCostsByHand) {
  const Robot r = robot(0, 0, 0.5, 2, 0.5);
  const Costs c = taskCosts(r, task(3, 4));
  EXPECT_DOUBLE_EQ(c[0], 10);  // 5 m at 0.5 m/s
  EXPECT_DOUBLE_EQ(c[1], 20);  // 5 m * 2 / 0.5
  EXPECT_DOUBLE_EQ(c[2], 5);
  // Starting where an earlier task left it, 4 s into its plan.
  const Costs later = taskCosts(r, Eigen::Vector2d(3, 0), 4, task(3, 4));
  EXPECT_DOUBLE_EQ(later[0], 4 + 8);
  EXPECT_DOUBLE_EQ(later[1], 16);
  EXPECT_DOUBLE_EQ(later[2], 4);
}

TEST(Problem, BatteryIsFlooredAtFivePercent) {
  for (double battery : {0.05, 0.01, 0.0, -1.0}) {
    EXPECT_DOUBLE_EQ(taskCosts(robot(0, 0, 1, 1.5, battery), task(2, 0))[1], 2 * 1.5 / 0.05) << battery;
  }
  EXPECT_DOUBLE_EQ(taskCosts(robot(0, 0, 1, 1.5, 0.06), task(2, 0))[1], 2 * 1.5 / 0.06);
}

TEST(Problem, TaskCostsRejectsWhatCannotBeCosted) {
  EXPECT_THROW(taskCosts(robot(0, 0, 0, 1, 1), task(1, 0)), std::invalid_argument);
  EXPECT_THROW(taskCosts(robot(0, 0, -0.2, 1, 1), task(1, 0)), std::invalid_argument);
  EXPECT_THROW(taskCosts(robot(std::nan(""), 0, 0.2, 1, 1), task(1, 0)), std::invalid_argument);
  EXPECT_THROW(taskCosts(robot(0, 0, 0.2, 1, 1), task(1, std::numeric_limits<double>::infinity())),
               std::invalid_argument);
}

TEST(Problem, UtilityCostsByHand) {
  Instance in;
  in.robots = {robot(0, 0, 1, 1, 1), robot(0, 0, 0.5, 2, 0.5)};
  in.tasks = {task(1, 0), task(2, 0)};
  in.criteriaWeights = Eigen::Vector3d(0.5, 0.3, 0.2);
  // (time, energy, distance): r0 t0 (1, 1, 1), r0 t1 (2, 2, 2), r1 t0 (2, 4, 1), r1 t1 (4, 8, 2).
  // Means: time 9/4 = 2.25, energy 15/4 = 3.75, distance 6/4 = 1.5.
  const Eigen::MatrixXd u = utilityCosts(in);
  ASSERT_EQ(u.rows(), 2);
  ASSERT_EQ(u.cols(), 2);
  EXPECT_NEAR(u(0, 0), 0.5 * 1 / 2.25 + 0.3 * 1 / 3.75 + 0.2 * 1 / 1.5, 1e-12);  // 0.435556
  EXPECT_NEAR(u(0, 1), 0.5 * 2 / 2.25 + 0.3 * 2 / 3.75 + 0.2 * 2 / 1.5, 1e-12);  // 0.871111
  EXPECT_NEAR(u(1, 0), 0.5 * 2 / 2.25 + 0.3 * 4 / 3.75 + 0.2 * 1 / 1.5, 1e-12);  // 0.897778
  EXPECT_NEAR(u(1, 1), 0.5 * 4 / 2.25 + 0.3 * 8 / 3.75 + 0.2 * 2 / 1.5, 1e-12);  // 1.795556
  EXPECT_NEAR(u(0, 0), 0.4355556, 1e-7);
}

TEST(Problem, UtilityCostsZeroMeanUsesScaleOne) {
  Instance in;
  in.robots = {robot(1, 1, 0.2, 1, 1), robot(1, 1, 0.3, 2, 0.4)};
  in.tasks = {task(1, 1)};  // every robot already there: every criterion is 0 everywhere
  const Eigen::MatrixXd u = utilityCosts(in);
  EXPECT_EQ(u(0, 0), 0.0);
  EXPECT_EQ(u(1, 0), 0.0);
}

TEST(Problem, UtilityCostsShapesAndWeights) {
  Instance in = randomInstance(3, 0, 1);
  EXPECT_EQ(utilityCosts(in).rows(), 3);
  EXPECT_EQ(utilityCosts(in).cols(), 0);
  in = randomInstance(2, 2, 1);
  in.criteriaWeights = Eigen::Vector2d(0.5, 0.5);
  EXPECT_THROW(utilityCosts(in), std::invalid_argument);
}

TEST(Problem, UtilityCostsAreScaleFree) {
  // Doubling every distance doubles every criterion and its mean: the scalar costs do not change.
  const Instance a = randomInstance(4, 3, 99);
  Instance b = a;
  for (Robot& r : b.robots)
    r.position *= 2;
  for (Task& t : b.tasks)
    t.target *= 2;
  EXPECT_TRUE(utilityCosts(a).isApprox(utilityCosts(b), 1e-12));
  // With the SPEC's weights the scaled criteria average 0.7482 + 0.1804 + 0.0714 = 1 over all pairs.
  EXPECT_NEAR(utilityCosts(a).mean(), 1.0, 1e-12);
}

TEST(Problem, ReferenceGeneratorMatchesPublishedSplitMix64) {
  Reference r{1234567};
  EXPECT_EQ(r.next(), 6457827717110365317ULL);
  EXPECT_EQ(r.next(), 3203168211198807973ULL);
  EXPECT_EQ(r.next(), 9817491932198370423ULL);
  Reference zero{0};
  EXPECT_EQ(zero.next(), 0xE220A8397B1DCDAFULL);
}

TEST(Problem, RandomInstanceIsSplitMix64InTheDocumentedOrder) {
  for (std::uint64_t seed : {0ULL, 1ULL, 1234567ULL, 0xFFFFFFFFFFFFFFFFULL}) {
    const Instance in = randomInstance(3, 4, seed);
    Reference ref{seed};
    for (const Robot& r : in.robots) {
      EXPECT_EQ(r.position.x(), ref.uniform(-4.5, 4.5));
      EXPECT_EQ(r.position.y(), ref.uniform(-3, 3));
      EXPECT_EQ(r.speed, ref.uniform(0.15, 0.35));
      EXPECT_EQ(r.energyPerMetre, ref.uniform(0.5, 2));
      EXPECT_EQ(r.battery, ref.uniform(0.3, 1));
    }
    for (const Task& t : in.tasks) {
      EXPECT_EQ(t.target.x(), ref.uniform(-4.5, 4.5));
      EXPECT_EQ(t.target.y(), ref.uniform(-3, 3));
      EXPECT_EQ(t.radius, 0.2);
    }
  }
  // Pinned once, so a change of generator, order or arithmetic shows even if the reference changes with it.
  const Instance in = randomInstance(1, 1, 1234567);
  EXPECT_EQ(in.robots[0].position.x(), -0x1.596aaf282caf4p+0);  // -1.3492841218073268
  EXPECT_EQ(in.tasks[0].target.y(), 0x1.16783214b8602p-1);      // 0.54388576987202009
}

TEST(Problem, RandomInstanceRangesAndDeterminism) {
  const Instance a = randomInstance(200, 150, 42);
  ASSERT_EQ(a.robots.size(), 200u);
  ASSERT_EQ(a.tasks.size(), 150u);
  double minX = 1e9, maxX = -1e9;
  for (const Robot& r : a.robots) {
    EXPECT_GE(r.position.x(), -4.5);
    EXPECT_LT(r.position.x(), 4.5);
    EXPECT_GE(r.position.y(), -3);
    EXPECT_LT(r.position.y(), 3);
    EXPECT_GE(r.speed, 0.15);
    EXPECT_LT(r.speed, 0.35);
    EXPECT_GE(r.energyPerMetre, 0.5);
    EXPECT_LT(r.energyPerMetre, 2);
    EXPECT_GE(r.battery, 0.3);
    EXPECT_LT(r.battery, 1);
    minX = std::min(minX, r.position.x());
    maxX = std::max(maxX, r.position.x());
  }
  EXPECT_LT(minX, -4);  // spread over the whole field, not a corner of it
  EXPECT_GT(maxX, 4);
  for (const Task& t : a.tasks) {
    EXPECT_LE(std::abs(t.target.x()), 4.5);
    EXPECT_LE(std::abs(t.target.y()), 3);
  }
  const Instance b = randomInstance(200, 150, 42);
  const Instance c = randomInstance(200, 150, 43);
  EXPECT_EQ(a.robots[17].position, b.robots[17].position);
  EXPECT_EQ(a.tasks[149].target, b.tasks[149].target);
  EXPECT_NE(a.robots[0].position, c.robots[0].position);
  EXPECT_TRUE(a.criteriaWeights.isApprox(Eigen::Vector3d(0.7482, 0.1804, 0.0714)));
  EXPECT_TRUE(randomInstance(0, 0, 5).robots.empty());
  EXPECT_THROW(randomInstance(-1, 2, 5), std::invalid_argument);
  EXPECT_THROW(randomInstance(1, -2, 5), std::invalid_argument);
}

TEST(Problem, AssignmentCostSumsAndPenalises) {
  Eigen::MatrixXd c(2, 3);
  c << 1, 2, 3,  //
      4, 5, 6;
  EXPECT_DOUBLE_EQ(assignmentCost(c, {1, 0, -1}, 10), 4 + 2 + 10);
  EXPECT_DOUBLE_EQ(assignmentCost(c, {-1, -1, -1}, 2.5), 7.5);
  EXPECT_DOUBLE_EQ(assignmentCost(c, {0, 0, 1}, 0), 1 + 2 + 6);  // a plan may give a robot two tasks
  EXPECT_THROW(assignmentCost(c, {0, 1}, 0), std::invalid_argument);
  EXPECT_THROW(assignmentCost(c, {0, 2, 1}, 0), std::invalid_argument);
  EXPECT_THROW(assignmentCost(c, {0, -2, 1}, 0), std::invalid_argument);
}

}  // namespace
}  // namespace splkit::alloc
