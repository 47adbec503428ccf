#include "motion/PoseInterpolator.h"

#include <gtest/gtest.h>

using namespace splkit::motion;

TEST(PoseInterpolator, StartsAndEndsAtThePosesWithZeroVelocity) {
  PoseInterpolator p;
  Eigen::VectorXf from(2), to(2), speed(2);
  from << 0.0f, 1.0f;
  to << 1.0f, -1.0f;
  speed << 100.0f, 100.0f;
  p.plan(from, to, 2.0, speed);
  EXPECT_DOUBLE_EQ(p.duration(), 2.0);
  EXPECT_TRUE(p.at(0.0).isApprox(from));
  EXPECT_TRUE(p.at(2.0).isApprox(to));
  EXPECT_TRUE(p.at(5.0).isApprox(to));
  EXPECT_NEAR(p.at(1.0)(0), 0.5f, 1e-6);
  const float v0 = (p.at(1e-4)(0) - p.at(0.0)(0)) / 1e-4f;
  EXPECT_NEAR(v0, 0.0f, 1e-3);
}

TEST(PoseInterpolator, StretchesTheMoveSoNoJointExceedsItsSpeed) {
  PoseInterpolator p;
  Eigen::VectorXf from = Eigen::VectorXf::Zero(2), to(2), speed(2);
  to << 2.0f, 0.1f;
  speed << 1.0f, 1.0f;
  p.plan(from, to, 0.5, speed);
  EXPECT_NEAR(p.duration(), 15.0 / 8.0 * 2.0, 1e-9);
  double peak = 0;
  const double dt = 1e-3;
  for (double t = 0; t < p.duration(); t += dt)
    peak = std::max(peak, double(p.at(t + dt)(0) - p.at(t)(0)) / dt);
  EXPECT_LE(peak, 1.0 + 1e-3);
  EXPECT_GE(peak, 0.99);
}

TEST(PoseInterpolator, RejectsBadInput) {
  PoseInterpolator p;
  Eigen::VectorXf a = Eigen::VectorXf::Zero(2), b = Eigen::VectorXf::Zero(3), s = Eigen::VectorXf::Ones(2);
  EXPECT_THROW(p.plan(a, b, 1.0, s), std::invalid_argument);
  Eigen::VectorXf nan = a;
  nan(0) = std::numeric_limits<float>::quiet_NaN();
  EXPECT_THROW(p.plan(a, nan, 1.0, s), std::invalid_argument);
  EXPECT_THROW(p.plan(a, a, 1.0, Eigen::VectorXf::Zero(2)), std::invalid_argument);
}
