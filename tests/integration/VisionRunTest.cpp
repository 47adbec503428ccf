// Vision in the simulation loop: the vision scenario in camera perception (rendered frames, the
// pipeline in the perception thread) and in truth perception (no frames at all).

#include <gtest/gtest.h>

#include "modules/app/SimRun.h"

using namespace splkit;

namespace {

SimOptions visionRun(const std::string& perception, double seconds) {
  SimOptions o;
  o.configDir = SPLKIT_CONFIG_DIR;
  o.scenario = "vision";
  o.duration = seconds;
  o.perception = perception;
  return o;
}

// The perception thread's modules in run order, from the run summary.
nlohmann::json perceptionModules(const nlohmann::json& summary) {
  for (const auto& t : summary["robots"][0]["threads"])
    if (t["name"] == "perception") return t["modules"];
  return nullptr;
}

}  // namespace

TEST(VisionRun, CameraModeRendersAt30HzAndSeesTheBallNearTheTruth) {
  const auto s = runSimulation(visionRun("camera", 2.0));
  EXPECT_EQ(s["perception"], "camera");
  EXPECT_EQ(s["module_errors"], 0);
  // The frames reach vision as memory keys (BodyCameras), not through the body.
  EXPECT_EQ(perceptionModules(s),
            nlohmann::json({"BodyCameras", "VisionModule", "Localisation", "WorldModel"}));
  const auto& v = s["robots"][0]["vision"];
  for (const char* camera : {"top", "bottom"}) {
    // 30 Hz over 2 s: frames for the perception ticks at 0, 1/30, ..., 2 s (the last one taken at the
    // body instant before it, 1.992 s).
    EXPECT_EQ(v[camera]["frames_rendered"], 61) << camera;
    // Every tick up to 1.992 s processed a new frame: ticks 0 .. 59.
    EXPECT_EQ(v[camera]["percepts"], 60) << camera;
  }
  // The robot looks at the ball 1.5 m ahead: the top camera sees it in most frames, near the truth.
  const auto& top = v["top"];
  EXPECT_GT(top["ball_frames"].get<int>(), 40);
  ASSERT_TRUE(top.contains("ball_error_mean_m"));
  EXPECT_LT(top["ball_error_mean_m"].get<double>(), 0.15);
}

TEST(VisionRun, TruthModeRendersNoFrameAndStillWritesPercepts) {
  const auto s = runSimulation(visionRun("truth", 1.0));
  EXPECT_EQ(s["perception"], "truth");
  EXPECT_EQ(perceptionModules(s),
            nlohmann::json({"TruthPerception", "Localisation", "WorldModel"}));  // no camera
  const auto& v = s["robots"][0]["vision"];
  for (const char* camera : {"top", "bottom"}) {
    EXPECT_EQ(v[camera]["frames_rendered"], 0) << camera;
    EXPECT_EQ(v[camera]["percepts"], 30) << camera;  // ticks 0 .. 29 up to 0.996 s
  }
  EXPECT_EQ(v["top"]["ball_frames"], 30);
  EXPECT_LT(v["top"]["ball_error_mean_m"].get<double>(), 0.15);
}

TEST(VisionRun, CameraModeIsDeterministic) {
  auto a = visionRun("camera", 0.5);
  auto b = a;
  b.parallel = false;  // the threads one after another: the same bits
  const auto ra = runSimulation(a), rb = runSimulation(b);
  EXPECT_EQ(ra["log_digest"], rb["log_digest"]);
  EXPECT_NE(ra["log_digest"], runSimulation(visionRun("truth", 0.5))["log_digest"]);
}

TEST(VisionRun, UnknownPerceptionModeIsRefused) {
  EXPECT_THROW(runSimulation(visionRun("sonar", 0.1)), std::invalid_argument);
}
