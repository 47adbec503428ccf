// TeamModel in the planning thread: teamcomm.self from localisation.pose (never a NaN pose), the team
// ball from the own ball and the teammates' messages, the obstacles from the robots seen and the
// teammates' reported poses.

#include "modules/behaviour/TeamModel.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "framework/ControllerSpec.h"
#include "modules/assembly/RobotController.h"
#include "modules/assembly/RobotModules.h"

namespace splkit {
namespace {

struct TeamModelRobot {
  TeamModelRobot()
      : robot(factory(), nullptr,
              Config::fromString("identity: {team_number: 5, player_number: 1}\nmodules: {}\n", "id.yaml")) {
    robot.configure(parseControllerSpec(
        Config::fromString("threads:\n  - {name: planning, rate_hz: 30, modules: [TeamModel]}\n"
                           "external_keys: [localisation.pose, world.ball, world.robots_seen, "
                           "teamcomm.teammates, gamecontroller.data]\n",
                           "threads.yaml")
            .root()));
    robot.controller().start();
  }
  ~TeamModelRobot() { robot.controller().stop(); }
  static const ModuleFactory& factory() {
    static const ModuleFactory f = [] {
      ModuleFactory m;
      registerRobotModules(m);
      return m;
    }();
    return f;
  }
  Memory& memory() { return robot.memory(); }
  void pose(double x, double y, double theta, double confidence = 0.7, bool valid = true) {
    localisation::PoseEstimate e;
    e.valid = valid;
    e.pose = {x, y, theta};
    e.confidence = confidence;
    memory().insertData(memory().key(keys::localisationPose), e);
  }
  void ball(double x, double y, double age, Time time, double restingFor = 0) {
    worldmodel::BallEstimate b;
    b.known = true;
    b.restingFor = restingFor;
    b.positionOnField = {x, y};
    b.velocityOnField = {0.5, 0.0};
    b.age = age;
    b.time = time;
    memory().insertData(memory().key(keys::worldBall), b);
  }
  RobotStateMessage self() { return *memory().getData(keys::teamSelf); }
  RobotController robot;
};

TeammateEntry mate(int player, double x, double y, double ballX, double ballY, double heard) {
  TeammateEntry e;
  e.player = player;
  e.lastHeard = heard;
  e.hasState = true;
  e.state.x = x;
  e.state.y = y;
  e.state.poseConfidence = 0.9;
  e.state.ballKnown = true;
  e.state.ballX = ballX;
  e.state.ballY = ballY;
  e.state.ballAge = 0.5;
  return e;
}

TEST(TeamModel, TeamcommSelfIsThePoseEstimate) {
  TeamModelRobot r;
  r.pose(1.2, -0.8, 0.3, 0.7);
  r.ball(2.0, 1.0, 0.2, 0);
  r.robot.controller().stepTo(fromSeconds(0.1));
  const RobotStateMessage m = r.self();
  EXPECT_DOUBLE_EQ(m.x, 1.2);
  EXPECT_DOUBLE_EQ(m.y, -0.8);
  EXPECT_DOUBLE_EQ(m.theta, 0.3);
  EXPECT_DOUBLE_EQ(m.poseConfidence, 0.7);
  EXPECT_TRUE(m.ballKnown);
  // Written 0.1 s ago at 0.5 m/s along x: rolled on by 0.5 * 0.1 - 0.33 * 0.1^2 / 2 (0.33 m/s^2, the
  // SPL field's deceleration), its speed down by 0.033.
  const double rolledX = 2.0 + 0.05 - 0.5 * 0.33 * 0.01, rolledV = 0.5 - 0.033;
  EXPECT_NEAR(m.ballX, rolledX, 1e-9);
  EXPECT_DOUBLE_EQ(m.ballY, 1.0);
  EXPECT_NEAR(m.ballVX, rolledV, 1e-9);
  EXPECT_DOUBLE_EQ(m.ballVY, 0.0);
  EXPECT_NEAR(m.ballAge, 0.3, 1e-9);  // 0.2 s when written, 0.1 s ago
  EXPECT_FALSE(m.fallen);
  // Alone, the team ball is the own ball, with its velocity.
  const auto team = r.memory().getData(keys::teamBall);
  ASSERT_TRUE(team->known);
  EXPECT_EQ(team->contributors, 1);
  EXPECT_NEAR(team->position.x(), rolledX, 1e-9);
  EXPECT_NEAR(team->velocity.x(), rolledV, 1e-9);
  EXPECT_EQ(r.robot.controller().stats().front().errors, 0u);
}

TEST(TeamModel, ANanPoseIsNotBroadcast) {
  TeamModelRobot r;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  r.pose(nan, 0.0, 0.0, 0.9);  // before any good pose: the origin at confidence 0
  r.ball(2.0, 1.0, 0.0, 0);
  r.robot.controller().stepTo(0);
  EXPECT_DOUBLE_EQ(r.self().x, 0.0);
  EXPECT_DOUBLE_EQ(r.self().poseConfidence, 0.0);
  EXPECT_FALSE(r.self().ballKnown);
  r.pose(1.0, 2.0, 0.5, 0.8);
  r.robot.controller().stepTo(fromSeconds(1 / 30.0));
  EXPECT_DOUBLE_EQ(r.self().x, 1.0);
  r.pose(1.0, nan, 0.5, 0.8);  // the last good pose stays, at confidence 0, without a ball
  r.robot.controller().stepTo(fromSeconds(2 / 30.0));
  RobotStateMessage m = r.self();
  EXPECT_DOUBLE_EQ(m.x, 1.0);
  EXPECT_DOUBLE_EQ(m.y, 2.0);
  EXPECT_DOUBLE_EQ(m.poseConfidence, 0.0);
  EXPECT_FALSE(m.ballKnown);
  r.pose(3.0, 3.0, 0.0, 0.8, false);  // an invalid estimate is not sent either
  r.robot.controller().stepTo(fromSeconds(3 / 30.0));
  m = r.self();
  EXPECT_DOUBLE_EQ(m.x, 1.0);
  EXPECT_DOUBLE_EQ(m.poseConfidence, 0.0);
  EXPECT_TRUE(std::isfinite(m.x) && std::isfinite(m.y) && std::isfinite(m.theta));
  EXPECT_FALSE(r.memory().getData(keys::teamBall)->known);  // no own ball without a pose, no teammates
}

TEST(TeamModel, TeamBallAndObstaclesFromTheTeammates) {
  TeamModelRobot r;
  r.pose(0.0, 0.0, 0.0, 0.8);
  r.ball(1.0, 1.0, 0.0, 0);
  Teammates mates;
  mates.robots.push_back(mate(2, -2.0, 0.0, 1.1, 0.9, 0.0));
  mates.robots.push_back(mate(3, 2.0, -2.0, 4.0, 1.0, 0.0));  // its ball 3 m off: an outlier
  mates.robots.push_back(mate(4, 3.0, 2.0, 1.0, 1.1, 0.0));   // penalised: left out
  r.memory().insertData(r.memory().key(keys::teammates), mates);
  GameControlData gc;
  gc.teams[0].teamNumber = 5;
  gc.teams[0].players[3].penalty = Penalty::PlayerPushing;
  r.memory().insertData(r.memory().key(keys::gameControllerData), gc);
  worldmodel::ObstacleList seen;
  worldmodel::Obstacle o;
  o.positionOnField = {-2.1, 0.1};  // player 2, seen
  o.covariance = 0.01 * Eigen::Matrix2d::Identity();
  seen.obstacles.push_back(o);
  o.positionOnField = {0.0, 3.0};  // someone else
  seen.obstacles.push_back(o);
  r.memory().insertData(r.memory().key(keys::worldRobotsSeen), seen);
  r.robot.controller().stepTo(0);
  r.robot.controller().stepTo(fromSeconds(1 / 30.0));  // teammates are read from the cycle before
  const auto team = r.memory().getData(keys::teamBall);
  ASSERT_TRUE(team->known);
  EXPECT_EQ(team->contributors, 2);
  EXPECT_EQ(team->outliers, (std::vector<int>{3}));
  EXPECT_NEAR(team->position.x(), 1.0, 0.1);
  const auto obstacles = r.memory().getData(keys::worldObstacles);
  ASSERT_EQ(obstacles->obstacles.size(), 3u);  // player 2 (seen and reported), the other, player 3
  int named = 0;
  for (const worldmodel::Obstacle& ob : obstacles->obstacles) {
    EXPECT_NE(ob.player, 4);
    if (ob.player == 2) {
      ++named;
      EXPECT_NEAR(ob.positionOnField.x(), -2.1, 0.05);  // the fresh sighting outweighs the report
    }
  }
  EXPECT_EQ(named, 1);
  EXPECT_EQ(r.robot.controller().stats().front().errors, 0u);
}

// A teammate's report of a rolling ball is rolled on from when it was heard, by the velocity it carries:
// 1 m/s along x heard at t = 0 is, at t = 2 s, 1 * 2 - 0.33 * 2^2 / 2 = 1.34 m on at 0.34 m/s.
TEST(TeamModel, ATeammatesRollingBallIsRolledOnFromWhenItWasHeard) {
  TeamModelRobot r;
  r.pose(0.0, 0.0, 0.0, 0.8);
  Teammates mates;
  mates.robots.push_back(mate(2, -2.0, 0.0, 0.5, -1.0, 0.0));
  mates.robots[0].state.ballVX = 1.0;
  r.memory().insertData(r.memory().key(keys::teammates), mates);
  r.robot.controller().stepTo(fromSeconds(2.0));
  const auto team = r.memory().getData(keys::teamBall);
  ASSERT_TRUE(team->known);
  EXPECT_NEAR(team->position.x(), 0.5 + 1.34, 1e-9);
  EXPECT_NEAR(team->position.y(), -1.0, 1e-12);
  EXPECT_NEAR(team->velocity.x(), 0.34, 1e-9);
  EXPECT_NEAR(team->age, 0.5 + 2.0, 1e-9);
  // Long after, it rests where it stopped: 1 / (2 * 0.33) m on.
  r.robot.controller().stepTo(fromSeconds(5.0));
  EXPECT_NEAR(r.memory().getData(keys::teamBall)->position.x(), 0.5 + 1.0 / 0.66, 1e-9);
  EXPECT_EQ(r.memory().getData(keys::teamBall)->velocity, Eigen::Vector2d::Zero());
}

// The teammates' consensus that localisation weighs against the own view (othersPosition) holds only
// what they reported since the own ball came to rest: a report from before shows where it lay then.
TEST(TeamModel, TheOthersConsensusHoldsOnlyReportsSinceTheOwnBallCameToRest) {
  for (const double resting : {0.0, 2.0, 10.0}) {
    TeamModelRobot r;
    r.pose(0.0, 0.0, 0.0, 0.8);
    r.ball(1.0, 1.0, 0.0, 0, resting);
    Teammates mates;
    mates.robots.push_back(mate(2, -2.0, 0.0, 1.1, 0.9, 0.0));
    mates.robots.push_back(mate(3, 2.0, -2.0, 1.0, 1.1, 0.0));
    mates.robots[1].state.ballAge = 4.0;  // seen 4 s ago: before a rest of 2 s began
    r.memory().insertData(r.memory().key(keys::teammates), mates);
    r.robot.controller().stepTo(0);
    r.robot.controller().stepTo(fromSeconds(1 / 30.0));
    const auto team = r.memory().getData(keys::teamBall);
    EXPECT_EQ(team->contributors, 3) << resting;  // the team ball itself takes every report
    EXPECT_EQ(team->othersContributors, resting == 0.0 ? 0 : resting == 2.0 ? 1 : 2) << resting;
    EXPECT_EQ(team->othersKnown, resting > 0) << resting;
    if (resting == 10.0) {
      EXPECT_NEAR(team->othersOldestAge, 4.0 + 1 / 30.0, 1e-6);
    }
  }
}

}  // namespace
}  // namespace splkit
