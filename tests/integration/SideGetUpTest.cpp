// Lying on a side: the placement, and the whole program getting up from it (MotionEngine's fall engine
// rolls the robot onto its back with getup_side, then gets up from the back); the run's events time it.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "modules/app/SimRun.h"
#include "modules/sim/SimRobot.h"
#include "tests/unit/modules/sim/SimRig.h"

using namespace splkit;
namespace fs = std::filesystem;

TEST(SideLying, TheRobotLiesOnTheSideItIsPutOn) {
  test::SimRig rig;
  for (const SimLying lying : {SimLying::Left, SimLying::Right}) {
    SimWorld world(rig.field);
    SimRobotPlacement p{{0.5, 1.0}, 0.7, "stand"};
    p.lying = lying;
    p.stiffness = 0.2f;
    SimRobot nao(world, rig.robot, p);
    const Eigen::Matrix3d R = nao.torsoPose().linear();
    // On the left side the torso's left (its y axis) points into the ground; on the right, up.
    EXPECT_NEAR(R(2, 1), lying == SimLying::Left ? -1.0 : 1.0, 1e-6);
    EXPECT_TRUE(nao.fallen());
  }
}

TEST(SideLying, TheRobotGetsUpFromEitherSide) {
  const fs::path dir = fs::temp_directory_path() / "splkit-side-getup-test";
  fs::create_directories(dir);
  for (const char* side : {"left", "right"}) {
    SCOPED_TRACE(side);
    const fs::path file = dir / (std::string(side) + ".yaml");
    std::ofstream(file)
        << "name: side\nduration: 40\nseed: 7\nfidelity: dynamic\ngame: {referee: false}\n"
        << "ball: {at: [4.0, 2.5]}\nteams:\n  - number: 5\n    robots: [{player: 1, at: [0.3, "
           "-0.2, 1.1], lying: "
        << side << "}]\n";
    SimOptions o;
    o.configDir = SPLKIT_CONFIG_DIR;
    o.scenario = file.string();
    o.perception = "truth";
    const nlohmann::json s = runSimulation(o);
    const auto& r = s["robots"][0];
    EXPECT_FALSE(r["fallen_at_end"].get<bool>());
    EXPECT_EQ(r["final_motion"]["mode"], "pose");
    EXPECT_EQ(r["final_motion"]["fallState"], "upright");
    double stoodUp = -1.0;
    for (const auto& e : s["events"])
      if (e["event"] == "stood_up") stoodUp = e["time"].get<double>();
    // Rolled onto the back, then up from there (the bench times it: getup_side_s).
    EXPECT_GT(stoodUp, 5.0);
    EXPECT_LT(stoodUp, 38.0);
  }
}
