// The kick engine's pieces on their own: the ball model, the foot outline, quintic splines and the
// collision model, each against hand-computed values.

#include <gtest/gtest.h>

#include <cmath>

#include "motion/kick/BallLaunch.h"
#include "motion/kick/FootOutline.h"
#include "motion/kick/KickDynamics.h"
#include "motion/kick/QuinticSpline.h"
#include "tests/unit/motion/kinematics/NaoModel.h"

using namespace splkit;
using namespace splkit::motion;

TEST(BallLaunch, RollingOnlyIsVSquaredOverTwoA) {
  BallLaunchModel m;
  m.slidingFriction = 0.0;
  m.rollingDeceleration = 0.33;
  EXPECT_NEAR(launchSpeed(m, 6.0), std::sqrt(2 * 0.33 * 6.0), 1e-12);
  EXPECT_NEAR(reachedDistance(m, 2.0), 4.0 / 0.66, 1e-12);
  EXPECT_EQ(slideDistance(m, 2.0), 0.0);
}

TEST(BallLaunch, ASlideLosesTwoSeventhsOfTheSpeedOfASolidBall) {
  BallLaunchModel m;  // solid, mu 0.8
  const double v0 = 3.0;
  const double v1 = rollingSpeedAfterSlide(m, v0);
  EXPECT_NEAR(v1, v0 * 5.0 / 7.0, 1e-12);
  // By hand: slide (9 - 4.5918) / (2 * 0.8 * 9.81) = 0.2809 m, roll 4.5918 / 0.66 = 6.9573 m.
  EXPECT_NEAR(slideDistance(m, v0), 0.28087, 1e-4);
  EXPECT_NEAR(reachedDistance(m, v0), 0.28087 + 6.95733, 1e-4);
  for (const double d : {0.5, 1.0, 3.0, 6.0, 9.0})
    EXPECT_NEAR(reachedDistance(m, launchSpeed(m, d)), d, 1e-9);
  EXPECT_EQ(launchSpeed(m, -1.0), 0.0);
  EXPECT_EQ(launchSpeed(m, 0.0), 0.0);
}

TEST(FootOutline, NormalsTurnFromTheInnerSideThroughTheToeToTheOuterSide) {
  const FootOutline o(0.10, 0.0444, 0.0222);
  // Ends: inner side (-y), toe (+x) twice, outer side (+y); the curves meet at the toe's middle.
  EXPECT_TRUE(o.inner().normal(0.0).isApprox(Eigen::Vector2d(0, -1)));
  EXPECT_TRUE(o.inner().normal(1.0).isApprox(Eigen::Vector2d(1, 0)));
  EXPECT_TRUE(o.outer().normal(0.0).isApprox(Eigen::Vector2d(1, 0)));
  EXPECT_TRUE(o.outer().normal(1.0).isApprox(Eigen::Vector2d(0, 1)));
  EXPECT_TRUE(o.inner().point(1.0).isApprox(o.outer().point(0.0)));
  // A normal is perpendicular to the tangent everywhere and turns one way only (the outline is convex).
  double last = -M_PI;
  for (const Bezier3* c : {&o.inner(), &o.outer()}) {
    for (double t = 0.0; t <= 1.0; t += 0.05) {
      EXPECT_NEAR(c->normal(t).dot(c->tangent(t)), 0.0, 1e-12);
      EXPECT_NEAR(c->normal(t).norm(), 1.0, 1e-12);
      const double a = std::atan2(c->normal(t).y(), c->normal(t).x());
      EXPECT_GE(a, last - 1e-12);
      last = a;
    }
  }
}

TEST(FootOutline, ContactPointsHaveTheKickDirectionAsNormal) {
  const FootOutline o(0.10, 0.0444, 0.0222);
  for (const Side side : {Side::Left, Side::Right}) {
    for (const double deg : {-90.0, -60.0, -45.0, -20.0, 0.0, 10.0, 45.0, 75.0, 90.0}) {
      const Eigen::Vector2d d(std::cos(deg * M_PI / 180), std::sin(deg * M_PI / 180));
      const FootContact c = o.contactFor(side, 2.0 * d);
      ASSERT_TRUE(c.valid) << deg;
      EXPECT_NEAR(c.normal.dot(d), 1.0, 1e-9) << deg;
      // On the foot: no further forward than the toe, no wider than the sole.
      EXPECT_LE(c.point.x(), 0.10 + 1e-12);
      EXPECT_LE(std::abs(c.point.y()), 0.0444 + 1e-12);
    }
  }
  // Straight ahead is the toe's middle; 45 degrees inwards on the left foot lies on the inner corner's
  // curve, halfway (the curve is symmetric about the corner's diagonal when rounding == its run).
  EXPECT_TRUE(o.contactFor(Side::Left, {1, 0}).point.isApprox(Eigen::Vector2d(0.10, 0.0), 1e-9));
  const FootOutline sym(0.10, 0.04, 0.04);
  const FootContact inward = sym.contactFor(Side::Left, {1, -1});
  EXPECT_TRUE(inward.inner);
  EXPECT_NEAR(inward.t, 0.5, 1e-9);
  EXPECT_TRUE(inward.point.isApprox(Eigen::Vector2d(0.10 - 0.005, -0.04 + 0.005), 1e-9));  // corner - a/8
  // The right foot mirrors the left: its inner side is +y.
  const FootContact rightInward = sym.contactFor(Side::Right, {1, 1});
  EXPECT_TRUE(rightInward.inner);
  EXPECT_TRUE(rightInward.point.isApprox(Eigen::Vector2d(0.095, 0.035), 1e-9));
  EXPECT_FALSE(o.contactFor(Side::Left, {-1, 0.2}).valid);
  EXPECT_FALSE(o.contactFor(Side::Left, {0, 0}).valid);
}

TEST(QuinticSpline, MeetsPositionVelocityAndAccelerationAtEveryKnot) {
  const std::vector<SplineKnot> knots = {
      {0.0, 0.1, 0.0, 0.0}, {0.3, -0.4, 0.0, 0.0}, {0.42, 0.2, 5.0, 1.5}, {0.6, 0.3, 0.0, -2.0}};
  const QuinticSpline s(knots);
  for (const SplineKnot& k : knots) {
    for (const double eps : {-1e-9, 1e-9}) {
      const double t = std::clamp(k.t + eps, 0.0, 0.6);
      EXPECT_NEAR(s.position(t), k.q, 1e-7) << k.t;
      EXPECT_NEAR(s.velocity(t), k.v, 1e-5) << k.t;
      EXPECT_NEAR(s.acceleration(t), k.a, 1e-3) << k.t;
    }
  }
  // Velocity and acceleration are the derivatives of position (central differences mid-segment).
  for (const double t : {0.1, 0.35, 0.5}) {
    const double h = 1e-5;
    EXPECT_NEAR((s.position(t + h) - s.position(t - h)) / (2 * h), s.velocity(t), 1e-5);
    EXPECT_NEAR((s.velocity(t + h) - s.velocity(t - h)) / (2 * h), s.acceleration(t), 1e-3);
  }
  // Outside the knots it holds the ends at rest.
  EXPECT_DOUBLE_EQ(s.position(-1.0), 0.1);
  EXPECT_NEAR(s.position(2.0), 0.3, 1e-12);
  EXPECT_EQ(s.velocity(2.0), 0.0);
  EXPECT_THROW(QuinticSpline({{0.0, 0, 0, 0}}), std::invalid_argument);
  EXPECT_THROW(QuinticSpline({{0.0, 0, 0, 0}, {0.0, 1, 0, 0}}), std::invalid_argument);
}

TEST(KickCollision, MatchesTheElasticCollisionByHand) {
  // 0.5 kg foot at 2 m/s on a 44 g ball at rest, e = 0.5: (1.5 * 0.5 / 0.544) * 2 = 2.7574 m/s.
  EXPECT_NEAR(ballSpeedAfter(2.0, 0.5, 0.044, 0.5), 2.757353, 1e-6);
  // Perfectly plastic: the two move on together at mf / (mf + mb) of the foot's speed.
  EXPECT_NEAR(ballSpeedAfter(1.0, 0.5, 0.5, 0.0), 0.5, 1e-12);
  // Elastic with equal masses: the foot stops, the ball takes its speed.
  EXPECT_NEAR(ballSpeedAfter(1.0, 0.3, 0.3, 1.0), 1.0, 1e-12);
  EXPECT_NEAR(footSpeedFor(2.757353, 0.5, 0.044, 0.5), 2.0, 1e-6);
  EXPECT_NEAR(footSpeedFor(ballSpeedAfter(1.7, 0.8, 0.044, 0.2), 0.8, 0.044, 0.2), 1.7, 1e-12);
}
