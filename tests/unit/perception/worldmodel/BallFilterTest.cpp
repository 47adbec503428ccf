// The ball filter: rolling to rest as worked out by hand, the robot frame carried by odometry, the
// ball-lost age, confirmation by agreeing percepts, false balls that neither become the ball nor move it,
// and refused percepts (NaN, absurd, outside the gate) counted.

#include "perception/worldmodel/BallFilter.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace splkit::worldmodel {
namespace {

using localisation::Pose2;

vision::BallPercept ballAt(double x, double y, double sigma = 0.02) {
  vision::BallPercept p;
  p.position = {x, y};
  p.covariance = sigma * sigma * Eigen::Matrix2d::Identity();
  p.confidence = 1;
  return p;
}

// A filter that takes one percept for the ball, for the tests of what it does with a track (rolling,
// odometry, the lost age, refusals); confirmation has tests of its own.
BallFilterParameters believesOne() {
  BallFilterParameters p;
  p.confirmAfter = 1;
  return p;
}

// A ball rolling along +x at `speed` m/s from x0, seen at 30 Hz for `frames` frames with no noise.
BallFilter rollingBall(double x0, double speed, int frames, double deceleration) {
  BallFilterParameters p;
  p.rollingDeceleration = deceleration;
  BallFilter f(p);
  const double dt = 1.0 / 30;
  for (int i = 0; i < frames; ++i) {
    const double t = i * dt;
    if (i > 0) f.predict(dt, Pose2{});
    f.update(ballAt(x0 + speed * t - 0.5 * deceleration * t * t, 0.0), t);
  }
  return f;
}

TEST(BallFilter, RollsToRestWhereTheDecelerationSays) {
  // Once the percepts stop, the ball at x with speed v comes to rest v^2 / (2 a) further on, after v / a.
  const double a = 0.33;
  BallFilter f = rollingBall(0.5, 1.5, 30, a);
  const BallEstimate before = f.estimate(Pose2{}, 29.0 / 30);
  const double v = before.velocityInRobot.x();
  EXPECT_NEAR(v, 1.5 - a * 29.0 / 30, 0.05);  // the filter learnt the speed
  EXPECT_TRUE(before.moving);
  EXPECT_LE(before.restingFor, 0.25 / v + 1e-9);  // rolling: never longer than it takes to leave rest
  const double x = before.positionInRobot.x();
  double t = 29.0 / 30;
  for (int i = 0; i < 200; ++i) {  // 6.7 s in 30 Hz steps: longer than v / a = 3.5 s
    f.predict(1.0 / 30, Pose2{});
    t += 1.0 / 30;
  }
  const BallEstimate after = f.estimate(Pose2{}, t);
  EXPECT_NEAR(after.positionInRobot.x(), x + v * v / (2 * a), 1e-9);
  EXPECT_NEAR(after.positionInRobot.y(), before.positionInRobot.y(), 1e-9);
  EXPECT_DOUBLE_EQ(after.velocityInRobot.norm(), 0.0);
  EXPECT_FALSE(after.moving);
  // Rolled away from its rest (it rolls on v^2 / 2a = 1.8 m after the last sighting): not resting.
  EXPECT_EQ(after.restingFor, 0.0);
  // Sightings of it lying there: at rest from the first of them that found it away from the old place,
  // however the velocity estimate wobbles.
  BallFilter g = rollingBall(0.5, 1.5, 30, a);
  const double rest = after.positionInRobot.x();
  for (int i = 0; i < 60; ++i) {
    g.predict(1.0 / 30, Pose2{});
    g.update(ballAt(rest + (i % 2 == 0 ? 0.04 : -0.04), 0.0), (30.0 + i) / 30);
  }
  const BallEstimate lying = g.estimate(Pose2{}, 89.0 / 30);
  EXPECT_NEAR(lying.restingFor, 1.9, 0.25);
}

TEST(BallFilter, OneLongStepLandsWhereManyShortOnesDo) {
  // Halfway to rest: x + v t - a t^2 / 2 and v - a t, by hand, after 1 s.
  BallFilter f = rollingBall(0.0, 1.0, 30, 0.33);
  BallFilter g = f;
  const BallEstimate e = f.estimate(Pose2{}, 29.0 / 30);
  const double x = e.positionInRobot.x(), v = e.velocityInRobot.x();
  f.predict(1.0, Pose2{});
  for (int i = 0; i < 10; ++i)
    g.predict(0.1, Pose2{});
  const BallEstimate ef = f.estimate(Pose2{}, 1 + 29.0 / 30), eg = g.estimate(Pose2{}, 1 + 29.0 / 30);
  EXPECT_NEAR(ef.positionInRobot.x(), x + v - 0.5 * 0.33, 1e-9);
  EXPECT_NEAR(ef.velocityInRobot.x(), v - 0.33, 1e-9);
  EXPECT_NEAR(eg.positionInRobot.x(), ef.positionInRobot.x(), 1e-9);
  EXPECT_NEAR(eg.velocityInRobot.x(), ef.velocityInRobot.x(), 1e-9);
}

TEST(BallFilter, OdometryCarriesTheRobotFrame) {
  // A ball at rest 2 m ahead; the robot walks 0.5 m forward and turns left by 90 degrees: the ball is
  // then 1.5 m to its right.
  BallFilter f{believesOne()};
  ASSERT_TRUE(f.update(ballAt(2, 0), 0));
  ASSERT_TRUE(f.predict(0.05, Pose2{0.5, 0, M_PI / 4}));  // in two steps: one turn is at most 1.5 rad
  ASSERT_TRUE(f.predict(0.05, Pose2{0, 0, M_PI / 4}));
  const BallEstimate e = f.estimate(Pose2{}, 0.1);
  EXPECT_NEAR(e.positionInRobot.x(), 0.0, 1e-9);
  EXPECT_NEAR(e.positionInRobot.y(), -1.5, 1e-9);
  // On the field it has not moved: the robot now stands at (0.5, 0) facing +y.
  const BallEstimate onField = f.estimate(Pose2{0.5, 0, M_PI / 2}, 0.1);
  EXPECT_NEAR(onField.positionOnField.x(), 2.0, 1e-9);
  EXPECT_NEAR(onField.positionOnField.y(), 0.0, 1e-9);
  // The covariance turned with the frame: the percept's isotropic one stays isotropic, grown.
  EXPECT_NEAR(e.positionCovariance(0, 1), 0.0, 1e-12);
  // A percept where the ball now is passes the gate.
  EXPECT_TRUE(f.update(ballAt(0, -1.5), 0.1));
  EXPECT_EQ(f.gated(), 0u);
}

TEST(BallFilter, AbsurdOdometryIsRefusedAndCounted) {
  BallFilter f{believesOne()};
  ASSERT_TRUE(f.update(ballAt(1, 0), 0));
  EXPECT_FALSE(f.predict(0.03, Pose2{std::nan(""), 0, 0}));
  EXPECT_FALSE(f.predict(0.03, Pose2{3.0, 0, 0}));  // an odometry reset, not a step
  EXPECT_FALSE(f.predict(-0.1, Pose2{}));
  EXPECT_EQ(f.badPredictions(), 3u);
  const BallEstimate e = f.estimate(Pose2{}, 0.06);
  EXPECT_TRUE(e.positionInRobot.allFinite());
  EXPECT_NEAR(e.positionInRobot.x(), 1.0, 1e-9);
}

TEST(BallFilter, BallLostAge) {
  BallFilterParameters p = believesOne();
  p.lostAfter = 3;
  BallFilter f(p);
  EXPECT_FALSE(f.estimate(Pose2{}, 0).known);
  ASSERT_TRUE(f.update(ballAt(1, 1), 10));
  for (int i = 0; i < 75; ++i)
    f.predict(1.0 / 30, Pose2{});
  const BallEstimate seen = f.estimate(Pose2{}, 12.5);
  EXPECT_TRUE(seen.known);
  EXPECT_DOUBLE_EQ(seen.age, 2.5);
  const BallEstimate lost = f.estimate(Pose2{}, 13.5);
  EXPECT_FALSE(lost.known);
  EXPECT_DOUBLE_EQ(lost.age, 3.5);
  // Seen again elsewhere after it was lost: a new track, not a gated percept.
  EXPECT_TRUE(f.update(ballAt(-2, 3), 13.5));
  EXPECT_EQ(f.gated(), 0u);
  EXPECT_NEAR(f.estimate(Pose2{}, 13.5).positionInRobot.x(), -2.0, 1e-12);
}

TEST(BallFilter, NanAndAbsurdPerceptsAreRefusedAndCounted) {
  BallFilter f{believesOne()};
  ASSERT_TRUE(f.update(ballAt(1, 0), 0));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(f.update(ballAt(nan, 0), 0.03));
  vision::BallPercept badCovariance = ballAt(1, 0);
  badCovariance.covariance(0, 0) = nan;
  EXPECT_FALSE(f.update(badCovariance, 0.03));
  vision::BallPercept notSpd = ballAt(1, 0);
  notSpd.covariance << 1, 2, 2, 1;
  EXPECT_FALSE(f.update(notSpd, 0.03));
  EXPECT_FALSE(f.update(ballAt(40, 0), 0.03));  // far beyond the field
  EXPECT_FALSE(f.update(ballAt(1, 0), nan));
  EXPECT_EQ(f.rejected(), 5u);
  const BallEstimate e = f.estimate(Pose2{}, 0.03);
  EXPECT_EQ(e.rejected, 5u);
  EXPECT_TRUE(e.positionInRobot.allFinite());
  EXPECT_TRUE(e.positionCovariance.allFinite());
  EXPECT_NEAR(e.positionInRobot.x(), 1.0, 1e-9);
}

// Percepts of a ball at rest at (x, y), one per 30 Hz frame from frame `first` on: the number taken.
int seenAt(BallFilter& f, double x, double y, int first, int frames) {
  int taken = 0;
  for (int i = first; i < first + frames; ++i) {
    if (i > 0) f.predict(1.0 / 30, Pose2{});
    taken += f.update(ballAt(x, y), i / 30.0) ? 1 : 0;
  }
  return taken;
}

TEST(BallFilter, OnePerceptIsNotABallThreeThatAgreeAre) {
  BallFilter f{BallFilterParameters{}};
  ASSERT_EQ(BallFilterParameters{}.confirmAfter, 3);
  // A lone false ball: a hypothesis, not a known ball.
  EXPECT_TRUE(f.update(ballAt(0.3, 0.1), 0));
  EXPECT_TRUE(f.tracking());
  EXPECT_FALSE(f.confirmed());
  EXPECT_FALSE(f.estimate(Pose2{}, 0).known);
  // Two more that disagree with it and with each other: each is a new hypothesis, none confirmed.
  seenAt(f, 2.0, -1.0, 1, 1);
  seenAt(f, -1.0, 2.0, 2, 1);
  EXPECT_FALSE(f.estimate(Pose2{}, 2 / 30.0).known);
  // Three that agree: the ball, where they say.
  EXPECT_EQ(seenAt(f, 1.5, 0.5, 3, 3), 3);
  const BallEstimate e = f.estimate(Pose2{}, 5 / 30.0);
  EXPECT_TRUE(f.confirmed());
  EXPECT_TRUE(e.known);
  EXPECT_NEAR(e.positionInRobot.x(), 1.5, 0.01);
  EXPECT_NEAR(e.positionInRobot.y(), 0.5, 0.01);
  // A hypothesis not seen again within the window is dropped: the next percept starts afresh.
  BallFilter g{BallFilterParameters{}};
  seenAt(g, 1.0, 0.0, 0, 2);
  for (int i = 0; i < 30; ++i)
    g.predict(1.0 / 30, Pose2{});
  seenAt(g, 1.0, 0.0, 31, 1);
  EXPECT_FALSE(g.confirmed());
}

TEST(BallFilter, FalseBallsNeitherMoveTheBallNorReplaceIt) {
  BallFilter f{BallFilterParameters{}};
  ASSERT_EQ(seenAt(f, 1, 0, 0, 10), 10);
  // False balls at scattered places, between sightings of the ball: refused (gated), the ball stays.
  const double falseBalls[][2] = {{3, 0}, {-1, 2}, {2, -2}, {0.2, 1.5}};
  int frame = 10;
  for (const auto& b : falseBalls) {
    f.predict(1.0 / 30, Pose2{});
    EXPECT_FALSE(f.update(ballAt(b[0], b[1]), frame / 30.0));
    ++frame;
    EXPECT_EQ(seenAt(f, 1, 0, frame, 1), 1);
    ++frame;
  }
  EXPECT_EQ(f.gated(), 4u);
  EXPECT_EQ(f.rejected(), 4u);
  EXPECT_NEAR(f.estimate(Pose2{}, frame / 30.0).positionInRobot.x(), 1.0, 0.01);
  // The ball was moved: the third percept that agrees at the new place replaces the track there.
  EXPECT_EQ(seenAt(f, 3, 0, frame, 3), 1);
  EXPECT_EQ(f.gated(), 6u);
  EXPECT_NEAR(f.estimate(Pose2{}, (frame + 2) / 30.0).positionInRobot.x(), 3.0, 0.01);
  EXPECT_TRUE(f.estimate(Pose2{}, (frame + 2) / 30.0).known);
}

TEST(BallFilter, MissesLoseTheBallASightingForgivesThem) {
  BallFilter f{BallFilterParameters{}};
  ASSERT_EQ(BallFilterParameters{}.missesToLose, 10);
  f.missed(0);  // nothing known: no effect
  ASSERT_EQ(seenAt(f, 1.5, 0, 0, 5), 5);
  for (int i = 0; i < 9; ++i)
    f.missed(5 / 30.0);
  EXPECT_TRUE(f.estimate(Pose2{}, 5 / 30.0).known);
  ASSERT_EQ(seenAt(f, 1.5, 0, 5, 1), 1);  // seen again: the misses start over
  for (int i = 0; i < 9; ++i)
    f.missed(6 / 30.0);
  EXPECT_TRUE(f.estimate(Pose2{}, 6 / 30.0).known);
  f.missed(6 / 30.0);
  const BallEstimate lost = f.estimate(Pose2{}, 7 / 30.0);
  EXPECT_FALSE(lost.known);
  EXPECT_NEAR(lost.age, 2 / 30.0, 1e-9);  // its age goes on
  EXPECT_EQ(f.dismissals(), 1u);
  // Seen elsewhere afterwards: a new track from the first percept (not one gated against the old).
  EXPECT_TRUE(f.update(ballAt(-1, 2), 8 / 30.0));
  EXPECT_EQ(f.gated(), 0u);
}

TEST(BallFilter, ParametersOutsideTheirRangeAreRefused) {
  BallFilterParameters p;
  p.gateChi2 = -1;
  EXPECT_THROW(BallFilter{p}, std::invalid_argument);
  BallFilterParameters q;
  q.rollingDeceleration = std::nan("");
  EXPECT_THROW(BallFilter{q}, std::invalid_argument);
}

}  // namespace
}  // namespace splkit::worldmodel
