// The odometry motion model: steps in the robot frame, rejected steps, and the noise against hand-computed
// sigmas and sampled spreads.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "perception/localisation/OdometryMotionModel.h"

namespace splkit::localisation {
namespace {

constexpr double kMotionTestHalfPi = 1.5707963267948966;

TEST(OdometryMotionModelTest, StepIsInTheRobotFrameAtTheFirstPose) {
  const OdometryMotionModel model{MotionNoiseParameters{}};
  // Facing +y in the odometry frame: moving +y is moving forwards.
  const auto step = model.step({1, 2, kMotionTestHalfPi}, {1, 2.1, kMotionTestHalfPi + 0.1});
  ASSERT_TRUE(step.has_value());
  EXPECT_NEAR(step->x, 0.1, 1e-12);
  EXPECT_NEAR(step->y, 0.0, 1e-12);
  EXPECT_NEAR(step->theta, 0.1, 1e-12);
  // Across the +-pi seam the turn is the short way round.
  const auto seam = model.step({0, 0, 3.1}, {0, 0, -3.1});
  ASSERT_TRUE(seam.has_value());
  EXPECT_NEAR(seam->theta, 4 * kMotionTestHalfPi - 6.2, 1e-12);
}

TEST(OdometryMotionModelTest, ShortBackwardStepIsOrdinary) {
  const OdometryMotionModel model{MotionNoiseParameters{}};
  const auto step = model.step({1, 0, 0}, {0.95, 0.01, -0.02});
  ASSERT_TRUE(step.has_value());
  EXPECT_NEAR(step->x, -0.05, 1e-12);
  EXPECT_NEAR(step->y, 0.01, 1e-12);
}

TEST(OdometryMotionModelTest, RejectsNonFiniteAbsurdAndResetSteps) {
  const OdometryMotionModel model{MotionNoiseParameters{}};
  const double nan = std::nan(""), inf = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(model.step({0, 0, 0}, {nan, 0, 0}).has_value());
  EXPECT_FALSE(model.step({0, inf, 0}, {0, 0, 0}).has_value());
  EXPECT_FALSE(model.step({0, 0, 0}, {0, 0, nan}).has_value());
  EXPECT_FALSE(model.step({0, 0, 0}, {0.5, 0, 0}).has_value());  // beyond maxStepXy (0.3)
  EXPECT_FALSE(model.step({0, 0, 0}, {0, 0, 1.5}).has_value());  // beyond maxStepTheta (1.0)
  // An odometry reset: the cumulative pose jumps back to the origin, a long step backwards.
  EXPECT_FALSE(model.step({3, 1, 0.5}, {0, 0, 0}).has_value());
  EXPECT_TRUE(model.step({0, 0, 0}, {0.29, 0, 0.99}).has_value());
}

TEST(OdometryMotionModelTest, CovarianceAsComputedByHand) {
  const OdometryMotionModel model{MotionNoiseParameters{}};
  // d = 0.1, |dtheta| = 0.05: sigma_xy = 0.002 + 0.15 * 0.1 = 0.017,
  // sigma_theta = 0.002 + 0.1 * 0.05 + 0.05 * 0.1 = 0.012.
  const Eigen::Matrix3d c = model.covariance({0.1, 0, 0.05}, BodyState::Upright);
  EXPECT_NEAR(c(0, 0), 0.017 * 0.017, 1e-15);
  EXPECT_NEAR(c(1, 1), 0.017 * 0.017, 1e-15);
  EXPECT_NEAR(c(2, 2), 0.012 * 0.012, 1e-15);
  EXPECT_EQ(c(0, 1), 0.0);
  // Standing still keeps the floor.
  const Eigen::Matrix3d still = model.covariance({0, 0, 0}, BodyState::Upright);
  EXPECT_NEAR(still(0, 0), 0.002 * 0.002, 1e-15);
  EXPECT_NEAR(still(2, 2), 0.002 * 0.002, 1e-15);
}

TEST(OdometryMotionModelTest, SpreadGrowsWithDistanceAndTurn) {
  const OdometryMotionModel model{MotionNoiseParameters{}};
  const Eigen::Matrix3d shortStep = model.covariance({0.05, 0, 0}, BodyState::Upright);
  const Eigen::Matrix3d longStep = model.covariance({0.2, 0.05, 0}, BodyState::Upright);
  const Eigen::Matrix3d turn = model.covariance({0.05, 0, 0.5}, BodyState::Upright);
  EXPECT_GT(longStep(0, 0), shortStep(0, 0));
  EXPECT_GT(longStep(2, 2), shortStep(2, 2));
  EXPECT_GT(turn(2, 2), shortStep(2, 2));
  EXPECT_EQ(turn(0, 0), shortStep(0, 0));
}

TEST(OdometryMotionModelTest, FallStateWidensTheStep) {
  const OdometryMotionModel model{MotionNoiseParameters{}};
  const Pose2 step{0.1, 0, 0.05};
  for (const BodyState state : {BodyState::Falling, BodyState::Lying, BodyState::GettingUp}) {
    const Eigen::Matrix3d c = model.covariance(step, state);
    EXPECT_NEAR(c(0, 0), 0.017 * 0.017 + 0.05 * 0.05, 1e-15);
    EXPECT_NEAR(c(2, 2), 0.012 * 0.012 + 0.6 * 0.6, 1e-15);
  }
}

// Mean and standard deviations of many samples of one step from one pose.
struct MotionSampledSpread {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero(), sigma = Eigen::Vector3d::Zero();
};

MotionSampledSpread motionSampleSpread(const OdometryMotionModel& model, const Pose2& pose, const Pose2& step,
                                       BodyState state, int n) {
  Random random(7);
  Eigen::Vector3d sum = Eigen::Vector3d::Zero(), sum2 = Eigen::Vector3d::Zero();
  const Pose2 expected = pose * step;
  for (int i = 0; i < n; ++i) {
    const Pose2 p = model.sample(pose, step, state, random);
    // Relative to the noise-free result, in the robot frame at the start (where the noise is drawn).
    const Eigen::Vector2d d = Pose2{0, 0, pose.theta}.toLocal({p.x - expected.x, p.y - expected.y});
    const Eigen::Vector3d e(d.x(), d.y(), wrapAngle(p.theta - expected.theta));
    sum += e;
    sum2 += e.cwiseAbs2();
  }
  MotionSampledSpread s;
  s.mean = sum / n;
  s.sigma = (sum2 / n - s.mean.cwiseAbs2()).cwiseSqrt();
  return s;
}

TEST(OdometryMotionModelTest, SampleMeanIsTheStepAndSpreadIsTheCovariance) {
  const OdometryMotionModel model{MotionNoiseParameters{}};
  const Pose2 pose{1, -1, 2.0}, step{0.1, 0, 0.05};
  const int n = 20000;
  const MotionSampledSpread s = motionSampleSpread(model, pose, step, BodyState::Upright, n);
  // The mean is within 4 standard errors of the step's end, the sigmas within 3 % of the model's.
  EXPECT_NEAR(s.mean.x(), 0, 4 * 0.017 / std::sqrt(n));
  EXPECT_NEAR(s.mean.y(), 0, 4 * 0.017 / std::sqrt(n));
  EXPECT_NEAR(s.mean.z(), 0, 4 * 0.012 / std::sqrt(n));
  // The rotation noise moves the end point a little too (second order), hence the tolerance.
  EXPECT_NEAR(s.sigma.x(), 0.017, 0.03 * 0.017);
  EXPECT_NEAR(s.sigma.y(), 0.017, 0.03 * 0.017);
  EXPECT_NEAR(s.sigma.z(), 0.012, 0.03 * 0.012);
  const MotionSampledSpread fallen = motionSampleSpread(model, pose, step, BodyState::Falling, n);
  EXPECT_NEAR(fallen.sigma.z(), std::hypot(0.012, 0.6), 0.03 * 0.6);
  EXPECT_GT(fallen.sigma.x(), 2.5 * s.sigma.x());
}

}  // namespace
}  // namespace splkit::localisation
