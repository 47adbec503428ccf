#include "modules/robot/RobotDescription.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace splkit {

RobotDescription RobotDescription::fromConfig(const ConfigNode& robot) {
  if (!robot.isDefined()) throw ConfigError(robot.location(), "missing 'robot' section");
  robot.checkKeys({"name", "cycle_ms", "joints", "poses"});
  RobotDescription d;
  d.name = robot.required<std::string>("name");
  if (robot.has("cycle_ms"))
    d.cycleTime = fromSeconds(robot["cycle_ms"].asInRange<double>(1.0, 100.0) * 1e-3);
  const ConfigNode joints = robot["joints"];
  if (!joints.isMap()) robot.fail("'joints' must map each joint name to {lower, upper, speed, effort}");
  std::array<bool, kJointCount> seen{};
  for (const auto& name : joints.keys()) {
    const ConfigNode j = joints[name];
    const auto id = jointFromName(name);
    if (!id) j.fail("unknown joint '" + name + "' (joints follow LoLA's names, e.g. LHipPitch)");
    j.checkKeys({"lower", "upper", "speed", "effort"});
    JointDescription& out = d.joints[static_cast<std::size_t>(*id)];
    out.lower = j.required<float>("lower");
    out.upper = j.required<float>("upper");
    if (!(out.lower < out.upper)) j.fail("lower limit must be below upper limit");
    out.maxSpeed = j["speed"].asInRange<float>(0.01f, 100.0f);
    out.maxTorque = j.get<float>("effort", 0.0f);
    seen[static_cast<std::size_t>(*id)] = true;
  }
  for (std::size_t i = 0; i < kJointCount; ++i) {
    if (!seen[i])
      joints.fail(std::string("joint '") + jointName(static_cast<Joint>(i)) + "' is not described");
  }
  const ConfigNode poses = robot["poses"];
  if (poses.isDefined()) {
    for (const auto& poseName : poses.keys()) {
      const ConfigNode p = poses[poseName];
      if (!p.isMap()) p.fail("a pose maps joint names to angles");
      JointArray<float> angles{};  // joints a pose leaves out stay at 0
      for (const auto& jn : p.keys()) {
        const auto id = jointFromName(jn);
        if (!id) p[jn].fail("unknown joint '" + jn + "'");
        const JointDescription& lim = d.joints[static_cast<std::size_t>(*id)];
        angles[static_cast<std::size_t>(*id)] = p[jn].asInRange<float>(lim.lower, lim.upper);
      }
      d.poses[poseName] = angles;
    }
  }
  return d;
}

const JointArray<float>& RobotDescription::pose(const std::string& poseName) const {
  auto it = poses.find(poseName);
  if (it == poses.end()) {
    std::string known;
    for (const auto& [n, p] : poses)
      known += (known.empty() ? "" : ", ") + n;
    throw std::out_of_range("robot '" + name + "' has no pose '" + poseName + "' (poses: " + known + ")");
  }
  return it->second;
}

float RobotDescription::clamp(Joint j, float angle) const {
  const JointDescription& lim = joints[static_cast<std::size_t>(j)];
  return std::clamp(angle, lim.lower, lim.upper);
}

}  // namespace splkit
