// `splkit bench kick`: the kick engine in full dynamics. Every kick is a run of the whole program (a
// MotionScript kick request, MotionEngine, the simulated NAO and ball); every figure is measured from the
// simulator's ground truth (where the ball stopped, whether the robot fell), never from the plan.

#include <unistd.h>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <random>
#include <sstream>

#include "framework/Config.h"
#include "modules/app/SimRun.h"
#include "modules/app/bench/BenchKickCost.h"
#include "modules/app/bench/BenchKickRuns.h"
#include "modules/app/bench/Benchmarks.h"
#include "modules/app/plot/Plot.h"
#include "modules/robot/KinematicModel.h"
#include "modules/robot/RobotDescription.h"
#include "motion/kick/KickPlanner.h"
#include "motion/walk/WalkEngine.h"

namespace splkit {

namespace {

// The kicks of one distance and direction (deg, robot frame; + to the left), from varied placements of
// the ball in front of either foot.
KickSeries kickSeries(const std::filesystem::path& configDir, const std::filesystem::path& dir,
                      const motion::KickPlanner& planner, double distance, double deg, int count,
                      int& index) {
  std::mt19937_64 rng(static_cast<std::uint64_t>(1000 * distance + deg + 7));
  std::uniform_real_distribution<double> jitter(-0.015, 0.015);
  const Eigen::Vector2d d(std::cos(deg * M_PI / 180), std::sin(deg * M_PI / 180));
  // Room to roll: straight kicks start from the own goal area, angled ones from mid-field.
  const Eigen::Vector2d at = deg == 0.0 ? Eigen::Vector2d(-4.0, 0.0) : Eigen::Vector2d(-1.0, 0.0);
  const double speed = motion::launchSpeed(planner.parameters().launch, distance);
  KickSeries s;
  for (int k = 0; k < count; ++k) {
    // Straight kicks alternate the feet; angled ones are placed for the foot the planner aligns for (the
    // inward one).
    motion::Side foot = k % 2 == 0 ? motion::Side::Left : motion::Side::Right;
    if (deg != 0.0) foot = planner.preferredFoot(Eigen::Vector2d::Zero(), d);
    const Eigen::Vector2d ball = planner.nominalBall(foot, d) + Eigen::Vector2d(jitter(rng), jitter(rng));
    KickRun run;
    run.at = at, run.ball = ball, run.target = ball + distance * d, run.rollSeconds = speed / 0.33 + 2.0;
    const KickResult r = kickOnce(configDir, dir, index++, run);
    s.add(r);
    if (std::getenv("SPLKIT_BENCH_KICK_EACH") != nullptr)
      std::printf(
          "    kick %d: %s foot, ball (%.3f, %.3f): reached %.2f m, direction %+.1f deg, turned %+.1f "
          "deg%s%s\n",
          index - 1, foot == motion::Side::Left ? "left" : "right", ball.x(), ball.y(), r.reached,
          r.directionErr * 180 / M_PI, r.turn * 180 / M_PI, r.fell ? ", fell" : "",
          r.refused ? (", refused: " + r.refusal).c_str() : "");
  }
  return s;
}

// The mean reached distance of each series with +-1 sd bars (a NaN ends each bar's line).
void addSeries(plot::Chart& c, const std::string& name, const std::vector<double>& asked,
               const std::vector<KickSeries>& series, double offset) {
  plot::Series means{name + ": mean reached", {}, {}};
  plot::Series bars{name + ": +-1 sd", {}, {}};
  for (std::size_t i = 0; i < asked.size(); ++i) {
    const double m = kickMean(series[i].reached), sd = kickSd(series[i].reached);
    means.x.push_back(asked[i] + offset), means.y.push_back(m);
    for (const double y : {m - sd, m + sd, std::nan("")})
      bars.x.push_back(asked[i] + offset), bars.y.push_back(y);
  }
  c.series.push_back(means);
  c.series.push_back(bars);
}

void drawAccuracy(const std::filesystem::path& png, const std::vector<double>& asked,
                  const std::vector<KickSeries>& straight, const std::vector<KickSeries>& inWalk) {
  plot::Chart c;
  c.title = "Straight kicks: reached against asked distance (mean, +-1 sd)";
  c.xLabel = "asked distance (m)";
  c.yLabel = "reached distance (m)";
  c.series = {plot::Series{"reached = asked", {0.0, 7.0}, {0.0, 7.0}}};
  addSeries(c, "from the stand", asked, straight, -0.05);
  addSeries(c, "in the walk", asked, inWalk, 0.05);
  plot::writeChart(png, c);
}

}  // namespace

nlohmann::json benchKick(const BenchOptions& options, const std::filesystem::path& configDir) {
  nlohmann::json out;
  const RobotDescription robot = RobotDescription::fromConfig(
      Config::loadFile((configDir / "robots" / "nao_v6.yaml").string()).root()["robot"]);
  const motion::BodyModel model = kinematicModel(robot);
  // The kick starts from the walk's stand, as MotionEngine plays it (default parameters: the bench's
  // scenarios set none).
  motion::JointAngles stand{};
  for (std::size_t i = 0; i < kJointCount; ++i)
    stand[i] = robot.pose("stand")[i];
  const motion::WalkEngine walk(model, motion::WalkParameters{}, stand);
  const motion::KickPlanner planner(model, motion::KickParameters{}, walk.standAngles());
  std::printf("kick benchmark\n");
  benchKickCost(options, model, walk.standAngles(), out);
  const auto tmp =
      std::filesystem::temp_directory_path() / ("splkit_bench_kick_" + std::to_string(::getpid()));
  std::filesystem::create_directories(tmp);
  const int count = options.quick ? 2 : 20;
  const std::vector<double> asked =
      options.quick ? std::vector<double>{1, 3} : std::vector<double>{1, 2, 3, 4, 5, 6};
  std::printf("  %d kicks per series, dynamic fidelity, measured from the ground truth\n", count);
  int index = 0, falls = 0;
  std::vector<KickSeries> straight;
  std::vector<double> directions, seconds;
  for (const double d : asked) {
    straight.push_back(kickSeries(configDir, tmp, planner, d, 0.0, count, index));
    const KickSeries& s = straight.back();
    reportSeries("d" + std::to_string(static_cast<int>(d)), d, s, out);
    falls += s.falls;
    directions.insert(directions.end(), s.direction.begin(), s.direction.end());
    seconds.insert(seconds.end(), s.seconds.begin(), s.seconds.end());
  }
  for (const double deg : {45.0, -45.0, 90.0, -90.0}) {
    const KickSeries s = kickSeries(configDir, tmp, planner, 2.0, deg, options.quick ? 1 : count / 2, index);
    const std::string key =
        std::string(deg > 0 ? "left" : "right") + std::to_string(static_cast<int>(std::abs(deg)));
    reportSeries(key, 2.0, s, out);
    falls += s.falls;
    directions.insert(directions.end(), s.direction.begin(), s.direction.end());
    seconds.insert(seconds.end(), s.seconds.begin(), s.seconds.end());
  }
  out["direction_rms_deg"] = kickRms(directions);
  out["falls"] = falls;
  out["kicks"] = index;
  out["kick_s"] = kickMean(seconds);
  out["kick_s_max"] = seconds.empty() ? NAN : *std::max_element(seconds.begin(), seconds.end());
  std::printf("  direction_rms_deg %.2f over all kicks, falls %d of %d, kick_s %.2f (max %.2f)\n",
              kickRms(directions), falls, index, kickMean(seconds), out["kick_s_max"].get<double>());
  const std::vector<KickSeries> inWalk = benchWalkKick(options, configDir, model, tmp, asked, index, out);
  const auto png = options.pictures / "kick_accuracy.png";
  drawAccuracy(png, asked, straight, inWalk);
  std::printf("  wrote %s\n", png.string().c_str());
  std::filesystem::remove_all(tmp);
  return out;
}

}  // namespace splkit
