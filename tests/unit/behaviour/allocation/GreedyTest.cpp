#include "behaviour/allocation/Greedy.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "behaviour/allocation/Hungarian.h"

namespace splkit::alloc {
namespace {

Instance onLine(const std::vector<double>& robotsX, const std::vector<double>& tasksX) {
  Instance in;
  for (double x : robotsX) {
    Robot r;
    r.position = Eigen::Vector2d(x, 0);
    in.robots.push_back(r);
  }
  for (double x : tasksX) {
    Task t;
    t.target = Eigen::Vector2d(x, 0);
    in.tasks.push_back(t);
  }
  return in;
}

Eigen::MatrixXd distances(const Instance& in) {
  Eigen::MatrixXd d(static_cast<Eigen::Index>(in.robots.size()), static_cast<Eigen::Index>(in.tasks.size()));
  for (std::size_t i = 0; i < in.robots.size(); ++i) {
    for (std::size_t j = 0; j < in.tasks.size(); ++j) {
      d(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) =
          (in.tasks[j].target - in.robots[i].position).norm();
    }
  }
  return d;
}

TEST(NearestGreedy, TaskOrderMakesItSuboptimal) {
  // Robots at 0 and 2. Task 0 at 0.9 takes robot 0 (0.9 < 1.1), so task 1 at -3 gets robot 1 (5):
  // 5.9 m in all, where robot 1 -> task 0 (1.1) and robot 0 -> task 1 (3) is 4.1 m.
  const Instance in = onLine({0, 2}, {0.9, -3});
  const Assignment a = nearestGreedy(in);
  EXPECT_EQ(a, (Assignment{0, 1}));
  EXPECT_NEAR(assignmentCost(distances(in), a, 0), 5.9, 1e-12);
  const Solution best = hungarian(distances(in));
  EXPECT_EQ(best.assignment, (Assignment{1, 0}));
  EXPECT_NEAR(best.cost, 4.1, 1e-12);
}

TEST(NearestGreedy, UsesDistanceOnlyNotSpeedOrBattery) {
  Instance in;
  Robot slow;  // 1 m away, crawling, nearly flat
  slow.position = Eigen::Vector2d(1, 0);
  slow.speed = 0.01;
  slow.battery = 0.1;
  Robot quick;  // 1.5 m away, fast and full
  quick.position = Eigen::Vector2d(0, 1.5);
  quick.speed = 0.35;
  in.robots = {slow, quick};
  in.tasks.push_back(Task{});
  EXPECT_EQ(nearestGreedy(in), (Assignment{0}));
  // The weighted utility would have picked the quick one.
  const Eigen::MatrixXd u = utilityCosts(in);
  EXPECT_LT(u(1, 0), u(0, 0));
  EXPECT_EQ(hungarian(u).assignment, (Assignment{1}));
}

TEST(NearestGreedy, TiesGoToTheLowerRobot) {
  EXPECT_EQ(nearestGreedy(onLine({1, -1}, {0})), (Assignment{0}));
  EXPECT_EQ(nearestGreedy(onLine({-1, 1}, {0})), (Assignment{0}));
}

TEST(NearestGreedy, RectangularAndEmpty) {
  EXPECT_EQ(nearestGreedy(onLine({5}, {0, 4, 6})), (Assignment{0, -1, -1}));  // first task takes the robot
  EXPECT_EQ(nearestGreedy(onLine({-2, 3, 0.5}, {1})), (Assignment{2}));
  EXPECT_EQ(nearestGreedy(onLine({}, {1, 2})), (Assignment{-1, -1}));
  EXPECT_TRUE(nearestGreedy(onLine({1}, {})).empty());
}

TEST(GlobalGreedy, CheapestPairFirstIsSuboptimal) {
  Eigen::MatrixXd c(2, 2);
  c << 1, 2,  //
      2, 100;
  const Assignment a = globalGreedy(c);
  EXPECT_EQ(a, (Assignment{0, 1}));  // takes the 1, is left with the 100
  EXPECT_DOUBLE_EQ(assignmentCost(c, a, 0), 101);
  EXPECT_DOUBLE_EQ(hungarian(c).cost, 4);
}

TEST(GlobalGreedy, IgnoresIndexOrder) {
  Eigen::MatrixXd c(2, 2);
  c << 5, 4,  //
      1, 9;
  EXPECT_EQ(globalGreedy(c), (Assignment{1, 0}));
}

TEST(GlobalGreedy, RectangularAndTies) {
  Eigen::MatrixXd wide(2, 3);
  wide << 1, 2, 3,  //
      1, 5, 0.5;
  EXPECT_EQ(globalGreedy(wide), (Assignment{0, -1, 1}));

  Eigen::MatrixXd tall(3, 2);
  tall << 3, 3,  //
      1, 2,      //
      1, 0.5;
  EXPECT_EQ(globalGreedy(tall), (Assignment{1, 2}));  // (1, 0) and (2, 0) tie at 1: the lower robot

  EXPECT_EQ(globalGreedy(Eigen::MatrixXd::Ones(2, 2)), (Assignment{0, 1}));
  EXPECT_EQ(globalGreedy(Eigen::MatrixXd(0, 2)), (Assignment{-1, -1}));
}

TEST(GlobalGreedy, NonFiniteEntryNamesRowAndColumn) {
  Eigen::MatrixXd c = Eigen::MatrixXd::Zero(2, 3);
  c(1, 2) = std::numeric_limits<double>::infinity();
  try {
    globalGreedy(c);
    FAIL() << "infinity accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("row 1, col 2"), std::string::npos) << e.what();
  }
}

TEST(Greedy, NeverBeatsTheOptimumAndAssignsMinSize) {
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    const int robots = static_cast<int>(seed % 5) + 1;
    const int tasks = static_cast<int>((seed / 5) % 5) + 1;
    const Instance in = randomInstance(robots, tasks, seed);
    const Eigen::MatrixXd u = utilityCosts(in);
    const double best = hungarian(u).cost;
    for (const Assignment& a : {nearestGreedy(in), globalGreedy(u)}) {
      ASSERT_EQ(a.size(), in.tasks.size());
      std::vector<int> seen(in.robots.size(), 0);
      int assigned = 0;
      for (int r : a) {
        if (r < 0) continue;
        EXPECT_EQ(seen[static_cast<std::size_t>(r)]++, 0);
        ++assigned;
      }
      EXPECT_EQ(assigned, std::min(robots, tasks));
      EXPECT_GE(assignmentCost(u, a, 0), best - 1e-9);
    }
  }
}

}  // namespace
}  // namespace splkit::alloc
