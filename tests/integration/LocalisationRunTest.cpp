// Localisation through the whole program in the simulator: four robots walking their routes (RouteWalker),
// one of them picked up and put down elsewhere; it must find itself again, in truth perception (with
// occlusion, misses, tilt and false points) and in camera perception (rendered images through vision).

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "modules/app/SimRun.h"

using namespace splkit;
namespace fs = std::filesystem;

namespace {

const char* const kKidnapScenario = R"(name: localisation_kidnap
duration: 30
seed: 12
fidelity: kinematic
threads: bench/threads_localisation.yaml
game: {state: playing, half_seconds: 3600}
ball: {at: [-1.5, 0.5]}
teams:
  - number: 5
    robots:
      - {player: 2, at: [-2, 0, 0], pose: stand}
      - {player: 3, at: [-1, 2, -1.0], pose: stand}
      - {player: 4, at: [-1.5, -2, 1.0], pose: stand}
      - {player: 5, at: [-3, 1, 0.0], pose: stand}
modules:
  RouteWalker: {players: [2, 3, 4, 5], seed: 12, speed: 0.2}
  TruthPerception:
    percepts: {occlusion: true, miss_per_metre: 0.05, tilt_sigma: 0.01, false_rate: 0.05, confidence_per_metre: 0.1}
events:
  - {at: 12, robot: 1, kidnap: [-0.8, -1.5, 2.5]}
)";

nlohmann::json runKidnap(const std::string& perception) {
  const fs::path dir = fs::temp_directory_path() / "splkit-localisation-test";
  fs::create_directories(dir);
  const fs::path file = dir / "kidnap.yaml";
  std::ofstream(file) << kKidnapScenario;
  SimOptions o;
  o.configDir = SPLKIT_CONFIG_DIR;
  o.scenario = file.string();
  o.perception = perception;
  return runSimulation(o);
}

void expectRecovered(const nlohmann::json& s, const std::string& mode) {
  const nlohmann::json& loc = s["robots"][0]["localisation"];
  ASSERT_TRUE(loc.is_object()) << mode << ": no localisation section";
  // Found at the start (before the kidnap) ...
  EXPECT_GE(loc["filter"]["to_kalman"].get<int>(), 1) << mode;
  // ... and found again after it: back under 0.3 m and 15 degrees, held 1 s, within 10 s.
  const nlohmann::json& kidnap = loc["kidnaps"]["events"].at(0);
  ASSERT_TRUE(kidnap["recovery_s"].is_number()) << mode << ": not recovered " << loc["kidnaps"].dump();
  EXPECT_LT(kidnap["recovery_s"].get<double>(), 10.0) << mode;
  EXPECT_GE(loc["filter"]["to_particles"].get<int>(), 1) << mode << ": the Kalman filter never let go";
  // The teammates, never kidnapped, stay localised.
  for (std::size_t i = 1; i < s["robots"].size(); ++i)
    EXPECT_LT(s["robots"][i]["localisation"]["pose_rmse_m"].get<double>(), 0.3) << mode << " robot " << i;
}

}  // namespace

TEST(LocalisationRun, AKidnappedRobotFindsItselfInTruthPerception) {
  expectRecovered(runKidnap("truth"), "truth");
}

TEST(LocalisationRun, AKidnappedRobotFindsItselfInCameraPerception) {
  expectRecovered(runKidnap("camera"), "camera");
}
