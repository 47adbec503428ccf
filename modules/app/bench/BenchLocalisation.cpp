// `splkit bench localisation`: localisation and the world model measured on simulated NAOs in full
// dynamics, through the whole program (cameras, vision, Localisation, WorldModel, TeamModel), against the
// simulator's ground truth (LocalisationReport, the "localisation" section of each robot's summary).
// Every phase runs in camera perception (the headline) and in truth perception (the figures with a
// _truth suffix). The method is in docs/benchmarks.md#localisation.
//
// It runs config/bench/threads_localisation.yaml, whose modules (Localisation, WorldModel, TeamModel,
// HeadControl) land with issue 22's WP5: until they are registered the scenarios do not load.

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "framework/Random.h"
#include "modules/app/SimRun.h"
#include "modules/app/bench/Benchmarks.h"

namespace splkit {

namespace {

// The places on the field the phases draw from (the SPL field, 9 x 6 m): inside the lines by 0.5 m.
constexpr double kLocHalfLength = 4.0, kLocHalfWidth = 2.5;

// Truth perception as a camera sees (docs/simulator.md, "Truth perception"): robots hide what is behind
// them, misses grow with distance, one tilt error per image, false points, confidences falling with
// distance. Camera perception ignores it.
constexpr const char* kRealisticTruth =
    "{occlusion: true, miss_per_metre: 0.05, tilt_sigma: 0.01, false_rate: 0.05, confidence_per_metre: 0.1}";

struct LocScenario {
  std::string name;
  double duration = 10;
  std::uint64_t seed = 1;
  std::string game;     // the game: section
  std::string robots;   // team 5's robots: entries
  std::string events;   // events: entries, one per line ("  - {...}\n")
  std::string walkers;  // RouteWalker's players, as a YAML list
};

// A scenario of team 5 in dynamic fidelity with the localisation threads, where runSimulation reads it.
std::filesystem::path writeLocalisationScenario(const std::filesystem::path& dir, const LocScenario& s) {
  std::filesystem::create_directories(dir);
  const auto file = dir / (s.name + ".yaml");
  std::ofstream out(file);
  out << "name: " << s.name << "\nduration: " << s.duration << "\nseed: " << s.seed
      << "\nfidelity: dynamic\nthreads: bench/threads_localisation.yaml\ngame: " << s.game
      << "\nteams:\n  - number: 5\n    robots:\n"
      << s.robots << "modules:\n  RouteWalker: {players: " << s.walkers << ", seed: " << s.seed
      << ", speed: 0.2}\n  TruthPerception: {percepts: " << kRealisticTruth << "}\n";
  if (!s.events.empty()) out << "events:\n" << s.events;
  return file;
}

// The ball put somewhere on the field with a random velocity every 10 s, from 5 s on.
std::string ballEvents(Random& random, double duration) {
  std::string events;
  for (double at = 5; at < duration; at += 10) {
    std::ostringstream e;
    e << "  - {at: " << at << ", ball: [" << random.uniform(-kLocHalfLength, kLocHalfLength) << ", "
      << random.uniform(-kLocHalfWidth, kLocHalfWidth) << ", " << random.uniform(-1.0, 1.0) << ", "
      << random.uniform(-1.0, 1.0) << "]}\n";
    events += e.str();
  }
  return events;
}

// The ball kicked where it lies every 10 s, from 5 s on, to come to rest at a random place on the field
// (inside the lines by 0.5 m), as a game moves it: it rolls, it does not jump, and it neither leaves the
// field nor enters a goal unless a robot deflects it (the referee's placement would be a jump; a goal's
// READY and SET, which the route game plays in no time, would stand the robots anywhere at SET).
std::string kickEvents(Random& random, double duration) {
  std::string events;
  for (double at = 5; at < duration; at += 10) {
    std::ostringstream e;
    e << "  - {at: " << at << ", kick_to: [" << random.uniform(-kLocHalfLength, kLocHalfLength) << ", "
      << random.uniform(-kLocHalfWidth, kLocHalfWidth) << "]}\n";
    events += e.str();
  }
  return events;
}

std::string robotEntry(int player, double x, double y, double yaw) {
  std::ostringstream o;
  o << "      - {player: " << player << ", at: [" << x << ", " << y << ", " << yaw << "], pose: stand}\n";
  return o.str();
}

nlohmann::json runLocalisationScenario(const std::filesystem::path& configDir,
                                       const std::filesystem::path& file, const std::string& perception) {
  SimOptions sim;
  sim.configDir = configDir;
  sim.scenario = file.string();
  sim.perception = perception;
  sim.physicsThreads = 1;
  sim.parallel = false;
  return runSimulation(sim);
}

// The localisation section of robot `index` (0-based), or null when it has none.
nlohmann::json localisationOf(const nlohmann::json& summary, std::size_t index) {
  const auto& robots = summary.at("robots");
  if (index >= robots.size() || !robots[index].contains("localisation")) return nullptr;
  return robots[index]["localisation"];
}

double figure(const nlohmann::json& j, const char* a, const char* b = nullptr) {
  if (j.is_null() || !j.contains(a)) return std::nan("");
  const nlohmann::json& v = b == nullptr ? j[a] : (j[a].contains(b) ? j[a][b] : nlohmann::json());
  return v.is_number() ? v.get<double>() : std::nan("");
}

// Robot 1 on a route among six others, the ball kicked every 10 s: pose and heading
// error, the filter's modes, the own ball at 1-4 m, the team ball. Five of the others walk routes of
// their own; the goalkeeper keeps its goal, as in a game (localisation holds a goalkeeper to its own
// half). The routes give way to each other (RouteWalk): nothing the robots run steers round other
// robots yet (issue 24), and blind routes through six walkers measure collisions and falls more than
// localisation. A keeper that stands is no inactive robot here: the referee's inactivity call is
// stretched beyond the run.
void benchRoutePhase(const BenchOptions& options, const std::filesystem::path& configDir,
                     const std::filesystem::path& tmp, const std::string& perception,
                     const std::string& suffix, nlohmann::json& out) {
  LocScenario s;
  s.name = "localisation_route_" + perception;
  s.duration = options.quick ? 20.0 : 300.0;
  s.seed = 11;
  s.game = "{state: playing, half_seconds: 3600, inactive_seconds: 600}";
  s.walkers = "[2, 3, 4, 5, 6, 7]";
  Random random(s.seed);
  // The measured robot is listed first (index 0) and is player 2: player 1 keeps goal.
  // They start in their own half, as a game does (localisation starts there), and walk the whole field.
  for (int p : {2, 1, 3, 4, 5, 6, 7})
    s.robots +=
        p == 1 ? robotEntry(1, -4.2, 0.0, 0.0) : robotEntry(p, -4.0 + 0.5 * p, p % 2 == 0 ? 1.5 : -1.5, 0.0);
  s.events = kickEvents(random, s.duration);
  const nlohmann::json summary =
      runLocalisationScenario(configDir, writeLocalisationScenario(tmp, s), perception);
  const nlohmann::json loc = localisationOf(summary, 0);
  out["pose_rmse_m" + suffix] = figure(loc, "pose_rmse_m");
  out["heading_rmse_deg" + suffix] = figure(loc, "heading_rmse_deg");
  out["share_particles" + suffix] = figure(loc, "share_particles");
  out["share_kalman" + suffix] = figure(loc, "share_kalman");
  out["ball_error_m" + suffix] = figure(loc, "ball", "error_1_4m_mean_m");
  // The team ball: the mean over the seven robots of each one's mean error while it knew the ball.
  std::vector<double> team;
  for (std::size_t i = 0; i < 7; ++i)
    if (const double e = figure(localisationOf(summary, i), "team_ball", "error_mean_m"); std::isfinite(e))
      team.push_back(e);
  double sum = 0;
  for (double e : team)
    sum += e;
  out["team_ball_error_m" + suffix] = team.empty() ? std::nan("") : sum / static_cast<double>(team.size());
  std::printf(
      "  route (%s, %.0f s): pose_rmse_m %.3f heading_rmse_deg %.2f share_kalman %.2f ball_error_m %.3f "
      "team_ball_error_m %.3f\n",
      perception.c_str(), s.duration, out["pose_rmse_m" + suffix].get<double>(),
      out["heading_rmse_deg" + suffix].get<double>(), out["share_kalman" + suffix].get<double>(),
      out["ball_error_m" + suffix].get<double>(), out["team_ball_error_m" + suffix].get<double>());
}

// Robot 1 alone on a route, kidnapped every 25 s to a seeded random pose: the time to recover.
void benchKidnapPhase(const BenchOptions& options, const std::filesystem::path& configDir,
                      const std::filesystem::path& tmp, const std::string& perception,
                      const std::string& suffix, nlohmann::json& out) {
  const int kidnaps = options.quick ? 2 : 20;
  LocScenario s;
  s.name = "localisation_kidnap_" + perception;
  s.duration = 25.0 * (kidnaps + 1);
  s.seed = 12;
  // A kidnap is a teleport in mid-step, and the dynamic body often falls from it; the referee would call
  // a robot that lies 15 s inactive, and nothing of a penalised robot is measured.
  s.game = "{state: playing, half_seconds: 3600, inactive_seconds: 600, fallen_seconds: 600}";
  // Three teammates walk routes of their own and see the ball (rolled every 10 s): nothing a robot sees
  // of the point-symmetric field tells the halves apart after a kidnap, their ball does.
  s.walkers = "[2, 3, 4, 5]";
  s.robots = robotEntry(2, -2.0, 0.0, 0.0) + robotEntry(3, -1.0, 2.0, -1.0) + robotEntry(4, -1.5, -2.0, 1.0) +
             robotEntry(5, -3.0, 1.0, 0.0);  // not the goalkeeper (player 1)
  Random random(s.seed);
  s.events = ballEvents(random, s.duration);
  for (int k = 1; k <= kidnaps; ++k) {
    std::ostringstream e;
    e << "  - {at: " << 25.0 * k << ", robot: 1, kidnap: [" << random.uniform(-kLocHalfLength, kLocHalfLength)
      << ", " << random.uniform(-kLocHalfWidth, kLocHalfWidth) << ", " << random.uniform(-M_PI, M_PI)
      << "]}\n";
    s.events += e.str();
  }
  const nlohmann::json loc =
      localisationOf(runLocalisationScenario(configDir, writeLocalisationScenario(tmp, s), perception), 0);
  // Over every kidnap: one not recovered before the next counts as never (infinite), so the median and
  // the p90 are "not recovered" (null) once half or a tenth of them were not.
  std::vector<double> recoveries;
  if (!loc.is_null())
    for (const auto& e : loc["kidnaps"]["events"])
      recoveries.push_back(e["recovery_s"].is_number() ? e["recovery_s"].get<double>() : INFINITY);
  std::sort(recoveries.begin(), recoveries.end());
  auto censored = [&](double q) {  // nearest rank, which an infinite value cannot turn into NaN
    if (recoveries.empty()) return nlohmann::json();
    const auto rank = static_cast<std::size_t>(std::ceil(q * static_cast<double>(recoveries.size())));
    const double v = recoveries[std::max<std::size_t>(rank, 1) - 1];
    return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json();
  };
  out["kidnap_recovery_s" + suffix] = censored(0.5);
  out["kidnap_recovery_p90_s" + suffix] = censored(0.9);
  out["kidnap_recovered_median_s" + suffix] = figure(loc, "kidnaps", "recovery_median_s");
  out["kidnaps_unrecovered" + suffix] = figure(loc, "kidnaps", "unrecovered");
  out["kidnaps" + suffix] = kidnaps;
  auto seconds = [](const nlohmann::json& j) { return j.is_number() ? j.get<double>() : INFINITY; };
  std::printf(
      "  kidnaps (%s, %d): recovery median %.2f s p90 %.2f s (inf: not recovered), %.0f not recovered, "
      "median of the recovered %.2f s\n",
      perception.c_str(), kidnaps, seconds(out["kidnap_recovery_s" + suffix]),
      seconds(out["kidnap_recovery_p90_s" + suffix]), out["kidnaps_unrecovered" + suffix].get<double>(),
      out["kidnap_recovered_median_s" + suffix].get<double>());
}

// The mirrored checkpoints (the estimate nearer (-x, -y, theta + pi) of the truth) of a run's robot 1.
int mirroredCheckpoints(const nlohmann::json& loc, int& judged) {
  int mirrored = 0;
  if (loc.is_null()) return 0;
  for (const auto& c : loc.at("checkpoints")) {
    if (!c.value("judged", false)) continue;
    ++judged;
    if (c.value("mirrored", false)) ++mirrored;
  }
  return mirrored;
}

// Game starts (robot 1 placed at a seeded random pose in its own half, judged at SET + 5 s) and returns
// from an illegal-motion-in-set penalty (15 s, judged at the return + 5 s): the estimates on the wrong
// side of the field's point symmetry.
void benchSymmetryPhase(const BenchOptions& options, const std::filesystem::path& configDir,
                        const std::filesystem::path& tmp, const std::string& perception,
                        const std::string& suffix, nlohmann::json& out) {
  const int starts = options.quick ? 2 : 20, returns = options.quick ? 2 : 20;
  int judged = 0, errors = 0;
  Random random(13);
  for (int k = 0; k < starts; ++k) {
    LocScenario s;
    s.name = "localisation_start_" + perception + "_" + std::to_string(k + 1);
    s.duration = 9.0;
    s.seed = 100 + static_cast<std::uint64_t>(k);
    s.game = "{state: ready, ready_seconds: 3, set_seconds: 10, half_seconds: 3600}";
    s.walkers = "[]";
    s.robots = robotEntry(1, random.uniform(-kLocHalfLength, -0.5),
                          random.uniform(-kLocHalfWidth, kLocHalfWidth), random.uniform(-M_PI, M_PI));
    errors += mirroredCheckpoints(
        localisationOf(runLocalisationScenario(configDir, writeLocalisationScenario(tmp, s), perception), 0),
        judged);
  }
  LocScenario s;
  s.name = "localisation_returns_" + perception;
  s.duration = 30.0 * returns + 10.0;
  s.seed = 14;
  s.game = "{state: playing, half_seconds: 3600, penalty_seconds: 15}";
  s.walkers = "[2]";
  s.robots = robotEntry(2, -2.0, 0.0, 0.0);
  for (int k = 0; k < returns; ++k)
    s.events += "  - {at: " + std::to_string(10 + 30 * k) + ", robot: 1, penalize: illegal_motion_in_set}\n";
  errors += mirroredCheckpoints(
      localisationOf(runLocalisationScenario(configDir, writeLocalisationScenario(tmp, s), perception), 0),
      judged);
  out["symmetry_errors" + suffix] = errors;
  out["symmetry_judged" + suffix] = judged;
  std::printf("  symmetry (%s): %d of %d judged estimates mirrored (%d starts, %d returns)\n",
              perception.c_str(), errors, judged, starts, returns);
}

}  // namespace

nlohmann::json benchLocalisation(const BenchOptions& options, const std::filesystem::path& configDir) {
  nlohmann::json out;
  out["quick"] = options.quick;
  const auto tmp =
      std::filesystem::temp_directory_path() / ("splkit_bench_localisation_" + std::to_string(::getpid()));
  std::printf("localisation benchmark%s\n", options.quick ? " (quick)" : "");
  for (const char* perception : {"camera", "truth"}) {
    const std::string suffix = std::string(perception) == "camera" ? "" : "_truth";
    benchRoutePhase(options, configDir, tmp, perception, suffix, out);
    benchKidnapPhase(options, configDir, tmp, perception, suffix, out);
    benchSymmetryPhase(options, configDir, tmp, perception, suffix, out);
  }
  benchLocalisationUpdate(options, out);
  // The scenarios stay for a look (splkit sim --scenario FILE --out DIR, with pictures: added) when asked.
  if (std::getenv("SPLKIT_KEEP_BENCH_SCENARIOS") == nullptr)
    std::filesystem::remove_all(tmp);
  else
    std::printf("scenarios kept in %s\n", tmp.c_str());
  return out;
}

}  // namespace splkit
