// Team-NUST's "reach the goal" experiment (SPEC.md 7.5) in the simulator: three robots with the hybrid
// allocator over TeamComm and the simulated radio, AHP picking the winner, a scripted failure of the
// winner and the take-over by the second-best, and the plots and event log of the run.

#include <gtest/gtest.h>

#include <filesystem>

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

std::vector<nlohmann::json> eventsOf(const nlohmann::json& summary, const std::string& kind) {
  std::vector<nlohmann::json> r;
  for (const auto& e : summary["allocation"]["events"]) {
    if (e["event"] == kind) r.push_back(e);
  }
  return r;
}

}  // namespace

TEST(AllocationScenario, WinnerGoesSilentAndTheSecondBestByAhpCompletesTheTask) {
  const auto s = runSimulation(options("reach_goal"));
  EXPECT_EQ(s["module_errors"], 0);
  const auto& decisions = s["allocation"]["decisions"];
  ASSERT_GE(decisions.size(), 1u);
  const auto& first = decisions[0];
  EXPECT_EQ(first["winner"], 3) << "time first: the nearest, fastest robot";
  const double f1 = first["fitness"]["1"], f2 = first["fitness"]["2"], f3 = first["fitness"]["3"];
  EXPECT_GT(f3, f2);
  EXPECT_GT(f2, f1) << "robot 2 is second-best";
  // Robot 3 goes silent at 10 s; robot 2 notices and takes over within gamma plus an acknowledgement.
  const auto failures = eventsOf(s, "failure");
  ASSERT_FALSE(failures.empty());
  EXPECT_EQ(failures[0]["robot"], 3);
  EXPECT_EQ(failures[0]["detail"], "holder silent");
  const double noticed = failures[0]["time"];
  EXPECT_GT(noticed, 10.0);
  EXPECT_LT(noticed, 10.0 + 3.5 + 1.5);
  bool takenBy2 = false;
  for (const auto& e : eventsOf(s, "take"))
    takenBy2 |= e["robot"] == 2 && e["time"].get<double>() >= noticed;
  EXPECT_TRUE(takenBy2);
  const auto done = eventsOf(s, "completion");
  ASSERT_FALSE(done.empty());
  EXPECT_EQ(done[0]["robot"], 2) << "the second-best reached the goal";
  // Robot 2 walked to the goal.
  EXPECT_NEAR(s["robots"][1]["final_pose"][0].get<double>(), 3.5, 0.4);
}

TEST(AllocationScenario, WinnerStuckButTalkingIsReplacedForMakingNoProgress) {
  const auto s = runSimulation(options("reach_goal_stuck"));
  const auto failures = eventsOf(s, "failure");
  ASSERT_FALSE(failures.empty());
  EXPECT_EQ(failures[0]["robot"], 3);
  EXPECT_EQ(failures[0]["detail"], "holder makes no progress");
  const auto done = eventsOf(s, "completion");
  ASSERT_FALSE(done.empty());
  EXPECT_EQ(done[0]["robot"], 2);
}

TEST(AllocationScenario, WinnerStopsAltogetherAndTheSecondBestCompletesTheTask) {
  const auto s = runSimulation(options("reach_goal_stop"));
  const auto failures = eventsOf(s, "failure");
  ASSERT_FALSE(failures.empty());
  EXPECT_EQ(failures[0]["robot"], 3);
  EXPECT_EQ(failures[0]["detail"], "holder silent");
  const auto done = eventsOf(s, "completion");
  ASSERT_FALSE(done.empty());
  EXPECT_EQ(done[0]["robot"], 2);
  // Robot 3 stood where it stopped (its watchdog took the safe pose), far from the goal.
  EXPECT_LT(s["robots"][2]["final_pose"][0].get<double>(), 2.5);
}

TEST(AllocationScenario, AnotherTaskNaturePicksAnotherRobot) {
  const auto s = runSimulation(options("reach_goal_energy"));
  ASSERT_GE(s["allocation"]["decisions"].size(), 1u);
  EXPECT_EQ(s["allocation"]["decisions"][0]["winner"], 2) << "energy first: the most frugal robot";
  EXPECT_TRUE(eventsOf(s, "failure").empty()) << "nobody fails, nobody is replaced";
  const auto done = eventsOf(s, "completion");
  ASSERT_FALSE(done.empty());
  EXPECT_EQ(done[0]["robot"], 2);
}

TEST(AllocationScenario, RunWritesThePlotsAndIsDeterministic) {
  const fs::path dir = fs::temp_directory_path() / "splkit-allocation-scenario";
  fs::remove_all(dir);
  auto o = options("reach_goal");
  o.pictures = dir;
  const auto a = runSimulation(o);
  ASSERT_TRUE(a.contains("pictures"));
  for (const char* f : {"allocation_progress.png", "allocation_subsumption.png", "allocation_fitness.png"}) {
    EXPECT_TRUE(fs::exists(dir / f)) << f;
    EXPECT_GT(fs::file_size(dir / f), 1000u) << f;
  }
  auto b = options("reach_goal");
  b.parallel = false;
  const auto c = runSimulation(b);
  EXPECT_EQ(a["log_digest"], c["log_digest"]);
  EXPECT_EQ(a["allocation"]["events"], c["allocation"]["events"]);
}
