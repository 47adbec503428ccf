// Fall detection, the protective fall and the get-ups in full dynamics: a SimWorld and a SimRobot driven
// every 12 ms of simulated time, the way the motion thread drives the real robot.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "modules/app/Scenario.h"
#include "modules/motion/SensorInputs.h"
#include "modules/sim/MotionTrials.h"
#include "modules/sim/SimBody.h"
#include "modules/sim/SimRobot.h"
#include "motion/fall/FallDetector.h"
#include "motion/special/KeyframeMotion.h"
#include "tests/unit/modules/sim/SimRig.h"

using namespace splkit;

namespace {

constexpr double kCycle = 0.012;

// Plays key frame sequences on a robot, one command per body cycle.
struct Driver {
  Driver(SimWorld& w, SimRobot& n, const RobotDescription& r) : world(w), nao(n), robot(r) {}
  SimWorld& world;
  SimRobot& nao;
  const RobotDescription& robot;
  double t = 0.0;
  motion::KeyframeMotion motion;

  void step() {
    t += kCycle;
    world.advanceTo(fromSeconds(t));
  }
  void hold(const std::string& pose, float stiffness, double seconds) {
    ActuatorFrame a;
    a.position = robot.pose(pose);
    a.stiffness.fill(stiffness);
    nao.command(a);
    for (const double end = t + seconds; t < end;)
      step();
  }
  void play(const std::string& name) {
    motion.start(robot.motion(name), nao.jointPositions(), robot.maxSpeeds(), t);
  }
  // One cycle of the playing sequence (its last frame once it is done).
  void cycle() {
    const motion::JointCommand c = motion.at(t + kCycle);
    ActuatorFrame a;
    a.position = c.position;
    a.stiffness = c.stiffness;
    nao.command(a);
    step();
  }
};

// The lowest point of a link's collision shape, field frame (+inf for links without one).
double lowestPoint(const SimRobot& nao, const LinkDescription& l) {
  const ShapeDescription& s = l.shape;
  if (s.kind == ShapeDescription::Kind::None) return std::numeric_limits<double>::infinity();
  const Eigen::Isometry3d T = nao.linkPose(l.name);
  switch (s.kind) {
    case ShapeDescription::Kind::Sphere:
      return (T * s.at).z() - s.size.x();
    case ShapeDescription::Kind::CapsuleX:
    case ShapeDescription::Kind::CapsuleZ: {
      const Eigen::Vector3d axis =
          s.kind == ShapeDescription::Kind::CapsuleX ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitZ();
      return std::min((T * (s.at + s.size.y() * axis)).z(), (T * (s.at - s.size.y() * axis)).z()) -
             s.size.x();
    }
    default: {
      double lowest = std::numeric_limits<double>::infinity();
      for (int i = 0; i < 8; ++i) {
        const Eigen::Vector3d c((i & 1 ? 1 : -1) * s.size.x(), (i & 2 ? 1 : -1) * s.size.y(),
                                (i & 4 ? 1 : -1) * s.size.z());
        lowest = std::min(lowest, (T * (s.at + c)).z());
      }
      return lowest;
    }
  }
}

// The first link other than the feet to touch the ground (empty while none has).
std::string firstBodyContact(const RobotDescription& robot, const SimRobot& nao) {
  for (const LinkDescription& l : robot.links) {
    if (l.name == "LAnkleRoll" || l.name == "RAnkleRoll") continue;
    if (lowestPoint(nao, l) < 0.003) return l.name;
  }
  return "";
}

struct GetUpCase {
  bool front;
  Eigen::Vector2d position;
  double yaw;
  std::string startPose;
};

// Lies the robot down as the case says, lets it settle, plays the get-up and expects it up for 2 s.
void expectGetsUp(const GetUpCase& c) {
  test::SimRig rig;
  SimWorld world(rig.field);
  SimRobotPlacement placement{c.position, c.yaw, c.startPose};
  placement.lying = c.front ? SimLying::Front : SimLying::Back;
  placement.stiffness = 0.2f;
  SimRobot nao(world, rig.robot, placement);
  Driver d(world, nao, rig.robot);
  d.hold(c.startPose, 0.2f, 1.0);
  ASSERT_TRUE(nao.fallen()) << "starts lying";
  d.play(c.front ? "getup_front" : "getup_back");
  const double getUpEnd = d.t + d.motion.duration();
  while (d.t < getUpEnd)
    d.cycle();
  // Up and staying up: the stand pose held for 2 s.
  for (const double end = d.t + 2.0; d.t < end;) {
    d.cycle();
    ASSERT_FALSE(nao.fallen()) << "at t = " << d.t;
    ASSERT_GT(nao.torsoPose().translation().z(), 0.25) << "at t = " << d.t;
  }
  // Near where it lay: it stands up over its feet, about a body length from where the torso lay.
  EXPECT_LT((nao.torsoPose().translation().head<2>() - c.position).norm(), 0.7);
}

}  // namespace

TEST(GetUp, FromTheFrontAtSeveralPlacesAndHeadings) {
  for (const GetUpCase& c :
       {GetUpCase{true, {-1.0, 0.5}, 0.0, "stand"}, GetUpCase{true, {2.5, -1.5}, 1.9, "stand"},
        GetUpCase{true, {-3.0, 2.0}, -2.6, "crouch"}}) {
    SCOPED_TRACE("yaw " + std::to_string(c.yaw));
    expectGetsUp(c);
  }
}

TEST(GetUp, FromTheBackAtSeveralPlacesAndHeadings) {
  for (const GetUpCase& c :
       {GetUpCase{false, {-1.0, 0.5}, 0.0, "stand"}, GetUpCase{false, {2.5, -1.5}, 1.9, "stand"},
        GetUpCase{false, {-3.0, 2.0}, -2.6, "crouch"}}) {
    SCOPED_TRACE("yaw " + std::to_string(c.yaw));
    expectGetsUp(c);
  }
}

TEST(GetUp, BenchmarkTrialsSucceedAndAreReproducible) {
  test::SimRig rig;
  for (const bool front : {true, false}) {
    for (std::uint64_t seed = 1; seed <= 4; ++seed) {
      GetUpTrialOptions o;
      o.front = front;
      o.seed = seed;
      const GetUpTrialResult r = runGetUpTrial(rig.field, rig.robot, o);
      EXPECT_TRUE(r.success) << (front ? "front" : "back") << " seed " << seed << " ended at "
                             << r.finalTorsoHeight << " m";
      EXPECT_GT(r.getUpTime, 1.0);
      EXPECT_LT(r.getUpTime, 30.0);
      if (seed == 1) {
        const GetUpTrialResult again = runGetUpTrial(rig.field, rig.robot, o);
        EXPECT_EQ(again.finalTorsoHeight, r.finalTorsoHeight);  // bit for bit
      }
    }
  }
}

namespace {

struct PushResult {
  motion::FallStatus atDetection;
  double tiltAtDetection = 0.0;  // rad, ground truth
  double detectedAt = -1.0;      // s
  double impactAt = -1.0;        // s: the first body part other than the feet touched the ground
  std::string firstContact;
  motion::FallStatus final;
};

// A robot standing at stiffness 1, pushed at the torso; its sensor frames (SimBody, with noise and bias)
// feed the detector every cycle. With `protect`, the protective pose for the detected direction is played
// from the moment of detection.
PushResult pushAndWatch(double heading, double pushDirection, double impulse, bool protect) {
  test::SimRig rig;
  SimWorld world(rig.field);
  SimRobot nao(world, rig.robot, {{0.5, -0.5}, heading, "stand"});
  SimBody body(world, nao, rig.robot.cycleTime, SensorNoise{}, 11);
  Driver d(world, nao, rig.robot);
  motion::FallDetector detector;
  ActuatorFrame command = rig.hold("stand", 1.0f);
  bool playing = false;
  PushResult r;
  for (int i = 0; i < 300; ++i) {
    if (playing) {
      const motion::JointCommand c = d.motion.at(d.t + kCycle);
      command.position = c.position;
      command.stiffness = c.stiffness;
    }
    body.actuate(command);
    body.apply();
    if (i == 80)
      nao.push(impulse *
               Eigen::Vector3d(std::cos(heading + pushDirection), std::sin(heading + pushDirection), 0));
    d.step();
    body.measure(fromSeconds(d.t));
    const SensorFrame s = body.sensors();
    const motion::FallInput in = fallInput(s, d.t);
    const motion::FallStatus& status = detector.update(in);
    if (r.detectedAt < 0.0 && status.state == motion::FallState::Falling) {
      r.atDetection = status;
      r.detectedAt = d.t;
      r.tiltAtDetection = std::acos(std::clamp(nao.torsoPose().linear()(2, 2), -1.0, 1.0));
      if (protect) {
        d.play(status.direction == motion::FallDirection::Back ? "fall_back" : "fall_front");
        playing = true;
      }
    }
    if (r.impactAt < 0.0 && i > 80) {
      r.firstContact = firstBodyContact(rig.robot, nao);
      if (!r.firstContact.empty()) r.impactAt = d.t;
    }
  }
  r.final = detector.status();
  return r;
}

}  // namespace

TEST(FallDetection, APushedRobotIsSeenFallingTheRightWayBeforeItHitsTheGround) {
  struct Case {
    double direction;  // of the push, relative to the heading
    motion::FallDirection expected;
    motion::LyingSide lying;
  };
  for (const Case& c : {Case{0.0, motion::FallDirection::Front, motion::LyingSide::Front},
                        Case{M_PI, motion::FallDirection::Back, motion::LyingSide::Back},
                        Case{M_PI / 2, motion::FallDirection::Left, motion::LyingSide::Side},
                        Case{-M_PI / 2, motion::FallDirection::Right, motion::LyingSide::Side}}) {
    SCOPED_TRACE("push direction " + std::to_string(c.direction));
    const PushResult r = pushAndWatch(0.7, c.direction, 4.0, false);
    ASSERT_GT(r.detectedAt, 0.0) << "never detected";
    EXPECT_EQ(r.atDetection.direction, c.expected) << motion::fallDirectionName(r.atDetection.direction);
    ASSERT_GT(r.impactAt, 0.0);
    // Early enough for a protective pose: at least 0.2 s before the impact, before 45 degrees of tilt.
    EXPECT_GT(r.impactAt - r.detectedAt, 0.2);
    EXPECT_LT(r.tiltAtDetection, 45.0 * M_PI / 180.0);
    // And once the body has come to rest it is lying, on the right side.
    EXPECT_EQ(r.final.state, motion::FallState::Lying);
    EXPECT_EQ(r.final.lying, c.lying) << motion::lyingSideName(r.final.lying);
  }
}

TEST(FallDetection, AStandingRobotIsNotSeenFalling) {
  // A push too weak to fell it (and sensor noise) is no fall.
  const PushResult r = pushAndWatch(-1.2, 0.0, 0.5, false);
  EXPECT_LT(r.detectedAt, 0.0);
  EXPECT_EQ(r.final.state, motion::FallState::Upright);
}

TEST(FallDetection, TheProtectivePoseKeepsTheHeadOffTheGroundFirst) {
  // Unprotected, a forward fall lands on the face; with fall_front taken at detection the arms land first.
  EXPECT_EQ(pushAndWatch(0.3, 0.0, 4.0, false).firstContact, "HeadPitch");
  for (const double direction : {0.0, 0.4, M_PI, M_PI - 0.4}) {
    const PushResult r = pushAndWatch(0.3, direction, 4.0, true);
    EXPECT_NE(r.firstContact, "") << "direction " << direction;
    EXPECT_NE(r.firstContact, "HeadPitch") << "direction " << direction;
  }
}

TEST(FallDetection, AFallenRobotIsSeenLyingGetsUpAndIsSeenUprightAgain) {
  // The whole loop on sensor frames: pushed, detected falling, protective pose, lying (front or back),
  // the matching get-up, recovering, upright.
  for (const double direction : {0.0, M_PI}) {
    SCOPED_TRACE("push direction " + std::to_string(direction));
    test::SimRig rig;
    SimWorld world(rig.field);
    SimRobot nao(world, rig.robot, {{-2.0, 1.0}, -0.4, "stand"});
    SimBody body(world, nao, rig.robot.cycleTime, SensorNoise{}, 5);
    Driver d(world, nao, rig.robot);
    motion::FallDetector detector;
    ActuatorFrame command = rig.hold("stand", 1.0f);
    bool playing = false, gettingUp = false, sawRecovering = false;
    double upSince = -1.0;
    for (int i = 0; i < 3500 && upSince < 0.0; ++i) {
      if (playing) {
        const motion::JointCommand c = d.motion.at(d.t + kCycle);
        command.position = c.position;
        command.stiffness = c.stiffness;
      }
      body.actuate(command);
      body.apply();
      if (i == 50) nao.push(5.0 * Eigen::Vector3d(std::cos(-0.4 + direction), std::sin(-0.4 + direction), 0));
      d.step();
      body.measure(fromSeconds(d.t));
      const SensorFrame s = body.sensors();
      const motion::FallInput in = fallInput(s, d.t);
      const motion::FallStatus st = detector.update(in);
      if (st.state == motion::FallState::Falling && !playing) {
        d.play(st.direction == motion::FallDirection::Back ? "fall_back" : "fall_front");
        playing = true;
      }
      if (st.state == motion::FallState::Lying && !gettingUp) {
        ASSERT_NE(st.lying, motion::LyingSide::Side);
        EXPECT_EQ(st.lying, direction == 0.0 ? motion::LyingSide::Front : motion::LyingSide::Back);
        d.play(st.lying == motion::LyingSide::Front ? "getup_front" : "getup_back");
        gettingUp = true;
      }
      sawRecovering = sawRecovering || st.state == motion::FallState::Recovering;
      if (gettingUp && st.state == motion::FallState::Upright) upSince = d.t;
    }
    ASSERT_TRUE(gettingUp);
    EXPECT_TRUE(sawRecovering);
    ASSERT_GT(upSince, 0.0) << "never seen upright again";
    // Seen upright only once the get-up has brought it onto its feet, and it stays up.
    EXPECT_GT(upSince, d.motion.startTime() + 0.5 * d.motion.duration());
    for (int i = 0; i < 150; ++i)
      d.cycle();
    EXPECT_FALSE(nao.fallen());
    EXPECT_GT(nao.torsoPose().translation().z(), 0.25);
  }
}

TEST(LyingStart, TheRobotLiesOnTheGroundWithoutPenetratingIt) {
  test::SimRig rig;
  for (const SimLying lying : {SimLying::Front, SimLying::Back}) {
    for (const char* pose : {"stand", "crouch"}) {
      SimWorld world(rig.field);
      SimRobotPlacement p{{1.5, -2.0}, 2.3, pose};
      p.lying = lying;
      p.stiffness = 0.2f;
      SimRobot nao(world, rig.robot, p);
      double lowest = std::numeric_limits<double>::infinity();
      for (const LinkDescription& l : rig.robot.links)
        lowest = std::min(lowest, lowestPoint(nao, l));
      EXPECT_GE(lowest, -1e-6) << pose;  // resting on the ground, not in it ...
      EXPECT_LT(lowest, 0.005) << pose;  // ... and not dropped from a height
      const Eigen::Matrix3d R = nao.torsoPose().linear();
      // Belly down: the torso's x axis points into the ground; on the back it points up. The head points
      // along the heading (front) or against it (back), as after a fall from standing there.
      EXPECT_NEAR(R(2, 0), lying == SimLying::Front ? -1.0 : 1.0, 1e-6);
      const Eigen::Vector3d head = R.col(2);
      const double sign = lying == SimLying::Front ? 1.0 : -1.0;
      EXPECT_NEAR(head.x(), sign * std::cos(2.3), 1e-6);
      EXPECT_NEAR(head.y(), sign * std::sin(2.3), 1e-6);
      EXPECT_NEAR(nao.torsoPose().translation().x(), 1.5, 0.05);
      EXPECT_TRUE(nao.fallen());
      // It settles where it was put, without bouncing or sinking.
      world.advanceTo(fromSeconds(1.0));
      for (const LinkDescription& l : rig.robot.links)
        EXPECT_GT(lowestPoint(nao, l), -0.003) << l.name;
      EXPECT_LT(nao.torsoVelocity().norm(), 0.05);
    }
  }
}

TEST(LyingStart, ScenarioRobotsMayStartLying) {
  const Config ok = Config::fromString(
      "teams:\n  - number: 5\n    robots:\n      - {player: 1, at: [0, 0, 0], lying: front}\n"
      "      - {player: 2, at: [1, 0, 0], lying: back}\n      - {player: 3, at: [2, 0, 0]}\n"
      "      - {player: 4, at: [3, 0, 0], lying: left}\n      - {player: 5, at: [4, 0, 0], lying: right}\n",
      "s.yaml");
  const Scenario s = parseScenario(ok, "s.yaml");
  ASSERT_EQ(s.robots.size(), 5u);
  EXPECT_EQ(s.robots[0].lying, SimLying::Front);
  EXPECT_EQ(s.robots[1].lying, SimLying::Back);
  EXPECT_EQ(s.robots[2].lying, SimLying::None);
  EXPECT_EQ(s.robots[3].lying, SimLying::Left);
  EXPECT_EQ(s.robots[4].lying, SimLying::Right);
  const Config bad = Config::fromString(
      "teams:\n  - number: 5\n    robots:\n      - {player: 1, at: [0, 0, 0], lying: sideways}\n", "s.yaml");
  try {
    parseScenario(bad, "s.yaml");
    ADD_FAILURE() << "lying: sideways accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("s.yaml:4:"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("front, back, left or right"), std::string::npos) << e.what();
  }
}
