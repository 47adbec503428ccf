// The walk, fall protection and get-ups on the dynamic simulated NAO, through the whole program.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "modules/app/SimRun.h"

using namespace splkit;
namespace fs = std::filesystem;

namespace {

nlohmann::json run(const std::string& name, const std::string& text) {
  const fs::path dir = fs::temp_directory_path() / "splkit-walk-test";
  fs::create_directories(dir);
  const fs::path file = dir / (name + ".yaml");
  std::ofstream(file) << text;
  SimOptions o;
  o.configDir = SPLKIT_CONFIG_DIR;
  o.scenario = file.string();
  return runSimulation(o);
}

std::string oneRobot(const std::string& name, double duration, const std::string& robot,
                     const std::string& steps) {
  return "name: " + name + "\nduration: " + std::to_string(duration) +
         "\nseed: 5\nfidelity: dynamic\ngame: {referee: false}\nteams:\n  - number: 5\n    robots: [" +
         robot + "]\nmodules:\n  MotionScript:\n    steps:\n" + steps;
}

}  // namespace

TEST(Walk, AShortWalkForwardEndsWhereTheOdometrySays) {
  const auto s =
      run("walk_forward", oneRobot("walk_forward", 9.0, "{player: 1, at: [-2.0, 0.0, 0.0], pose: stand}",
                                   "      - {at: 0.3, walk: [0.2, 0.0, 0.0]}\n"
                                   "      - {at: 7.5, pose: stand, duration: 0.5}\n"));
  const auto& r = s["robots"][0];
  EXPECT_EQ(r["falls"], 0);
  EXPECT_FALSE(r["fallen_at_end"].get<bool>());
  ASSERT_TRUE(r.contains("odometry")) << r.dump();
  const auto& odo = r["odometry"];
  const double walked = odo["truth"][0].get<double>();
  // About 7 s at 0.2 m/s, less the start and the ramp; the robot really went forward ...
  EXPECT_GT(walked, 0.8) << odo.dump();
  EXPECT_LT(std::abs(odo["truth"][1].get<double>()), 0.25) << odo.dump();
  // ... and the odometry says where to, within an eighth of the distance (calibrated for the carpet's
  // slip, it is off by a few per cent of straight walks: docs/motion.md).
  EXPECT_LT(odo["position_error"].get<double>(), 0.125 * odo["path_length"].get<double>()) << odo.dump();
  EXPECT_EQ(r["motion"]["mode"], "pose") << r["motion"].dump();  // stopped and standing
}

TEST(Walk, ARobotPushedOverIsSeenFallingFallsSafelyAndGetsUp) {
  for (const char* direction : {"front", "back"}) {
    const std::string name = std::string("pushed_") + direction;
    // A get-up from the front works at the first attempt about 2 times in 5 (seeds 5-9, with or without
    // head control; issue 23 makes it reliable): the run leaves time for a second attempt.
    const auto s = run(name, oneRobot(name, 70.0, "{player: 1, at: [-2.0, 0.0, 0.0], pose: stand}",
                                      "      - {at: 0.3, walk: [0.1, 0.0, 0.0]}\n"
                                      "      - {at: 3.5, pose: stand, duration: 0.5}\n") +
                                 "events:\n  - {at: 3.0, robot: 1, fall: " + direction + "}\n");
    const auto& r = s["robots"][0];
    // The ground truth saw it fall once; motion saw it coming (before or as it fell) ...
    EXPECT_EQ(r["falls"], 1) << direction;
    EXPECT_EQ(r["motion"]["falls"], 1) << direction << r["motion"].dump();
    // ... and it is standing again at the end, back in a pose, the detector upright.
    EXPECT_FALSE(r["fallen_at_end"].get<bool>()) << direction;
    EXPECT_EQ(r["motion"]["mode"], "pose") << direction << r["motion"].dump();
    EXPECT_EQ(r["motion"]["fallState"], "upright") << direction << r["motion"].dump();
  }
}
