// The figures a match asks of the walk (issue 23): the speed walked once it holds, straight-line odometry,
// walking to poses, and get-ups from every side with their times. Every figure is the ground truth's.

#include <cmath>
#include <cstdio>
#include <random>
#include <sstream>
#include <vector>

#include "modules/app/bench/BenchWalkRuns.h"

namespace splkit::benchwalk {

namespace {

constexpr const char* kStraightStart = "{player: 1, at: [-4.9, 1.5, 0.0], pose: stand}";

// Forward at 0.15-0.30 m/s: the speed walked over the hold (the ground truth at its end minus at its
// start, the start from the same lockstep run cut short there), and the odometry's error over the whole
// straight walk against the path walked.
void benchHeldSpeeds(const BenchOptions& options, const std::filesystem::path& configDir,
                     const std::filesystem::path& tmp, nlohmann::json& out) {
  const double hold = options.quick ? 6.0 : 30.0;
  nlohmann::json ratios, odometry;
  double worstOdometry = 0.0;
  for (const double v : {0.15, 0.20, 0.25, 0.30}) {
    const double ramp = 1.5 + v / 0.4 + 1.0;
    const std::string steps = poseStep(0.3, "stand") + walkStep(kWalkFrom, v, 0.0, 0.0) +
                              poseStep(kWalkFrom + ramp + hold, "stand");
    const WalkRun start = run(
        configDir, writeScenario(tmp, "held_start", kStraightStart, kWalkFrom + ramp, 11, steps, ""), 0.0, 0);
    const WalkRun end =
        run(configDir, writeScenario(tmp, "held_end", kStraightStart, kWalkFrom + ramp + hold, 11, steps, ""),
            0.0, 0);
    const double walked = (end.finalPose.x() - start.finalPose.x()) / hold;
    const double pct = end.pathLength > 0.0 ? 100.0 * end.odometryError / end.pathLength : 0.0;
    char key[16];
    std::snprintf(key, sizeof key, "%.2f", v);
    ratios[key] = walked / v;
    odometry[key] = pct;
    worstOdometry = std::max(worstOdometry, pct);
    std::printf(
        "  forward %.2f m/s held %.0f s: walked %.3f m/s (%.2f of the command)%s; odometry off by "
        "%.1f %% of %.2f m\n",
        v, hold, walked, walked / v, end.fell ? ", FELL" : "", pct, end.pathLength);
  }
  out["walked_over_commanded_030"] = ratios["0.30"];
  out["walked_over_commanded"] = ratios;
  out["straight_odometry_error_pct"] = worstOdometry;
  out["straight_odometry_error_pct_by_speed"] = odometry;
  std::printf("  walked_over_commanded_030 %.3f; straight_odometry_error_pct %.1f (worst of 0.15-0.30 m/s)\n",
              out["walked_over_commanded_030"].get<double>(), worstOdometry);
}

// Walking to poses from a stand: targets all around (robot frame), 30 s each, from four seeds each (the
// noise and the slip make one run of a target differ from the next by a few centimetres); how far from the
// target the robot stood at the end by the ground truth, and by its own odometry.
void benchWalkToPose(const BenchOptions& options, const std::filesystem::path& configDir,
                     const std::filesystem::path& tmp, nlohmann::json& out) {
  std::vector<Eigen::Vector3d> targets = {{1.0, 0.0, 0.0},  {0.5, 0.5, 1.57},  {-0.5, 0.0, 0.0},
                                          {0.0, -0.4, 0.0}, {1.5, -1.0, -1.0}, {2.0, 1.0, 3.0},
                                          {0.3, 0.1, -0.8}, {0.0, 0.0, 3.1},   {0.15, -0.05, 0.3}};
  const int seeds = options.quick ? 1 : 4;
  if (options.quick) targets.resize(3);
  double sumDistance = 0.0, sumHeading = 0.0, worstDistance = 0.0, worstHeading = 0.0, sumLeft = 0.0;
  int arrived = 0, falls = 0, runs = 0;
  for (std::size_t i = 0; i < targets.size(); ++i) {
    const Eigen::Vector3d& t = targets[i];
    std::ostringstream step;
    step << poseStep(0.3, "stand") << "      - {at: " << kWalkFrom << ", walk_to: [" << t.x() << ", " << t.y()
         << ", " << t.z() << "]}\n";
    double targetDistance = 0.0;
    for (int k = 0; k < seeds; ++k, ++runs) {
      const std::uint64_t seed = 300 + i + 1000 * static_cast<std::uint64_t>(k);
      const WalkRun r = run(configDir,
                            writeScenario(tmp, "walk_to_" + std::to_string(i + 1) + "_" + std::to_string(k),
                                          "{player: 1, at: [-3.0, 0.0, 0.0], pose: stand}", 30.0 + kWalkFrom,
                                          seed, step.str(), "", false),
                            0.0, 0);
      const double distance = std::hypot(r.finalPose.x() + 3.0 - t.x(), r.finalPose.y() - t.y());
      const double heading = std::abs(std::remainder(r.finalPose.z() - t.z(), 2.0 * M_PI));
      sumDistance += distance, sumHeading += heading, sumLeft += r.walkToLeft, targetDistance += distance;
      worstDistance = std::max(worstDistance, distance), worstHeading = std::max(worstHeading, heading);
      arrived += r.walkToArrived ? 1 : 0;
      falls += r.falls;
      std::printf(
          "  walk to (%.2f, %.2f, %.2f), seed %llu: %s, off by %.3f m and %.1f deg (by its odometry %.3f "
          "m)\n",
          t.x(), t.y(), t.z(), static_cast<unsigned long long>(seed),
          r.walkToArrived ? "arrived" : "NOT ARRIVED", distance, heading * 180.0 / M_PI, r.walkToLeft);
    }
    std::printf("  walk to (%.2f, %.2f, %.2f): off by %.3f m on average\n", t.x(), t.y(), t.z(),
                targetDistance / seeds);
  }
  const double n = static_cast<double>(runs);
  out["walk_to_pose_error_m"] = sumDistance / n;
  out["walk_to_pose_error_deg"] = sumHeading / n * 180.0 / M_PI;
  out["walk_to_pose_error_max_m"] = worstDistance;
  out["walk_to_pose_error_max_deg"] = worstHeading * 180.0 / M_PI;
  out["walk_to_pose_odometry_error_m"] = sumLeft / n;
  out["walk_to_pose_arrived"] = arrived;
  out["walk_to_pose_targets"] = targets.size();
  out["walk_to_pose_runs"] = runs;
  out["walk_to_pose_falls"] = falls;
  std::printf("  walk_to_pose_error_m %.3f, _deg %.1f (worst %.3f m, %.1f deg; %d of %d arrived, %d falls)\n",
              sumDistance / n, sumHeading / n * 180.0 / M_PI, worstDistance, worstHeading * 180.0 / M_PI,
              arrived, runs, falls);
}

// Get-ups: lying on the front, the back and either side at seeded positions and headings, through
// MotionEngine; a success is a robot standing (MotionEngine back in a pose, the fall detector upright,
// the ground truth not fallen) 45 s after the start; its time, the last moment the ground truth came back
// within 60 degrees of upright.
void benchGetUps(const BenchOptions& options, const std::filesystem::path& configDir,
                 const std::filesystem::path& tmp, nlohmann::json& out) {
  const int trials = options.quick ? 2 : 10;
  std::mt19937_64 grng(99);
  std::uniform_real_distribution<double> yaw(-M_PI, M_PI), pos(-1.0, 1.0);
  nlohmann::json bySide, seconds;
  int frontBack = 0, sides = 0;
  std::vector<double> sideTimes;
  for (const char* side : {"front", "back", "left", "right"}) {
    int ok = 0;
    std::vector<double> times;
    for (int i = 0; i < trials; ++i) {
      std::ostringstream robotSpec;
      robotSpec << "{player: 1, at: [" << pos(grng) << ", " << pos(grng) << ", " << yaw(grng)
                << "], lying: " << side << "}";
      const auto file = writeScenario(tmp, std::string("getup_") + side, robotSpec.str(), 45.0,
                                      200 + static_cast<std::uint64_t>(i), "      []\n", "");
      const WalkRun r = run(configDir, file, 0.0, 0);
      const bool success = !r.fallenAtEnd && r.mode == "pose" && r.fallState == "upright";
      ok += success ? 1 : 0;
      if (success && r.stoodUpAt > 0.0) times.push_back(r.stoodUpAt);
    }
    bySide[side] = static_cast<double>(ok) / trials;
    seconds[side] = percentile(times, 0.5);
    const bool onSide = std::string(side) == "left" || std::string(side) == "right";
    (onSide ? sides : frontBack) += ok;
    if (onSide) sideTimes.insert(sideTimes.end(), times.begin(), times.end());
    std::printf("  get up from the %s: %d of %d, median %.1f s\n", side, ok, trials, percentile(times, 0.5));
  }
  out["getup_success_rate"] = static_cast<double>(frontBack) / (2.0 * trials);
  out["getup_success_by_side"] = bySide;
  out["getup_front_s"] = seconds["front"];
  out["getup_back_s"] = seconds["back"];
  out["getup_side_s"] = percentile(sideTimes, 0.5);
  out["getup_side_success_rate"] = static_cast<double>(sides) / (2.0 * trials);
  std::printf("  getup_front_s %.1f, getup_back_s %.1f, getup_side_s %.1f, getup_side_success_rate %.2f\n",
              out["getup_front_s"].get<double>(), out["getup_back_s"].get<double>(),
              out["getup_side_s"].get<double>(), out["getup_side_success_rate"].get<double>());
}

}  // namespace

void benchMatchWalk(const BenchOptions& options, const std::filesystem::path& configDir,
                    const std::filesystem::path& tmp, nlohmann::json& out) {
  benchHeldSpeeds(options, configDir, tmp, out);
  benchWalkToPose(options, configDir, tmp, out);
  benchGetUps(options, configDir, tmp, out);
}

}  // namespace splkit::benchwalk
