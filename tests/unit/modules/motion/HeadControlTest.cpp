// HeadControl in the planning thread against memory: the ball looked at (the bottom camera when near),
// the team ball through the pose once the own ball is lost, the scan without anything, and glances at
// the field's landmarks while the pose is uncertain.
#include "modules/behaviour/HeadControl.h"

#include <gtest/gtest.h>

#include "framework/ControllerSpec.h"
#include "modules/assembly/RobotController.h"
#include "modules/assembly/RobotModules.h"

namespace splkit {
namespace {

const ModuleFactory& headControlFactory() {
  static const ModuleFactory f = [] {
    ModuleFactory m;
    registerRobotModules(m);
    return m;
  }();
  return f;
}

struct HeadControlRig {
  HeadControlRig()
      : robot(headControlFactory(), nullptr,
              Config::loadFile(std::string(SPLKIT_CONFIG_DIR) + "/fields/spl2025.yaml")) {
    robot.configure(parseControllerSpec(
        Config::fromString("threads:\n  - {name: planning, rate_hz: 30, modules: [HeadControl]}\n"
                           "external_keys: [localisation.pose, world.ball, world.team_ball, motion.status]\n",
                           "threads.yaml")
            .root()));
    robot.controller().start();
  }
  ~HeadControlRig() { robot.controller().stop(); }
  motion::HeadRequest step() {
    robot.controller().stepTo(fromSeconds(cycles++ / 30.0));
    return *robot.memory().getData(keys::headRequest);
  }
  template <class T>
  void write(const KeyName<T>& key, const T& value) {
    robot.memory().insertData(robot.memory().key(key), value);
  }
  RobotController robot;
  int cycles = 0;
};

localisation::PoseEstimate poseAt(double x, double y, double theta, double sigma) {
  localisation::PoseEstimate p;
  p.valid = true;
  p.pose = {x, y, theta};
  p.covariance = Eigen::Vector3d(sigma * sigma, sigma * sigma, 0.01).asDiagonal();
  return p;
}

TEST(HeadControl, NothingKnownScans) {
  HeadControlRig rig;
  EXPECT_EQ(rig.step().mode, motion::HeadRequest::Mode::Scan);
}

TEST(HeadControl, TheBallIsLookedAtAndTheTeamBallThroughThePose) {
  HeadControlRig rig;
  rig.write(keys::localisationPose, poseAt(-1.0, 0.0, M_PI / 2, 0.05));
  worldmodel::BallEstimate ball;
  ball.known = true;
  ball.positionInRobot = {0.6, 0.1};
  rig.write(keys::worldBall, ball);
  worldmodel::TeamBallEstimate team;
  team.known = true;
  team.position = {-1.0, 3.0};  // 3 m straight ahead of a robot facing +y
  rig.write(keys::teamBall, team);
  motion::HeadRequest r = rig.step();
  ASSERT_EQ(r.mode, motion::HeadRequest::Mode::LookAt);
  EXPECT_FLOAT_EQ(r.target.x(), 0.6f);
  EXPECT_EQ(r.camera, 1) << "a near ball through the bottom camera";
  ball.known = false;
  rig.write(keys::worldBall, ball);
  r = rig.step();
  ASSERT_EQ(r.mode, motion::HeadRequest::Mode::LookAt);
  EXPECT_NEAR(r.target.x(), 3.0, 1e-5);
  EXPECT_NEAR(r.target.y(), 0.0, 1e-5);
  EXPECT_EQ(r.camera, 0);
  // Fallen: the scan (which motion ignores until the robot is up).
  motion::MotionStatus status;
  status.mode = "lying";
  rig.write(keys::motionStatus, status);
  EXPECT_EQ(rig.step().mode, motion::HeadRequest::Mode::Scan);
}

TEST(HeadControl, AnUncertainPoseGlancesAtAFieldLandmark) {
  HeadControlRig rig;
  // On the halfway line facing the opponent goal, 0.8 m spread: the centre circle's centre is nearest.
  rig.write(keys::localisationPose, poseAt(-0.5, 0.0, 0.0, 0.8));
  worldmodel::BallEstimate ball;
  ball.known = true;
  ball.positionInRobot = {2.0, 1.0};
  rig.write(keys::worldBall, ball);
  const motion::HeadRequest r = rig.step();
  ASSERT_EQ(r.mode, motion::HeadRequest::Mode::LookAt);
  EXPECT_NEAR(r.target.x(), 0.5, 1e-5);
  EXPECT_NEAR(r.target.y(), 0.0, 1e-5);
  EXPECT_FLOAT_EQ(r.target.z(), 0.0f);
}

}  // namespace
}  // namespace splkit
