// WorldModel in the perception thread: world.ball from a vision.top percept, placed on the field by
// localisation.pose, each frame taken once, carried by the odometry; world.robots_seen.

#include "modules/perception/WorldModel.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "framework/ControllerSpec.h"
#include "modules/assembly/RobotController.h"
#include "modules/assembly/RobotModules.h"
#include "perception/vision/CameraMounts.h"

namespace splkit {
namespace {

ControllerSpec worldModelThread() {
  return parseControllerSpec(
      Config::fromString("threads:\n  - {name: perception, rate_hz: 30, modules: [WorldModel]}\n"
                         "external_keys: [vision.top, vision.bottom, localisation.pose, motion.odometry]\n",
                         "threads.yaml")
          .root());
}

// A ball filter that takes one percept for the ball (confirm_after 1) unless told otherwise: most tests
// here are about frames, poses and odometry, and confirmation has its own (here and in BallFilterTest).
struct WorldModelRobot {
  explicit WorldModelRobot(const std::string& modules = "{WorldModel: {ball: {confirm_after: 1}}}")
      : robot(factory(), nullptr, Config::fromString("modules: " + modules + "\n", "modules.yaml")) {
    robot.configure(worldModelThread());
    robot.controller().start();
  }
  ~WorldModelRobot() { robot.controller().stop(); }
  static const ModuleFactory& factory() {
    static const ModuleFactory f = [] {
      ModuleFactory m;
      registerRobotModules(m);
      return m;
    }();
    return f;
  }
  Memory& memory() { return robot.memory(); }
  void frame(std::uint64_t sequence, Time time, double ballX, double ballY) {
    vision::BallPercept b;
    b.position = {ballX, ballY};
    b.covariance = 0.02 * 0.02 * Eigen::Matrix2d::Identity();
    b.confidence = 1;
    frameWith(sequence, time, {b}, nullptr);
  }
  // A top camera frame with these balls, recording the camera's view when there is one.
  void frameWith(std::uint64_t sequence, Time time, std::vector<vision::BallPercept> balls,
                 const vision::CameraModel* view) {
    vision::CameraPercepts p;
    p.camera = 0;
    p.sequence = sequence;
    p.time = time;
    p.balls = std::move(balls);
    if (view) vision::recordView(p, *view);
    memory().insertData(memory().key(keys::visionTop), p);
  }
  void pose(double x, double y, double theta) {
    localisation::PoseEstimate e;
    e.valid = true;
    e.pose = {x, y, theta};
    e.confidence = 0.8;
    memory().insertData(memory().key(keys::localisationPose), e);
  }
  void odometry(double x, double y, double theta, std::uint64_t steps) {
    motion::Odometry o;
    o.pose = Eigen::Vector3f(static_cast<float>(x), static_cast<float>(y), static_cast<float>(theta));
    o.steps = steps;
    memory().insertData(memory().key(keys::odometry), o);
  }
  worldmodel::BallEstimate ball() { return *memory().getData(keys::worldBall); }
  RobotController robot;
};

TEST(WorldModel, WorldBallFromATopPercept) {
  WorldModelRobot r;
  r.pose(1.0, 0.0, M_PI / 2);
  r.frame(1, 0, 2.0, 0.5);
  r.robot.controller().stepTo(0);
  const worldmodel::BallEstimate b = r.ball();
  ASSERT_TRUE(b.known);
  EXPECT_NEAR(b.positionInRobot.x(), 2.0, 1e-9);
  EXPECT_NEAR(b.positionInRobot.y(), 0.5, 1e-9);
  // The robot at (1, 0) facing +y: 2 m ahead and 0.5 m to its left is (0.5, 2) on the field.
  EXPECT_NEAR(b.positionOnField.x(), 0.5, 1e-9);
  EXPECT_NEAR(b.positionOnField.y(), 2.0, 1e-9);
  EXPECT_EQ(b.time, 0);
  EXPECT_EQ(r.robot.controller().stats().front().errors, 0u);
  // No more frames: the ball ages and is lost after lost_after (3 s).
  r.robot.controller().stepTo(fromSeconds(2.0));
  EXPECT_TRUE(r.ball().known);
  EXPECT_NEAR(r.ball().age, 2.0, 1e-9);
  r.robot.controller().stepTo(fromSeconds(3.5));
  EXPECT_FALSE(r.ball().known);
}

TEST(WorldModel, EachFrameIsTakenOnceBySequence) {
  // A frame with a NaN ball, seen by three cycles: refused and counted once.
  WorldModelRobot r;
  r.frame(1, 0, std::numeric_limits<double>::quiet_NaN(), 0.0);
  for (int i = 0; i < 3; ++i)
    r.robot.controller().stepTo(fromSeconds(i / 30.0));
  EXPECT_EQ(r.ball().rejected, 1u);
  EXPECT_FALSE(r.ball().known);
  r.frame(2, fromSeconds(3 / 30.0), std::numeric_limits<double>::quiet_NaN(), 0.0);
  r.robot.controller().stepTo(fromSeconds(3 / 30.0));
  EXPECT_EQ(r.ball().rejected, 2u);
}

TEST(WorldModel, TheOdometryStepCarriesTheBall) {
  WorldModelRobot r;
  r.odometry(3.0, 1.0, 0.5, 10);  // the walk's cumulative pose: only its steps matter
  r.frame(1, 0, 2.0, 0.0);
  r.robot.controller().stepTo(0);
  // 0.4 m forward in the robot's frame (its heading is 0.5 rad in the odometry's frame).
  r.odometry(3.0 + 0.4 * std::cos(0.5), 1.0 + 0.4 * std::sin(0.5), 0.5, 11);
  r.robot.controller().stepTo(fromSeconds(1 / 30.0));
  EXPECT_NEAR(r.ball().positionInRobot.x(), 1.6, 1e-5);  // float odometry
  EXPECT_NEAR(r.ball().positionInRobot.y(), 0.0, 1e-5);
  // A NaN odometry value is refused: the ball stays where it was.
  r.odometry(std::numeric_limits<double>::quiet_NaN(), 0, 0, 12);
  r.robot.controller().stepTo(fromSeconds(2 / 30.0));
  EXPECT_NEAR(r.ball().positionInRobot.x(), 1.6, 1e-5);
  EXPECT_TRUE(r.ball().positionInRobot.allFinite());
}

// A top camera 0.5 m up, looking ahead and 0.3 rad down: a ball 2 m ahead lies well inside its image.
vision::CameraModel forwardCamera() {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translate(Eigen::Vector3d(0, 0, 0.5));
  pose.rotate(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitY()));
  return vision::CameraModel(vision::cameraIntrinsics(640, 480), pose);
}

TEST(WorldModel, ABallIsKnownOnlyOnceThreePerceptsAgree) {
  WorldModelRobot r("{}");
  r.frame(1, 0, 2.0, 0.0);
  r.robot.controller().stepTo(0);
  EXPECT_FALSE(r.ball().known);
  for (std::uint64_t i = 2; i <= 3; ++i) {
    r.frame(i, fromSeconds((i - 1) / 30.0), 2.0, 0.0);
    r.robot.controller().stepTo(fromSeconds((i - 1) / 30.0));
  }
  EXPECT_TRUE(r.ball().known);
}

// The ball taken away while the camera looks at where it was: lost after the filter's misses (10
// frames), not after lost_after (3 s). Frames that could not have shown it (no recorded view, or the
// ball outside the image) leave it known.
TEST(WorldModel, ABallInViewAndNotFoundIsLost) {
  const vision::CameraModel camera = forwardCamera();
  for (const char* what : {"in view", "no view", "behind"}) {
    WorldModelRobot r("{}");
    const double x = std::string(what) == "behind" ? -2.0 : 2.0;
    std::uint64_t sequence = 1;
    Time t = 0;
    auto step = [&](std::vector<vision::BallPercept> balls) {
      r.frameWith(sequence, t, std::move(balls), std::string(what) == "no view" ? nullptr : &camera);
      r.robot.controller().stepTo(t);
      ++sequence;
      t += fromSeconds(1 / 30.0);
    };
    vision::BallPercept b;
    b.position = {x, 0.0};
    b.covariance = 0.02 * 0.02 * Eigen::Matrix2d::Identity();
    b.confidence = 1;
    for (int i = 0; i < 5; ++i)
      step({b});
    ASSERT_TRUE(r.ball().known) << what;
    for (int i = 0; i < 9; ++i)
      step({});
    EXPECT_TRUE(r.ball().known) << what << ": nine misses are not yet ten";
    step({});
    EXPECT_EQ(r.ball().known, std::string(what) != "in view") << what;
    EXPECT_LT(r.ball().age, 1.0) << what;
  }
}

TEST(WorldModel, RobotsSeenArePlacedByThePose) {
  WorldModelRobot r;
  vision::CameraPercepts p;
  p.sequence = 1;
  vision::RobotPercept seen;
  seen.position = {1.0, 0.0};
  seen.covariance = 0.01 * Eigen::Matrix2d::Identity();
  seen.confidence = 0.9;
  p.robots.push_back(seen);
  r.memory().insertData(r.memory().key(keys::visionTop), p);
  r.robot.controller().stepTo(0);
  // Without a pose a robot seen cannot be placed.
  EXPECT_TRUE(r.memory().getData(keys::worldRobotsSeen)->obstacles.empty());
  r.pose(-1.0, 2.0, M_PI);
  p.sequence = 2;
  p.time = fromSeconds(1 / 30.0);
  r.memory().insertData(r.memory().key(keys::visionTop), p);
  r.robot.controller().stepTo(fromSeconds(1 / 30.0));
  const auto robots = r.memory().getData(keys::worldRobotsSeen);
  ASSERT_EQ(robots->obstacles.size(), 1u);
  EXPECT_NEAR(robots->obstacles[0].positionOnField.x(), -2.0, 1e-9);
  EXPECT_NEAR(robots->obstacles[0].positionOnField.y(), 2.0, 1e-9);
}

}  // namespace
}  // namespace splkit
