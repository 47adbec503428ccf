#include "modules/sim/SimCameras.h"

#include <algorithm>
#include <stdexcept>
#include <thread>

#include "framework/Random.h"

namespace splkit {

SimCameras::SimCameras(const FieldDescription& field, const SimCameraSettings& settings,
                       const ThreadSpec& ticks, std::uint64_t seed, int threads)
    : field_(field),
      renderer_(field),
      settings_(settings),
      ticks_(ticks),
      seed_(seed),
      threads_(std::max(1, threads)) {
  if (!ticks_.periodic() || ticks_.due(1) <= 0) {
    // A triggered thread has no due times to pace the cameras by: the NAO's own 30 Hz then.
    ticks_.trigger.clear();
    ticks_.periodNs = kNanosPerSecond;
    ticks_.periodDen = 30;
  }
  for (std::size_t c = 0; c < 2; ++c) {
    if (settings_.width[c] <= 0 || settings_.height[c] <= 0 || settings_.width[c] % 2 != 0)
      throw std::invalid_argument("camera image size " + std::to_string(settings_.width[c]) + "x" +
                                  std::to_string(settings_.height[c]) +
                                  " is not a YUYV size (positive, even width)");
  }
}

bool SimCameras::update(Time t, Time cycle, const std::vector<SimCameraRobot>& robots,
                        const BallState& ball) {
  if (ticks_.due(nextTick_) > t + cycle) return false;
  // One frame serves every tick up to the next body instant (a pacing thread faster than the body).
  while (ticks_.due(nextTick_) <= t + cycle)
    ++nextTick_;
  RenderScene scene;
  scene.field = &field_;
  RenderBall b;
  b.centre = ball.position;
  b.radius = field_.ball.radius;
  scene.balls.push_back(b);
  // Scenes first (they read the world), then the pictures (they only read the scenes).
  std::vector<RenderScene> scenes(robots.size(), scene);
  std::vector<std::uint64_t> seeds(robots.size());
  std::vector<SimBody::CameraPoses> poses(robots.size());
  for (std::size_t i = 0; i < robots.size(); ++i) {
    // Everyone but the robot itself (its own body is not drawn: no chest or feet in the bottom camera).
    for (std::size_t j = 0; j < robots.size(); ++j) {
      if (j == i) continue;
      RenderRobot r;
      r.torsoToField = robots[j].body->robot().torsoPose();
      r.jersey = robots[j].jersey;
      scenes[i].robots.push_back(r);
    }
    seeds[i] = mixSeeds(mixSeeds(seed_, i + 1), captures_);
    poses[i] = robots[i].body->cameraPoses();
  }
  const std::size_t lanes = std::min<std::size_t>(static_cast<std::size_t>(threads_), robots.size());
  auto lane = [&](std::size_t k) {
    for (std::size_t i = k; i < robots.size(); i += lanes)
      robots[i].body->capture(renderer_, scenes[i], settings_, poses[i], seeds[i], t);
  };
  std::vector<std::thread> helpers;
  for (std::size_t k = 1; k < lanes; ++k)
    helpers.emplace_back(lane, k);
  lane(0);
  for (auto& h : helpers)
    h.join();
  ++captures_;
  return true;
}

}  // namespace splkit
