// `splkit bench walk`: the kinematics and the walk in full dynamics, every figure measured on the
// simulated NAO through the whole program (controller, MotionEngine, SimBody), never from the plan.

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>
#include <sstream>
#include <vector>

#include "framework/Config.h"
#include "modules/app/SimRun.h"
#include "modules/app/bench/BenchWalkRuns.h"
#include "modules/app/bench/Benchmarks.h"
#include "modules/robot/KinematicModel.h"
#include "modules/robot/RobotDescription.h"
#include "motion/kinematics/ForwardKinematics.h"
#include "motion/kinematics/LegKinematics.h"
#include "motion/walk/WalkEngine.h"

namespace splkit {

namespace benchwalk {
namespace {

struct Axis {
  const char* key;
  int index;
  std::vector<double> ladder;
  const char* start;
  double scale;  // printed unit per request unit
  const char* unit;
};

// The three axes' ladders of commanded speeds, each from a start with room to walk.
std::vector<Axis> speedAxes() {
  return {
      {"max_forward_mps",
       0,
       {0.15, 0.2, 0.25, 0.3, 0.35, 0.4},
       "{player: 1, at: [-4.9, 1.5, 0.0], pose: stand}",
       1.0,
       "m/s"},
      {"max_sideways_mps",
       1,
       {0.1, 0.15, 0.2, 0.25},
       "{player: 1, at: [0.0, -3.3, 0.0], pose: stand}",
       1.0,
       "m/s"},
      {"max_turn_dps",
       2,
       {40, 60, 80, 100, 110},
       "{player: 1, at: [0.0, 0.0, 0.0], pose: stand}",
       M_PI / 180.0,
       "deg/s"},
  };
}

// Kinematics: FK of IK over random reachable foot poses, and the cost of one solve against FK alone.
void benchIk(const BenchOptions& options, const motion::BodyModel& model, nlohmann::json& out) {
  const int samples = options.quick ? 2000 : 100000;
  const double ikError = motion::legIkRoundTripMaxError(model, samples, 7);
  out["ik_roundtrip_max_error_m"] = ikError;
  out["ik_roundtrip_samples"] = samples;
  std::printf("walk benchmark\n  ik_roundtrip_max_error_m %.3g over %d random reachable poses\n", ikError,
              samples);
}

// Compute per 12 ms cycle: the walk engine offline on a realistic request, with the forward
// kinematics of the whole body (one call) as the same-run baseline.
void benchCycleCost(const BenchOptions& options, const RobotDescription& robot,
                    const motion::BodyModel& model, nlohmann::json& out) {
  motion::JointAngles stand{};
  const auto& pose = robot.pose("stand");
  for (std::size_t i = 0; i < stand.size(); ++i)
    stand[i] = pose[i];
  motion::WalkParameters p;
  motion::WalkEngine engine(model, p, stand);
  motion::WalkInput in;
  in.walk = true;
  in.request = Eigen::Vector3d(0.2, 0.05, 0.3);
  const int cycles = options.quick ? 2000 : 50000;
  double sink = 0.0;
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < cycles; ++i) {
    // The support foot carries the weight; the swing foot lands at the end of its step.
    const auto& o = engine.output();
    in.fsrLeft = o.leftSupport ? 4.0 : (o.phase > 0.9 ? 5.0 : 0.0);
    in.fsrRight = o.leftSupport ? (o.phase > 0.9 ? 5.0 : 0.0) : 4.0;
    sink += engine.cycle(in).q[9];
  }
  const auto t1 = std::chrono::steady_clock::now();
  motion::Poses poses;
  for (int i = 0; i < cycles; ++i) {
    stand[9] = 0.001 * (i % 7);
    motion::linkPoses(model, stand, poses);
    sink += poses.back().translation().x();
  }
  const auto t2 = std::chrono::steady_clock::now();
  const double walkUs = std::chrono::duration<double, std::micro>(t1 - t0).count() / cycles;
  const double fkUs = std::chrono::duration<double, std::micro>(t2 - t1).count() / cycles;
  out["walk_cycle_us"] = walkUs;
  out["fk_all_links_us"] = fkUs;
  out["walk_cycle_over_fk"] = fkUs > 0 ? walkUs / fkUs : 0.0;
  out["walk_cycle_budget_fraction"] = walkUs / 12000.0;
  std::printf("  walk_cycle_us %.2f (whole-body FK %.2f us: %.1fx; %.3f%% of the 12 ms cycle)%s\n", walkUs,
              fkUs, fkUs > 0 ? walkUs / fkUs : 0.0, 100.0 * walkUs / 12000.0, sink == 1.2345 ? " " : "");
}

// Highest commanded speeds walked for 30 s without a fall: a ladder per axis, stopping at the first
// fall. The robot stands, starts, ramps (the walk accelerates at its limit), then holds the speed.
// Returns the limits found (request units).
Eigen::Vector3d benchMaxSpeeds(const BenchOptions& options, const std::filesystem::path& configDir,
                               const std::filesystem::path& tmp, nlohmann::json& out) {
  const double hold = options.quick ? 6.0 : 30.0;
  Eigen::Vector3d limits = Eigen::Vector3d::Zero();
  for (const Axis& axis : speedAxes()) {
    double best = 0.0;
    nlohmann::json tried = nlohmann::json::array();
    for (double rung : axis.ladder) {
      const double v = rung * axis.scale;
      Eigen::Vector3d req = Eigen::Vector3d::Zero();
      req(axis.index) = v;
      const double ramp = 1.5 + std::abs(v) / (axis.index == 2 ? 2.0 : 0.4) + 1.0;
      const std::string steps = poseStep(0.3, "stand") + walkStep(kWalkFrom, req.x(), req.y(), req.z()) +
                                poseStep(kWalkFrom + ramp + hold, "stand");
      const auto file = writeScenario(tmp, std::string("speed_") + axis.key, axis.start,
                                      kWalkFrom + ramp + hold + 2.0, 11, steps, "");
      const WalkRun r = run(configDir, file, ramp + hold, axis.index);
      // The speed walked: the ground truth's displacement over the ramp and the hold (the start included,
      // so it understates the speed held).
      const double walked = r.walkedSpeed / axis.scale;
      tried.push_back({{"commanded", rung},
                       {"fell", r.fell},
                       {"walked", walked},
                       {"path_m", r.pathLength},
                       {"odometry_error_m", r.odometryError}});
      std::printf("  %-17s %6.2f %s: %s (walked %.2f %s on average; path %.2f m, odometry error %.3f m)\n",
                  axis.key, rung, axis.unit, r.fell ? "FELL" : "ok", walked, axis.unit, r.pathLength,
                  r.odometryError);
      if (r.fell) break;
      best = rung;
    }
    out[axis.key] = best;
    out[std::string(axis.key) + "_tried"] = tried;
    limits(axis.index) = best * axis.scale;
  }

  return limits;
}

// Ten simulated minutes of random requests inside those limits (as ten one-minute walks from the
// centre circle, so the robot stays on the carpet), counting falls; odometry against ground truth.
// Returns whether a run fell (its scenario file is kept, to be replayed with `splkit sim`).
bool benchRandomWalk(const BenchOptions& options, const std::filesystem::path& configDir,
                     const std::filesystem::path& tmp, const Eigen::Vector3d& limits, nlohmann::json& out) {
  const int minutes = options.quick ? 1 : 10;
  std::mt19937_64 rng(2026);
  std::uniform_real_distribution<double> unit(-1.0, 1.0), hold2(2.0, 5.0);
  int falls = 0;
  bool keep = false;
  double path = 0.0, error = 0.0, worstDrift = 0.0;
  for (int m = 0; m < minutes; ++m) {
    std::string steps = poseStep(0.3, "stand");
    double at = kWalkFrom;
    while (at < kWalkFrom + 58.0) {
      Eigen::Vector3d v(unit(rng) * limits.x(), unit(rng) * limits.y(), unit(rng) * limits.z());
      if (v.x() < 0) v.x() *= 0.5;  // backward at half the forward limit
      // Inside the ellipsoid the limits span.
      const double n = std::sqrt((limits.array() > 0).select(v.array() / limits.array(), 0.0).square().sum());
      if (n > 1.0) v /= n;
      steps += walkStep(at, v.x(), v.y(), v.z());
      at += hold2(rng);
    }
    steps += poseStep(kWalkFrom + 58.0, "stand");
    const auto file = writeScenario(tmp, "random_walk_" + std::to_string(m + 1),
                                    "{player: 1, at: [0.0, 0.0, 0.0], pose: stand}", kWalkFrom + 60.0,
                                    100 + static_cast<std::uint64_t>(m), steps, "");
    const WalkRun r = run(configDir, file, 0.0, 0);
    falls += r.falls + (r.fallenAtEnd && r.falls == 0 ? 1 : 0);
    path += r.pathLength;
    error += r.odometryError;
    if (r.pathLength > 0.5) worstDrift = std::max(worstDrift, 100.0 * r.odometryError / r.pathLength);
    std::printf("  random walk minute %d: %d falls, path %.2f m, odometry error %.3f m%s%s\n", m + 1, r.falls,
                r.pathLength, r.odometryError, r.fell ? "; kept " : "", r.fell ? file.string().c_str() : "");
    keep = keep || r.fell;
  }
  out["falls_per_10min"] = falls * 10.0 / minutes;
  out["random_walk_minutes"] = minutes;
  out["odometry_drift_pct"] = path > 0 ? 100.0 * error / path : 0.0;
  out["odometry_drift_worst_run_pct"] = worstDrift;
  out["random_walk_path_m"] = path;
  std::printf("  falls_per_10min %.1f; odometry_drift_pct %.2f (worst minute %.2f) over %.1f m\n",
              out["falls_per_10min"].get<double>(), out["odometry_drift_pct"].get<double>(), worstDrift,
              path);

  return keep;
}

}  // namespace
}  // namespace benchwalk

nlohmann::json benchWalk(const BenchOptions& options, const std::filesystem::path& configDir) {
  nlohmann::json out;
  const RobotDescription robot = RobotDescription::fromConfig(
      Config::loadFile((configDir / "robots" / "nao_v6.yaml").string()).root()["robot"]);
  const motion::BodyModel model = kinematicModel(robot);
  const auto tmp =
      std::filesystem::temp_directory_path() / ("splkit_bench_walk_" + std::to_string(::getpid()));
  benchwalk::benchIk(options, model, out);
  benchwalk::benchCycleCost(options, robot, model, out);
  const Eigen::Vector3d limits = benchwalk::benchMaxSpeeds(options, configDir, tmp, out);
  // The random requests stay within the walk's own limits as well, which a match uses: the ladder's top
  // rung is where the walk begins to fail, and whether it passes changes with small changes anywhere.
  const motion::WalkParameters walk;
  const Eigen::Vector3d matchLimits =
      limits.cwiseMin(Eigen::Vector3d(walk.maxForward, walk.maxSideways, walk.maxTurn));
  out["random_walk_limits"] = {matchLimits.x(), matchLimits.y(), matchLimits.z()};
  const bool keep = benchwalk::benchRandomWalk(options, configDir, tmp, matchLimits, out);
  benchwalk::benchMatchWalk(options, configDir, tmp, out);
  if (keep) {
    std::printf("  scenarios of the runs that fell kept in %s\n", tmp.string().c_str());
  } else {
    std::filesystem::remove_all(tmp);
  }
  return out;
}

}  // namespace splkit
