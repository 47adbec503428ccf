// `splkit bench localisation`'s cost figures: one localisation update (the odometry's prediction and one
// camera frame's percepts) timed offline on the steady clock, in each filter mode, with the prediction
// alone as the baseline. The frames come from the simulator's truth perceiver with its realistic options
// (misses growing with distance, a per-frame tilt error, false points), on a robot walking a circle with
// its head sweeping, generated before any timing starts. Nothing here feeds back into a run.

#include <chrono>
#include <cmath>
#include <cstdio>
#include <vector>

#include "framework/Random.h"
#include "modules/app/bench/Benchmarks.h"
#include "modules/sim/TruthPercepts.h"
#include "perception/localisation/Localiser.h"
#include "perception/vision/CameraMounts.h"

namespace splkit {

namespace {

constexpr int kUpdateTicks = 900;  // 30 s at 30 Hz
constexpr double kUpdateTorsoHeight = 0.32;

struct UpdateTick {
  Eigen::Vector3d odometry;
  std::array<vision::CameraPercepts, 2> frames;
};

// A walk on a circle of 1.5 m about (-1.5, 0) at 0.2 m/s, the head sweeping +-1 rad; the odometry reports
// 5 % short, as the walk does.
std::vector<UpdateTick> updateTicks(const FieldDescription& field, int ticks) {
  TruthPerceptionParameters p;
  p.missPerMetre = 0.05;
  p.tiltSigma = 0.01;
  p.falseRate = 0.05;
  const TruthPerceiver perceiver(field, p);
  Random random(41);
  std::vector<UpdateTick> out;
  for (int i = 0; i < ticks; ++i) {
    const double t = i / 30.0, angle = 0.2 * t / 1.5;
    const Eigen::Vector3d pose(-1.5 + 1.5 * std::sin(angle), -1.5 * std::cos(angle), angle);
    TruthView view;
    view.torsoToField = Eigen::Isometry3d::Identity();
    view.torsoToField.translate(Eigen::Vector3d(pose.x(), pose.y(), kUpdateTorsoHeight));
    view.torsoToField.rotate(Eigen::AngleAxisd(pose.z(), Eigen::Vector3d::UnitZ()));
    const double yaw = std::sin(0.8 * t);
    for (int c = 0; c < 2; ++c)
      view.cameraToField[c] =
          view.torsoToField * vision::cameraToTorso(static_cast<vision::Camera>(c), yaw, 0.1);
    UpdateTick tick;
    tick.odometry =
        Eigen::Vector3d(0.95 * 1.5 * std::sin(angle), 0.95 * (1.5 - 1.5 * std::cos(angle)), angle);
    for (int c = 0; c < 2; ++c) {
      tick.frames[c] = perceiver.perceive(static_cast<vision::Camera>(c), view, random);
      tick.frames[c].time = static_cast<std::int64_t>(t * 1e9);
      tick.frames[c].sequence = static_cast<std::uint64_t>(i + 1);
    }
    out.push_back(std::move(tick));
  }
  return out;
}

double elapsedUs(std::chrono::steady_clock::time_point a, std::chrono::steady_clock::time_point b) {
  return std::chrono::duration<double, std::micro>(b - a).count();
}

struct UpdateTimes {
  std::vector<double> particles, kalman, predict;
};

// Every camera frame's update, sorted by the mode the filter was in when it came.
void timeLocaliser(localisation::Localiser& l, const std::vector<UpdateTick>& ticks, UpdateTimes& times) {
  using Clock = std::chrono::steady_clock;
  for (const UpdateTick& tick : ticks) {
    const bool kalman = l.mode() == localisation::FilterMode::Kalman;
    auto t0 = Clock::now();
    l.odometry(tick.odometry);
    const auto t1 = Clock::now();
    if (!kalman) times.predict.push_back(elapsedUs(t0, t1));
    for (const vision::CameraPercepts& f : tick.frames) {
      const bool k = l.mode() == localisation::FilterMode::Kalman;
      const auto a = Clock::now();
      l.percepts(f);
      const auto b = Clock::now();
      // The prediction belongs to the frame that follows it.
      const double us = elapsedUs(a, b) + (&f == &tick.frames[0] ? elapsedUs(t0, t1) : 0.0);
      (k ? times.kalman : times.particles).push_back(us);
    }
  }
}

}  // namespace

void benchLocalisationUpdate(const BenchOptions& options, nlohmann::json& out) {
  const FieldDescription field;
  const std::vector<UpdateTick> ticks = updateTicks(field, options.quick ? 150 : kUpdateTicks);
  UpdateTimes times;
  // Particles: global localisation from the own half, never handed over (the costly mode: candidates,
  // injection, clustering every frame).
  localisation::LocaliserParameters particlesOnly;
  particlesOnly.handOver.unimodalSigma = 0.0;  // no cloud is that narrow: never handed over
  localisation::Localiser global(field, particlesOnly, 7);
  timeLocaliser(global, ticks, times);
  // Kalman: the default localiser from the known start, in the Kalman filter once it has it.
  localisation::Localiser tracking(field, {}, 7);
  tracking.knownStart({-1.5, -1.5, 0.0}, Eigen::Vector3d(0.01, 0.01, 0.01).asDiagonal());
  UpdateTimes kalmanTimes;
  timeLocaliser(tracking, ticks, kalmanTimes);
  auto put = [&](const char* name, const std::vector<double>& v) {
    out[std::string(name)] = v.empty() ? nlohmann::json() : nlohmann::json(percentile(v, 0.5));
    out[std::string(name) + "_p95"] = v.empty() ? nlohmann::json() : nlohmann::json(percentile(v, 0.95));
  };
  put("update_us_particles", times.particles);
  put("update_us_kalman", kalmanTimes.kalman);
  put("baseline_predict_us_particles", times.predict);
  const double base = times.predict.empty() ? 0.0 : percentile(times.predict, 0.5);
  out["update_over_predict_particles"] = base > 0 && !times.particles.empty()
                                             ? nlohmann::json(percentile(times.particles, 0.5) / base)
                                             : nlohmann::json();
  out["particle_count"] = particlesOnly.particles.count;
  out["update_frames_particles"] = times.particles.size();
  out["update_frames_kalman"] = kalmanTimes.kalman.size();
  std::printf(
      "  update_us (one core, steady clock): particles median %.0f p95 %.0f (%d particles, %zu frames), "
      "kalman median %.0f p95 %.0f (%zu frames); prediction alone %.1f\n",
      out["update_us_particles"].is_null() ? NAN : out["update_us_particles"].get<double>(),
      out["update_us_particles_p95"].is_null() ? NAN : out["update_us_particles_p95"].get<double>(),
      particlesOnly.particles.count, times.particles.size(),
      out["update_us_kalman"].is_null() ? NAN : out["update_us_kalman"].get<double>(),
      out["update_us_kalman_p95"].is_null() ? NAN : out["update_us_kalman_p95"].get<double>(),
      kalmanTimes.kalman.size(), base);
}

}  // namespace splkit
