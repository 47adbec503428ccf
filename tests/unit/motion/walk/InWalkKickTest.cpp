#include "motion/walk/InWalkKick.h"

#include <gtest/gtest.h>

#include <cmath>

#include "motion/kick/KickDynamics.h"
#include "tests/unit/motion/kinematics/NaoModel.h"

using namespace splkit;
using namespace splkit::motion;

namespace {

constexpr double kSeparation = 0.1;

struct Kicks {
  BodyModel model = test::naoModel();
  InWalkKickParameters params;
  InWalkKick kicks{model, params, kSeparation};
  Kicks() = default;
  explicit Kicks(const InWalkKickParameters& p) : params(p), kicks(model, p, kSeparation) {}

  WalkKickPlan plan(Side foot, const Eigen::Vector2d& d, double distance) const {
    WalkKickPlan p;
    std::string why;
    EXPECT_TRUE(kicks.plan(foot, d, distance, p, why)) << why;
    return p;
  }
};

}  // namespace

TEST(InWalkKick, AForwardKickStrikesWithTheToesMiddleThroughTheBall) {
  InWalkKickParameters straight;
  straight.faceOutward = 0.0;
  const Kicks k(straight);
  const WalkKickPlan p = k.plan(Side::Left, {1.0, 0.0}, 2.0);
  EXPECT_DOUBLE_EQ(p.yaw, 0.0);
  EXPECT_NEAR(p.contact.x(), k.params.contactAhead, 1e-12);
  EXPECT_NEAR(p.contact.y(), kSeparation, 1e-12);  // the kicking foot's own lane
  const double toe = k.model.soleInFoot.x() + k.model.soleHalfSize.x();
  EXPECT_NEAR(p.ball.x(), p.contact.x() + toe + k.params.ballRadius, 1e-6);
  EXPECT_NEAR(p.ball.y(), p.contact.y(), 1e-6);
  EXPECT_NEAR((p.contact - p.retract).norm(), k.params.backswing, 1e-12);
  EXPECT_NEAR((p.follow - p.contact).norm(), k.params.followThrough, 1e-12);
  // The speed the collision model asks for the ball's launch speed to 2 m, not clipped.
  const double want = footSpeedFor(launchSpeed(k.params.launch, 2.0), k.params.footMass, k.params.ballMass,
                                   k.params.restitution);
  EXPECT_NEAR(p.footSpeed, want, 1e-12);
  EXPECT_FALSE(p.clipped);
  EXPECT_TRUE(k.plan(Side::Left, {1.0, 0.0}, 9.0).clipped);
  EXPECT_DOUBLE_EQ(k.plan(Side::Left, {1.0, 0.0}, 9.0).footSpeed, k.params.maxFootSpeed);
}

TEST(InWalkKick, TheRightFootMirrorsTheLeft) {
  const Kicks k;
  const WalkKickPlan l = k.plan(Side::Left, {1.0, 0.3}, 2.0), r = k.plan(Side::Right, {1.0, -0.3}, 2.0);
  for (const auto& [a, b] : {std::pair{l.ball, r.ball}, {l.contact, r.contact}, {l.land, r.land}}) {
    EXPECT_NEAR(a.x(), b.x(), 1e-9);
    EXPECT_NEAR(a.y(), -b.y(), 1e-9);
  }
  EXPECT_NEAR(l.yaw, -r.yaw, 1e-12);
}

TEST(InWalkKick, AKickNearTheAxisTurnsTheFootToFaceIt) {
  const Kicks k;
  const double a = 0.1;
  const WalkKickPlan p = k.plan(Side::Left, {std::cos(a), std::sin(a)}, 1.0);
  // Turned to the kick and a little further outward (the lag's correction): the right foot the other way.
  EXPECT_NEAR(p.yaw, a + k.params.faceOutward, 1e-12);
  EXPECT_NEAR(k.plan(Side::Right, {std::cos(a), -std::sin(a)}, 1.0).yaw, -a - k.params.faceOutward, 1e-12);
  // The ball's centre is one radius from the turned toe's middle, on the foot's axis.
  const double toe = k.model.soleInFoot.x() + k.model.soleHalfSize.x();
  const Eigen::Vector2d toeMiddle = p.contact + toe * Eigen::Vector2d(std::cos(p.yaw), std::sin(p.yaw));
  EXPECT_NEAR((p.ball - toeMiddle).norm(), k.params.ballRadius, 1e-6);
  EXPECT_NEAR(std::atan2(p.ball.y() - toeMiddle.y(), p.ball.x() - toeMiddle.x()), p.yaw, 1e-6);
}

TEST(InWalkKick, ATurnedKickMeetsTheBallWhereTheOutlinesNormalIsTheKick) {
  const Kicks k;
  const Eigen::Vector2d d(std::cos(M_PI / 4), std::sin(M_PI / 4));
  const WalkKickPlan p = k.plan(Side::Left, d, 2.0);
  // The foot turns part of the way; the rest is the outline's rounding, in the turned foot's frame.
  EXPECT_NEAR(p.yaw, std::min(M_PI / 4, k.params.turnedYaw), 1e-12);
  const Eigen::Rotation2Dd turn(p.yaw);
  const FootContact c = FootOutline::fromModel(k.model).contactFor(Side::Left, turn.inverse() * d);
  ASSERT_TRUE(c.valid);
  EXPECT_NEAR((turn * c.normal - d).norm(), 0.0, 1e-6);
  EXPECT_NEAR((p.ball - (p.contact + turn * c.point + k.params.ballRadius * d)).norm(), 0.0, 1e-9);
  // The foot moves along part of the kick's angle, faster for the part of its speed that pushes.
  const Eigen::Vector2d strike = (p.follow - p.retract).normalized();
  EXPECT_NEAR(std::atan2(strike.y(), strike.x()), k.params.strikeTurn * M_PI / 4, 1e-9);
  const double want = footSpeedFor(launchSpeed(k.params.launch, 2.0), k.params.footMass, k.params.ballMass,
                                   k.params.restitution) /
                      std::cos(M_PI / 4 * (1 - k.params.strikeTurn));
  EXPECT_NEAR(p.footSpeed, want, 1e-9);
}

TEST(InWalkKick, ASidewaysKickStrikesOutwardAndShorter) {
  const Kicks k;
  const WalkKickPlan p = k.plan(Side::Right, {0.0, -1.0}, 1.0);
  const Eigen::Vector2d strike = p.follow - p.retract;
  EXPECT_NEAR(strike.x(), 0.0, 1e-12);
  EXPECT_NEAR(strike.y(), -k.params.sideStrike, 1e-12);
  EXPECT_LT(p.ball.y(), p.contact.y());  // beyond the foot's outer side
}

TEST(InWalkKick, InwardBackwardAndEmptyKicksAreRefusedWithTheReason) {
  const Kicks k;
  WalkKickPlan p;
  std::string why;
  EXPECT_FALSE(k.kicks.plan(Side::Left, {0.5, -0.8}, 2.0, p, why));
  EXPECT_NE(why.find("outward"), std::string::npos) << why;
  EXPECT_FALSE(k.kicks.plan(Side::Right, {-1.0, 0.0}, 2.0, p, why));
  EXPECT_FALSE(k.kicks.plan(Side::Right, {0.0, 0.0}, 2.0, p, why));
  EXPECT_NE(why.find("direction"), std::string::npos) << why;
  EXPECT_FALSE(k.kicks.plan(Side::Right, {1.0, 0.0}, NAN, p, why));
}

TEST(InWalkKick, TheStrikeHoldsItsSpeedThroughTheContact) {
  const Kicks k;
  const WalkKickPlan p = k.plan(Side::Left, {1.0, 0.0}, 1.5);
  const double length = (p.follow - p.retract).norm();
  EXPECT_DOUBLE_EQ(p.strikeAt(0.0), 0.0);
  EXPECT_DOUBLE_EQ(p.strikeAt(p.strikeTime), length);
  double last = 0.0;
  for (double t = 0.0; t <= p.strikeTime; t += 1e-4) {
    const double s = p.strikeAt(t);
    EXPECT_GE(s, last - 1e-12) << t;
    EXPECT_LT(s - last, p.footSpeed * 1e-4 * 1.0001) << t;  // never faster than the strike's speed
    last = s;
  }
  // At the contact (backswing along the path) the foot moves at the planned speed.
  double tContact = 0.0;
  while (p.strikeAt(tContact) < k.params.backswing)
    tContact += 1e-5;
  const double h = 1e-4;
  EXPECT_NEAR((p.strikeAt(tContact + h) - p.strikeAt(tContact - h)) / (2 * h), p.footSpeed, 1e-6);
}

TEST(InWalkKick, TheSwingIsContinuousFromItsStartToItsLanding) {
  const Kicks k;
  const WalkKickPlan p = k.plan(Side::Left, {1.0, 0.0}, 2.0);
  const Pose2D start(-0.06, kSeparation, 0.0);
  Pose2D foot, last;
  double lift = 0.0;
  p.swingAt(0.0, start, foot, lift);
  EXPECT_NEAR(foot.x, start.x, 1e-12);
  EXPECT_NEAR(lift, 0.0, 1e-12);
  last = foot;
  double maxLift = 0.0;
  for (double t = 1e-3; t <= p.duration() + 1e-9; t += 1e-3) {
    p.swingAt(t, start, foot, lift);
    // At most the strike's speed (and no jump at the phases' ends).
    EXPECT_LT(std::hypot(foot.x - last.x, foot.y - last.y), 1e-3 * std::max(p.footSpeed, 2.0)) << t;
    maxLift = std::max(maxLift, lift);
    last = foot;
  }
  EXPECT_NEAR(maxLift, p.lift, 1e-12);
  p.swingAt(p.duration(), start, foot, lift);
  EXPECT_NEAR(foot.x, p.land.x(), 1e-9);
  EXPECT_NEAR(foot.y, p.land.y(), 1e-9);
  EXPECT_NEAR(lift, 0.0, 1e-12);
}

TEST(InWalkKick, TheStandingFootIsPlacedForTheBallWithinAStepsReach) {
  const Kicks k;
  const WalkKickPlan p = k.plan(Side::Left, {1.0, 0.0}, 2.0);
  const Eigen::Vector2d ball(1.3, 0.4);
  const double heading = 0.2;
  const Pose2D standing = k.kicks.standingFootFor(p, ball, heading);
  const Pose2D rel = standing.inverse() * Pose2D(ball.x(), ball.y(), 0.0);
  EXPECT_NEAR(rel.x, p.ball.x(), 1e-12);
  EXPECT_NEAR(rel.y, p.ball.y(), 1e-12);
  // From a kicking foot beside where it must stand: placed there exactly.
  const Pose2D kicking = standing * Pose2D(0.02, kSeparation, 0.0);
  Pose2D placed;
  EXPECT_TRUE(k.kicks.placeStanding(kicking, standing, Side::Left, placed));
  EXPECT_NEAR(placed.x, standing.x, 1e-12);
  EXPECT_NEAR(placed.y, standing.y, 1e-12);
  // Too far ahead for a step, or so close inward the feet would overlap by more than the strike makes up.
  EXPECT_FALSE(k.kicks.placeStanding(kicking * Pose2D(-0.2, 0.0, 0.0), standing, Side::Left, placed));
  EXPECT_FALSE(k.kicks.placeStanding(standing * Pose2D(0.0, 0.03, 0.0), standing, Side::Left, placed));
  // A little closer than the feet's width: placed at the width, the strike makes up the rest.
  EXPECT_TRUE(k.kicks.placeStanding(standing * Pose2D(0.0, 0.085, 0.0), standing, Side::Left, placed));
  EXPECT_NEAR((kicking.inverse() * placed).y, -(2 * k.model.soleHalfSize.y() + 0.005), 0.02);
}

TEST(InWalkKick, BadParametersAreNamed) {
  InWalkKickParameters p;
  p.minFootSpeed = 2.0;
  p.maxFootSpeed = 1.0;
  EXPECT_NE(p.validate().find("min_foot_speed"), std::string::npos);
  p = InWalkKickParameters();
  p.lift = 0.5;
  EXPECT_NE(p.validate().find("lift"), std::string::npos);
  EXPECT_THROW(InWalkKick(test::naoModel(), p, kSeparation), std::invalid_argument);
  p = InWalkKickParameters();
  p.ballMass = 0.0;
  EXPECT_NE(p.validate().find("ball model"), std::string::npos);
}
