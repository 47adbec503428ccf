#pragma once

// The runs behind `splkit bench walk` (BenchWalk.cpp, BenchWalkMatch.cpp): one dynamic NAO with a
// MotionScript in a scenario written to a temporary folder, run through the whole program; what the
// ground truth and the robot's own status say at the end.

#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <string>

#include "modules/app/bench/Benchmarks.h"

namespace splkit::benchwalk {

struct WalkRun {
  bool fell = false;
  int falls = 0;
  double walkedSpeed = 0.0;  // along the commanded axis, from the ground truth
  double pathLength = 0.0;
  double odometryError = 0.0;
  std::string mode;
  std::string fallState;
  bool fallenAtEnd = false;
  Eigen::Vector3d finalPose = Eigen::Vector3d::Zero();  // ground truth, field frame (x, y, heading)
  double stoodUpAt = -1.0;  // s, the last time the ground truth came back within 60 degrees of upright
  bool walkToArrived = false;
  double walkToLeft = 0.0;  // m, where the target still is by the robot's own odometry
};

// A scenario with one dynamic NAO (`robot`: its YAML placement) and scripted motion requests (`steps`:
// MotionScript step lines), the ball out of the way; `moduleExtra` goes into MotionEngine's section.
// `raisedLimits`: the walk's request limits raised (0.6 m/s, 0.4 m/s, 3 rad/s) for the speed ladders;
// otherwise the walk's own, as in a match.
std::filesystem::path writeScenario(const std::filesystem::path& dir, const std::string& name,
                                    const std::string& robot, double duration, std::uint64_t seed,
                                    const std::string& steps, const std::string& moduleExtra,
                                    bool raisedLimits = true);
// Runs it; `walkSeconds` and `axis` (0 x, 1 y, 2 turn) give walkedSpeed.
WalkRun run(const std::filesystem::path& configDir, const std::filesystem::path& scenario, double walkSeconds,
            int axis);

// When the bench's walks start: the robot takes its stand pose at 0.3 s and stands still until then, so
// that its gyro's offset is learnt before the walk integrates the rate of turn (a robot in a match stands
// through INITIAL and SET first). Walking from 1.0 s left 0.2 s of still readings.
constexpr double kWalkFrom = 3.0;

std::string walkStep(double at, double vx, double vy, double vtheta);
std::string poseStep(double at, const char* pose);

// The figures a match asks of the walk (BenchWalkMatch.cpp): the speed walked against the command once
// it holds, straight-line odometry, walking to poses, and timed get-ups from the front, back and sides.
void benchMatchWalk(const BenchOptions& options, const std::filesystem::path& configDir,
                    const std::filesystem::path& tmp, nlohmann::json& out);

}  // namespace splkit::benchwalk
