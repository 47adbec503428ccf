// Short lockstep scenarios through the same path as `splkit sim`.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "framework/Config.h"
#include "modules/app/SimRun.h"

using namespace splkit;
namespace fs = std::filesystem;

namespace {

SimOptions options(const std::string& scenario) {
  SimOptions o;
  o.configDir = SPLKIT_CONFIG_DIR;
  o.scenario = scenario;
  return o;
}

fs::path writeTemp(const std::string& name, const std::string& text) {
  const fs::path dir = fs::temp_directory_path() / "splkit-simrun-test";
  fs::create_directories(dir);
  const fs::path file = dir / name;
  std::ofstream(file) << text;
  return file;
}

}  // namespace

TEST(SimRun, StandScenarioReachesTheStandPoseAndReportsThePlainTruth) {
  const auto s = runSimulation(options("stand"));
  EXPECT_EQ(s["scenario"], "stand");
  EXPECT_DOUBLE_EQ(s["sim_seconds"].get<double>(), 7.992);  // 666 body cycles of 12 ms
  EXPECT_EQ(s["physics"], false);
  EXPECT_NE(s["body"].get<std::string>().find("no physics"), std::string::npos);
  EXPECT_EQ(s["module_errors"], 0);
  EXPECT_EQ(s["final_motion"]["pose"], "crouch");
  EXPECT_FLOAT_EQ(s["final_motion"]["progress"].get<float>(), 1.0f);
  for (const char* key : {"seed", "wall_seconds", "rtf", "log_digest"})
    EXPECT_TRUE(s.contains(key)) << key;
  // action at 12 ms and planning at 30 Hz over 7.992 s
  EXPECT_EQ(s["threads"][0]["name"], "action");
  EXPECT_EQ(s["threads"][0]["cycles"], 667);  // t = 0 .. 7.992
  EXPECT_EQ(s["threads"][1]["cycles"], 240);  // t = 0 .. 7.9667
}

TEST(SimRun, SameSeedSameDigestWhetherThreadsRunInParallelOrNot) {
  auto a = options("stand");
  auto b = options("stand");
  b.parallel = false;
  const auto ra = runSimulation(a);
  const auto rb = runSimulation(b);
  const auto rc = runSimulation(a);
  EXPECT_EQ(ra["log_digest"], rb["log_digest"]);
  EXPECT_EQ(ra["log_digest"], rc["log_digest"]);
  EXPECT_EQ(ra["memory_writes"], rb["memory_writes"]);
}

TEST(SimRun, AnotherSeedChangesTheDigest) {
  auto a = options("stand");
  auto b = options("stand");
  b.seed = 99;  // the encoder noise differs
  EXPECT_NE(runSimulation(a)["log_digest"], runSimulation(b)["log_digest"]);
}

TEST(SimRun, WatchdogScenarioTakesTheSafeStanceAfterPlanningStops) {
  const auto s = runSimulation(options("watchdog"));
  EXPECT_EQ(s["final_motion"]["safeStance"], true);
  EXPECT_EQ(s["final_motion"]["pose"], "crouch");
  EXPECT_GT(s["threads"][1]["skipped"].get<int>(), 100);
  ASSERT_EQ(s["events"].size(), 1u);
  EXPECT_EQ(s["events"][0]["event"], "pause");
}

TEST(SimRun, MissingScenarioFileIsAnErrorNamingIt) {
  try {
    runSimulation(options("/nonexistent/dir/nothing.yaml"));
    FAIL() << "expected an error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/dir/nothing.yaml"), std::string::npos) << e.what();
  }
}

TEST(SimRun, UnknownScenarioNameListsTheBuiltInOnes) {
  try {
    runSimulation(options("no-such-scenario"));
    FAIL() << "expected an error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("stand"), std::string::npos) << e.what();
  }
}

TEST(SimRun, MalformedScenarioYamlNamesFileAndLine) {
  const auto file = writeTemp("broken.yaml", "name: broken\nduration: 3\nmodules: {MotionScript: [\n");
  try {
    runSimulation(options(file.string()));
    FAIL() << "expected an error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find(file.string() + ":"), std::string::npos) << e.what();
  }
}

TEST(SimRun, BadParameterInScenarioNamesFileLineAndKey) {
  const auto file = writeTemp("badparam.yaml",
                              "name: badparam\n"
                              "duration: 1\n"
                              "modules:\n"
                              "  PoseMotion:\n"
                              "    stiffness: 3.5\n");
  try {
    runSimulation(options(file.string()));
    FAIL() << "expected an error";
  } catch (const ConfigError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(file.string() + ":5:"), std::string::npos) << what;
    EXPECT_NE(what.find("stiffness"), std::string::npos) << what;
  }
}

TEST(SimRun, UnknownScenarioKeyIsRejectedWithASuggestion) {
  const auto file = writeTemp("typo.yaml", "name: typo\nduraton: 1\n");
  try {
    runSimulation(options(file.string()));
    FAIL() << "expected an error";
  } catch (const ConfigError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(":2:"), std::string::npos) << what;
    EXPECT_NE(what.find("duration"), std::string::npos) << what;
  }
}

TEST(SimRun, WatchdogPauseAndResumeIsDeterministicInParallelAndSequentialRuns) {
  // The resume at 3.6 s falls on an instant where action (the watchdog's reporter) and planning both run.
  const auto file =
      writeTemp("pause-resume.yaml",
                "name: pause-resume\n"
                "duration: 5\n"
                "faults: [{at: 2.0, pause: planning}, {at: 3.6, resume: planning}]\n"
                "modules: {MotionScript: {steps: [{at: 0.1, pose: stand}, {at: 4.0, pose: crouch}]}}\n");
  auto parallel = options(file.string());
  auto sequential = options(file.string());
  sequential.parallel = false;
  const auto reference = runSimulation(sequential);
  EXPECT_EQ(reference["final_motion"]["safeStance"], false);
  for (int i = 0; i < 5; ++i)
    EXPECT_EQ(runSimulation(parallel)["log_digest"], reference["log_digest"]) << i;
}
