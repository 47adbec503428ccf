// The pose Kalman filter: prediction and update against hand-computed values, the odometry scale and the
// slip learnt from walks, the gate scaled by the degrees of freedom, the NIS under a biased odometry, and
// malformed measurements.

#include <gtest/gtest.h>

#include <cmath>

#include "framework/Random.h"
#include "perception/localisation/NisMonitor.h"
#include "perception/localisation/OdometryMotionModel.h"
#include "perception/localisation/PoseKalmanFilter.h"

namespace splkit::localisation {
namespace {

constexpr double kKalmanTestPi = 3.14159265358979323846;

LinearMeasurement kalmanMeasurement(const Eigen::VectorXd& residual, const Eigen::MatrixXd& jacobian,
                                    const Eigen::MatrixXd& noise) {
  return LinearMeasurement{residual, jacobian, noise};
}

// A direct measurement of the pose's components (rows of the identity) with sigma per row.
LinearMeasurement kalmanPoseMeasurement(const Pose2& truth, const PoseKalmanFilter& f, Random& random,
                                        double sigmaXy, double sigmaTheta, bool withHeading) {
  const int rows = withHeading ? 3 : 2;
  Eigen::VectorXd r(rows);
  r(0) = truth.x + sigmaXy * random.normal() - f.pose().x;
  r(1) = truth.y + sigmaXy * random.normal() - f.pose().y;
  Eigen::MatrixXd noise = Eigen::MatrixXd::Identity(rows, rows) * sigmaXy * sigmaXy;
  if (withHeading) {
    r(2) = wrapAngle(truth.theta + sigmaTheta * random.normal() - f.pose().theta);
    noise(2, 2) = sigmaTheta * sigmaTheta;
  }
  return kalmanMeasurement(r, Eigen::MatrixXd::Identity(rows, 3), noise);
}

TEST(PoseKalmanFilterTest, UpdateAsComputedByHand) {
  PoseKalmanFilter f{KalmanParameters{}};
  ASSERT_TRUE(f.reset({1, 2, 0.5}, Eigen::Vector3d(0.04, 0.04, 0.01).asDiagonal()));
  // x seen 0.1 m further with variance 0.01: S = 0.05, K = 0.8, NIS = 0.01 / 0.05.
  const auto nis = f.update(kalmanMeasurement(Eigen::VectorXd::Constant(1, 0.1), Eigen::RowVector3d(1, 0, 0),
                                              Eigen::MatrixXd::Constant(1, 1, 0.01)));
  ASSERT_TRUE(nis.has_value());
  EXPECT_NEAR(*nis, 0.2, 1e-12);
  EXPECT_NEAR(f.pose().x, 1.08, 1e-12);
  EXPECT_NEAR(f.pose().y, 2.0, 1e-12);
  // Joseph form: (1 - 0.8)^2 0.04 + 0.8^2 0.01 = 0.008.
  EXPECT_NEAR(f.poseCovariance()(0, 0), 0.008, 1e-12);
  EXPECT_NEAR(f.poseCovariance()(1, 1), 0.04, 1e-12);
  EXPECT_NEAR(f.scale(), 1.0, 1e-12);
  // x and theta at once: S = diag(0.008 + 0.01, 0.02); NIS = 0.05^2 / 0.018 + 0.04^2 / 0.02.
  Eigen::MatrixXd h(2, 3);
  h << 1, 0, 0, 0, 0, 1;
  const auto two =
      f.update(kalmanMeasurement(Eigen::Vector2d(0.05, -0.04), h, Eigen::Matrix2d::Identity() * 0.01));
  ASSERT_TRUE(two.has_value());
  EXPECT_NEAR(*two, 0.0025 / 0.018 + 0.0016 / 0.02, 1e-12);
  EXPECT_NEAR(f.pose().x, 1.08 + 0.05 * 0.008 / 0.018, 1e-12);
  EXPECT_NEAR(f.pose().theta, 0.5 - 0.04 * 0.5, 1e-12);
  EXPECT_NEAR(f.poseCovariance()(2, 2), 0.005, 1e-12);  // 0.5^2 0.01 + 0.5^2 0.01
}

TEST(PoseKalmanFilterTest, PredictAsComputedByHand) {
  KalmanParameters params;
  PoseKalmanFilter f{params};
  ASSERT_TRUE(f.reset({0, 0, kKalmanTestPi / 2}, Eigen::Matrix3d::Zero()));
  // 0.1 m forwards facing +y, noise (a^2, b^2, c^2) in the robot frame.
  ASSERT_TRUE(f.predict({0.1, 0, 0.2}, Eigen::Vector3d(4e-4, 1e-4, 9e-4).asDiagonal()));
  EXPECT_NEAR(f.pose().x, 0, 1e-12);
  EXPECT_NEAR(f.pose().y, 0.1, 1e-12);
  EXPECT_NEAR(f.pose().theta, kKalmanTestPi / 2 + 0.2, 1e-12);
  const Eigen::Matrix3d p = f.poseCovariance();
  // Field x is the robot's -y: b^2, plus the slip's lever (0.1 m walked) 0.1^2 0.05^2.
  EXPECT_NEAR(p(0, 0), 1e-4 + 0.01 * 0.0025, 1e-12);
  // Field y is the robot's x: a^2, plus the scale's lever 0.1^2 0.1^2.
  EXPECT_NEAR(p(1, 1), 4e-4 + 0.01 * 0.01, 1e-12);
  EXPECT_NEAR(p(2, 2), 9e-4, 1e-12);
  // The scale and the slip drift per metre walked.
  EXPECT_NEAR(f.covariance()(3, 3), 0.01 + 1e-4 * 0.1, 1e-12);
  EXPECT_NEAR(f.covariance()(4, 4), 0.0025 + 1e-4 * 0.1, 1e-12);
  EXPECT_NEAR(f.covariance()(1, 3), 0.1 * 0.01, 1e-12);  // y learns from k
  EXPECT_FALSE(f.predict({std::nan(""), 0, 0}, Eigen::Matrix3d::Zero()));
  EXPECT_FALSE(f.predict({0.1, 0, 0}, Eigen::Matrix3d::Constant(std::nan(""))));
  EXPECT_NEAR(f.pose().y, 0.1, 1e-12);
}

// Walks straight along +x with true steps `scale` times what the odometry reports plus a sideways drift
// of `slip` per metre, measuring the pose every fifth step; returns the filter afterwards.
PoseKalmanFilter kalmanWalkStraight(double odometryUnder, double slip, int steps, bool withHeading) {
  const OdometryMotionModel model{MotionNoiseParameters{}};
  PoseKalmanFilter f{KalmanParameters{}};
  f.reset({-4, 0, 0}, Eigen::Vector3d(0.01, 0.01, 0.001).asDiagonal());
  Random random(21);
  Pose2 truth{-4, 0, 0};
  const Pose2 reported{0.02, 0, 0};
  for (int i = 0; i < steps; ++i) {
    truth = truth * Pose2{reported.x / odometryUnder, slip * reported.x / odometryUnder, 0};
    f.predict(reported, model.covariance(reported, BodyState::Upright));
    if (i % 5 == 4) f.update(kalmanPoseMeasurement(truth, f, random, 0.05, 0.02, withHeading));
  }
  return f;
}

TEST(PoseKalmanFilterTest, LearnsTheScaleOfAnUnderReportingOdometry) {
  // The odometry reports 85 % of each step: the scale converges to 1 / 0.85 over 8 m.
  const PoseKalmanFilter f = kalmanWalkStraight(0.85, 0.0, 400, false);
  EXPECT_NEAR(f.scale(), 1 / 0.85, 0.03);
  EXPECT_NEAR(f.slip(), 0.0, 0.02);
  EXPECT_NEAR(f.pose().x, -4 + 400 * 0.02 / 0.85, 0.1);
  // Without that the filter would still say 1 (the start), and its sigma has shrunk from 0.1.
  EXPECT_LT(std::sqrt(f.covariance()(3, 3)), 0.03);
}

TEST(PoseKalmanFilterTest, LearnsTheSidewaysSlip) {
  // 5 cm of drift to the left per metre walked, told apart from a heading error by the heading
  // kalmanMeasurement.
  const PoseKalmanFilter f = kalmanWalkStraight(1.0, 0.05, 400, true);
  EXPECT_NEAR(f.slip(), 0.05, 0.015);
  EXPECT_NEAR(f.scale(), 1.0, 0.03);
  EXPECT_NEAR(f.pose().y, 400 * 0.02 * 0.05, 0.1);
}

TEST(PoseKalmanFilterTest, GateScalesWithTheDegreesOfFreedom) {
  // Wilson-Hilferty against the chi-square table at 99 %.
  EXPECT_NEAR(chiSquareGate(11.34, 3), 11.34, 1e-9);
  EXPECT_NEAR(chiSquareGate(11.34, 2), 9.21, 0.05);
  EXPECT_NEAR(chiSquareGate(11.34, 1), 6.63, 0.1);
  EXPECT_NEAR(chiSquareGate(11.34, 10), 23.21, 0.2);
  EXPECT_EQ(chiSquareGate(11.34, 0), chiSquareGate(11.34, 1));
  KalmanParameters params;
  params.gateChi2 = 11.34;
  PoseKalmanFilter f{params};
  f.reset({0, 0, 0}, Eigen::Matrix3d::Identity() * 0.005);
  // NIS 8 on one row: beyond the 1-dof gate (6.56); nothing changes.
  const auto one = f.update(kalmanMeasurement(Eigen::VectorXd::Constant(1, 0.2), Eigen::RowVector3d(1, 0, 0),
                                              Eigen::MatrixXd::Constant(1, 1, 0.0)));
  EXPECT_FALSE(one.has_value());
  EXPECT_EQ(f.gatedCount(), 1u);
  EXPECT_EQ(f.pose().x, 0.0);
  // NIS 8 over three rows is within the 3-dof gate.
  const double r = 0.2 / std::sqrt(3.0);
  const auto three = f.update(
      kalmanMeasurement(Eigen::Vector3d(r, r, r), Eigen::Matrix3d::Identity(), Eigen::Matrix3d::Zero()));
  ASSERT_TRUE(three.has_value());
  EXPECT_NEAR(*three, 8.0, 1e-9);
  EXPECT_GT(f.pose().x, 0.0);
}

// Turns on the spot for `steps` steps of 0.05 rad, the odometry reporting `reported` of each; the
// heading is kalmanMeasurement every step. Returns the monitor's windowed mean NIS per dof.
double kalmanTurningNis(double reported, int steps, NisMonitor& monitor) {
  const OdometryMotionModel model{MotionNoiseParameters{}};
  KalmanParameters params;
  params.gateChi2 = 60;  // this is about the NIS: a biased residual beyond the usual gate would stop updates
  PoseKalmanFilter f{params};
  f.reset({0, 0, 0}, Eigen::Vector3d(0.01, 0.01, 0.001).asDiagonal());
  Random random(8);
  Pose2 truth{0, 0, 0};
  const double sigma = 0.02;
  for (int i = 0; i < steps; ++i) {
    const Pose2 step{0, 0, 0.05 * reported};
    const Eigen::Matrix3d noise = model.covariance(step, BodyState::Upright);
    truth = truth * Pose2{0, 0, 0.05 + std::sqrt(noise(2, 2)) * random.normal()};
    f.predict(step, noise);
    const auto nis = f.update(kalmanMeasurement(
        Eigen::VectorXd::Constant(1, wrapAngle(truth.theta + sigma * random.normal() - f.pose().theta)),
        Eigen::RowVector3d(0, 0, 1), Eigen::MatrixXd::Constant(1, 1, sigma * sigma)));
    if (nis) monitor.add(*nis, 1);
  }
  return monitor.mean();
}

TEST(PoseKalmanFilterTest, NisRisesUnderABiasedOdometry) {
  // The filter models no error in the turn: an odometry that reports 75 % of every turn leaves a
  // residual of the same sign at every step, which the NIS shows while a truthful one averages about 1.
  NisMonitor truthful(30, 3.0), biased(30, 3.0);
  const double fair = kalmanTurningNis(1.0, 200, truthful);
  const double off = kalmanTurningNis(0.75, 200, biased);
  EXPECT_GT(fair, 0.5);
  EXPECT_LT(fair, 1.6);
  EXPECT_TRUE(truthful.consistent());
  EXPECT_GT(off, 3.0);
  EXPECT_FALSE(biased.consistent());
}

TEST(PoseKalmanFilterTest, RejectsMalformedMeasurements) {
  PoseKalmanFilter f{KalmanParameters{}};
  f.reset({1, 1, 1}, Eigen::Matrix3d::Identity() * 0.01);
  const Eigen::VectorXd r = Eigen::VectorXd::Constant(1, 0.01);
  const Eigen::MatrixXd h = Eigen::RowVector3d(1, 0, 0), noise = Eigen::MatrixXd::Constant(1, 1, 0.01);
  EXPECT_FALSE(f.update(kalmanMeasurement(Eigen::VectorXd(), Eigen::MatrixXd(0, 3), Eigen::MatrixXd())));
  EXPECT_FALSE(f.update(kalmanMeasurement(r, Eigen::MatrixXd::Identity(1, 2), noise)));  // columns
  EXPECT_FALSE(f.update(kalmanMeasurement(r, h, Eigen::MatrixXd::Identity(2, 2))));      // noise size
  EXPECT_FALSE(f.update(kalmanMeasurement(Eigen::VectorXd::Constant(1, std::nan("")), h, noise)));  // NaN
  EXPECT_FALSE(f.update(kalmanMeasurement(r, h, Eigen::MatrixXd::Constant(1, 1, -1.0))));           // S < 0
  EXPECT_EQ(f.rejectedCount(), 5u);
  EXPECT_EQ(f.gatedCount(), 0u);
  EXPECT_EQ(f.pose().x, 1.0);
  EXPECT_FALSE(f.reset({std::nan(""), 0, 0}, Eigen::Matrix3d::Identity()));
  EXPECT_EQ(f.pose().x, 1.0);
}

}  // namespace
}  // namespace splkit::localisation
