// The NIS monitor: the windowed mean of NIS per degree of freedom against its bound.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "perception/localisation/NisMonitor.h"

namespace splkit::localisation {
namespace {

TEST(NisMonitorTest, NeedsAFewSamplesBeforeJudging) {
  NisMonitor monitor(30, 3.0);
  EXPECT_TRUE(monitor.consistent());
  for (int i = 0; i < 4; ++i)
    monitor.add(100, 1);
  EXPECT_TRUE(monitor.consistent());  // four values say nothing yet
  monitor.add(100, 1);
  EXPECT_FALSE(monitor.consistent());
  EXPECT_DOUBLE_EQ(monitor.mean(), 100);
}

TEST(NisMonitorTest, DividesByTheDegreesOfFreedom) {
  NisMonitor monitor(10, 3.0);
  for (int i = 0; i < 5; ++i)
    monitor.add(6, 3);
  EXPECT_DOUBLE_EQ(monitor.mean(), 2);
  EXPECT_TRUE(monitor.consistent());
  for (int i = 0; i < 5; ++i)
    monitor.add(12, 2);  // 6 per dof: the mean of ten is 4
  EXPECT_DOUBLE_EQ(monitor.mean(), 4);
  EXPECT_FALSE(monitor.consistent());
}

TEST(NisMonitorTest, WindowSlides) {
  NisMonitor monitor(30, 3.0);
  for (int i = 0; i < 30; ++i)
    monitor.add(10, 1);
  EXPECT_FALSE(monitor.consistent());
  for (int i = 0; i < 20; ++i)
    monitor.add(1, 1);
  EXPECT_NEAR(monitor.mean(), (10 * 10 + 20) / 30.0, 1e-12);  // ten old values left: 4 > 3
  EXPECT_FALSE(monitor.consistent());
  for (int i = 0; i < 9; ++i)
    monitor.add(1, 1);
  monitor.add(1, 1);
  EXPECT_DOUBLE_EQ(monitor.mean(), 1);
  EXPECT_TRUE(monitor.consistent());
  EXPECT_EQ(monitor.size(), 30u);
}

TEST(NisMonitorTest, IgnoresBadValuesAndResets) {
  NisMonitor monitor(5, 3.0);
  monitor.add(std::nan(""), 1);
  monitor.add(-1, 1);
  monitor.add(2, 0);
  monitor.add(std::numeric_limits<double>::infinity(), 2);
  EXPECT_EQ(monitor.ignored(), 4u);
  EXPECT_EQ(monitor.size(), 0u);
  for (int i = 0; i < 5; ++i)
    monitor.add(50, 1);
  EXPECT_FALSE(monitor.consistent());
  monitor.reset();
  EXPECT_EQ(monitor.size(), 0u);
  EXPECT_TRUE(monitor.consistent());
  EXPECT_EQ(monitor.mean(), 0);
}

TEST(NisMonitorTest, ShortWindowJudgesWhenFull) {
  NisMonitor monitor(2, 3.0);
  monitor.add(10, 1);
  EXPECT_TRUE(monitor.consistent());
  monitor.add(10, 1);
  EXPECT_FALSE(monitor.consistent());
  NisMonitor clamped(0, 3.0);  // a window below 1 is one value
  clamped.add(10, 1);
  EXPECT_FALSE(clamped.consistent());
}

}  // namespace
}  // namespace splkit::localisation
