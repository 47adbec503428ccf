#include "modules/app/bench/BenchKickRuns.h"

#include <cmath>
#include <cstdio>
#include <fstream>

#include "modules/app/SimRun.h"

namespace splkit {

// The kick as a MotionScript step: from the stand, or with a walk velocity (in-walk).
KickResult kickOnce(const std::filesystem::path& configDir, const std::filesystem::path& dir, int index,
                    const KickRun& k) {
  const auto file = dir / ("kick_" + std::to_string(index) + ".yaml");
  const bool walking = k.walkSpeed > 0.0;
  const double request = 1.5, after = walking ? k.walkSeconds : 2.5;
  std::ofstream out(file);
  out.precision(9);
  out << "name: bench_kick\nduration: " << request + after + k.rollSeconds << "\nseed: " << 100 + index
      << "\nfidelity: dynamic\ngame: {referee: false}\nball: {at: [" << k.at.x() + k.ball.x() << ", "
      << k.at.y() + k.ball.y() << "]}\nteams:\n  - number: 5\n    robots: [{player: 1, at: [" << k.at.x()
      << ", " << k.at.y() << ", 0.0], pose: stand}]\nmodules:\n  MotionScript:\n    steps:\n"
      << "      - {at: 0.3, pose: stand, duration: 0.5}\n"
      << "      - {at: " << request << ", kick: {ball: [" << k.ball.x() << ", " << k.ball.y()
      << "], target: [" << k.target.x() << ", " << k.target.y() << "]";
  if (walking) out << ", walk: [" << k.walkSpeed << ", 0, 0]";
  out << "}}\n";
  if (walking) out << "      - {at: " << request + after << ", pose: stand}\n";
  out.close();
  SimOptions sim;
  sim.configDir = configDir;
  sim.scenario = file.string();
  sim.perception = "truth";
  sim.parallel = false;
  const nlohmann::json s = runSimulation(sim);
  const auto& robot = s.at("robots").at(0);
  const auto& m = robot.at("final_motion");
  KickResult r;
  r.fell = s.at("falls").get<int>() > 0 || robot.at("fallen_at_end").get<bool>();
  const std::string prefix = walking ? "walkKick" : "kick";
  r.refusal = m.value(prefix + "Refusal", "");
  r.refused = !r.fell && m.at(prefix + "s").get<int>() == 0 && (walking || !r.refusal.empty());
  if (r.refused && r.refusal.empty()) r.refusal = "still waiting at the end";
  r.seconds = m.value(prefix + "Seconds", 0.0);
  r.preStepSeconds = m.value("walkKickPreStepSeconds", 0.0);
  const Eigen::Vector2d end(s.at("ball_final")[0].get<double>(), s.at("ball_final")[1].get<double>());
  const Eigen::Vector2d moved = end - (k.at + k.ball), asked = k.target - k.ball;
  r.reached = moved.norm();
  r.directionErr =
      std::remainder(std::atan2(moved.y(), moved.x()) - std::atan2(asked.y(), asked.x()), 2 * M_PI);
  r.turn = robot.at("final_pose")[2].get<double>();
  return r;
}

void KickSeries::add(const KickResult& r) {
  falls += r.fell ? 1 : 0;
  if (r.refused) {
    ++refused;
    return;
  }
  if (r.fell) return;  // counted as a fall; where the ball went is no kick's distance
  reached.push_back(r.reached);
  direction.push_back(r.directionErr * 180 / M_PI);
  turn.push_back(r.turn * 180 / M_PI);
  seconds.push_back(r.seconds);
  preStep.push_back(r.preStepSeconds);
}

double kickMean(const std::vector<double>& v) {
  double s = 0.0;
  for (const double x : v)
    s += x;
  return v.empty() ? NAN : s / static_cast<double>(v.size());
}

double kickSd(const std::vector<double>& v) {
  if (v.size() < 2) return NAN;
  const double m = kickMean(v);
  double s = 0.0;
  for (const double x : v)
    s += (x - m) * (x - m);
  return std::sqrt(s / static_cast<double>(v.size() - 1));
}

double kickRms(const std::vector<double>& v) {
  double s = 0.0;
  for (const double x : v)
    s += x * x;
  return v.empty() ? NAN : std::sqrt(s / static_cast<double>(v.size()));
}

void reportSeries(const std::string& key, double distance, const KickSeries& s, nlohmann::json& out) {
  const double m = kickMean(s.reached);
  const double sem = kickSd(s.reached) / std::sqrt(static_cast<double>(s.reached.size()));
  out[key + "_mean_m"] = m;
  out[key + "_sem_pct"] = 100.0 * sem / m;
  out[key + "_abs_err_pct"] = 100.0 * std::abs(m - distance) / distance;
  out[key + "_sd_m"] = kickSd(s.reached);
  out[key + "_kicks"] = s.reached.size();
  out[key + "_refused"] = s.refused;
  out[key + "_direction_rms_deg"] = kickRms(s.direction);
  std::printf(
      "  %-4s asked %.1f m: reached %.2f m (sd %.2f, sem %.1f %%, error %.1f %%), direction rms %.1f deg, "
      "%zu kicks, %d refused, %d falls\n",
      key.c_str(), distance, m, kickSd(s.reached), 100.0 * sem / m, 100.0 * std::abs(m - distance) / distance,
      kickRms(s.direction), s.reached.size(), s.refused, s.falls);
}

}  // namespace splkit
