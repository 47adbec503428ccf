#pragma once

// The NAO V6 body as a motion::BodyModel built by hand from FACTS.md 1 (offsets, limits, masses), so the
// kinematics tests need neither the config loader nor modules/.

#include <string>

#include "motion/kinematics/BodyModel.h"

namespace splkit::test {

inline motion::BodyModel naoModel() {
  using motion::BodyLink;
  namespace j = motion::joint;
  motion::BodyModel m;
  auto add = [&](const std::string& name, const std::string& parent, int joint, Eigen::Vector3d origin,
                 Eigen::Vector3d axis, double mass, Eigen::Vector3d com) {
    BodyLink l;
    l.name = name;
    l.parent = parent.empty() ? -1 : m.linkIndex(parent);
    l.joint = joint;
    l.origin = origin;
    l.axis = axis;
    l.mass = mass;
    l.com = com;
    m.links.push_back(l);
  };
  const Eigen::Vector3d X = Eigen::Vector3d::UnitX(), Y = Eigen::Vector3d::UnitY(),
                        Z = Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d O = Eigen::Vector3d::Zero();
  add("torso", "", -1, O, Z, 1.0496, {-0.00413, 0, 0.04342});
  add("HeadYaw", "torso", j::HeadYaw, {0, 0, 0.1265}, Z, 0.0784, {0, 0, -0.02742});
  add("HeadPitch", "HeadYaw", j::HeadPitch, O, Y, 0.6053, {-0.00112, 0, 0.05258});
  for (const int s : {1, -1}) {
    const std::string p = s > 0 ? "L" : "R";
    const bool left = s > 0;
    add(p + "ShoulderPitch", "torso", left ? j::LShoulderPitch : j::RShoulderPitch, {0, s * 0.098, 0.100}, Y,
        0.0930, {-0.00165, -s * 0.02663, 0.00014});
    add(p + "ShoulderRoll", p + "ShoulderPitch", left ? j::LShoulderRoll : j::RShoulderRoll, O, Z, 0.1578,
        {0.02455, s * 0.00563, 0.0033});
    add(p + "ElbowYaw", p + "ShoulderRoll", left ? j::LElbowYaw : j::RElbowYaw, {0.105, s * 0.015, 0}, X,
        0.0648, {-0.02744, 0, -0.00014});
    add(p + "ElbowRoll", p + "ElbowYaw", left ? j::LElbowRoll : j::RElbowRoll, O, Z, 0.0776,
        {0.02556, s * 0.00281, 0.00076});
    add(p + "WristYaw", p + "ElbowRoll", left ? j::LWristYaw : j::RWristYaw, {0.05595, 0, 0}, X, 0.1853,
        {0.03434, -s * 0.00088, 0.00308});
  }
  const double r = 0.70710678118654752;
  for (const int s : {1, -1}) {
    const std::string p = s > 0 ? "L" : "R";
    const bool left = s > 0;
    add(p + "HipYawPitch", "torso", left ? j::LHipYawPitch : -1, {0, s * 0.050, -0.085}, {0, r, -s * r},
        0.0698, {-0.00781, -s * 0.01114, 0.02661});
    if (!left) m.links.back().gearedTo = m.linkIndex("LHipYawPitch");
    add(p + "HipRoll", p + "HipYawPitch", left ? j::LHipRoll : j::RHipRoll, O, X, 0.1405,
        {-0.01549, s * 0.00029, -0.00515});
    add(p + "HipPitch", p + "HipRoll", left ? j::LHipPitch : j::RHipPitch, O, Y, 0.3897,
        {0.00138, s * 0.00221, -0.05373});
    add(p + "KneePitch", p + "HipPitch", left ? j::LKneePitch : j::RKneePitch, {0, 0, -0.100}, Y, 0.3014,
        {0.00453, s * 0.00225, -0.04936});
    add(p + "AnklePitch", p + "KneePitch", left ? j::LAnklePitch : j::RAnklePitch, {0, 0, -0.1029}, Y, 0.1342,
        {0.00045, s * 0.00029, 0.00685});
    add(p + "AnkleRoll", p + "AnklePitch", left ? j::LAnkleRoll : j::RAnkleRoll, O, X, 0.1718,
        {0.02542, s * 0.0033, -0.03239});
  }
  // Limits in LoLA order (FACTS.md 1; right rolls mirrored).
  const double lim[25][3] = {
      {-2.0857, 2.0857, 8.27}, {-0.6720, 0.5149, 7.19},  {-2.0857, 2.0857, 8.27}, {-0.3142, 1.3265, 7.19},
      {-2.0857, 2.0857, 8.27}, {-1.5446, -0.0349, 7.19}, {-1.8239, 1.8239, 24.6}, {-1.1453, 0.7407, 4.16},
      {-0.3794, 0.7905, 4.16}, {-1.5359, 0.4840, 6.40},  {-0.0923, 2.1126, 6.40}, {-1.1894, 0.9226, 6.40},
      {-0.3978, 0.7690, 4.16}, {-0.7905, 0.3794, 4.16},  {-1.5359, 0.4840, 6.40}, {-0.0923, 2.1126, 6.40},
      {-1.1894, 0.9226, 6.40}, {-0.7690, 0.3978, 4.16},  {-2.0857, 2.0857, 8.27}, {-1.3265, 0.3142, 7.19},
      {-2.0857, 2.0857, 8.27}, {0.0349, 1.5446, 7.19},   {-1.8239, 1.8239, 24.6}, {0.0, 1.0, 8.33},
      {0.0, 1.0, 8.33}};
  for (int i = 0; i < 25; ++i) {
    m.lower[static_cast<std::size_t>(i)] = lim[i][0];
    m.upper[static_cast<std::size_t>(i)] = lim[i][1];
    m.maxSpeed[static_cast<std::size_t>(i)] = lim[i][2];
  }
  m.soleInFoot = {0.02, 0.0, -0.04519};
  m.handOffset = {0.05775, 0.0, 0.01231};
  m.finalize();
  return m;
}

// The walk's starting pose: knees bent, feet under the hips (config/robots/nao_v6.yaml's stand).
inline motion::JointAngles naoStandPose() {
  namespace j = motion::joint;
  motion::JointAngles q{};
  q[j::LShoulderPitch] = q[j::RShoulderPitch] = 1.5708;
  q[j::LShoulderRoll] = 0.15;
  q[j::RShoulderRoll] = -0.15;
  q[j::LHipPitch] = q[j::RHipPitch] = -0.436;
  q[j::LKneePitch] = q[j::RKneePitch] = 0.873;
  q[j::LAnklePitch] = q[j::RAnklePitch] = -0.436;
  return q;
}

// One model shared by a test binary's tests (building it is cheap, but it never changes).
inline const motion::BodyModel& nao() {
  static const motion::BodyModel m = naoModel();
  return m;
}

}  // namespace splkit::test
