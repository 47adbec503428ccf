#include "modules/assembly/RobotModels.h"

#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "modules/assembly/RobotConfig.h"
#include "modules/assembly/RobotController.h"
#include "modules/assembly/RobotModules.h"

namespace splkit {
namespace {

RobotConfigSources modelsSources() {
  RobotConfigSources sources;
  sources.configDir = SPLKIT_CONFIG_DIR;
  return sources;
}

// A body that walks by velocity and has nothing else.
class VelocityBody final : public Body {
 public:
  std::string description() const override { return "test body: walks by velocity"; }
  Time cycleTime() const override { return fromMilliseconds(12); }
  SensorFrame sensors() override { return {}; }
  void actuate(const ActuatorFrame& /*command*/) override {}
  bool walksByVelocity() const override { return true; }
};

Config robotAndField() {
  return loadRobotConfig(modelsSources()).config;
}

TEST(RobotModels, TheRobotAndFieldSectionsAreReadOnceAndLentAsConstServices) {
  const Config config = robotAndField();
  Services services;
  RobotModels models;
  VelocityBody body;
  provideModels(config, &body, services, models);
  const RobotDescription* robot = services.find<const RobotDescription>();
  const FieldDescription* field = services.find<const FieldDescription>();
  ASSERT_NE(robot, nullptr);
  ASSERT_NE(field, nullptr);
  EXPECT_EQ(robot, &*models.robot);
  EXPECT_EQ(robot->name, "NAO V6");
  EXPECT_EQ(field->lineWidth, loadRobotConfig(modelsSources()).field.lineWidth);
  ASSERT_NE(services.find<const BodyTraits>(), nullptr);
  EXPECT_TRUE(services.find<const BodyTraits>()->walksByVelocity);
  EXPECT_THROW(services.find<RobotDescription>(), std::logic_error);  // lent read-only
}

TEST(RobotModels, AConfigurationWithoutModelsProvidesNoneAndNoBodyWalksByJoints) {
  Services services;
  RobotModels models;
  provideModels(Config::fromString("modules: {}\n", "empty.yaml"), nullptr, services, models);
  EXPECT_EQ(services.find<const RobotDescription>(), nullptr);
  EXPECT_EQ(services.find<const FieldDescription>(), nullptr);
  ASSERT_NE(services.find<const BodyTraits>(), nullptr);
  EXPECT_FALSE(services.find<const BodyTraits>()->walksByVelocity);
}

TEST(RobotModels, AMalformedModelIsAConfigErrorWithItsLine) {
  Services services;
  RobotModels models;
  const Config bad = Config::fromString("robot:\n  name: x\n  joints:\n    Elbow: {lower: 0}\n", "r.yaml");
  try {
    provideModels(bad, nullptr, services, models);
    FAIL() << "a malformed robot model was accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("r.yaml:"), std::string::npos) << e.what();
  }
}

TEST(RobotModels, TheIdentityIsLentOnceAndABadOneNamesItsLine) {
  Services services;
  RobotModels models;
  provideModels(Config::fromString("identity: {team_number: 5, player_number: 3}\n", "id.yaml"), nullptr,
                services, models);
  const RobotIdentity* id = services.find<const RobotIdentity>();
  ASSERT_NE(id, nullptr);
  EXPECT_EQ(id->teamNumber, 5);
  EXPECT_EQ(id->playerNumber, 3);
  EXPECT_EQ(requireIdentity(&services, "TeamComm").playerNumber, 3);
  Services none;
  EXPECT_THROW(requireIdentity(&none, "TeamComm"), std::runtime_error);
  RobotModels again;
  try {
    provideModels(Config::fromString("identity:\n  team_number: 5\n  player_number: 21\n", "id.yaml"),
                  nullptr, none, again);
    FAIL() << "player 21 was accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("id.yaml:3:"), std::string::npos) << e.what();
  }
}

TEST(RobotModels, RobotControllerProvidesThemBeforeItsModulesAreConfigured) {
  ModuleFactory factory;
  registerRobotModules(factory);
  VelocityBody body;
  RobotController robot(factory, &body, robotAndField());
  EXPECT_EQ(robot.services().find<const RobotDescription>(), &*robot.models().robot);
  EXPECT_EQ(robot.services().find<const FieldDescription>(), &*robot.models().field);
  EXPECT_TRUE(robot.services().find<const BodyTraits>()->walksByVelocity);
}

// The ball classifier of the configuration folder is found, read once and lent; a broken file is an
// error at the key that names it; a missing one means no classifier (balls by colour alone).
TEST(RobotModels, TheBallClassifierOfTheConfigFolderIsLentAndABrokenOneRefused) {
  Services services;
  RobotModels models;
  provideModels(robotAndField(), nullptr, services, models);
  const auto* classifier = services.find<const vision::BallClassifier>();
  ASSERT_NE(classifier, nullptr);
  EXPECT_TRUE(classifier->loaded());

  const std::string broken = ::testing::TempDir() + "broken_classifier.txt";
  { std::ofstream(broken) << "splkit-ball-classifier 2\nmembers 1\nfeatures 3\n"; }
  const Config pointed =
      robotAndField().overlay(Config::fromString("vision_models: {ball: \"" + broken + "\"}", "layer.yaml"));
  Services s2;
  RobotModels m2;
  try {
    provideModels(pointed, nullptr, s2, m2);
    FAIL() << "a broken model was accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("layer.yaml"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(broken + ":3: the model takes 3 features"), std::string::npos)
        << e.what();
  }
  Services s3;
  RobotModels m3;
  provideModels(robotAndField().overlay(Config::fromString("vision_models: {ball: /no/such/model.txt}", "l")),
                nullptr, s3, m3);
  EXPECT_EQ(s3.find<const vision::BallClassifier>(), nullptr);
}

}  // namespace
}  // namespace splkit
