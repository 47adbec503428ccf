#include "motion/GyroBias.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace splkit::motion;

namespace {

// Readings of a gyro with a constant offset and white noise (the simulator's defaults: 0.005 rad/s).
struct NoisyGyro {
  Eigen::Vector3d offset{0.002, -0.0015, 0.0025};
  std::mt19937 random{7};
  std::normal_distribution<double> noise{0.0, 0.005};
  Eigen::Vector3d read() { return offset + Eigen::Vector3d(noise(random), noise(random), noise(random)); }
};

// The share of the offset learnt, along it.
double learnt(const GyroBias& b, const Eigen::Vector3d& offset) {
  return b.bias().dot(offset) / offset.squaredNorm();
}

}  // namespace

TEST(GyroBias, TwoSecondsOfStandingLearnMostOfTheOffset) {
  // 2.2 s at 12 ms (what `bench walk` stands before it walks): a fixed 2 s window would have learnt
  // 1 - exp(-1.1) = 0.67 of the offset.
  NoisyGyro gyro;
  GyroBias bias;
  bias.addStill(gyro.read(), 0.0);  // the first reading has no interval: not counted
  EXPECT_EQ(bias.bias(), Eigen::Vector3d::Zero());
  for (int i = 0; i < 183; ++i)
    bias.addStill(gyro.read(), 0.012);
  EXPECT_NEAR(bias.stillSeconds(), 2.196, 1e-9);
  EXPECT_GT(learnt(bias, gyro.offset), 0.8);
  EXPECT_LT((bias.bias() - gyro.offset).norm(), 0.0012);
}

TEST(GyroBias, ASettlingSwayAtTheStartIsForgotten) {
  // The robot settles for 0.1 s after it is placed (rates of 0.03 rad/s about x), then stands still.
  NoisyGyro gyro;
  GyroBias bias;
  for (int i = 0; i < 8; ++i)
    bias.addStill(gyro.read() + Eigen::Vector3d(0.03, 0.0, 0.0), 0.012);
  for (int i = 0; i < 125; ++i)
    bias.addStill(gyro.read(), 0.012);  // 1.5 s
  EXPECT_LT(std::abs(bias.bias().x() - gyro.offset.x()), 0.0015);
  // And learnt meanwhile: a fixed 2 s window would have 0.55 of it, a plain running mean the sway.
  EXPECT_GT(learnt(bias, gyro.offset), 0.8);
}

TEST(GyroBias, AfterTheWindowItFollowsAChangedOffset) {
  NoisyGyro gyro;
  GyroBias bias;
  for (int i = 0; i < 500; ++i)
    bias.addStill(gyro.read(), 0.012);  // 6 s
  EXPECT_LT((bias.bias() - gyro.offset).norm(), 0.0015);
  gyro.offset = Eigen::Vector3d(-0.003, 0.0, 0.001);
  for (int i = 0; i < 1000; ++i)
    bias.addStill(gyro.read(), 0.012);                    // 12 s: six windows
  EXPECT_LT((bias.bias() - gyro.offset).norm(), 0.0015);  // the window's noise: about 0.0005
}

TEST(GyroBias, IgnoresReadingsWithoutAnIntervalOrValue) {
  GyroBias bias;
  bias.addStill(Eigen::Vector3d(1.0, 1.0, 1.0), -0.01);
  bias.addStill(Eigen::Vector3d(std::nan(""), 0.0, 0.0), 0.012);
  EXPECT_EQ(bias.bias(), Eigen::Vector3d::Zero());
  EXPECT_EQ(bias.stillSeconds(), 0.0);
}
