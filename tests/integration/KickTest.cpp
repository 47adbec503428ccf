// The kick engine on the dynamic simulated NAO, through the whole program (MotionScript's kick request,
// MotionEngine, KickMotion, the physics): the ball goes toward the target, a kick out of reach is refused
// with the alignment, a walking robot stops before it kicks from the stand, and an in-walk kick is made
// without stopping.

#include <gtest/gtest.h>

#include <Eigen/Core>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <utility>
#include <vector>

#include "framework/Config.h"
#include "modules/app/SimRun.h"

using namespace splkit;
namespace fs = std::filesystem;

namespace {

// One NAO at (-1, 0) facing +x, the ball at `ball` in its robot frame, one scripted step after standing.
nlohmann::json kickRun(const std::string& name, const Eigen::Vector2d& ball, const std::string& step,
                       double duration = 8.0) {
  const fs::path dir = fs::temp_directory_path() / "splkit-kick-test";
  fs::create_directories(dir);
  const fs::path file = dir / (name + ".yaml");
  std::ofstream(file)
      << "name: " << name << "\nduration: " << duration
      << "\nseed: 5\nfidelity: dynamic\ngame: {referee: false}\n"
      << "ball: {at: [" << ball.x() - 1.0 << ", " << ball.y() << "]}\n"
      << "teams:\n  - number: 5\n    robots: [{player: 1, at: [-1.0, 0.0, 0.0], pose: stand}]\n"
      << "modules:\n  MotionScript:\n    steps:\n      - {at: 0.3, pose: stand, duration: 0.5}\n"
      << step;
  SimOptions o;
  o.configDir = SPLKIT_CONFIG_DIR;
  o.scenario = file.string();
  o.perception = "truth";
  return runSimulation(o);
}

// Where the ball went from `from` (robot frame of the robot at (-1, 0)): distance and direction.
Eigen::Vector2d ballMoved(const nlohmann::json& s, const Eigen::Vector2d& from) {
  const Eigen::Vector2d end(s["ball_final"][0].get<double>() + 1.0, s["ball_final"][1].get<double>());
  return end - from;
}

}  // namespace

TEST(Kick, AForwardKickSendsTheBallTowardItsTarget) {
  const Eigen::Vector2d ball(0.199, 0.05);  // in front of the left foot
  const auto s =
      kickRun("kick_forward", ball, "      - {at: 2.0, kick: {ball: [0.199, 0.05], target: [1.2, 0.05]}}\n");
  const auto& m = s["robots"][0]["final_motion"];
  EXPECT_EQ(s["falls"], 0);
  EXPECT_EQ(m["kicks"], 1);
  EXPECT_EQ(m["kickRefusal"], "");
  const Eigen::Vector2d d = ballMoved(s, ball);
  // Asked for 1 m; the bench (splkit bench kick) measures how close: here, that it went and where.
  EXPECT_GT(d.norm(), 0.5) << d.transpose();
  EXPECT_LT(d.norm(), 2.5) << d.transpose();
  EXPECT_LT(std::abs(std::atan2(d.y(), d.x())), 8.0 * M_PI / 180) << d.transpose();
}

TEST(Kick, ABallOutOfReachIsRefusedWithTheAlignmentAndStaysPut) {
  const Eigen::Vector2d ball(0.6, 0.05);
  const auto s =
      kickRun("kick_far", ball, "      - {at: 2.0, kick: {ball: [0.6, 0.05], target: [2.0, 0.05]}}\n");
  const auto& m = s["robots"][0]["final_motion"];
  EXPECT_EQ(m["kicks"], 0);
  EXPECT_EQ(m["kickId"], 2);
  EXPECT_NE(m["kickRefusal"].get<std::string>().find("reach"), std::string::npos) << m["kickRefusal"];
  EXPECT_GT(m["kickAlignment"][0].get<double>(), 0.3);  // walk about 40 cm forward first
  EXPECT_LT(s["ball_distance_m"].get<double>(), 0.01);
  EXPECT_EQ(s["falls"], 0);
}

TEST(Kick, AWalkingRobotStopsAndThenKicks) {
  // Walking on the spot, then the kick request: the walk comes to a stop, the robot settles in the stand
  // (up to 1.5 s), the kick plays (up to 2.6 s): 10 s in all.
  const Eigen::Vector2d ball(0.199, 0.05);
  const auto s = kickRun("kick_walking", ball,
                         "      - {at: 1.0, walk: [0.0, 0.0, 0.0]}\n"
                         "      - {at: 3.0, kick: {ball: [0.199, 0.05], target: [1.2, 0.05], foot: left}}\n",
                         10.0);
  const auto& m = s["robots"][0]["final_motion"];
  EXPECT_EQ(s["falls"], 0);
  EXPECT_EQ(m["kicks"], 1) << m;
  EXPECT_GT(s["ball_distance_m"].get<double>(), 0.3);
}

TEST(Kick, AnInWalkKickIsMadeWithoutStoppingAndSendsTheBallAhead) {
  // Walking toward the ball in front of the left foot's lane: the pre-step and the kick step, no stand.
  const Eigen::Vector2d ball(0.4, 0.05);
  const auto s =
      kickRun("kick_in_walk", ball,
              "      - {at: 1.5, kick: {ball: [0.4, 0.05], target: [2.4, 0.05], walk: [0.15, 0, 0]}}\n"
              "      - {at: 5.5, pose: stand}\n");
  const auto& m = s["robots"][0]["final_motion"];
  EXPECT_EQ(s["falls"], 0);
  EXPECT_EQ(m["walkKicks"], 1) << m;
  EXPECT_EQ(m["kicks"], 0) << m;  // not the kick from the stand
  EXPECT_EQ(m["walkKickRefusal"], "");
  EXPECT_GT(m["walkKickSeconds"].get<double>(), 0.2);
  EXPECT_LT(m["walkKickSeconds"].get<double>(), 0.6);
  const Eigen::Vector2d d = ballMoved(s, ball);
  EXPECT_GT(d.norm(), 0.5) << d.transpose();
  EXPECT_LT(d.norm(), 3.5) << d.transpose();
  EXPECT_LT(std::abs(std::atan2(d.y(), d.x())), 10.0 * M_PI / 180) << d.transpose();
}

TEST(Kick, AnInWalkKickAcrossTheStandingFootIsRefusedAndTheWalkGoesOn) {
  const Eigen::Vector2d ball(0.4, 0.05);
  const auto s = kickRun(
      "kick_in_walk_inward", ball,
      "      - {at: 1.5, kick: {ball: [0.4, 0.05], target: [0.4, -2.0], foot: left, walk: [0.1, 0, 0]}}\n");
  const auto& m = s["robots"][0]["final_motion"];
  EXPECT_EQ(m["walkKicks"], 0);
  EXPECT_EQ(m["walkKickId"], 2);
  EXPECT_NE(m["walkKickRefusal"].get<std::string>().find("outward"), std::string::npos) << m;
  EXPECT_EQ(m["mode"], "walk");
  EXPECT_EQ(s["falls"], 0);
}

TEST(Kick, ABadKickStepNamesItsLine) {
  for (const auto& [step, what] : std::vector<std::pair<std::string, std::string>>{
           {"{at: 2.0, kick: {ball: [0.2, 0.05], target: [1, 0], foot: middle}}",
            "foot is auto, left or right"},
           {"{at: 2.0, kick: {ball: [0.2], target: [1, 0]}}", "ball is [x, y]"},
           {"{at: 2.0, kick: {ball: [0.2, 0.0], target: [1, 0], walk: [0.1, 0]}}",
            "walk is [vx, vy, vtheta]"},
           {"{at: 2.0, kick: {ball: [0.2, 0.0], target: [1, 0]}, pose: stand}", "exactly one of"}}) {
    try {
      kickRun("kick_bad", {0.2, 0.05}, "      - " + step + "\n");
      ADD_FAILURE() << "accepted " << step;
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find("kick_bad.yaml:"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
  }
}
