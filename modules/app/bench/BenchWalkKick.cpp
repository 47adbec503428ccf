// `splkit bench kick`'s in-walk kicks: the robot walks toward the ball and kicks it without stopping
// (motion/walk/InWalkKick), every figure from the simulator's ground truth.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>

#include "modules/app/bench/BenchKickRuns.h"
#include "modules/app/bench/Benchmarks.h"
#include "motion/walk/InWalkKick.h"
#include "motion/walk/WalkParameters.h"

namespace splkit {

namespace {

// In-walk kicks of one distance and direction (deg, robot frame, + left): the ball ahead of the robot in
// the kicking foot's lane (where the pre-step puts it, by the default parameters), placed and walked up
// to at varied distances and speeds.
KickSeries walkKickSeries(const std::filesystem::path& configDir, const std::filesystem::path& dir,
                          const motion::InWalkKick& kicks, double distance, double deg, int count,
                          int& index) {
  std::mt19937_64 rng(static_cast<std::uint64_t>(2000 * distance + deg + 11));
  std::uniform_real_distribution<double> jitter(-0.015, 0.015), ahead(0.3, 0.5), speed(0.1, 0.2);
  const Eigen::Vector2d d(std::cos(deg * M_PI / 180), std::sin(deg * M_PI / 180));
  const Eigen::Vector2d at = deg == 0.0 ? Eigen::Vector2d(-4.0, 0.0) : Eigen::Vector2d(-1.0, 0.0);
  const double separation = motion::WalkParameters{}.footSeparation;
  KickSeries s;
  for (int k = 0; k < count; ++k) {
    const motion::Side foot = deg != 0.0   ? (deg > 0 ? motion::Side::Left : motion::Side::Right)
                              : k % 2 == 0 ? motion::Side::Left
                                           : motion::Side::Right;
    motion::WalkKickPlan plan;
    std::string why;
    if (!kicks.plan(foot, d, distance, plan, why)) throw std::logic_error("bench walk kick: " + why);
    const double standingY = foot == motion::Side::Left ? -separation / 2 : separation / 2;
    const Eigen::Vector2d ball(ahead(rng), standingY + plan.ball.y() + jitter(rng));
    KickRun run;
    run.at = at, run.ball = ball, run.target = ball + distance * d;
    run.walkSpeed = speed(rng);
    run.rollSeconds = motion::launchSpeed(kicks.parameters().launch, distance) / 0.33 + 1.0;
    const KickResult r = kickOnce(configDir, dir, index++, run);
    s.add(r);
    if (std::getenv("SPLKIT_BENCH_KICK_EACH") != nullptr)
      std::printf(
          "    walk kick %d: %s foot, ball (%.3f, %.3f), walking %.2f m/s: reached %.2f m, direction %+.1f "
          "deg, kick step %.2f s, pre-step %.2f s%s%s\n",
          index - 1, foot == motion::Side::Left ? "left" : "right", ball.x(), ball.y(), run.walkSpeed,
          r.reached, r.directionErr * 180 / M_PI, r.seconds, r.preStepSeconds, r.fell ? ", fell" : "",
          r.refused ? (", refused: " + r.refusal).c_str() : "");
  }
  return s;
}

}  // namespace

std::vector<KickSeries> benchWalkKick(const BenchOptions& options, const std::filesystem::path& configDir,
                                      const motion::BodyModel& model, const std::filesystem::path& dir,
                                      const std::vector<double>& asked, int& index, nlohmann::json& out) {
  const motion::InWalkKick kicks(model, motion::InWalkKickParameters{},
                                 motion::WalkParameters{}.footSeparation);
  const int count = options.quick ? 2 : 20;
  std::printf("  in-walk kicks: %d per series, walking at 0.1-0.2 m/s toward the ball\n", count);
  int falls = 0, made = 0;
  std::vector<double> directions, seconds, preSteps;
  const auto gather = [&](const KickSeries& s) {
    falls += s.falls;
    made += static_cast<int>(s.reached.size()) + s.falls + s.refused;
    directions.insert(directions.end(), s.direction.begin(), s.direction.end());
    seconds.insert(seconds.end(), s.seconds.begin(), s.seconds.end());
    preSteps.insert(preSteps.end(), s.preStep.begin(), s.preStep.end());
  };
  std::vector<KickSeries> straight;
  for (const double d : asked) {
    straight.push_back(walkKickSeries(configDir, dir, kicks, d, 0.0, count, index));
    reportSeries("walk_kick_d" + std::to_string(static_cast<int>(d)), d, straight.back(), out);
    gather(straight.back());
  }
  for (const auto& [deg, distance] : {std::pair{45.0, 2.0}, {-45.0, 2.0}, {90.0, 1.0}, {-90.0, 1.0}}) {
    const KickSeries s =
        walkKickSeries(configDir, dir, kicks, distance, deg, options.quick ? 1 : count / 2, index);
    reportSeries(std::string("walk_kick_") + (deg > 0 ? "left" : "right") +
                     std::to_string(static_cast<int>(std::abs(deg))),
                 distance, s, out);
    gather(s);
  }
  out["walk_kick_direction_rms_deg"] = kickRms(directions);
  out["walk_kick_falls"] = falls;
  out["walk_kick_kicks"] = made;
  out["walk_kick_s"] = kickMean(seconds);
  out["walk_kick_s_max"] = seconds.empty() ? NAN : *std::max_element(seconds.begin(), seconds.end());
  out["walk_kick_prestep_s"] = kickMean(preSteps);
  std::printf(
      "  walk_kick_direction_rms_deg %.2f, falls %d of %d, walk_kick_s %.2f (max %.2f; the pre-step before "
      "it %.2f)\n",
      kickRms(directions), falls, made, kickMean(seconds), out["walk_kick_s_max"].get<double>(),
      kickMean(preSteps));
  return straight;
}

}  // namespace splkit
