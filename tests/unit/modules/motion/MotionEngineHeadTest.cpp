// MotionEngine with the head laid over the body: the head request (the motion request's own, else
// motion.head_request) moves only the two head joints, in pose and walk mode, never during a fall, and
// Auto changes nothing; on a body that walks by velocity the odometry is the clamped command integrated.
// (And the one in-walk kick answer MotionEngine gives itself: refused when the request does not walk.)
#include "modules/motion/MotionEngine.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>

#include "framework/ControllerSpec.h"
#include "modules/assembly/RobotController.h"
#include "modules/assembly/RobotModules.h"
#include "modules/body/BodyTraits.h"

namespace splkit {
namespace {

constexpr auto kYaw = static_cast<std::size_t>(Joint::HeadYaw);
constexpr auto kPitch = static_cast<std::size_t>(Joint::HeadPitch);

Config headRigModels() {
  const std::string dir = SPLKIT_CONFIG_DIR;
  return Config::loadFile(dir + "/fields/spl2025.yaml")
      .overlay(Config::loadFile(dir + "/robots/nao_v6.yaml"));
}

SensorFrame standingSensors() {
  SensorFrame s;
  s.accelerometer = Eigen::Vector3f(0.0f, 0.0f, 9.81f);
  s.fsrLeft.fill(0.7f);
  s.fsrRight.fill(0.7f);
  return s;
}

SensorFrame tippedSensors() {
  SensorFrame s = standingSensors();
  s.torsoAngle = Eigen::Vector2f(0.0f, 1.0f);  // pitched well forward, falling
  s.gyroscope = Eigen::Vector3f(0.0f, 3.0f, 0.0f);
  s.fsrLeft.fill(0.0f);
  s.fsrRight.fill(0.0f);
  return s;
}

const ModuleFactory& headRigFactory() {
  static const ModuleFactory f = [] {
    ModuleFactory m;
    registerRobotModules(m);
    return m;
  }();
  return f;
}

// MotionEngine alone in the action thread; its sensors and requests come from the test.
struct HeadRig {
  explicit HeadRig(bool walksByVelocity = false) : robot(headRigFactory(), nullptr, headRigModels()) {
    traits.walksByVelocity = walksByVelocity;
    robot.services().provide<const BodyTraits>(&traits);
    robot.configure(parseControllerSpec(
        Config::fromString("threads:\n  - {name: action, period_ms: 12, modules: [MotionEngine]}\n"
                           "external_keys: [body.sensors, motion.request, motion.head_request]\n",
                           "threads.yaml")
            .root()));
    robot.controller().start();
  }
  ~HeadRig() { robot.controller().stop(); }
  void request(const motion::MotionRequest& r) { memory().insertData(memory().key(keys::motionRequest), r); }
  void head(const motion::HeadRequest& r) { memory().insertData(memory().key(keys::headRequest), r); }
  // One 12 ms cycle with these sensors; returns the command.
  ActuatorFrame step(const SensorFrame& sensors = standingSensors()) {
    memory().insertData(memory().key(keys::bodySensors), sensors);
    robot.controller().stepTo(fromMilliseconds(12 * cycles++));
    return *memory().getData(keys::motionCommand);
  }
  Memory& memory() { return robot.memory(); }
  BodyTraits traits;
  RobotController robot;
  std::int64_t cycles = 0;
};

// Every joint but the head's the same.
testing::AssertionResult sameBody(const ActuatorFrame& a, const ActuatorFrame& b) {
  for (std::size_t j = 0; j < kJointCount; ++j)
    if (j != kYaw && j != kPitch && a.position[j] != b.position[j])
      return testing::AssertionFailure() << "joint " << j << ": " << a.position[j] << " vs " << b.position[j];
  return testing::AssertionSuccess();
}

motion::MotionRequest standRequest() {
  motion::MotionRequest r;
  r.pose = "stand";
  r.duration = 0.5;
  return r;
}

motion::HeadRequest headAngles(float yaw, float pitch) {
  motion::HeadRequest h;
  h.mode = motion::HeadRequest::Mode::Angles;
  h.angles = {yaw, pitch};
  return h;
}

TEST(MotionEngineHead, AutoOrNoHeadRequestChangesNothing) {
  HeadRig none, automatic;
  none.request(standRequest());
  automatic.request(standRequest());
  automatic.head(motion::HeadRequest{});
  for (int i = 0; i < 150; ++i) {
    const ActuatorFrame a = none.step(), b = automatic.step();
    for (std::size_t j = 0; j < kJointCount; ++j) {
      ASSERT_EQ(a.position[j], b.position[j]) << "cycle " << i << " joint " << j;
      ASSERT_EQ(a.stiffness[j], b.stiffness[j]);
    }
  }
}

TEST(MotionEngineHead, InPoseModeOnlyTheHeadFollowsTheRequest) {
  HeadRig plain, headed;
  plain.request(standRequest());
  headed.request(standRequest());
  headed.head(headAngles(1.0f, 0.2f));
  ActuatorFrame a, b;
  float yaw = 0.0f;
  for (int i = 0; i < 150; ++i) {
    a = plain.step(), b = headed.step();
    if (i == 0) yaw = a.position[kYaw];
    ASSERT_TRUE(sameBody(a, b)) << "cycle " << i;
    ASSERT_LE(std::abs(b.position[kYaw] - yaw), 3.0 * 0.012 + 1e-6) << "within the head's speed";
    yaw = b.position[kYaw];
  }
  EXPECT_NEAR(b.position[kYaw], 1.0, 1e-6);
  EXPECT_NEAR(b.position[kPitch], 0.2, 1e-6);
  // The request's own head wins over the head control's.
  motion::MotionRequest own = standRequest();
  own.head = headAngles(-0.5f, 0.1f);
  headed.request(own);
  for (int i = 0; i < 100; ++i)
    b = headed.step();
  EXPECT_NEAR(b.position[kYaw], -0.5, 1e-6);
  // Back to Auto: the head goes back to the pose's within the limits, then the pose has it again.
  headed.request(standRequest());
  headed.head(motion::HeadRequest{});
  for (int i = 0; i < 100; ++i)
    a = plain.step(), b = headed.step();
  EXPECT_EQ(a.position[kYaw], b.position[kYaw]);
  EXPECT_EQ(a.position[kPitch], b.position[kPitch]);
}

TEST(MotionEngineHead, WhileWalkingTheHeadIsLaidOverTheWalk) {
  HeadRig plain, headed;
  motion::MotionRequest walk;
  walk.walk = true;
  walk.walkVelocity = {0.1f, 0.0f, 0.0f};
  plain.request(walk);
  headed.request(walk);
  headed.head(headAngles(-0.8f, 0.3f));
  ActuatorFrame a, b;
  for (int i = 0; i < 200; ++i) {
    a = plain.step(), b = headed.step();
    ASSERT_TRUE(sameBody(a, b)) << "cycle " << i;
  }
  EXPECT_EQ(headed.memory().getData(keys::motionStatus)->mode, "walk");
  EXPECT_NEAR(b.position[kYaw], -0.8, 1e-6);
  EXPECT_NEAR(b.position[kPitch], 0.3, 1e-6);
}

TEST(MotionEngineHead, NoOverlayDuringAFall) {
  HeadRig plain, headed;
  plain.request(standRequest());
  headed.request(standRequest());
  headed.head(headAngles(1.0f, 0.2f));
  for (int i = 0; i < 100; ++i)
    plain.step(), headed.step();
  // The fall engine takes the head from where it was, to its own angles: the request is not followed.
  int falling = 0;
  ActuatorFrame a, b;
  float yaw = 1.0f;
  for (int i = 0; i < 200; ++i) {
    a = plain.step(tippedSensors()), b = headed.step(tippedSensors());
    const std::string mode = headed.memory().getData(keys::motionStatus)->mode;
    if (mode != "fall" && mode != "lying") continue;
    ++falling;
    EXPECT_LE(b.position[kYaw], yaw) << "never back toward the request";
    yaw = b.position[kYaw];
  }
  EXPECT_GT(falling, 10);
  EXPECT_EQ(a.position[kYaw], b.position[kYaw]) << "the protective fall's head";
  EXPECT_EQ(a.position[kPitch], b.position[kPitch]);
}

TEST(MotionEngineHead, NonFiniteHeadRequestHoldsTheHead) {
  HeadRig rig;
  rig.request(standRequest());
  rig.head(headAngles(0.5f, 0.1f));
  ActuatorFrame c;
  for (int i = 0; i < 100; ++i)
    c = rig.step();
  rig.head(headAngles(std::numeric_limits<float>::quiet_NaN(), 0.0f));
  for (int i = 0; i < 20; ++i) {
    const ActuatorFrame next = rig.step();
    EXPECT_EQ(next.position[kYaw], c.position[kYaw]);
    EXPECT_TRUE(std::isfinite(next.position[kPitch]));
  }
}

TEST(MotionEngineHead, KinematicOdometryIsTheClampedCommandIntegrated) {
  HeadRig rig(true);
  rig.request(standRequest());
  rig.step();
  EXPECT_FALSE(rig.memory().getData(keys::odometry).written()) << "nothing before walking";
  // Forward beyond the body's 0.25 m/s, turning; then a non-finite command (the body keeps the last);
  // then sideways beyond its 0.15 m/s.
  const std::vector<std::pair<Eigen::Vector3f, int>> phases{
      {{0.4f, 0.05f, 0.5f}, 150},
      {{std::numeric_limits<float>::quiet_NaN(), 0.0f, 0.0f}, 20},
      {{0.0f, -0.3f, -2.0f}, 100}};
  Eigen::Vector3d expected = Eigen::Vector3d::Zero();
  Eigen::Vector3d moving = Eigen::Vector3d::Zero();
  std::uint64_t sequence = 0, cycles = 0;
  for (const auto& [velocity, n] : phases) {
    motion::MotionRequest walk;
    walk.walk = true;
    walk.walkVelocity = velocity;
    rig.request(walk);
    for (int i = 0; i < n; ++i) {
      rig.step();
      const auto odometry = rig.memory().getData(keys::odometry);
      ASSERT_TRUE(odometry.written());
      EXPECT_GT(odometry.sequence(), sequence) << "written every cycle while walking";
      sequence = odometry.sequence();
      if (cycles++ > 0) {
        const double c = std::cos(expected.z()), s = std::sin(expected.z());
        expected += 0.012 * Eigen::Vector3d(c * moving.x() - s * moving.y(), s * moving.x() + c * moving.y(),
                                            moving.z());
      }
      const Eigen::Vector3d limit(0.25, 0.15, 1.0);  // modules/sim/KinematicRobot.h maxVelocity
      if (velocity.allFinite()) moving = velocity.cast<double>().cwiseMax(-limit).cwiseMin(limit);
      EXPECT_NEAR(odometry->pose.x(), expected.x(), 1e-4);
      EXPECT_NEAR(odometry->pose.y(), expected.y(), 1e-4);
      EXPECT_NEAR(odometry->pose.z(), std::remainder(expected.z(), 2 * M_PI), 1e-4);
    }
  }
  // Straight ahead for 150 cycles at the clamped 0.25 m/s with 0.5 rad/s turning: about 0.45 m covered.
  const auto odometry = rig.memory().getData(keys::odometry);
  EXPECT_EQ(odometry->steps, cycles - 1) << "one a body cycle integrated";
  rig.request(standRequest());
  rig.step();
  EXPECT_FALSE(rig.memory().getData(keys::motionStatus)->walking);
}

}  // namespace
}  // namespace splkit

namespace splkit {

TEST(MotionEngineKick, AnInWalkKickWithoutAWalkIsRefusedAndNotKickedFromTheStand) {
  HeadRig rig;
  motion::MotionRequest r = standRequest();
  r.kick.kick = r.kick.inWalk = true;
  r.kick.id = 9;
  r.kick.ball = {0.2f, 0.05f};
  r.kick.target = {1.2f, 0.05f};
  rig.request(r);
  for (int i = 0; i < 100; ++i)
    rig.step();
  const auto sample = rig.memory().getData(keys::motionStatus);
  ASSERT_TRUE(sample);
  const motion::MotionStatus s = *sample;
  EXPECT_EQ(s.walkKickId, 9u);
  EXPECT_FALSE(s.walkKickPending);
  EXPECT_NE(s.walkKickRefusal.find("walk"), std::string::npos) << s.walkKickRefusal;
  EXPECT_EQ(s.kicks, 0u);
  EXPECT_NE(s.mode, "kick");
}

}  // namespace splkit
