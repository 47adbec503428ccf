// Walking to a pose through the whole program (MotionScript's walk_to request, MotionEngine, WalkToMotion,
// the walk, the physics): the robot arrives by its odometry and stands, near the target by the ground truth
// (the bench, splkit bench walk, measures how near); kinematic bodies walk to poses too; a new target
// re-anchors; bad steps name their line.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "framework/Config.h"
#include "modules/app/SimRun.h"

using namespace splkit;
namespace fs = std::filesystem;

namespace {

nlohmann::json walkToRun(const std::string& name, const std::string& fidelity, const std::string& steps,
                         double duration = 20.0) {
  const fs::path dir = fs::temp_directory_path() / "splkit-walk-to-test";
  fs::create_directories(dir);
  const fs::path file = dir / (name + ".yaml");
  std::ofstream(file)
      << "name: " << name << "\nduration: " << duration << "\nseed: 3\nfidelity: " << fidelity
      << "\ngame: {referee: false}\nball: {at: [4.0, 2.5]}\n"
      << "teams:\n  - number: 5\n    robots: [{player: 1, at: [-3.0, 0.0, 0.0], pose: stand}]\n"
      << "modules:\n  MotionScript:\n    steps:\n      - {at: 0.3, pose: stand, duration: 0.5}\n"
      << steps;
  SimOptions o;
  o.configDir = SPLKIT_CONFIG_DIR;
  o.scenario = file.string();
  o.perception = "truth";
  return runSimulation(o);
}

// Where the robot ended (ground truth) against `target` (x, y, heading) in the frame it started in (at
// (-3, 0) facing +x, the ball out of the way).
struct Miss {
  double distance, heading;
};
Miss missed(const nlohmann::json& s, double x, double y, double theta) {
  const auto& p = s["robots"][0]["final_pose"];
  return {std::hypot(p[0].get<double>() + 3.0 - x, p[1].get<double>() - y),
          std::abs(std::remainder(p[2].get<double>() - theta, 2.0 * M_PI))};
}

}  // namespace

TEST(WalkToPose, TheDynamicNaoWalksToAPoseAndStands) {
  const auto s = walkToRun("walk_to_dynamic", "dynamic", "      - {at: 1.0, walk_to: [0.8, 0.3, 1.0]}\n");
  const auto& m = s["robots"][0]["final_motion"];
  EXPECT_EQ(s["falls"], 0);
  EXPECT_TRUE(m["walkToArrived"].get<bool>()) << m;
  EXPECT_EQ(m["walkToId"], 2);
  EXPECT_FALSE(m["walking"].get<bool>());
  // By its own odometry it is there; by the ground truth within what the odometry drifts over 0.85 m.
  EXPECT_LT(std::hypot(m["walkToRemaining"][0].get<double>(), m["walkToRemaining"][1].get<double>()), 0.04);
  const Miss miss = missed(s, 0.8, 0.3, 1.0);
  EXPECT_LT(miss.distance, 0.15);
  EXPECT_LT(miss.heading, 0.15);
}

TEST(WalkToPose, AKinematicBodyWalksToAPoseAndANewTargetReanchors) {
  // Half a metre ahead turned left, then (robot frame of then) back to where it started.
  const auto s = walkToRun("walk_to_kinematic", "kinematic",
                           "      - {at: 1.0, walk_to: [0.5, 0.0, 1.57]}\n"
                           "      - {at: 12.0, walk_to: [0.0, 0.5, -1.57]}\n",
                           24.0);
  const auto& m = s["robots"][0]["final_motion"];
  EXPECT_TRUE(m["walkToArrived"].get<bool>()) << m;
  EXPECT_EQ(m["walkToId"], 3);
  const Miss miss = missed(s, 0.0, 0.0, 0.0);
  EXPECT_LT(miss.distance, 0.1);
  EXPECT_LT(miss.heading, 0.1);
}

TEST(WalkToPose, ABadWalkToStepNamesItsLine) {
  for (const std::string step : {"{at: 1.0, walk_to: [0.5, 0.0]}", "{at: 1.0, walk_to: [0.5, 0.0, 9.0]}",
                                 "{at: 1.0, walk_to: [0.5, 0.0, 0.0], walk: [0.1, 0, 0]}"}) {
    try {
      walkToRun("walk_to_bad", "dynamic", "      - " + step + "\n", 1.0);
      ADD_FAILURE() << "accepted " << step;
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find("walk_to_bad.yaml:"), std::string::npos) << e.what();
    }
  }
}
