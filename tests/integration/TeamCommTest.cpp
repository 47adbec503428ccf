// Team communication and the GameController link in lockstep runs: the modules, the simulated radio
// and the referee's budget, through the same path as `splkit sim`.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "modules/app/SimRun.h"

using namespace splkit;
namespace fs = std::filesystem;

namespace {

fs::path writeScenario(const std::string& name, const std::string& extra) {
  const fs::path dir = fs::temp_directory_path() / "splkit-teamcomm-test";
  fs::create_directories(dir);
  const fs::path file = dir / (name + ".yaml");
  std::ofstream(file) << "name: " << name << "\n"
                      << "duration: 40\n"
                         "seed: 5\n"
                         "fidelity: kinematic\n"
                         "game: {state: playing}\n"
                         "teams:\n"
                         "  - number: 5\n"
                         "    robots:\n"
                         "      - {player: 1, at: [-3.0, 0.0, 0.0]}\n"
                         "      - {player: 2, at: [-2.0, 1.0, 0.0]}\n"
                         "      - {player: 3, at: [-2.0, -1.0, 0.0]}\n"
                         "  - number: 12\n"
                         "    robots:\n"
                         "      - {player: 1, at: [3.0, 0.0, 3.1416]}\n"
                         "      - {player: 2, at: [2.0, 1.0, 3.1416]}\n"
                         "modules:\n"
                         "  MotionScript:\n"
                         "    steps:\n"
                         "      - {at: 0.5, pose: stand, duration: 1.0}\n"
                         "      - {at: 2.0, walk: [0.1, 0.0, 0.2]}\n"
                      << extra;
  return file;
}

nlohmann::json runTeamScenario(const fs::path& scenario, bool parallel = true) {
  SimOptions o;
  o.configDir = SPLKIT_CONFIG_DIR;
  o.scenario = scenario.string();
  o.parallel = parallel;
  return runSimulation(o);
}

const nlohmann::json* mate(const nlohmann::json& robot, int player) {
  for (const auto& m : robot["teammates"])
    if (m["player"] == player) return &m;
  return nullptr;
}

}  // namespace

TEST(TeamCommRun, TeammatesHearEachOtherAndTheGameControllerCountsTheBudget) {
  const auto s = runTeamScenario(writeScenario("talk", ""));
  EXPECT_EQ(s["module_errors"], 0);
  const auto& robots = s["robots"];
  ASSERT_EQ(robots.size(), 5u);
  for (const auto& r : robots) {
    const int team = r["team"].get<int>();
    // Every teammate, and nobody from the other team (another port), was heard, with its true pose.
    std::size_t expected = team == 0 ? 2 : 1;
    EXPECT_EQ(r["teammates"].size(), expected) << r.dump();
    for (const auto& m : r["teammates"]) {
      EXPECT_NE(m["player"], r["player"]);
      EXPECT_GT(m["last_heard"].get<double>(), 20.0);
    }
    EXPECT_GT(r["teamcomm"]["packetsReceived"].get<int>(), 0);
    EXPECT_LE(r["teamcomm"]["maxPacketBytes"].get<int>(), 128);
    EXPECT_GT(r["gamecontroller"]["accepted"].get<int>(), 60);  // 2 Hz for 40 s
    EXPECT_GT(r["gamecontroller"]["returnsSent"].get<int>(), 60);
  }
  // The pose a teammate reported is where that robot was (within a walk of 0.1 m/s since it sent).
  const auto* heard = mate(robots[0], 2);
  ASSERT_NE(heard, nullptr);
  EXPECT_NEAR((*heard)["pose"][0].get<double>(), robots[1]["final_pose"][0].get<double>(), 1.5);
  // The referee counted every counted packet of each team and took it from the budget it sends.
  for (int i = 0; i < 2; ++i) {
    const auto& t = s["teamcomm"]["teams"][static_cast<std::size_t>(i)];
    const int counted = t["packets_counted"].get<int>();
    EXPECT_GT(counted, 5);
    EXPECT_EQ(t["message_budget_left"].get<int>(), 1200 - counted);
    EXPECT_FALSE(t["illegal_communication"].get<bool>());
  }
  // What the robots were last told is within half a second of the referee's count.
  EXPECT_NEAR(robots[0]["game_packet"]["messageBudget"].get<double>(),
              s["teamcomm"]["teams"][0]["message_budget_left"].get<double>(), 3.0);
  EXPECT_GT(s["teamcomm"]["gc_returns_valid"].get<int>(), 5 * 60);
}

TEST(TeamCommRun, ASilentRobotIsNoLongerHeardAndTheOthersCarryOn) {
  const auto s = runTeamScenario(writeScenario("silent", "events:\n  - {at: 10, robot: 2, silent: true}\n"));
  const auto& robots = s["robots"];
  for (int r : {0, 2}) {
    const auto* two = mate(robots[static_cast<std::size_t>(r)], 2);
    ASSERT_NE(two, nullptr);
    EXPECT_LE((*two)["last_heard"].get<double>(), 10.1);
    const auto* other = mate(robots[static_cast<std::size_t>(r)], r == 0 ? 3 : 1);
    ASSERT_NE(other, nullptr);
    EXPECT_GT((*other)["last_heard"].get<double>(), 20.0);
  }
  EXPECT_GT(s["network"]["silenced"].get<int>(), 0);
  EXPECT_EQ(robots[1]["silent_at_end"], true);
  // Its radio is off, not its ears: it still hears its teammates and the GameController.
  EXPECT_GT(mate(robots[1], 1)->at("last_heard").get<double>(), 20.0);
}

TEST(TeamCommRun, LossCorruptionAndDuplicatesAreRejectedCountedAndDeterministic) {
  const auto file = writeScenario(
      "lossy",
      "network: {loss: 0.3, delay: 0.01, jitter: 0.05, duplicate: 0.2, reorder: 0.2, corrupt: 0.2}\n");
  const auto s = runTeamScenario(file);
  EXPECT_EQ(s["module_errors"], 0);
  EXPECT_GT(s["network"]["lost"].get<int>(), 0);
  EXPECT_GT(s["network"]["corrupted"].get<int>(), 0);
  std::uint64_t rejected = 0, gcRejected = 0;
  for (const auto& r : s["robots"]) {
    rejected += r["teamcomm"]["packetsRejected"].get<std::uint64_t>();
    gcRejected += r["gamecontroller"]["rejected"].get<std::uint64_t>();
    EXPECT_GT(r["teamcomm"]["packetsReceived"].get<int>(), 0);  // still heard through the noise
    EXPECT_EQ(r["game_packet"]["state"], "PLAYING");            // the last valid packet holds
  }
  EXPECT_GT(rejected, 0u);
  EXPECT_GT(gcRejected, 0u);
  // The radio's randomness is the run's seed: the same run again, on one OS thread, is identical.
  const auto again = runTeamScenario(file, false);
  EXPECT_EQ(again["log_digest"], s["log_digest"]);
  EXPECT_EQ(again["network"], s["network"]);
}

TEST(TeamCommRun, ANetworkSectionWithAnImpossibleValueIsAnErrorWithItsLine) {
  const auto file = writeScenario("bad", "network: {loss: 1.5}\n");
  try {
    runTeamScenario(file);
    FAIL() << "loss 1.5 accepted";
  } catch (const std::exception& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("bad.yaml:"), std::string::npos) << what;
    EXPECT_NE(what.find("loss"), std::string::npos) << what;
  }
}
