#include "modules/sim/SimWorld.h"
#include "tests/unit/modules/sim/SimRig.h"

#include <gtest/gtest.h>

using namespace splkit;

namespace {

// Rolls the ball from the centre along +x and returns the distance it covered until it stopped.
double rollDistance(SimWorld& world, double speed) {
  world.rollBall({-5.0, 2.5}, {speed, 0.0});  // beside the goals: nothing in the way for 10 m
  const double start = world.ball().position.x();
  for (int i = 0; i < 60 * 500; ++i) {
    world.step();
    if (world.ball().velocity.head<2>().norm() < 1e-3) break;
  }
  return world.ball().position.x() - start;
}

}  // namespace

TEST(FieldDescription, Spl2025MatchesTheRuleBook) {
  const auto f = test::spl2025Field();
  EXPECT_DOUBLE_EQ(f.carpetLength(), 10.4);
  EXPECT_DOUBLE_EQ(f.carpetWidth(), 7.4);
  EXPECT_DOUBLE_EQ(f.ball.mass, 0.044);
  EXPECT_DOUBLE_EQ(f.goal.innerWidth, 1.5);
}

TEST(FieldDescription, LinesAreTheRuleBookMarkingsByTheirCentres) {
  const auto f = test::spl2025Field();
  const auto lines = f.lines();
  // 2 touch lines, 2 goal lines, the halfway line, 3 per goal and penalty area on each side, 2 bars
  // per penalty mark, the centre mark.
  ASSERT_EQ(lines.size(), 5u + 2 * (3 + 3 + 2) + 1);
  double length = 0.0;
  for (const auto& l : lines) {
    EXPECT_LE(std::abs(l.from.x()), 4.5 - 0.025 + 1e-12);
    EXPECT_LE(std::abs(l.to.y()), 3.0 - 0.025 + 1e-12);
    length += (l.to - l.from).norm();
  }
  // Outer and halfway lines alone: 2 x 8.95 + 3 x 5.95.
  EXPECT_GT(length, 2 * 8.95 + 3 * 5.95);
  // The goal area's front line: 0.6 m in front of the goal line, by the outer edges.
  EXPECT_NEAR(lines[5].from.x(), -4.5 + 0.6 - 0.025, 1e-12);
  EXPECT_NEAR(f.centreCircleRadius(), 0.725, 1e-12);
}

TEST(FieldDescription, BadValuesAreRejectedWithLines) {
  auto text = [] {
    std::string s =
        "field:\n  name: x\n  length: 9\n  width: 6\n  border: 0.7\n  line_width: 0.05\n"
        "  goal_area: {length: 0.6, width: 2.2}\n  penalty_area: {length: 1.65, width: 4}\n"
        "  penalty_mark: {distance: 1.3, size: 0.1}\n  centre_circle_diameter: 1.5\n"
        "  goal: {inner_width: 1.5, depth: 0.5, height: 0.8, post_diameter: 0.1}\n"
        "  ball: {radius: 0.05, mass: -1, rolling_deceleration: 0.33, friction: 0.8, restitution: 0.5}\n";
    return s;
  };
  try {
    fieldFromConfig(Config::fromString(text(), "f.yaml").root()["field"]);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("f.yaml:12:"), std::string::npos) << e.what();
  }
}

TEST(SimWorld, BallRollsTheDistanceItsDecelerationPredicts) {
  const auto field = test::spl2025Field();
  SimWorld world(field);
  for (double v : {0.5, 1.0, 1.5, 2.0, 2.5}) {
    const double expected = v * v / (2.0 * field.ball.rollingDeceleration);
    const double d = rollDistance(world, v);
    // The issue allows 10 %; the calibration is analytic, so hold it to 2 %.
    EXPECT_NEAR(d, expected, 0.02 * expected) << "launch speed " << v;
  }
}

// The carpet slows the ball alike in every direction: rolled diagonally, it stops v^2 / 2a away on the
// line it was sent along (Bullet's own rolling friction, two fixed axes each limited on its own, stopped
// such a ball after 0.74 of the distance, bent toward an axis).
TEST(SimWorld, ABallRollsAsFarAndAsStraightInEveryDirection) {
  const auto field = test::spl2025Field();
  const double v = 1.5, expected = v * v / (2.0 * field.ball.rollingDeceleration);
  for (const double degrees : {0.0, 30.0, 45.0, 135.0, -60.0}) {
    SimWorld world(field);
    const double a = degrees * M_PI / 180.0;
    const Eigen::Vector2d start(0.0, 0.0), direction(std::cos(a), std::sin(a));
    world.rollBall(start, v * direction);
    world.advanceTo(fromSeconds(8.0));
    const Eigen::Vector2d moved = world.ball().position.head<2>() - start;
    EXPECT_NEAR(moved.norm(), expected, 0.02 * expected) << degrees;
    EXPECT_NEAR(std::abs(direction.x() * moved.y() - direction.y() * moved.x()), 0.0, 0.01) << degrees;
    EXPECT_LT(world.ball().velocity.norm(), 1e-3) << degrees;
  }
}

// A ball that slides without spin (a toe poke) is not taken for one at rest: the carpet's friction
// spins it up to rolling at 5/7 of its speed, and it rolls on (5/7 v)^2 / 2a.
TEST(SimWorld, ABallSlidingWithoutSpinRollsOn) {
  const auto field = test::spl2025Field();
  SimWorld world(field);
  world.placeBall({0.0, 0.0, field.ball.radius}, {1.4, 0.0, 0.0});
  world.advanceTo(fromSeconds(8.0));
  const double rolling = 1.4 * 5.0 / 7.0,
               expected = rolling * rolling / (2.0 * field.ball.rollingDeceleration);
  EXPECT_NEAR(world.ball().position.x(), expected, 0.1 * expected);
}

TEST(SimWorld, ADroppedBallComesToRestOnTheCarpet) {
  SimWorld world(test::spl2025Field());
  world.placeBall({1.0, 1.0, 0.5});
  for (int i = 0; i < 5 * 500; ++i)
    world.step();
  const BallState b = world.ball();
  EXPECT_NEAR(b.position.z(), 0.05, 2e-3);
  EXPECT_LT(b.velocity.norm(), 1e-2);
  EXPECT_NEAR(b.position.x(), 1.0, 1e-3);  // straight down: no drift
}

TEST(SimWorld, TheNetStopsABallShotIntoTheGoal) {
  const auto field = test::spl2025Field();
  SimWorld world(field);
  world.rollBall({3.5, 0.0}, {3.0, 0.0});
  for (int i = 0; i < 10 * 500; ++i)
    world.step();
  const BallState b = world.ball();
  EXPECT_GT(b.position.x(), field.length / 2 + field.ball.radius);  // over the line
  EXPECT_LT(b.position.x(), field.length / 2 + field.goal.depth);   // in front of the back net
  EXPECT_LT(std::abs(b.position.y()), field.goal.innerWidth / 2);
}

TEST(SimWorld, APostDeflectsTheBall) {
  const auto field = test::spl2025Field();
  SimWorld world(field);
  const double postY = field.goal.innerWidth / 2 + field.goal.postDiameter / 2;
  world.rollBall({3.0, postY}, {2.0, 0.0});
  for (int i = 0; i < 4 * 500; ++i)
    world.step();
  EXPECT_LT(world.ball().position.x(), field.length / 2);  // bounced back into the field
}

TEST(SimWorld, SameInputsGiveBitIdenticalStates) {
  const auto field = test::spl2025Field();
  auto run = [&] {
    SimWorld world(field);
    world.rollBall({0.0, 0.0}, {1.7, 0.4});
    world.advanceTo(fromSeconds(3.0));
    return world.ball();
  };
  const BallState a = run(), b = run();
  EXPECT_EQ(a.position, b.position);
  EXPECT_EQ(a.velocity, b.velocity);
}

TEST(SimWorld, BallOdometerAndTimeAdvance) {
  SimWorld world(test::spl2025Field());
  world.rollBall({0.0, 0.0}, {1.0, 0.0});
  world.advanceTo(fromSeconds(1.0));
  EXPECT_EQ(world.time(), fromSeconds(1.0));
  EXPECT_NEAR(world.ballDistanceTravelled(), 1.0 - 0.5 * 0.33, 0.02);  // v t - a t^2 / 2
  EXPECT_THROW(world.placeBall({std::nan(""), 0, 0}), std::invalid_argument);
}
