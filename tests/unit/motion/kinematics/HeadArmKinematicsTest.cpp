#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "motion/kinematics/ArmKinematics.h"
#include "motion/kinematics/ForwardKinematics.h"
#include "motion/kinematics/HeadKinematics.h"
#include "tests/unit/motion/kinematics/NaoModel.h"

using namespace splkit::motion;
using splkit::test::nao;
using splkit::test::naoModel;

namespace {

// FACTS.md 1 camera poses in the HeadPitch frame ("pitched down" is a positive turn about y).
Eigen::Isometry3d camera(const Eigen::Vector3d& at, double pitchDown) {
  Eigen::Isometry3d c = Eigen::Isometry3d::Identity();
  c.translation() = at;
  c.linear() = Eigen::AngleAxisd(pitchDown, Eigen::Vector3d::UnitY()).toRotationMatrix();
  return c;
}
const Eigen::Isometry3d kTop = camera({0.05871, 0, 0.06364}, 0.0209);
const Eigen::Isometry3d kBottom = camera({0.05071, 0, 0.01774}, 0.6929);

// The point in the camera frame, through the full forward kinematics.
Eigen::Vector3d seenBy(const Eigen::Isometry3d& cam, const HeadTarget& t, const Eigen::Vector3d& point) {
  JointAngles q{};
  q[joint::HeadYaw] = t.yaw;
  q[joint::HeadPitch] = t.pitch;
  const Eigen::Isometry3d head = linkPose(nao(), q, nao().headPitchLink);
  return (head * cam).inverse() * point;
}

}  // namespace

TEST(HeadKinematics, PitchRangeShrinksLinearlyWithYaw) {
  EXPECT_DOUBLE_EQ(headPitchLower(0.0), -0.672);
  EXPECT_DOUBLE_EQ(headPitchUpper(0.0), 0.515);
  EXPECT_DOUBLE_EQ(headPitchLower(-2.086), -0.449);
  EXPECT_DOUBLE_EQ(headPitchUpper(2.086), 0.330);
  EXPECT_NEAR(headPitchLower(1.043), 0.5 * (-0.672 - 0.449), 1e-12);
  EXPECT_NEAR(headPitchUpper(-1.043), 0.5 * (0.515 + 0.330), 1e-12);
  EXPECT_DOUBLE_EQ(headPitchUpper(3.0), 0.330);
  EXPECT_DOUBLE_EQ(headPitchUpper(std::numeric_limits<double>::quiet_NaN()), 0.330);
}

TEST(HeadKinematics, LookAtPutsThePointOnTheOpticalAxis) {
  std::mt19937_64 rng(21);
  std::uniform_real_distribution<double> az(-1.9, 1.9), range(0.3, 6.0), el(-0.4, 0.05);
  int reached = 0;
  for (int n = 0; n < 500; ++n) {
    const double a = az(rng), r = range(rng), e = el(rng);
    const Eigen::Vector3d point(r * std::cos(a) * std::cos(e), r * std::sin(a) * std::cos(e),
                                0.3 + r * std::sin(e));
    for (const auto& cam : {kTop, kBottom}) {
      const HeadTarget t = lookAt(nao(), point, cam);
      EXPECT_GE(t.pitch, headPitchLower(t.yaw) - 1e-15);
      EXPECT_LE(t.pitch, headPitchUpper(t.yaw) + 1e-15);
      EXPECT_LE(std::abs(t.yaw), 2.0857);
      const Eigen::Vector3d s = seenBy(cam, t, point);
      if (t.reachable) {
        ++reached;
        EXPECT_GT(s.x(), 0.0);
        EXPECT_LT(std::hypot(s.y(), s.z()) / s.x(), 1e-9) << "on the optical axis";
      }
    }
  }
  EXPECT_GT(reached, 600) << "most of these points are within the head's range";
}

TEST(HeadKinematics, KnownAimIsExact) {
  // A point on the top camera's axis at known head angles must give those angles back.
  const double yaw = 0.7, pitch = 0.2;
  const Eigen::Isometry3d cam = cameraInTorso(nao(), yaw, pitch, kTop);
  const Eigen::Vector3d point = cam * Eigen::Vector3d(2.0, 0, 0);
  const HeadTarget t = lookAt(nao(), point, kTop);
  EXPECT_TRUE(t.reachable);
  EXPECT_NEAR(t.yaw, yaw, 1e-9);
  EXPECT_NEAR(t.pitch, pitch, 1e-9);
}

TEST(HeadKinematics, YawDependentPitchLimitBitesAtTheSide) {
  // Down at the feet beside the robot: the pitch would be fine straight ahead but not at yaw ~1.6.
  const Eigen::Vector3d point(-0.01, 0.2, -0.3);
  const HeadTarget t = lookAt(nao(), point, kTop);
  EXPECT_FALSE(t.reachable);
  EXPECT_GT(t.yaw, 1.4);
  EXPECT_NEAR(t.pitch, headPitchUpper(t.yaw), 1e-12);
  EXPECT_LT(t.pitch, 0.515 - 0.1);
}

TEST(HeadKinematics, BehindAndNonFiniteAreFlaggedAndFinite) {
  const HeadTarget behind = lookAt(nao(), {-2.0, 0.1, 0.3}, kTop);
  EXPECT_FALSE(behind.reachable);
  EXPECT_NEAR(std::abs(behind.yaw), 2.0857, 1e-12) << "turned as far as it goes";
  const HeadTarget nan = lookAt(nao(), {std::numeric_limits<double>::quiet_NaN(), 0, 0}, kTop);
  EXPECT_FALSE(nan.reachable);
  EXPECT_TRUE(std::isfinite(nan.yaw) && std::isfinite(nan.pitch));
  const HeadTarget inside = lookAt(nao(), {0, 0, 0.1265}, kTop);  // on the pitch axis: no aim exists
  EXPECT_FALSE(inside.reachable);
  EXPECT_TRUE(std::isfinite(inside.yaw) && std::isfinite(inside.pitch));
}

TEST(ArmKinematics, ZeroArmPutsTheHandAtTheFactsOffsets) {
  const Eigen::Vector3d hand = handPosition(nao(), Side::Left, JointAngles{});
  EXPECT_LT((hand - Eigen::Vector3d(0.105 + 0.05595 + 0.05775, 0.098 + 0.015, 0.100 + 0.01231)).norm(),
            1e-12);
  const Eigen::Vector3d right = handPosition(nao(), Side::Right, JointAngles{});
  EXPECT_LT((right - Eigen::Vector3d(hand.x(), -hand.y(), hand.z())).norm(), 1e-12);
  JointAngles q{};
  q[joint::LWristYaw] = 1.0;
  const Eigen::Isometry3d w = linkPose(nao(), q, nao().linkIndex("LWristYaw"));
  EXPECT_LT((handPosition(nao(), Side::Left, q) - w * nao().handOffset).norm(), 1e-12);
}

TEST(ArmKinematics, RoundTripsFromTheStandSeed) {
  std::mt19937_64 rng(31);
  JointAngles seed{};
  seed[joint::LShoulderPitch] = seed[joint::RShoulderPitch] = 1.5708;
  seed[joint::LElbowYaw] = -1.2, seed[joint::RElbowYaw] = 1.2;
  seed[joint::LElbowRoll] = -0.5, seed[joint::RElbowRoll] = 0.5;
  int solved = 0;
  const int samples = 300;
  for (int n = 0; n < samples; ++n) {
    for (const Side s : {Side::Left, Side::Right}) {
      JointAngles q = seed;
      for (std::size_t k = 0; k < 4; ++k) {
        const auto j = static_cast<std::size_t>(nao().arm(s).joints[k]);
        q[j] = std::uniform_real_distribution<double>(nao().lower[j], nao().upper[j])(rng);
      }
      const Eigen::Vector3d target = handPosition(nao(), s, q);
      const ArmIk ik = solveArm(nao(), s, target, seed);
      JointAngles out = seed;
      for (std::size_t k = 0; k < 4; ++k) {
        const auto j = static_cast<std::size_t>(nao().arm(s).joints[k]);
        EXPECT_GE(ik.angles[k], nao().lower[j]);
        EXPECT_LE(ik.angles[k], nao().upper[j]);
        out[j] = ik.angles[k];
      }
      EXPECT_NEAR((handPosition(nao(), s, out) - target).norm(), ik.positionError, 1e-12);
      if (ik.reachable) {
        ++solved;
        EXPECT_LT(ik.positionError, 1e-6);
      }
    }
  }
  EXPECT_EQ(solved, 2 * samples) << "reachable by construction";
}

TEST(ArmKinematics, OutOfReachStretchesTowardTheTarget) {
  const Eigen::Vector3d shoulder(0, 0.098, 0.1), target(0.8, 0.3, 0.2);
  const ArmIk ik = solveArm(nao(), Side::Left, target, JointAngles{});
  EXPECT_FALSE(ik.reachable);
  JointAngles q{};
  for (std::size_t k = 0; k < 4; ++k)
    q[static_cast<std::size_t>(nao().arm(Side::Left).joints[k])] = ik.angles[k];
  const Eigen::Vector3d hand = handPosition(nao(), Side::Left, q);
  EXPECT_GT((hand - shoulder).normalized().dot((target - shoulder).normalized()), 0.99);
  EXPECT_GT(ik.positionError, (target - shoulder).norm() - 0.23);
  EXPECT_LT(ik.positionError, (target - shoulder).norm() - 0.20);
  const ArmIk nan =
      solveArm(nao(), Side::Right, {0, std::numeric_limits<double>::quiet_NaN(), 0}, JointAngles{});
  EXPECT_FALSE(nan.reachable);
  for (const double a : nan.angles)
    EXPECT_TRUE(std::isfinite(a));
}
