#pragma once

// `splkit bench NAME`: each benchmark measures splkit and a baseline in the same run, prints a table and
// returns the figures as JSON (keys named in the issues).

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace splkit {

struct BenchOptions {
  double seconds = 10.0;                 // per measured phase, where a phase is timed on the wall clock
  bool quick = false;                    // fewer iterations (smoke runs)
  std::vector<std::string> settings;     // vision: only these imaging settings (empty: all)
  std::filesystem::path pictures = ".";  // where a benchmark's charts go (beside --json)
};

// The q-quantile (q in [0, 1]) of the samples, linear between neighbouring order statistics; NaN when
// there are none. The benchmarks' medians and percentiles.
double percentile(std::vector<double> samples, double q);

nlohmann::json benchMemory(const BenchOptions& options);
nlohmann::json benchController(const BenchOptions& options);
// The simulated world: ball roll calibration now, robot figures as the bodies land.
nlohmann::json benchSim(const BenchOptions& options, const std::filesystem::path& configDir);
// A whole game of team messages (budget, sizes, auction traffic on a lossy radio) and the codec's speed.
nlohmann::json benchTeamComm(const BenchOptions& options, const std::filesystem::path& configDir);

// The task allocators (hybrid, greedy, Hungarian, ALLIANCE, CBBA, ablations) on the same instances.
nlohmann::json benchAllocation(const BenchOptions& options);

// Kinematics and the walk in full dynamics: IK round trips, the highest speeds walked without a fall,
// falls in ten minutes of random requests, odometry drift, get-ups, compute per cycle.
nlohmann::json benchWalk(const BenchOptions& options, const std::filesystem::path& configDir);

// The kick engine in full dynamics: straight kicks of 1-6 m and angled kicks of 2 m from varied ball
// placements, reached distance (mean, sem, error), direction, falls, duration; kick_accuracy.png.
nlohmann::json benchKick(const BenchOptions& options, const std::filesystem::path& configDir);

// Rendered frames with ground truth through the vision pipeline: ball recall, errors and false
// positives, lines, intersections, goal posts, robots, under noise and lighting sweeps; render and vision
// time per frame on one core.
nlohmann::json benchVision(const BenchOptions& options, const std::filesystem::path& configDir);
// The real-image figures of bench vision (BenchVisionReal.cpp), into `out`; skipped with a line when the
// real images are absent.
void benchVisionReal(const std::filesystem::path& configDir, nlohmann::json& out);

// A robot process against the simulator's LoLA server in real time, idle and loaded: deadline misses,
// the round trip, the codec's time per map.
nlohmann::json benchLola(const BenchOptions& options, const std::filesystem::path& configDir);

// Localisation and the world model in full dynamics against the truth, in camera and truth perception:
// pose and heading error on a route among walking occluders, the filter's modes, recovery from kidnaps,
// symmetry errors at game starts and penalty returns, ball and team-ball errors, and the cost of an update.
nlohmann::json benchLocalisation(const BenchOptions& options, const std::filesystem::path& configDir);
// The cost figures alone (update_us_*), offline (BenchLocalisationUpdate.cpp).
void benchLocalisationUpdate(const BenchOptions& options, nlohmann::json& out);

}  // namespace splkit
