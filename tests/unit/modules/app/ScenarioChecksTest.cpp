// Nothing nonsensical in a scenario, a robot model or a field model is accepted silently: each check
// refuses its input with the file and line of the offending entry.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "field/FieldDescription.h"
#include "framework/Config.h"
#include "modules/app/Scenario.h"
#include "modules/app/ScenarioChecks.h"
#include "modules/field/FieldConfig.h"
#include "modules/robot/RobotDescription.h"
#include "modules/teamcomm/Identity.h"

namespace splkit {
namespace {

const std::filesystem::path kConfig = SPLKIT_CONFIG_DIR;
const std::string kTeam =
    "teams: [{number: 5, robots: [{player: 1, at: [-1, 0, 0]}, {player: 2, at: [-2, 1, 0]}]}]\n";

std::string writeScenario(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::path(testing::TempDir()) / (name + ".yaml");
  std::ofstream(path, std::ios::binary) << text;
  return path.string();
}

// The error of loading `text` as a scenario file ("" if it loads).
std::string loadError(const std::string& name, const std::string& text) {
  try {
    loadScenario(kConfig, writeScenario(name, text));
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

void expectRefused(const std::string& name, const std::string& text, const std::string& place,
                   const std::string& what) {
  const std::string error = loadError(name, text);
  EXPECT_NE(error.find(name + ".yaml" + place), std::string::npos) << name << ": " << error;
  EXPECT_NE(error.find(what), std::string::npos) << name << ": " << error;
}

TEST(ScenarioChecks, ShippedScenariosLoad) {
  for (const auto& dir : {kConfig / "scenarios", kConfig / "bench"}) {
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
      // config/bench also holds the benchmarks' threads files (threads_*.yaml), which are no scenarios.
      if (entry.path().extension() != ".yaml" || entry.path().filename().string().rfind("threads_", 0) == 0)
        continue;
      EXPECT_NO_THROW(loadScenario(kConfig, entry.path().string())) << entry.path();
    }
  }
}

TEST(ScenarioChecks, ModulesIsAMapOfKnownModulesToMaps) {
  expectRefused("modlist", kTeam + "modules: [1, 2]\n", ":2:", "expected a map of module names");
  expectRefused("modscalar", kTeam + "modules: 3\n", ":2:", "expected a map of module names");
  expectRefused("modtypo", kTeam + "modules: {MotoinScript: {}}\n", ":2:", "did you mean 'MotionScript'?");
  expectRefused("modsection", kTeam + "modules: {MotionEngine: [1]}\n",
                ":2:", "expected a map of MotionEngine's parameters");
  EXPECT_EQ(
      loadError("modok", kTeam + "modules: {MotionEngine: {walk: {max_forward: 0.2}}, MotionScript:}\n"), "");
}

TEST(ScenarioChecks, UnknownPoseListsTheKnownOnes) {
  expectRefused("pose", "teams: [{number: 5, robots: [{player: 1, at: [-1, 0, 0], pose: moonwalk}]}]\n",
                ":1:", "unknown pose 'moonwalk' (NAO V6 knows: crouch, reach, sit, stand)");
}

TEST(ScenarioChecks, EmptyScenarioIsRefused) {
  for (const std::string text : {"", "# only a comment\n", "{}\n"}) {
    const std::string error = loadError("empty", text);
    EXPECT_NE(error.find("empty.yaml: an empty scenario (it needs at least"), std::string::npos) << error;
  }
}

TEST(ScenarioChecks, PlacesAreOnTheCarpet) {
  const std::string carpet = "is off the carpet (x within ±5.2, y within ±3.7";
  expectRefused("robotfar", "teams: [{number: 5, robots: [{player: 1, at: [-30, 0, 0]}]}]\n", ":1:", carpet);
  expectRefused("ballfar", kTeam + "ball: {at: [20, 0]}\n", ":2:", "the ball at (20, 0) " + carpet);
  expectRefused("kidnapfar", kTeam + "events: [{at: 1, robot: 1, kidnap: [9, 0, 0]}]\n",
                ":2:", "a kidnap to (9, 0) " + carpet);
  expectRefused("ballevent", kTeam + "events: [{at: 1, ball: [0, 4, 0, 0]}]\n", ":2:", carpet);
  expectRefused("kickto", kTeam + "events: [{at: 1, kick_to: [8, 0]}]\n",
                ":2:", "a kick to (8, 0) " + carpet);
  // The border is carpet too.
  EXPECT_EQ(loadError("edge", kTeam + "ball: {at: [5.1, -3.6]}\n"), "");
}

TEST(ScenarioChecks, RobotsStayClearOfGoalPostsAndKidnapsOfOtherStarts) {
  expectRefused("post", "teams: [{number: 5, robots: [{player: 1, at: [4.5, 0.8, 0]}]}]\n",
                ":1:", "overlaps the goal post at (4.525, 0.8)");
  expectRefused("kidnapover", kTeam + "events: [{at: 1, robot: 1, kidnap: [-2, 1.1, 0]}]\n",
                ":2:", "closer than 0.3 m to robot 2's starting position (-2, 1)");
  // A robot may be kidnapped back to where it started itself.
  EXPECT_EQ(loadError("kidnapself", kTeam + "events: [{at: 1, robot: 1, kidnap: [-1, 0, 1]}]\n"), "");
}

TEST(ScenarioChecks, BallSpeedIsBounded) {
  expectRefused("ballfast", kTeam + "ball: {velocity: [100, 100]}\n",
                ":2:", "a ball at 141.421 m/s is faster than any kick (at most 15 m/s");
  expectRefused("balleventfast", kTeam + "events: [{at: 1, ball: [0, 0, 30, 0]}]\n", ":2:", "30 m/s");
  expectRefused("kickfast", kTeam + "events: [{at: 1, kick: [0, 30]}]\n", ":2:", "30 m/s");
  expectRefused("kickrobot", kTeam + "events: [{at: 1, robot: 1, kick: [1, 0]}]\n", ":2:", "for no robot");
  expectRefused("kickone", kTeam + "events: [{at: 1, kick: [1]}]\n", ":2:", "[vx, vy]");
  // Unusual but legal: a warning only.
  EXPECT_EQ(loadError("ballquick", kTeam + "ball: {velocity: [8, 0]}\n"), "");
}

TEST(ScenarioChecks, NonFiniteNumbersAreRefused) {
  expectRefused("nan", kTeam + "ball: {at: [.nan, 0]}\n", ":2:", "expected a finite number");
  expectRefused("inf", kTeam + "duration: .inf\n", ":2:", "expected a finite number");
}

TEST(ScenarioChecks, TextIsUtf8) {
  expectRefused("utf8name",
                "name: \xff\xfe"
                "ab\n" +
                    kTeam,
                ":1:", "not valid UTF-8 (byte 1");
  expectRefused("utf8desc", kTeam + "description: caf\xc3\n", ":2:", "not valid UTF-8 (byte 4");
  expectRefused("utf8over", kTeam + "description: \xc0\xaf\n", ":2:", "not valid UTF-8");
  expectRefused("utf8key", kTeam + "modules: {\"Motion\xe9\": {}}\n", ":2:", "a key is not valid UTF-8");
  EXPECT_EQ(loadError("utf8ok", kTeam + "description: \"Torwart \xc3\xbc \xe2\x82\xac \xf0\x9f\xa4\x96\"\n"),
            "");
}

TEST(ScenarioChecks, TeamNumbersAgreeEverywhere) {
  const std::string legal = "team numbers are whole numbers 1..254 (255 means no team)";
  expectRefused("team255", "teams: [{number: 255, robots: [{player: 1, at: [-1, 0, 0]}]}]\n", ":1:", legal);
  expectRefused("game255", kTeam + "game: {team_numbers: [5, 255]}\n", ":2:", legal);
  expectRefused("team0", "teams: [{number: 0, robots: [{player: 1, at: [-1, 0, 0]}]}]\n", ":1:", legal);
  EXPECT_EQ(loadError("team254", "teams: [{number: 254, robots: [{player: 1, at: [-1, 0, 0]}]}]\n"), "");
  const Config id = Config::fromString("identity: {team_number: 255, player_number: 1}\n", "id.yaml");
  try {
    identityFromConfig(id.root()["identity"]);
    ADD_FAILURE() << "identity team 255 accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("id.yaml:1:"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(legal), std::string::npos) << e.what();
  }
}

TEST(ScenarioChecks, UnknownRobotModelNamesTheScenarioLine) {
  expectRefused("model", kTeam + "robot_model: nao_v7\n", ":2:", "no robot model 'nao_v7'");
}

// The shipped robot model with `patch` laid over it.
std::string robotModelError(const std::string& patch) {
  const Config c = Config::loadFile((kConfig / "robots" / "nao_v6.yaml").string())
                       .overlay(Config::fromString(patch, "p.yaml"));
  try {
    RobotDescription::fromConfig(c.root()["robot"]);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(RobotModelChecks, MassesSizesAndLegLengthsArePositive) {
  EXPECT_EQ(robotModelError("robot: {name: x}\n"), "");
  for (const std::string mass : {"0", "-1", ".nan"}) {
    const std::string e = robotModelError("robot: {links: {torso: {mass: " + mass + "}}}\n");
    EXPECT_NE(e.find("p.yaml:1:"), std::string::npos) << e;
  }
  EXPECT_NE(robotModelError("robot: {links: {LHipPitch: {mass: 0}}}\n").find("out of range [0.001, 100]"),
            std::string::npos);
  EXPECT_NE(
      robotModelError("robot: {links: {LAnkleRoll: {shape: {box: [0.08, 0.04, 0]}}}}\n").find("p.yaml:1:"),
      std::string::npos);
  const std::string leg = robotModelError("robot: {links: {LKneePitch: {origin: [0, 0, 0]}}}\n");
  EXPECT_NE(leg.find("p.yaml:1:"), std::string::npos) << leg;
  EXPECT_NE(leg.find("the thigh (LKneePitch's origin) is shorter than 1 cm"), std::string::npos) << leg;
}

std::string fieldModelError(const std::string& patch) {
  const Config c = Config::loadFile((kConfig / "fields" / "spl2025.yaml").string())
                       .overlay(Config::fromString(patch, "f.yaml"));
  try {
    fieldFromConfig(c.root()["field"]);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(FieldModelChecks, SizesArePositiveAndNest) {
  EXPECT_EQ(fieldModelError("field: {name: x}\n"), "");
  for (const std::string patch :
       {"field: {length: 0}\n", "field: {goal: {post_diameter: 0}}\n", "field: {penalty_mark: {size: 0}}\n",
        "field: {centre_circle_diameter: 0}\n", "field: {goal_area: {length: 2}}\n",
        "field: {penalty_area: {length: 5}}\n", "field: {ball: {radius: -1}}\n"}) {
    const std::string e = fieldModelError(patch);
    EXPECT_NE(e.find("f.yaml:1:"), std::string::npos) << patch << ": " << e;
  }
}

}  // namespace
}  // namespace splkit

namespace splkit {
namespace {

TEST(ScenarioChecks, ScriptedPosesAreTheRobotModels) {
  expectRefused(
      "scriptpose", kTeam + "modules:\n  MotionScript:\n    steps:\n      - {at: 0.1, pose: moonwalk}\n",
      ":5:", "MotionScript step: unknown pose 'moonwalk' (NAO V6 knows: crouch, reach, sit, stand)");
  EXPECT_EQ(loadError("scriptok", kTeam + "modules: {MotionScript: {steps: [{at: 0.1, pose: reach}]}}\n"),
            "");
}

}  // namespace
}  // namespace splkit

namespace splkit {
namespace {

TEST(ScenarioChecks, ModuleParametersAreCheckedAtLoad) {
  expectRefused("paramrange", kTeam + "modules: {MotionEngine: {walk: {max_forward: -3}}}\n",
                ":2:", "max_forward = -3 is outside [0, 1]");
  expectRefused("paramunknown", kTeam + "modules: {MotionEngine: {bogus: 1}}\n",
                ":2:", "unknown key 'bogus' in 'modules.MotionEngine'");
  expectRefused("paramtype", kTeam + "modules: {MotionEngine: {safe_duration: soon}}\n", ":2:", "soon");
  EXPECT_EQ(loadError("paramok", kTeam + "modules: {MotionEngine: {walk: {max_forward: 0.2}}}\n"), "");
}

}  // namespace
}  // namespace splkit
