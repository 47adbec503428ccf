// Short lockstep scenarios through the same path as `splkit sim`.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "framework/Config.h"
#include "modules/app/SimRun.h"

using namespace splkit;
namespace fs = std::filesystem;

namespace {

SimOptions simOptions(const std::string& scenario) {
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

TEST(SimRun, StandScenarioRunsTheRobotOnTheDynamicBodyAndReportsIt) {
  const auto s = runSimulation(simOptions("stand"));
  EXPECT_EQ(s["scenario"], "stand");
  EXPECT_DOUBLE_EQ(s["sim_seconds"].get<double>(), 7.992);  // 666 body cycles of 12 ms
  EXPECT_EQ(s["physics"], true);
  EXPECT_EQ(s["fidelity"], "dynamic");
  EXPECT_NE(s["body"].get<std::string>().find("dynamic"), std::string::npos);
  EXPECT_EQ(s["module_errors"], 0);
  EXPECT_EQ(s["falls"], 0);
  const auto& r = s["robots"][0];
  EXPECT_EQ(r["final_motion"]["pose"], "crouch");
  EXPECT_FLOAT_EQ(r["final_motion"]["progress"].get<float>(), 1.0f);
  for (const char* key :
       {"seed", "wall_seconds", "rtf", "log_digest", "ball_distance_m", "score", "state_timeline"})
    EXPECT_TRUE(s.contains(key)) << key;
  // action at 12 ms and planning at 30 Hz over 7.992 s
  EXPECT_EQ(r["threads"][0]["name"], "action");
  EXPECT_EQ(r["threads"][0]["cycles"], 667);  // t = 0 .. 7.992
  EXPECT_EQ(r["threads"][1]["cycles"], 240);  // t = 0 .. 7.9667
  // Standing in place: it stays near where it was put.
  EXPECT_NEAR(r["final_pose"][0].get<double>(), -1.0, 0.05);
}

TEST(SimRun, SameSeedSameDigestWhetherThreadsRunInParallelOrNot) {
  auto a = simOptions("stand");
  auto b = simOptions("stand");
  b.parallel = false;
  const auto ra = runSimulation(a);
  const auto rb = runSimulation(b);
  const auto rc = runSimulation(a);
  EXPECT_EQ(ra["log_digest"], rb["log_digest"]);
  EXPECT_EQ(ra["log_digest"], rc["log_digest"]);
}

TEST(SimRun, AnotherSeedChangesTheDigest) {
  auto a = simOptions("stand");
  auto b = simOptions("stand");
  b.seed = 99;  // the sensor noise differs
  EXPECT_NE(runSimulation(a)["log_digest"], runSimulation(b)["log_digest"]);
}

TEST(SimRun, WatchdogScenarioTakesTheSafeStanceAfterPlanningStops) {
  const auto s = runSimulation(simOptions("watchdog"));
  const auto& r = s["robots"][0];
  EXPECT_EQ(r["final_motion"]["safeStance"], true);
  EXPECT_EQ(r["final_motion"]["pose"], "crouch");
  EXPECT_GT(r["threads"][1]["skipped"].get<int>(), 100);
  ASSERT_EQ(s["events"].size(), 1u);
  EXPECT_EQ(s["events"][0]["event"], "pause robot 1 planning");
  EXPECT_EQ(s["falls"], 0);
}

TEST(SimRun, KinematicRobotWalksAtTheCommandedVelocityLessSlip) {
  const auto file = writeTemp("walk-straight.yaml",
                              "name: walk-straight\n"
                              "duration: 12\n"
                              "fidelity: kinematic\n"
                              "game: {referee: false}\n"
                              "kinematic: {velocity_noise: 0.05, slip: 0.1}\n"
                              "teams: [{robots: [{player: 1, at: [-3, 0, 0]}]}]\n"
                              "modules: {MotionScript: {steps: [{at: 1.0, walk: [0.2, 0, 0]}, "
                              "{at: 11.0, walk: [0, 0, 0]}]}}\n");
  const auto s = runSimulation(simOptions(file.string()));
  const auto& pose = s["robots"][0]["final_pose"];
  // 10 s at 0.2 m/s, 10 % lost to slip: 1.8 m (the speed noise averages out over 800 cycles).
  EXPECT_NEAR(pose[0].get<double>() + 3.0, 1.8, 0.1);
  EXPECT_NEAR(pose[1].get<double>(), 0.0, 1e-9);
  EXPECT_EQ(s["robots"][0]["final_motion"]["walkVelocity"][0], 0.0);
}

TEST(SimRun, ScriptedFailuresHappenWhenTheScenarioSays) {
  const auto s = runSimulation(simOptions("failures"));
  EXPECT_EQ(s["robots"][1]["silent_at_end"], true);
  EXPECT_EQ(s["robots"][2]["falls"], 1);
  EXPECT_EQ(s["falls"], 1);
  // Kidnapped to (1, 2) facing +y at 40 s, then walked on at 0.1 m/s (less slip) for 10 s.
  const auto& p = s["robots"][0]["final_pose"];
  EXPECT_NEAR(p[0].get<double>(), 1.0, 0.02);
  EXPECT_GT(p[1].get<double>(), 2.7);
  EXPECT_LT(p[1].get<double>(), 3.0);
  bool sawFallen = false;
  for (const auto& e : s["events"])
    sawFallen = sawFallen || (e["event"] == "fallen" && e["robot"] == 3);
  EXPECT_TRUE(sawFallen);
}

TEST(SimRun, TheRefereeRunsTheGameAndEveryRobotReceivesItsPackets) {
  const auto s = runSimulation(simOptions("lineup"));
  ASSERT_EQ(s["robots"].size(), 14u);
  std::vector<std::string> states;
  for (const auto& e : s["state_timeline"])
    states.push_back(e["state"]);
  EXPECT_EQ(states, (std::vector<std::string>{"INITIAL", "READY", "SET", "PLAYING"}));
  for (const auto& r : s["robots"])
    EXPECT_EQ(r["game_packet"]["state"], "PLAYING");
  EXPECT_EQ(s["score"], nlohmann::json::array({0, 0}));
}

TEST(SimRun, ManyRobotsAreDeterministicInParallelAndSequentialRuns) {
  auto a = simOptions("failures");
  auto b = simOptions("failures");
  b.parallel = false;
  a.duration = b.duration = 35.0;
  EXPECT_EQ(runSimulation(a)["log_digest"], runSimulation(b)["log_digest"]);
}

TEST(SimRun, MissingScenarioFileIsAnErrorNamingIt) {
  try {
    runSimulation(simOptions("/nonexistent/dir/nothing.yaml"));
    FAIL() << "expected an error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/dir/nothing.yaml"), std::string::npos) << e.what();
  }
}

TEST(SimRun, UnknownScenarioNameListsTheBuiltInOnes) {
  try {
    runSimulation(simOptions("no-such-scenario"));
    FAIL() << "expected an error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("stand"), std::string::npos) << e.what();
  }
}

TEST(SimRun, MalformedScenarioYamlNamesFileAndLine) {
  const auto file = writeTemp("broken.yaml", "name: broken\nduration: 3\nmodules: {MotionScript: [\n");
  try {
    runSimulation(simOptions(file.string()));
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
                              "  MotionEngine:\n"
                              "    stiffness: 3.5\n");
  try {
    runSimulation(simOptions(file.string()));
    FAIL() << "expected an error";
  } catch (const ConfigError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(file.string() + ":5:"), std::string::npos) << what;
    EXPECT_NE(what.find("stiffness"), std::string::npos) << what;
  }
}

// The walk's parameters are one section (MotionEngine walk:, every WalkParameters field): a scenario's value
// reaches the walk engine, and one outside its range names its line.
TEST(SimRun, WalkParametersInAScenarioReachTheWalkAndBadOnesNameTheirLine) {
  auto scenario = [](const std::string& walk) {
    return "name: walkparam\nduration: 5\nseed: 4\nfidelity: dynamic\ngame: {referee: false}\n"
           "teams:\n  - number: 5\n    robots: [{player: 1, at: [-3.0, 0.0, 0.0], pose: stand}]\n"
           "modules:\n  MotionEngine:\n    walk: {" +
           walk +
           "}\n  MotionScript:\n    steps:\n      - {at: 0.5, pose: stand, duration: 0.5}\n"
           "      - {at: 1.5, walk: [0.2, 0.0, 0.0]}\n";
  };
  auto forward = [](const nlohmann::json& s) { return s["robots"][0]["final_pose"][0].get<double>() + 3.0; };
  const double normal =
      forward(runSimulation(simOptions(writeTemp("walknormal.yaml", scenario("")).string())));
  const double slow =
      forward(runSimulation(simOptions(writeTemp("walkslow.yaml", scenario("max_forward: 0.05")).string())));
  EXPECT_GT(normal, 0.3);  // 3.5 s at up to 0.2 m/s
  EXPECT_LT(slow, 0.5 * normal);
  const auto bad = writeTemp("walkbad.yaml", scenario("step_height: 0.5"));
  try {
    runSimulation(simOptions(bad.string()));
    FAIL() << "expected an error";
  } catch (const ConfigError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(bad.string() + ":11:"), std::string::npos) << what;
    EXPECT_NE(what.find("step_height = 0.5 is outside [0, 0.08]"), std::string::npos) << what;
  }
}

TEST(SimRun, UnknownScenarioKeyIsRejectedWithASuggestion) {
  const auto file = writeTemp("typo.yaml", "name: typo\nduraton: 1\n");
  try {
    runSimulation(simOptions(file.string()));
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
                "events: [{at: 2.0, robot: 1, pause: planning}, {at: 3.6, robot: 1, resume: planning}]\n"
                "modules: {MotionScript: {steps: [{at: 0.1, pose: stand}, {at: 4.0, pose: crouch}]}}\n");
  auto parallel = simOptions(file.string());
  auto sequential = simOptions(file.string());
  sequential.parallel = false;
  const auto reference = runSimulation(sequential);
  EXPECT_EQ(reference["robots"][0]["final_motion"]["safeStance"], false);
  for (int i = 0; i < 5; ++i)
    EXPECT_EQ(runSimulation(parallel)["log_digest"], reference["log_digest"]) << i;
}

TEST(SimRun, ScenarioMistakesAreErrorsWithFileAndLine) {
  struct Case {
    const char* text;
    const char* line;
    const char* says;
  };
  const Case cases[] = {
      {"name: x\nfidelity: fast\n", ":2:", "dynamic or kinematic"},
      {"name: x\nteams: [{robots: [{player: 1, at: [0, 0, 0]}]}]\nevents:\n  - {at: 1, robot: 2, fall: "
       "front}\n",
       ":4:", "robot 2 does not exist"},
      {"name: x\nteams:\n  - robots:\n    - {player: 1, at: [0, 0, 0]}\n    - {player: 1, at: [1, 0, 0]}\n",
       ":5:", "listed twice"},
      {"name: x\nevents:\n  - {at: 1, robot: 1, fall: front, kidnap: [0, 0, 0]}\n", ":3:", "exactly one"},
      {"name: x\nevents:\n  - {at: 1, robot: 1, fall: sideways}\n", ":3:", "front, back, left or right"},
      {"name: x\nevents:\n  - {at: 1, robot: 1, kidnap: [0, 0]}\n", ":3:", "[x, y, yaw]"},
      {"name: x\ngame: {state: halftime}\n", ":2:", "unknown game state"},
      {"name: x\nteams:\n  - robots:\n    - {player: 1, at: [0, 0, 0]}\n    - {player: 2, at: [0.1, 0, 0]}\n",
       ":5:", "closer than 0.3 m"},
      {"name: x\nevents:\n  - {at: 1, robot: 1, penalize: shouting}\n", ":3:", "unknown penalty"},
  };
  int i = 0;
  for (const auto& c : cases) {
    const auto file = writeTemp("bad" + std::to_string(i++) + ".yaml", c.text);
    try {
      runSimulation(simOptions(file.string()));
      ADD_FAILURE() << "expected an error for:\n" << c.text;
    } catch (const ConfigError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(file.string() + c.line), std::string::npos) << what;
      EXPECT_NE(what.find(c.says), std::string::npos) << what;
    }
  }
}

TEST(SimRun, APenalisedRobotLeavesTheFieldAndComesBackAfterItsPenalty) {
  const auto file = writeTemp("penalty.yaml",
                              "name: penalty\n"
                              "fidelity: kinematic\n"
                              "game: {state: playing, penalty_seconds: 10}\n"
                              "teams: [{robots: [{player: 2, at: [-2, 1, 0]}]}]\n"
                              "events: [{at: 1, robot: 1, penalize: pushing}]\n"
                              "modules: {MotionScript: {steps: [{at: 0.1, walk: [0.05, 0, 0]}]}}\n");
  auto o = simOptions(file.string());
  o.duration = 5.0;
  const auto during = runSimulation(o);
  const auto& r = during["robots"][0];
  EXPECT_EQ(r["penalized_at_end"], true);
  EXPECT_EQ(r["game_packet"]["penalty"], 2);  // PENALTY_SPL_PLAYER_PUSHING, as its memory received it
  EXPECT_GT(std::abs(r["final_pose"][1].get<double>()), 3.0);  // beside the field
  o.duration = 14.0;
  const auto after = runSimulation(o);
  const auto& back = after["robots"][0];
  EXPECT_EQ(back["penalized_at_end"], false);
  EXPECT_EQ(back["game_packet"]["penalty"], 0);
  EXPECT_LT(std::abs(back["final_pose"][1].get<double>()), 3.0);  // on the field again
}

TEST(SimRun, PhysicsThreadsDoNotChangeADynamicRun) {
  // Robots that touch each other (one reaches into its neighbour, one falls onto another), the ball
  // rolling into a robot, a kidnap: the islands that merge and split are what the threads share.
  const auto file = writeTemp("threads.yaml",
                              "name: threads\n"
                              "duration: 3\n"
                              "seed: 3\n"
                              "fidelity: dynamic\n"
                              "game: {state: playing}\n"
                              "ball: {at: [-1.8, 0.05], velocity: [1.5, 0.0]}\n"
                              "teams:\n"
                              "  - number: 5\n"
                              "    robots:\n"
                              "      - {player: 1, at: [-1.0, 0.0, 0.0], pose: stand}\n"
                              "      - {player: 2, at: [-1.0, 0.3, -1.5708], pose: stand}\n"
                              "      - {player: 3, at: [1.0, 0.0, 0.0], pose: stand}\n"
                              "      - {player: 4, at: [2.0, 1.0, 0.0], pose: stand}\n"
                              "      - {player: 5, at: [1.35, 0.0, 3.1416], pose: stand}\n"
                              "events:\n"
                              "  - {at: 1.0, robot: 3, fall: front}\n"
                              "  - {at: 2.0, robot: 4, kidnap: [2.0, -1.0, 0.0]}\n"
                              "modules:\n"
                              "  MotionScript:\n"
                              "    steps:\n"
                              "      - {at: 0.5, pose: reach, duration: 0.5}\n"
                              "      - {at: 2.0, pose: stand, duration: 0.5}\n");
  auto one = simOptions(file.string());
  one.parallel = false;
  const auto reference = runSimulation(one);
  // The interactions happened: the ball stopped at robot 1, robot 3 fell and took robot 5 down.
  EXPECT_LT(reference["ball_distance_m"].get<double>(), 2.0);
  EXPECT_EQ(reference["falls"], 2);
  for (int threads : {2, 3}) {
    auto many = simOptions(file.string());
    many.parallel = false;
    many.physicsThreads = threads;
    const auto run = runSimulation(many);
    EXPECT_EQ(run["physics_threads"], threads);
    EXPECT_EQ(run["log_digest"], reference["log_digest"]) << threads << " threads";
  }
}

TEST(SimRun, AKickEventRollsTheBallFromWhereItLies) {
  // Two kicks of 1 m/s: each rolls the ball about v^2 / (2 * 0.33 m/s^2) = 1.5 m on from where the last
  // one left it, first along x, then along y. A ball event would have put it somewhere instead.
  const auto file = writeTemp("kick.yaml",
                              "name: kick\n"
                              "fidelity: kinematic\n"
                              "ball: {at: [1, 0]}\n"
                              "teams: [{robots: [{player: 2, at: [-3, 2, 0]}]}]\n"
                              "events: [{at: 1, kick: [1.0, 0]}, {at: 7, kick: [0, 1.0]}]\n");
  auto o = simOptions(file.string());
  o.duration = 14.0;
  const auto s = runSimulation(o);
  const auto end = s["ball_final"];
  EXPECT_NEAR(end[0].get<double>(), 2.5, 0.3);
  EXPECT_NEAR(end[1].get<double>(), 1.5, 0.3);
  EXPECT_NEAR(s["ball_distance_m"].get<double>(), 3.0, 0.5);
}

TEST(SimRun, AKickToAPlaceRollsTheBallToRestThere) {
  const auto file = writeTemp("kickto.yaml",
                              "name: kickto\n"
                              "fidelity: kinematic\n"
                              "ball: {at: [1, 0]}\n"
                              "teams: [{robots: [{player: 2, at: [-3, 2, 0]}]}]\n"
                              "events: [{at: 1, kick_to: [3, -1.5]}, {at: 9, kick_to: [0, -2]}]\n");
  auto o = simOptions(file.string());
  o.duration = 16.0;
  const auto s = runSimulation(o);
  EXPECT_NEAR(s["ball_final"][0].get<double>(), 0.0, 0.15);
  EXPECT_NEAR(s["ball_final"][1].get<double>(), -2.0, 0.15);
  EXPECT_NEAR(s["ball_distance_m"].get<double>(), std::hypot(2.0, 1.5) + std::hypot(3.0, 0.5), 0.3);
}
