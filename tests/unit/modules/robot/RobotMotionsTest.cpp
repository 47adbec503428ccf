// The `motions:` section of a robot description: key frame sequences, mirrored frames, errors with lines.

#include <gtest/gtest.h>

#include "modules/robot/RobotDescription.h"

using namespace splkit;

namespace {

// A robot with every LoLA joint in [-2, 2] rad, one pose and the given motions section (indented by 2).
std::string robotYaml(const std::string& motions) {
  std::string y = "robot:\n  name: test\n  joints:\n";
  for (std::size_t j = 0; j < kJointCount; ++j)
    y += std::string("    ") + jointName(static_cast<Joint>(j)) +
         ": {lower: -2, upper: 2, speed: 4, effort: 1}\n";
  y += "  poses:\n    bend: {LKneePitch: 1.0, RKneePitch: 1.0}\n";
  return y + motions;
}

RobotDescription parse(const std::string& motions) {
  return RobotDescription::fromConfig(Config::fromString(robotYaml(motions), "r.yaml").root()["robot"]);
}

std::string error(const std::string& motions) {
  try {
    parse(motions);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "no error";
}

std::size_t idx(Joint j) {
  return static_cast<std::size_t>(j);
}

}  // namespace

TEST(RobotMotions, FramesWithPosesMirroringAndStiffness) {
  const RobotDescription r = parse(
      "  motions:\n"
      "    wave:\n"
      "      - {duration: 0.5, pose: bend, joints: {HeadYaw: 0.3}}\n"
      "      - {duration: 1.0, stiffness: 0.4, symmetric: true,\n"
      "         joints: {LShoulderRoll: 0.5, LShoulderPitch: -1.0, RShoulderPitch: 0.2, LHipYawPitch: "
      "-0.5},\n"
      "         joint_stiffness: {LElbowRoll: 0.9}}\n");
  const motion::KeyframeSequence& m = r.motion("wave");
  ASSERT_EQ(m.frames.size(), 2u);
  EXPECT_EQ(m.name, "wave");
  const motion::Keyframe& a = m.frames[0];
  EXPECT_DOUBLE_EQ(a.duration, 0.5);
  EXPECT_FLOAT_EQ(a.stiffness, 1.0f);
  EXPECT_FLOAT_EQ(*a.target[idx(Joint::LKneePitch)], 1.0f);  // from the pose: every joint set
  EXPECT_FLOAT_EQ(*a.target[idx(Joint::LHand)], 0.0f);
  EXPECT_FLOAT_EQ(*a.target[idx(Joint::HeadYaw)], 0.3f);  // joints override the pose
  const motion::Keyframe& b = m.frames[1];
  EXPECT_FLOAT_EQ(b.stiffness, 0.4f);
  EXPECT_FLOAT_EQ(*b.target[idx(Joint::LShoulderRoll)], 0.5f);
  EXPECT_FLOAT_EQ(*b.target[idx(Joint::RShoulderRoll)], -0.5f);      // rolls mirror with a sign change
  EXPECT_FLOAT_EQ(*b.target[idx(Joint::RShoulderPitch)], 0.2f);      // a named twin wins over the mirror
  EXPECT_FLOAT_EQ(*b.target[idx(Joint::LHipYawPitch)], -0.5f);       // one motor: no twin
  EXPECT_FALSE(b.target[idx(Joint::HeadPitch)].has_value());         // held from the previous frame
  EXPECT_FLOAT_EQ(*b.jointStiffness[idx(Joint::RElbowRoll)], 0.9f);  // mirrored without a sign
  EXPECT_THROW(r.motion("dance"), std::out_of_range);
  // A motion may splice in an earlier one's frames.
  const RobotDescription r2 = parse(
      "  motions:\n    a:\n      - {duration: 0.5, joints: {HeadYaw: 0.1}}\n"
      "    b:\n      - {duration: 0.2, joints: {HeadYaw: 0.2}}\n      - {motion: a}\n");
  ASSERT_EQ(r2.motion("b").frames.size(), 2u);
  EXPECT_FLOAT_EQ(*r2.motion("b").frames[1].target[idx(Joint::HeadYaw)], 0.1f);
  EXPECT_FLOAT_EQ(r.maxSpeeds()[idx(Joint::HeadYaw)], 4.0f);
}

TEST(RobotMotions, BadFramesAreRejectedWithTheirLine) {
  const std::string head = "  motions:\n    m:\n";
  // Each error names r.yaml and the line of the offending frame.
  const int first = 3 + static_cast<int>(kJointCount) + 2 + 2 + 1;
  const std::string line = "r.yaml:" + std::to_string(first);
  EXPECT_NE(error(head + "      - {duration: 1, joints: {LKnee: 1}}\n").find(line), std::string::npos);
  EXPECT_NE(error(head + "      - {duration: 1, joints: {LKnee: 1}}\n").find("unknown joint 'LKnee'"),
            std::string::npos);
  EXPECT_NE(error(head + "      - {duration: -1}\n").find(line), std::string::npos);
  EXPECT_NE(error(head + "      - {joints: {HeadYaw: 0}}\n").find("duration"), std::string::npos);
  EXPECT_NE(error(head + "      - {duration: 1, joints: {HeadYaw: 2.5}}\n").find("out of range"),
            std::string::npos);
  EXPECT_NE(error(head + "      - {duration: 1, stiffness: 2}\n").find("out of range"), std::string::npos);
  EXPECT_NE(error(head + "      - {duration: 1, pose: sit}\n").find("unknown pose 'sit'"), std::string::npos);
  EXPECT_NE(error(head + "      - {duration: 1, speed: 2}\n").find("unknown key 'speed'"), std::string::npos);
  EXPECT_NE(error(head).find("non-empty list"), std::string::npos);
  EXPECT_NE(error(head + "      - {motion: later}\n").find("must be described before"), std::string::npos);
  EXPECT_NE(error(head + "      - {motion: m, duration: 1}\n").find("unknown key 'duration'"),
            std::string::npos);
  EXPECT_NE(error("  motions: 3\n").find("maps motion names"), std::string::npos);
  // A mirrored angle must fit the twin's range too.
  std::string y = robotYaml(head + "      - {duration: 1, symmetric: true, joints: {LHipRoll: 0.7}}\n");
  const auto at = y.find("RHipRoll: {lower: -2");
  y.replace(at, 20, "RHipRoll: {lower: -0.5");
  try {
    RobotDescription::fromConfig(Config::fromString(y, "r.yaml").root()["robot"]);
    ADD_FAILURE() << "mirrored angle out of range accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("RHipRoll"), std::string::npos) << e.what();
  }
}

TEST(RobotMotions, TheNaoDescribesItsGetUpsAndProtectiveFalls) {
  const Config c = Config::loadFile(std::string(SPLKIT_CONFIG_DIR) + "/robots/nao_v6.yaml");
  const RobotDescription r = RobotDescription::fromConfig(c.root()["robot"]);
  for (const char* name : {"getup_front", "getup_back", "fall_front", "fall_back"}) {
    SCOPED_TRACE(name);
    const motion::KeyframeSequence& m = r.motion(name);
    EXPECT_FALSE(m.frames.empty());
    EXPECT_NO_THROW(m.validate());
  }
  // Protective falls end compliant; get-ups end in the stand pose at full stiffness.
  EXPECT_LE(r.motion("fall_front").frames.back().stiffness, 0.3f);
  EXPECT_LE(r.motion("fall_back").frames.back().stiffness, 0.3f);
  for (const char* name : {"getup_front", "getup_back"}) {
    const motion::Keyframe& last = r.motion(name).frames.back();
    EXPECT_FLOAT_EQ(last.stiffness, 1.0f);
    for (std::size_t j = 0; j < kJointCount; ++j)
      EXPECT_FLOAT_EQ(last.target[j].value_or(99.0f), r.pose("stand")[j]) << name << " joint " << j;
  }
  EXPECT_NO_THROW(r.pose("sit"));
}
