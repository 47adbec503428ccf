#include "modules/app/bench/BenchWalkRuns.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "modules/app/SimRun.h"

namespace splkit::benchwalk {

std::filesystem::path writeScenario(const std::filesystem::path& dir, const std::string& name,
                                    const std::string& robot, double duration, std::uint64_t seed,
                                    const std::string& steps, const std::string& moduleExtra,
                                    bool raisedLimits) {
  std::filesystem::create_directories(dir);
  const auto file = dir / (name + ".yaml");
  std::ofstream out(file);
  out << "name: " << name << "\nduration: " << duration << "\nseed: " << seed
      << "\nfidelity: dynamic\ngame: {referee: false}\n"
      // The ball out of the way, in a corner of the carpet beyond the goal line (by default it lies on the
      // centre spot, where the random walks and turns start).
      << "ball: {at: [5.0, -3.5]}\nteams:\n  - number: 5\n    robots: [" << robot
      << "]\nmodules:\n  MotionEngine: {"
      << (raisedLimits ? "walk: {max_forward: 0.6, max_sideways: 0.4, max_turn: 3.0}" : "walk: {}")
      << moduleExtra << "}\n  MotionScript:\n    steps:\n"
      << steps;
  return file;
}

namespace {

void readMotion(const nlohmann::json& robot, WalkRun& r) {
  if (!robot.contains("final_motion")) return;
  const auto& m = robot["final_motion"];
  r.mode = m.value("mode", "");
  r.fallState = m.value("fallState", "");
  r.falls = std::max(r.falls, m.value("falls", 0));
  r.walkToArrived = m.value("walkToArrived", false);
  if (m.contains("walkToRemaining"))
    r.walkToLeft = std::hypot(m["walkToRemaining"][0].get<double>(), m["walkToRemaining"][1].get<double>());
}

void readOdometry(const nlohmann::json& robot, double walkSeconds, int axis, WalkRun& r) {
  if (!robot.contains("odometry")) return;
  const auto& o = robot["odometry"];
  r.pathLength = o.at("path_length").get<double>();
  r.odometryError = o.at("position_error").get<double>();
  // Headings wrap: a turn is measured by what the robot turned, sampled once a second.
  const double moved = axis == 2 ? o.at("turned").get<double>()
                                 : o.at("truth").at(static_cast<std::size_t>(axis)).get<double>();
  if (walkSeconds > 0.0) r.walkedSpeed = moved / walkSeconds;
}

}  // namespace

WalkRun run(const std::filesystem::path& configDir, const std::filesystem::path& scenario, double walkSeconds,
            int axis) {
  SimOptions sim;
  sim.configDir = configDir;
  sim.scenario = scenario.string();
  sim.physicsThreads = 1;
  sim.parallel = false;
  const nlohmann::json summary = runSimulation(sim);
  WalkRun r;
  const auto& robot = summary.at("robots").at(0);
  r.falls = robot.at("falls").get<int>();
  r.fallenAtEnd = robot.at("fallen_at_end").get<bool>();
  const auto& pose = robot.at("final_pose");
  r.finalPose = Eigen::Vector3d(pose[0].get<double>(), pose[1].get<double>(), pose[2].get<double>());
  readMotion(robot, r);
  r.fell = r.falls > 0 || r.fallenAtEnd;
  readOdometry(robot, walkSeconds, axis, r);
  for (const auto& e : summary.at("events"))
    if (e.value("event", "") == "stood_up" && e.value("robot", 0) == 1)
      r.stoodUpAt = e.at("time").get<double>();
  return r;
}

std::string walkStep(double at, double vx, double vy, double vtheta) {
  std::ostringstream s;
  s << "      - {at: " << at << ", walk: [" << vx << ", " << vy << ", " << vtheta << "]}\n";
  return s.str();
}

std::string poseStep(double at, const char* pose) {
  std::ostringstream s;
  s << "      - {at: " << at << ", pose: " << pose << ", duration: 0.5}\n";
  return s.str();
}

}  // namespace splkit::benchwalk
