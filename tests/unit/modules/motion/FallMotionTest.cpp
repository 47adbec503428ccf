// The fall engine on its own, driven by synthetic IMU frames: a forward fall takes the protective motion
// once, the robot lies still, gets up, tries again while it is still lying, and stays down when its
// attempts are spent; with protection off it never takes the joints.
#include "modules/motion/FallMotion.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "modules/assembly/RobotConfig.h"

namespace splkit {
namespace {

RobotDescription fallTestRobot() {
  RobotConfigSources sources;
  sources.configDir = SPLKIT_CONFIG_DIR;
  return RobotDescription::fromConfig(loadRobotConfig(sources).config.root()["robot"]);
}

SensorFrame uprightFrame() {
  SensorFrame s;
  s.accelerometer = Eigen::Vector3f(0.0f, 0.0f, 9.81f);
  s.fsrLeft.fill(0.7f);  // 2.8 kg a foot
  s.fsrRight.fill(0.7f);
  return s;
}

SensorFrame tippingFrame(float pitch, float rate) {
  SensorFrame s = uprightFrame();
  s.torsoAngle = Eigen::Vector2f(0.0f, pitch);
  s.gyroscope = Eigen::Vector3f(0.0f, rate, 0.0f);
  s.fsrLeft.fill(0.0f);
  s.fsrRight.fill(0.0f);
  return s;
}

SensorFrame bellyFrame() {
  SensorFrame s = tippingFrame(static_cast<float>(M_PI / 2), 0.0f);
  s.accelerometer = Eigen::Vector3f(-9.81f, 0.0f, 0.0f);  // "up" is the torso's -x
  return s;
}

// Runs the engine a 12 ms cycle at a time, keeping every event it reports.
struct FallRig {
  explicit FallRig(FallSettings settings) : robot(fallTestRobot()), fall(robot, settings) {}
  void run(const SensorFrame& frame, double seconds) {
    for (const double end = t + seconds; t < end; t += 0.012) {
      const FallMotion::Event e = fall.update(frame, frame.position, t);
      if (e != FallMotion::Event::None) events.push_back(e);
    }
  }
  // Runs until the engine reports `event` (true) or `seconds` pass (false).
  bool runUntil(const SensorFrame& frame, FallMotion::Event event, double seconds) {
    const std::size_t before = events.size();
    for (const double end = t + seconds; t < end;) {
      run(frame, 0.012);
      for (std::size_t i = before; i < events.size(); ++i)
        if (events[i] == event) return true;
    }
    return false;
  }
  void fallForward() {
    for (float pitch = 0.0f; pitch < 1.5f; pitch += 0.036f)
      run(tippingFrame(pitch, 3.0f), 0.012);
  }
  RobotDescription robot;
  FallMotion fall;
  double t = 0.0;
  std::vector<FallMotion::Event> events;
};

using FallEvent = FallMotion::Event;
using FallPhase = FallMotion::Phase;

TEST(FallMotion, AForwardFallIsCaughtOnceThenTheRobotLiesGetsUpAndTriesAgain) {
  FallSettings settings;
  settings.getUpAttempts = 2;
  FallRig rig(settings);
  rig.run(uprightFrame(), 0.5);
  EXPECT_FALSE(rig.fall.busy());
  rig.fallForward();
  ASSERT_EQ(rig.events, std::vector<FallEvent>{FallEvent::Falling});
  EXPECT_EQ(rig.fall.phase(), FallPhase::Fall);
  EXPECT_EQ(rig.fall.playing(), "fall_front");
  EXPECT_EQ(rig.fall.falls(), 1);
  EXPECT_TRUE(rig.fall.started());

  ASSERT_TRUE(rig.runUntil(bellyFrame(), FallEvent::GettingUp, 3.0));
  EXPECT_EQ(rig.fall.phase(), FallPhase::GetUp);
  EXPECT_EQ(rig.fall.playing(), "getup_front");
  EXPECT_EQ(rig.fall.attempts(), 1);
  // Still lying when the get-up is over: lie still again, then the second attempt.
  ASSERT_TRUE(rig.runUntil(bellyFrame(), FallEvent::GettingUp, 30.0));
  EXPECT_EQ(rig.fall.attempts(), 2);
  rig.run(bellyFrame(), 30.0);  // the second fails too, and no third is tried
  EXPECT_EQ(rig.fall.phase(), FallPhase::Lying);
  EXPECT_EQ(rig.fall.attempts(), 2);
  EXPECT_TRUE(rig.fall.busy());
  EXPECT_EQ(rig.fall.falls(), 1);
}

TEST(FallMotion, AGetUpThatWorksHandsTheJointsBack) {
  FallRig rig(FallSettings{});
  rig.run(uprightFrame(), 0.5);
  rig.fallForward();
  ASSERT_TRUE(rig.runUntil(bellyFrame(), FallEvent::GettingUp, 3.0));
  ASSERT_TRUE(rig.runUntil(uprightFrame(), FallEvent::GotUp, 30.0));
  EXPECT_EQ(rig.fall.phase(), FallPhase::None);
  EXPECT_FALSE(rig.fall.busy());
  ActuatorFrame cmd;
  rig.fall.command(rig.t, cmd);  // the get-up's last frame: what the stand pose starts from
  EXPECT_GT(cmd.stiffness[static_cast<std::size_t>(Joint::LKneePitch)], 0.0f);
}

TEST(FallMotion, OnASideTheRobotRollsOverFirstThenGetsUpFromThere) {
  FallRig rig(FallSettings{});
  rig.run(uprightFrame(), 0.5);
  rig.fallForward();
  // Lying on the left side: gravity along the torso's -y ("up" is its +y).
  SensorFrame side = bellyFrame();
  side.accelerometer = Eigen::Vector3f(0.0f, 9.81f, 0.0f);
  side.torsoAngle = Eigen::Vector2f(static_cast<float>(-M_PI / 2), 0.0f);
  ASSERT_TRUE(rig.runUntil(side, FallEvent::GettingUp, 3.0));
  EXPECT_EQ(rig.fall.status().lying, motion::LyingSide::Side);
  EXPECT_EQ(rig.fall.playing(), "getup_side");
  // Rolled onto the back: the next attempt is the get-up from there.
  SensorFrame back = tippingFrame(static_cast<float>(-M_PI / 2), 0.0f);
  back.accelerometer = Eigen::Vector3f(9.81f, 0.0f, 0.0f);
  ASSERT_TRUE(rig.runUntil(back, FallEvent::GettingUp, 10.0));
  EXPECT_EQ(rig.fall.playing(), "getup_back");
  EXPECT_EQ(rig.fall.attempts(), 2);
  // A robot description without getup_side tries the get-up from the front on a side, as before.
  RobotDescription plain = fallTestRobot();
  plain.motions.erase("getup_side");
  FallMotion fall(plain, FallSettings{});
  double t = 0.0;
  for (; t < 0.5; t += 0.012)
    fall.update(uprightFrame(), uprightFrame().position, t);
  for (float pitch = 0.0f; pitch < 1.5f; pitch += 0.036f, t += 0.012)
    fall.update(tippingFrame(pitch, 3.0f), uprightFrame().position, t);
  for (; t < 4.0 && fall.phase() != FallPhase::GetUp; t += 0.012)
    fall.update(side, side.position, t);
  EXPECT_EQ(fall.playing(), "getup_front");
}

TEST(FallMotion, WithoutProtectionItWatchesButNeverTakesTheJoints) {
  FallSettings off;
  off.protection = false;
  FallRig rig(off);
  rig.run(uprightFrame(), 0.5);
  rig.fallForward();
  rig.run(bellyFrame(), 5.0);
  EXPECT_TRUE(rig.events.empty());
  EXPECT_FALSE(rig.fall.busy());
  EXPECT_FALSE(rig.fall.started());
  EXPECT_EQ(rig.fall.status().state, motion::FallState::Lying);  // the detector still says what it sees
}

TEST(FallMotion, ProtectionNeedsTheFourMotionsInTheRobotDescription) {
  RobotDescription robot = fallTestRobot();
  robot.motions.erase("getup_back");
  EXPECT_THROW(FallMotion(robot, FallSettings{}), std::runtime_error);
  FallSettings off;
  off.protection = false;
  EXPECT_NO_THROW(FallMotion(robot, off));
}

}  // namespace
}  // namespace splkit
