#include <gtest/gtest.h>

#include "modules/body/MinimalBody.h"
#include "modules/robot/RobotDescription.h"

using namespace splkit;

namespace {
RobotDescription naoV6() {
  const Config c = Config::loadFile(std::string(SPLKIT_CONFIG_DIR) + "/robots/nao_v6.yaml");
  return RobotDescription::fromConfig(c.root()["robot"]);
}
}  // namespace

TEST(RobotDescription, NaoV6FileDescribesEveryJointAndThePoses) {
  const auto r = naoV6();
  EXPECT_EQ(r.name, "NAO V6");
  EXPECT_EQ(r.cycleTime, fromMilliseconds(12));
  EXPECT_FLOAT_EQ(r.joints[static_cast<std::size_t>(Joint::LKneePitch)].upper, 2.1126f);
  EXPECT_FLOAT_EQ(r.joints[static_cast<std::size_t>(Joint::RShoulderRoll)].lower, -1.3265f);
  EXPECT_FLOAT_EQ(r.pose("stand")[static_cast<std::size_t>(Joint::LKneePitch)], 0.873f);
  EXPECT_THROW(r.pose("handstand"), std::out_of_range);
}

TEST(RobotDescription, BadRobotFilesAreRejectedWithLines) {
  auto error = [](const std::string& yaml) {
    try {
      RobotDescription::fromConfig(Config::fromString(yaml, "r.yaml").root()["robot"]);
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(
      error("robot:\n  name: x\n  joints:\n    Elbow: {lower: 0, upper: 1, speed: 1}\n").find("r.yaml:4:"),
      std::string::npos);
  EXPECT_NE(error("robot:\n  name: x\n  joints:\n    HeadYaw: {lower: 0, upper: 1, speed: 1}\n")
                .find("not described"),
            std::string::npos);
  EXPECT_NE(
      error("robot:\n  name: x\n  joints:\n    HeadYaw: {lower: 1, upper: 0, speed: 1}\n").find("below"),
      std::string::npos);
}

TEST(MinimalBody, ServosTrackTargetsWithinSpeedAndLimits) {
  MinimalBody body(naoV6(), {"", 0.0, 1});
  ActuatorFrame cmd;
  const auto knee = static_cast<std::size_t>(Joint::LKneePitch);
  cmd.position[knee] = 5.0f;  // beyond the limit
  cmd.stiffness[knee] = 1.0f;
  body.actuate(cmd);
  body.step(fromMilliseconds(12));
  EXPECT_NEAR(body.sensors().position[knee], 6.40f * 0.012f, 1e-5);  // speed-limited
  for (int i = 2; i < 100; ++i)
    body.step(fromMilliseconds(12 * i));
  EXPECT_FLOAT_EQ(body.sensors().position[knee], 2.1126f);  // clamped to the limit
}

TEST(MinimalBody, LimpJointsStayPutAndNonFiniteCommandsAreIgnored) {
  MinimalBody body(naoV6(), {"stand", 0.0, 1});
  const auto hip = static_cast<std::size_t>(Joint::LHipPitch);
  ActuatorFrame cmd;
  cmd.position = naoV6().pose("stand");
  cmd.position[hip] = std::numeric_limits<float>::quiet_NaN();
  cmd.stiffness.fill(1.0f);
  body.actuate(cmd);
  body.step(fromMilliseconds(12));
  EXPECT_FLOAT_EQ(body.sensors().position[hip], -0.436f);
  cmd.position[hip] = 0.0f;
  cmd.stiffness.fill(0.0f);
  body.actuate(cmd);
  body.step(fromMilliseconds(24));
  EXPECT_FLOAT_EQ(body.sensors().position[hip], -0.436f);
  EXPECT_NE(body.description().find("no physics"), std::string::npos);
}

TEST(MinimalBody, EncoderNoiseIsSeeded) {
  MinimalBody a(naoV6(), {"stand", 0.01, 5}), b(naoV6(), {"stand", 0.01, 5}), c(naoV6(), {"stand", 0.01, 6});
  for (auto* body : {&a, &b, &c})
    body->step(fromMilliseconds(12));
  EXPECT_EQ(a.sensors().position, b.sensors().position);
  EXPECT_NE(a.sensors().position, c.sensors().position);
}
