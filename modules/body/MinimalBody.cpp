#include "modules/body/MinimalBody.h"

#include <algorithm>
#include <cmath>

namespace splkit {

MinimalBody::MinimalBody(RobotDescription robot, const MinimalBodyOptions& options)
    : robot_(std::move(robot)), options_(options), random_(options.seed) {
  if (!options_.initialPose.empty()) position_ = robot_.pose(options_.initialPose);
  command_.position = position_;
  step(0);
}

std::string MinimalBody::description() const {
  return "minimal body '" + robot_.name +
         "': joint servos only (speed-limited tracking, encoder noise); no physics, constant IMU/FSR/battery";
}

void MinimalBody::step(Time t) {
  std::lock_guard lock(mutex_);
  const double dt = std::max<double>(0.0, toSeconds(t - time_));
  time_ = t;
  for (std::size_t i = 0; i < kJointCount; ++i) {
    const JointDescription& lim = robot_.joints[i];
    const float stiffness = std::clamp(command_.stiffness[i], 0.0f, 1.0f);
    if (stiffness <= 0.0f) continue;
    const float target = std::clamp(command_.position[i], lim.lower, lim.upper);
    const auto maxStep = static_cast<float>(lim.maxSpeed * stiffness * dt);
    position_[i] += std::clamp(target - position_[i], -maxStep, maxStep);
  }
  SensorFrame f;
  f.time = t;
  f.sequence = cycle_++;
  for (std::size_t i = 0; i < kJointCount; ++i) {
    const double noise = options_.jointNoiseRad > 0 ? random_.normal(0.0, options_.jointNoiseRad) : 0.0;
    f.position[i] = position_[i] + static_cast<float>(noise);
    f.stiffness[i] = std::clamp(command_.stiffness[i], 0.0f, 1.0f);
    f.temperature[i] = 30.0f;
  }
  f.accelerometer = Eigen::Vector3f(0.0f, 0.0f, 9.81f);
  f.batteryCharge = 1.0f;
  frame_ = f;
}

SensorFrame MinimalBody::sensors() {
  std::lock_guard lock(mutex_);
  return frame_;
}

void MinimalBody::actuate(const ActuatorFrame& command) {
  std::lock_guard lock(mutex_);
  for (std::size_t i = 0; i < kJointCount; ++i) {
    // A non-finite command is ignored for that joint rather than driving the servo anywhere.
    if (std::isfinite(command.position[i])) command_.position[i] = command.position[i];
    if (std::isfinite(command.stiffness[i])) command_.stiffness[i] = command.stiffness[i];
  }
  command_.leds = command.leds;
}

JointArray<float> MinimalBody::truePositions() const {
  std::lock_guard lock(mutex_);
  return position_;
}

}  // namespace splkit
