#include "motion/kinematics/LegKinematics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include "motion/kinematics/ForwardKinematics.h"
#include "tests/unit/motion/kinematics/NaoModel.h"

using namespace splkit::motion;
using splkit::test::nao;
using splkit::test::naoModel;

namespace {

using Angles = std::array<double, 6>;

Angles randomLeg(std::mt19937_64& rng, Side s) {
  Angles a;
  for (std::size_t k = 0; k < 6; ++k) {
    const auto j = static_cast<std::size_t>(nao().leg(s).joints[k]);
    a[k] = std::uniform_real_distribution<double>(nao().lower[j], nao().upper[j])(rng);
  }
  return a;
}

void expectWithinLimits(Side s, const Angles& a) {
  for (std::size_t k = 0; k < 6; ++k) {
    const auto j = static_cast<std::size_t>(nao().leg(s).joints[k]);
    EXPECT_TRUE(std::isfinite(a[k]));
    EXPECT_GE(a[k], nao().lower[j]) << "leg joint " << k;
    EXPECT_LE(a[k], nao().upper[j]) << "leg joint " << k;
  }
}

double positionError(Side s, const Angles& a, const Eigen::Isometry3d& target) {
  return (legAnkle(nao(), s, a).translation() - target.translation()).norm();
}

Eigen::Isometry3d pose(const Eigen::Vector3d& p, double roll = 0, double pitch = 0, double yaw = 0) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = p;
  t.linear() =
      (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
       Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
          .toRotationMatrix();
  return t;
}

}  // namespace

TEST(LegKinematics, LegAnkleAgreesWithTheFullForwardKinematics) {
  std::mt19937_64 rng(1);
  for (int n = 0; n < 50; ++n) {
    for (const Side s : {Side::Left, Side::Right}) {
      const Angles a = randomLeg(rng, s);
      JointAngles q{};
      setLegAngles(nao(), s, a, q);
      const int ankle = nao().leg(s).links[5];
      EXPECT_TRUE(
          legAnkle(nao(), s, a).isApprox(linkPoses(nao(), q)[static_cast<std::size_t>(ankle)], 1e-12));
    }
  }
}

TEST(LegKinematics, StraightLegsSolveToZero) {
  const LegIk r = solveLeg(nao(), Side::Left, pose({0, 0.05, -0.2879}));
  EXPECT_TRUE(r.reachable);
  for (const double a : r.angles)
    EXPECT_NEAR(a, 0.0, 1e-7);
  EXPECT_LT(r.positionError, 1e-12);
}

TEST(LegKinematics, SingleLegRoundTripsAreExactAndWithinLimits) {
  std::mt19937_64 rng(7);
  double worst = 0.0;
  for (int n = 0; n < 2000; ++n) {
    for (const Side s : {Side::Left, Side::Right}) {
      const Angles a = randomLeg(rng, s);
      const Eigen::Isometry3d target = legAnkle(nao(), s, a);
      const LegIk r = solveLeg(nao(), s, target);
      ASSERT_TRUE(r.reachable) << "sample " << n;
      expectWithinLimits(s, r.angles);
      const double e = positionError(s, r.angles, target);
      worst = std::max(worst, e);
      EXPECT_LT(r.rotationError, 1e-9);
      EXPECT_NEAR(r.positionError, e, 1e-15);
    }
  }
  EXPECT_LT(worst, 1e-10);
}

TEST(LegKinematics, BackwardKneeBranchIsFoundWhenTheForwardOneBreaksALimit) {
  // A slightly overstretched knee (allowed down to -0.0923) with the thigh forward near its limit: the
  // mirror solution with the knee bent forward needs the thigh further forward, past -1.5359.
  const Angles a{0.0, 0.0, -1.5, -0.08, 0.3, 0.0};
  const Eigen::Isometry3d target = legAnkle(nao(), Side::Left, a);
  const LegIk r = solveLeg(nao(), Side::Left, target);
  EXPECT_TRUE(r.reachable);
  EXPECT_LT(r.positionError, 1e-10);
  EXPECT_NEAR(r.angles[3], -0.08, 1e-9);
}

TEST(LegKinematics, RoundTripBenchmarkFunctionReportsTinyError) {
  EXPECT_LT(legIkRoundTripMaxError(nao(), 3000, 42), 1e-10);
}

TEST(LegKinematics, BothLegsShareTheHipYawAndKeepOtherJoints) {
  std::mt19937_64 rng(9);
  for (int n = 0; n < 500; ++n) {
    Angles l = randomLeg(rng, Side::Left), r = randomLeg(rng, Side::Right);
    r[0] = l[0];
    const Eigen::Isometry3d tl = legAnkle(nao(), Side::Left, l), tr = legAnkle(nao(), Side::Right, r);
    JointAngles given{};
    given[joint::HeadYaw] = 0.4;
    given[joint::RElbowRoll] = 0.7;
    const LegsIk ik = solveLegs(nao(), tl, tr, given);
    ASSERT_TRUE(ik.reachable) << "sample " << n;
    EXPECT_LT(ik.maxPositionError, 1e-10);
    EXPECT_LT(ik.maxRotationError, 1e-9);
    EXPECT_EQ(ik.q[joint::HeadYaw], 0.4);
    EXPECT_EQ(ik.q[joint::RElbowRoll], 0.7);
    const Poses p = linkPoses(nao(), ik.q);
    EXPECT_LT(
        (p[static_cast<std::size_t>(nao().linkIndex("LAnkleRoll"))].translation() - tl.translation()).norm(),
        1e-10);
    EXPECT_LT(
        (p[static_cast<std::size_t>(nao().linkIndex("RAnkleRoll"))].translation() - tr.translation()).norm(),
        1e-10);
    for (int j = joint::LHipYawPitch; j <= joint::RAnkleRoll; ++j) {
      EXPECT_GE(ik.q[static_cast<std::size_t>(j)], nao().lower[static_cast<std::size_t>(j)]);
      EXPECT_LE(ik.q[static_cast<std::size_t>(j)], nao().upper[static_cast<std::size_t>(j)]);
    }
  }
}

TEST(LegKinematics, ConflictingFootYawsMeetPositionsAndSoleNormalsExactly) {
  // Feet turned outward by different amounts: one motor cannot give both, so the yaw error is split.
  const Eigen::Isometry3d tl = pose({0.02, 0.06, -0.25}, 0, 0, 0.3),
                          tr = pose({-0.01, -0.05, -0.24}, 0, 0, -0.1);
  const LegsIk ik = solveLegs(nao(), tl, tr, JointAngles{});
  EXPECT_FALSE(ik.reachable);
  EXPECT_LT(ik.maxPositionError, 1e-10);
  EXPECT_GT(ik.maxRotationError, 0.01);
  const Poses p = linkPoses(nao(), ik.q);
  const auto& la = p[static_cast<std::size_t>(nao().linkIndex("LAnkleRoll"))];
  const auto& ra = p[static_cast<std::size_t>(nao().linkIndex("RAnkleRoll"))];
  EXPECT_LT((la.linear().col(2) - tl.linear().col(2)).norm(), 1e-10) << "left sole stays flat";
  EXPECT_LT((ra.linear().col(2) - tr.linear().col(2)).norm(), 1e-10) << "right sole stays flat";
  const double yawL = solveLeg(nao(), Side::Left, tl).angles[0];
  const double yawR = solveLeg(nao(), Side::Right, tr).angles[0];
  EXPECT_NEAR(ik.q[joint::LHipYawPitch], 0.5 * (yawL + yawR), 1e-12);
}

TEST(LegKinematics, ImposedHipYawStillMeetsThePosition) {
  std::mt19937_64 rng(13);
  for (int n = 0; n < 300; ++n) {
    Angles a = randomLeg(rng, Side::Right);
    a[1] *= 0.5, a[2] = -0.4, a[3] = 0.8, a[4] *= 0.5, a[5] *= 0.5;  // walking-like, well inside the limits
    const Eigen::Isometry3d target = legAnkle(nao(), Side::Right, a);
    const double yaw = a[0] + 0.05;
    const LegIk r = solveLegWithHipYaw(nao(), Side::Right, target, yaw);
    EXPECT_EQ(r.angles[0], nao().clamp(joint::LHipYawPitch, yaw));
    expectWithinLimits(Side::Right, r.angles);
    if (r.angles[0] == yaw) {
      EXPECT_LT(r.positionError, 1e-10);
      EXPECT_LT((legAnkle(nao(), Side::Right, r.angles).linear().col(2) - target.linear().col(2)).norm(),
                1e-9);
    }
  }
  const Eigen::Isometry3d target = legAnkle(nao(), Side::Left, {-0.3, 0.1, -0.4, 0.8, -0.3, -0.1});
  const LegIk exact = solveLegWithHipYaw(nao(), Side::Left, target, -0.3);
  EXPECT_TRUE(exact.reachable);
  EXPECT_LT(exact.rotationError, 1e-10);
}

TEST(LegKinematics, TooFarStretchesTheLegTowardTheTarget) {
  const Eigen::Vector3d hip(0, 0.05, -0.085), target(0.1, 0.08, -0.6);
  const LegIk r = solveLeg(nao(), Side::Left, pose(target));
  EXPECT_FALSE(r.reachable);
  expectWithinLimits(Side::Left, r.angles);
  EXPECT_NEAR(r.angles[3], 0.0, 1e-9) << "knee straight";
  const Eigen::Vector3d reached = legAnkle(nao(), Side::Left, r.angles).translation();
  EXPECT_NEAR((reached - hip).norm(), 0.2029, 1e-9);
  EXPECT_LT((reached - hip).normalized().cross((target - hip).normalized()).norm(), 1e-9) << "pointing at it";
  EXPECT_NEAR(r.positionError, (target - hip).norm() - 0.2029, 1e-9);
  EXPECT_LT(r.rotationError, 1e-9) << "orientation is still met";
}

TEST(LegKinematics, PastAJointLimitClampsAndFlags) {
  // Left foot far inward under the body: needs HipRoll near -0.6, below the -0.3794 limit.
  const Eigen::Isometry3d target = pose({0.0, 0.05 - 0.2 * std::sin(0.6), -0.085 - 0.2 * std::cos(0.6)});
  const LegIk r = solveLeg(nao(), Side::Left, target);
  EXPECT_FALSE(r.reachable);
  expectWithinLimits(Side::Left, r.angles);
  EXPECT_GT(r.positionError + r.rotationError, 1e-3);
  EXPECT_NEAR(r.positionError, positionError(Side::Left, r.angles, target), 1e-12);
  // Folding the leg onto itself is out of reach as well.
  const LegIk close = solveLeg(nao(), Side::Right, pose({0, -0.05, -0.09}));
  EXPECT_FALSE(close.reachable);
  expectWithinLimits(Side::Right, close.angles);
}

TEST(LegKinematics, NonFiniteAndWildInputsGiveFiniteSafeAnswers) {
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  Eigen::Isometry3d bad = pose({0, 0.05, -0.25});
  bad.translation().x() = nan;
  const LegIk r = solveLeg(nao(), Side::Left, bad);
  EXPECT_FALSE(r.reachable);
  expectWithinLimits(Side::Left, r.angles);
  EXPECT_FALSE(solveLegWithHipYaw(nao(), Side::Left, pose({0, 0.05, -0.25}), nan).reachable);
  Eigen::Isometry3d rotNan = pose({0, -0.05, -0.25});
  rotNan.linear()(1, 2) = inf;
  const LegsIk both = solveLegs(nao(), pose({0, 0.05, -0.25}), rotNan, JointAngles{});
  EXPECT_FALSE(both.reachable);
  for (const double a : both.q)
    EXPECT_TRUE(std::isfinite(a));
  // Huge, degenerate and non-rotation targets: never NaN, always within limits.
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int n = 0; n < 2000; ++n) {
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    const double scale = n % 4 == 0 ? 1e300 : (n % 4 == 1 ? 1e-300 : 0.3);
    t.translation() = scale * Eigen::Vector3d(u(rng), u(rng), u(rng));
    if (n % 3 == 0) {
      t.linear() = Eigen::Matrix3d::Random() * (n % 2 ? 1e200 : 1.0);
    } else {
      t.linear() = Eigen::Quaterniond(u(rng), u(rng), u(rng), u(rng)).normalized().toRotationMatrix();
    }
    for (const Side s : {Side::Left, Side::Right}) {
      const LegIk ik = solveLeg(nao(), s, t);
      expectWithinLimits(s, ik.angles);
      EXPECT_FALSE(std::isnan(ik.positionError));
      EXPECT_FALSE(std::isnan(ik.rotationError));
      if (ik.reachable) {
        EXPECT_LT(positionError(s, ik.angles, t), 1e-6);
      }
    }
    const LegsIk legs = solveLegs(nao(), t, t * Eigen::Translation3d(0, -0.1, 0), JointAngles{});
    for (const double a : legs.q)
      EXPECT_TRUE(std::isfinite(a));
  }
}

TEST(LegKinematics, SoleTargetsShiftByTheFootHeight) {
  const Eigen::Isometry3d sole = pose({0.03, 0.05, -0.33}, 0.1, -0.2, 0.3);
  for (const Side s : {Side::Left, Side::Right}) {
    const Eigen::Isometry3d ankle = soleToAnkle(nao(), s, sole);
    EXPECT_TRUE(ankle.linear().isApprox(sole.linear()));
    EXPECT_LT((ankle * sided(s, nao().soleInFoot) - sole.translation()).norm(), 1e-15);
    EXPECT_TRUE(ankleToSole(nao(), s, ankle).isApprox(sole, 1e-15));
  }
  const Eigen::Isometry3d flat = soleToAnkle(nao(), Side::Right, pose({0.02, -0.05, -0.2879 - 0.04519}));
  EXPECT_LT((flat.translation() - Eigen::Vector3d(0, -0.05, -0.2879)).norm(), 1e-15);
}
