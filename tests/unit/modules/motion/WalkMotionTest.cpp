// The walk as a motion: its odometry is the engine's planned motion summed over restarts and calibrated
// (WalkParameters odometry_scale_x/y, odometry_slip_back), the heading untouched.
#include "modules/motion/WalkMotion.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/unit/motion/kinematics/NaoModel.h"

namespace splkit {
namespace {

// Walks `seconds` at `request` (forward and to the left unless told) with ideal FSRs (the swing foot lands
// at the end) and a gyro that sees no turn.
motion::Odometry walkedOdometry(const motion::WalkParameters& p, double seconds,
                                const Eigen::Vector3d& request = Eigen::Vector3d(0.2, 0.05, 0.0)) {
  WalkMotion walk(test::naoModel(), p, test::naoStandPose(), motion::InWalkKickParameters());
  JointArray<float> stand{};
  for (std::size_t i = 0; i < stand.size(); ++i)
    stand[i] = static_cast<float>(walk.standAngles()[i]);
  walk.reset(stand);
  motion::WalkInput in;
  in.walk = true;
  in.request = request;
  for (double t = 0.0; t < seconds; t += 0.012) {
    const motion::WalkOutput& o = walk.output();
    in.fsrLeft = o.leftSupport ? 4.0 : (o.phase > 0.9 ? 5.0 : 0.0);
    in.fsrRight = o.leftSupport ? (o.phase > 0.9 ? 5.0 : 0.0) : 4.0;
    walk.cycle(in);
  }
  return walk.odometry();
}

TEST(WalkMotion, TheOdometryCalibrationScalesTheWalkedDistance) {
  motion::WalkParameters uncalibrated;
  uncalibrated.odometryScaleX = uncalibrated.odometryScaleY = 1.0;
  uncalibrated.odometrySlipBack = 0.0;
  const motion::Odometry plain = walkedOdometry(uncalibrated, 6.0);
  motion::WalkParameters half = uncalibrated;
  half.odometryScaleX = 0.5;
  half.odometryScaleY = 0.5;
  const motion::Odometry scaled = walkedOdometry(half, 6.0);
  ASSERT_GT(plain.pose.head<2>().norm(), 0.5) << plain.pose.transpose() << " / " << scaled.pose.transpose();
  EXPECT_EQ(plain.steps, scaled.steps);                // the same walk ...
  EXPECT_NEAR(scaled.pose.z(), plain.pose.z(), 1e-6);  // ... in the same heading ...
  // ... reported as half the way (each cycle's motion halved in the robot's frame of the moment).
  EXPECT_NEAR(scaled.pose.x(), 0.5 * plain.pose.x(), 1e-4)
      << plain.pose.transpose() << " / " << scaled.pose.transpose();
  EXPECT_NEAR(scaled.pose.y(), 0.5 * plain.pose.y(), 1e-4);
}

// The slip takes its share of the way off a forward walk and adds it to a backward one; sideways it is
// no part of the calibration.
TEST(WalkMotion, TheBackwardSlipShortensForwardWalksAndLengthensBackwardOnes) {
  motion::WalkParameters uncalibrated;
  uncalibrated.odometryScaleX = uncalibrated.odometryScaleY = 1.0;
  uncalibrated.odometrySlipBack = 0.0;
  motion::WalkParameters slipping = uncalibrated;
  slipping.odometrySlipBack = 0.1;
  for (const double vx : {0.2, -0.1}) {
    const Eigen::Vector3d request(vx, 0.1, 0.0);  // sideways too, which the slip leaves alone
    const motion::Odometry plain = walkedOdometry(uncalibrated, 6.0, request);
    const motion::Odometry slipped = walkedOdometry(slipping, 6.0, request);
    ASSERT_GT(std::abs(plain.pose.x()), 0.3) << plain.pose.transpose();
    EXPECT_EQ(plain.steps, slipped.steps);
    EXPECT_NEAR(slipped.pose.x(), (vx > 0 ? 0.9 : 1.1) * plain.pose.x(), 2e-3)
        << vx << ": " << plain.pose.transpose() << " / " << slipped.pose.transpose();
    ASSERT_GT(std::abs(plain.pose.y()), 0.2) << plain.pose.transpose();
    EXPECT_NEAR(slipped.pose.y(), plain.pose.y(), 1e-4);
  }
}

}  // namespace
}  // namespace splkit
