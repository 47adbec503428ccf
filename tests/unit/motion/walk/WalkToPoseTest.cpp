#include "motion/walk/WalkToPose.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

using namespace splkit::motion;

namespace {

// A robot that walks like the walk engine does: the velocity is taken once per step (0.18 s) and ramped
// toward the request at the walk's accelerations; the pose integrates it every 12 ms cycle.
struct SteppingRobot {
  Pose2D pose;
  Eigen::Vector3d speed = Eigen::Vector3d::Zero();
  double sinceStep = 0.0;
  double fastest = 0.0;

  void cycle(const Eigen::Vector3d& request, double dt = 0.012) {
    sinceStep += dt;
    if (sinceStep >= 0.18) {
      sinceStep = 0.0;
      const Eigen::Vector3d limit(0.4 * 0.18, 0.4 * 0.18, 2.0 * 0.18);
      speed += (request - speed).cwiseMax(-limit).cwiseMin(limit);
    }
    fastest = std::max(fastest, speed.head<2>().norm());
    pose = pose * Pose2D(speed.x() * dt, speed.y() * dt, speed.z() * dt);
  }
};

struct WalkToOutcome {
  Pose2D left;  // the target in the robot's frame at the end
  bool arrived = false;
  double seconds = 0.0;
  double fastest = 0.0;
};

WalkToOutcome walkTo(const Pose2D& target, double limit = 60.0) {
  WalkToPose controller{WalkToPoseParameters{}};
  SteppingRobot robot;
  WalkToOutcome o;
  for (; o.seconds < limit; o.seconds += 0.012) {
    const Pose2D left = robot.pose.inverse() * target;
    const WalkToPoseStep s = controller.step(left);
    // Arrived and stood still (the walk has stopped).
    if (s.arrived && robot.speed.norm() < 1e-9) {
      o.arrived = true;
      break;
    }
    robot.cycle(s.velocity);
  }
  o.left = robot.pose.inverse() * target;
  o.fastest = robot.fastest;
  return o;
}

}  // namespace

TEST(WalkToPose, ReachesTargetsAllAroundWithinTheTolerances) {
  const WalkToPoseParameters p;
  for (const Pose2D& target :
       {Pose2D(1.5, 0.0, 0.0), Pose2D(0.3, 0.2, 1.0), Pose2D(-0.4, 0.0, 0.0), Pose2D(0.0, -0.6, -1.5),
        Pose2D(-2.0, 1.0, 3.0), Pose2D(0.05, 0.0, 0.0), Pose2D(0.0, 0.0, 2.5)}) {
    SCOPED_TRACE(testing::Message() << "target " << target.x << ", " << target.y << ", " << target.theta);
    const WalkToOutcome o = walkTo(target);
    ASSERT_TRUE(o.arrived);
    // The walk's ramp carries it at most one step's change past where it asked to stop.
    EXPECT_LT(std::hypot(o.left.x, o.left.y), 2.0 * p.positionTolerance);
    EXPECT_LT(std::abs(o.left.theta), 2.0 * p.angleTolerance);
    EXPECT_LE(o.fastest, p.maxSpeed + 1e-9);
  }
}

TEST(WalkToPose, FarTargetsAreFacedFirstAndNearOnesWalkedOmnidirectionally) {
  WalkToPose far{WalkToPoseParameters{}};
  // Two metres behind: turn on the spot before walking.
  const WalkToPoseStep behind = far.step(Pose2D(-2.0, 0.0, 0.0));
  EXPECT_NEAR(behind.velocity.head<2>().norm(), 0.0, 1e-12);
  EXPECT_GT(std::abs(behind.velocity.z()), 0.5);
  // Two metres to the left: turning left first.
  const WalkToPoseStep left = far.step(Pose2D(0.0, 2.0, 0.0));
  EXPECT_GT(left.velocity.z(), 0.5);
  // Thirty centimetres to the right, same heading: a sidestep, no turn.
  WalkToPose near{WalkToPoseParameters{}};
  const WalkToPoseStep side = near.step(Pose2D(0.0, -0.3, 0.0));
  EXPECT_LT(side.velocity.y(), -0.1);
  EXPECT_NEAR(side.velocity.x(), 0.0, 1e-12);
  EXPECT_NEAR(side.velocity.z(), 0.0, 1e-12);
}

TEST(WalkToPose, DeceleratesIntoTheTarget) {
  const WalkToPoseParameters p;
  WalkToPose c{p};
  double last = 1e9;
  for (double d = 1.0; d > 0.03; d -= 0.01) {
    const double v = c.step(Pose2D(d, 0.0, 0.0)).velocity.x();
    EXPECT_LE(v, std::sqrt(2.0 * p.braking * d) + 1e-12);
    EXPECT_LE(v, p.positionGain * d + 1e-12);
    EXPECT_LE(v, last + 1e-12);
    last = v;
  }
}

TEST(WalkToPose, ArrivalHasHysteresis) {
  const WalkToPoseParameters p;
  WalkToPose c{p};
  EXPECT_FALSE(c.step(Pose2D(1.2 * p.positionTolerance, 0.0, 0.0)).arrived);
  EXPECT_TRUE(c.step(Pose2D(0.5 * p.positionTolerance, 0.0, 0.0)).arrived);
  // Nudged (the walk settling, a touch): still there.
  const WalkToPoseStep nudged = c.step(Pose2D(1.5 * p.positionTolerance, 0.0, 0.0));
  EXPECT_TRUE(nudged.arrived);
  EXPECT_EQ(nudged.velocity, Eigen::Vector3d::Zero());
  // Pushed beyond twice the tolerance: walks back.
  EXPECT_FALSE(c.step(Pose2D(2.5 * p.positionTolerance, 0.0, 0.0)).arrived);
  // A new target forgets the arrival.
  c.step(Pose2D(0.0, 0.0, 0.0));
  c.restart();
  EXPECT_FALSE(c.step(Pose2D(1.5 * p.positionTolerance, 0.0, 0.0)).arrived);
}

TEST(WalkToPose, NonFiniteTargetsStopAndBadParametersAreRefused) {
  WalkToPose c{WalkToPoseParameters{}};
  const WalkToPoseStep s = c.step(Pose2D(std::nan(""), 0.0, 0.0));
  EXPECT_FALSE(s.arrived);
  EXPECT_EQ(s.velocity, Eigen::Vector3d::Zero());
  WalkToPoseParameters bad;
  bad.nearDistance = 2.0;
  bad.farDistance = 1.0;
  EXPECT_NE(bad.validate().find("near_distance"), std::string::npos);
  EXPECT_THROW(WalkToPose{bad}, std::invalid_argument);
  bad = WalkToPoseParameters{};
  bad.braking = -1.0;
  EXPECT_NE(bad.validate().find("braking"), std::string::npos);
}
