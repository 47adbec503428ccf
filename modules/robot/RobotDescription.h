#pragma once

// The robot model as data (config/robots/*.yaml): joints with limits, speeds and torques, and named key
// poses. Loaded once; bodies and motion modules take what they need from it. Later issues add masses,
// inertias and link offsets here, so another body can be described without code changes.

#include <map>
#include <string>

#include "framework/Body.h"
#include "framework/Config.h"

namespace splkit {

struct JointDescription {
  float lower = 0.0f;      // rad
  float upper = 0.0f;      // rad
  float maxSpeed = 1.0f;   // rad/s, no load
  float maxTorque = 0.0f;  // N m
};

struct RobotDescription {
  std::string name;
  Time cycleTime = fromMilliseconds(12);
  JointArray<JointDescription> joints{};
  std::map<std::string, JointArray<float>> poses;

  // Reads the `robot` section; every joint of the body interface must be described. Errors carry file:line.
  static RobotDescription fromConfig(const ConfigNode& robot);
  const JointArray<float>& pose(const std::string& name) const;  // std::out_of_range with the known names
  float clamp(Joint j, float angle) const;
};

}  // namespace splkit
