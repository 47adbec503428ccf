#include "modules/robot/RobotDescription.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace splkit {

// Key frames index joints by motion's LoLA constants, the description by framework's enum.
static_assert(motion::joint::Count == kJointCount);
static_assert(motion::joint::LHipYawPitch == static_cast<int>(Joint::LHipYawPitch));
static_assert(motion::joint::RShoulderPitch == static_cast<int>(Joint::RShoulderPitch));
static_assert(motion::joint::RHand == static_cast<int>(Joint::RHand));

namespace {

Eigen::Vector3d vec3(const ConfigNode& n) {
  const auto a = n.as<std::array<double, 3>>();
  const Eigen::Vector3d v(a[0], a[1], a[2]);
  if (!v.allFinite()) n.fail("expected three finite numbers");
  return v;
}

ShapeDescription parseShape(const ConfigNode& n) {
  n.checkKeys({"box", "sphere", "capsule_x", "capsule_z", "at"});
  ShapeDescription s;
  int kinds = 0;
  if (n.has("box")) {
    s.kind = ShapeDescription::Kind::Box;
    s.size = vec3(n["box"]);
    ++kinds;
  }
  if (n.has("sphere")) {
    s.kind = ShapeDescription::Kind::Sphere;
    s.size = Eigen::Vector3d::Constant(n["sphere"].asInRange<double>(1e-4, 2.0));
    ++kinds;
  }
  for (const char* key : {"capsule_x", "capsule_z"}) {
    if (!n.has(key)) continue;
    s.kind = key[8] == 'x' ? ShapeDescription::Kind::CapsuleX : ShapeDescription::Kind::CapsuleZ;
    const auto rl = n[key].as<std::array<double, 2>>();
    s.size = {rl[0], rl[1], 0.0};
    ++kinds;
  }
  if (kinds != 1) n.fail("a shape is exactly one of box, sphere, capsule_x, capsule_z");
  const bool flat = s.kind == ShapeDescription::Kind::Box ? (s.size.array() <= 0.0).any()
                                                          : (s.size.head<2>().array() <= 0.0).any();
  if (flat && s.kind != ShapeDescription::Kind::Sphere) n.fail("shape sizes must be positive");
  if (n.has("at")) s.at = vec3(n["at"]);
  return s;
}

// The right-side twin of a left joint (none for LHipYawPitch, whose twin LoLA does not name), and whether
// its angle changes sign: rolls and yaws mirror, pitches and hands do not.
std::optional<Joint> mirrored(Joint j, bool& negate) {
  const std::string name = jointName(j);
  if (name.empty() || name[0] != 'L') return std::nullopt;
  negate = name.find("Roll") != std::string::npos || name.find("Yaw") != std::string::npos;
  return jointFromName("R" + name.substr(1));
}

// `{joint: value, ...}` into `out`, each value in [lo, hi] of that joint (or [0, 1] for stiffness); with
// `symmetric` every left joint also sets its right twin unless the map names the twin itself.
void parseJointMap(const ConfigNode& map, const RobotDescription& d, bool symmetric, bool stiffness,
                   std::array<std::optional<float>, kJointCount>& out) {
  if (!map.isMap())
    map.fail("expected a map of joint names to " + std::string(stiffness ? "stiffness" : "angles"));
  std::array<bool, kJointCount> explicitly{};
  for (const auto& jn : map.keys()) {
    const auto id = jointFromName(jn);
    if (!id) map[jn].fail("unknown joint '" + jn + "' (joints follow LoLA's names, e.g. LHipPitch)");
    const JointDescription& lim = d.joints[static_cast<std::size_t>(*id)];
    out[static_cast<std::size_t>(*id)] =
        stiffness ? map[jn].asInRange<float>(0.0f, 1.0f) : map[jn].asInRange<float>(lim.lower, lim.upper);
    explicitly[static_cast<std::size_t>(*id)] = true;
  }
  if (!symmetric) return;
  for (const auto& jn : map.keys()) {
    bool negate = false;
    const auto twin = mirrored(*jointFromName(jn), negate);
    if (!twin || explicitly[static_cast<std::size_t>(*twin)]) continue;
    const float v = *out[static_cast<std::size_t>(*jointFromName(jn))];
    const float m = stiffness || !negate ? v : -v;
    const JointDescription& lim = d.joints[static_cast<std::size_t>(*twin)];
    if (!stiffness && (m < lim.lower || m > lim.upper))
      map[jn].fail("mirrored to " + std::string(jointName(*twin)) + " it is out of that joint's range");
    out[static_cast<std::size_t>(*twin)] = m;
  }
}

void parseMotions(const ConfigNode& motions, RobotDescription& d) {
  if (!motions.isMap()) motions.fail("'motions' maps motion names to lists of key frames");
  for (const auto& name : motions.keys()) {
    const ConfigNode frames = motions[name];
    if (!frames.isSequence() || frames.size() == 0)
      frames.fail("a motion is a non-empty list of key frames {duration, stiffness, pose, joints, ...}");
    motion::KeyframeSequence seq;
    seq.name = name;
    for (const auto& f : frames.elements()) {
      if (f.has("motion")) {
        // Another motion's frames spliced in (a get-up that ends like another one), written alone.
        f.checkKeys({"motion"});
        const auto other = f["motion"].as<std::string>();
        const auto it = d.motions.find(other);
        if (it == d.motions.end())
          f["motion"].fail("motion '" + other + "' must be described before '" + name + "'");
        seq.frames.insert(seq.frames.end(), it->second.frames.begin(), it->second.frames.end());
        continue;
      }
      f.checkKeys({"duration", "stiffness", "pose", "joints", "joint_stiffness", "symmetric"});
      motion::Keyframe k;
      if (!f.has("duration")) f.fail("missing required key 'duration' (seconds)");
      k.duration = f["duration"].asInRange<double>(0.0, 60.0);
      k.stiffness = f.has("stiffness") ? f["stiffness"].asInRange<float>(0.0f, 1.0f) : 1.0f;
      const bool symmetric = f.get<bool>("symmetric", false);
      if (f.has("pose")) {
        const auto poseName = f["pose"].as<std::string>();
        const auto it = d.poses.find(poseName);
        if (it == d.poses.end()) f["pose"].fail("unknown pose '" + poseName + "'");
        for (std::size_t j = 0; j < kJointCount; ++j)
          k.target[j] = it->second[j];
      }
      if (f.has("joints")) parseJointMap(f["joints"], d, symmetric, false, k.target);
      if (f.has("joint_stiffness")) parseJointMap(f["joint_stiffness"], d, symmetric, true, k.jointStiffness);
      seq.frames.push_back(k);
    }
    d.motions[name] = std::move(seq);
  }
}

}  // namespace

static void parseLinks(const ConfigNode& links, RobotDescription& d) {
  if (!links.isMap()) links.fail("'links' maps link names to {parent, origin, axis, mass, com, shape}");
  std::array<bool, kJointCount> moved{};
  for (const auto& name : links.keys()) {
    const ConfigNode n = links[name];
    n.checkKeys({"parent", "origin", "axis", "mass", "com", "shape", "geared_to"});
    LinkDescription l;
    l.name = name;
    if (d.linkIndex(name) >= 0) n.fail("link '" + name + "' is described twice");
    // A link of mass 0 would be a static body to the physics (and has no inertia); a NAO's lightest
    // link weighs 65 g, the whole robot 5.3 kg.
    l.mass = n["mass"].asInRange<double>(0.001, 100.0);
    l.com = vec3(n["com"]);
    if (n.has("shape")) l.shape = parseShape(n["shape"]);
    if (d.links.empty()) {
      if (n.has("parent")) n["parent"].fail("the first link is the root (the torso) and has no parent");
    } else {
      const auto parent = n.required<std::string>("parent");
      l.parent = d.linkIndex(parent);
      if (l.parent < 0) n["parent"].fail("parent '" + parent + "' must be described before '" + name + "'");
      l.origin = vec3(n["origin"]);
      l.axis = vec3(n["axis"]);
      if (std::abs(l.axis.norm() - 1.0) > 1e-6) n["axis"].fail("the joint axis must be a unit vector");
      // The thigh and the shin: the leg's inverse kinematics solves a triangle of these two lengths.
      if ((name.ends_with("KneePitch") || name.ends_with("AnklePitch")) && l.origin.norm() < 0.01)
        n["origin"].fail("the " + std::string(name.ends_with("KneePitch") ? "thigh" : "shin") + " (" + name +
                         "'s origin) is shorter than 1 cm");
      if (n.has("geared_to")) {
        const auto geared = n["geared_to"].as<std::string>();
        l.gearedTo = d.linkIndex(geared);
        if (l.gearedTo < 0) n["geared_to"].fail("'" + geared + "' must be described before '" + name + "'");
      } else {
        const auto joint = jointFromName(name);
        if (!joint) n.fail("link '" + name + "' is named after no joint (or give geared_to)");
        if (moved[static_cast<std::size_t>(*joint)]) n.fail("joint '" + name + "' moves two links");
        moved[static_cast<std::size_t>(*joint)] = true;
        l.joint = joint;
      }
    }
    d.links.push_back(std::move(l));
  }
}

RobotDescription RobotDescription::fromConfig(const ConfigNode& robot) {
  if (!robot.isDefined()) throw ConfigError(robot.location(), "missing 'robot' section");
  robot.checkKeys({"name", "cycle_ms", "joints", "poses", "motions", "links"});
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
  if (robot.has("motions")) parseMotions(robot["motions"], d);
  if (robot.has("links")) parseLinks(robot["links"], d);
  return d;
}

std::vector<Eigen::Isometry3d> RobotDescription::linkPoses(const JointArray<float>& q) const {
  std::vector<Eigen::Isometry3d> pose(links.size(), Eigen::Isometry3d::Identity());
  std::vector<double> angle(links.size(), 0.0);
  for (std::size_t i = 1; i < links.size(); ++i) {
    const LinkDescription& l = links[i];
    angle[i] = l.gearedTo > 0 ? angle[static_cast<std::size_t>(l.gearedTo)]
                              : (l.joint ? double{q[static_cast<std::size_t>(*l.joint)]} : 0.0);
    pose[i] = pose[static_cast<std::size_t>(l.parent)] * Eigen::Translation3d(l.origin) *
              Eigen::AngleAxisd(angle[i], l.axis);
  }
  return pose;
}

Eigen::Isometry3d RobotDescription::linkPose(int link, const JointArray<float>& q) const {
  auto angle = [&](int i) {
    const LinkDescription& l = links[static_cast<std::size_t>(i)];
    const LinkDescription& source = l.gearedTo > 0 ? links[static_cast<std::size_t>(l.gearedTo)] : l;
    return source.joint ? double{q[static_cast<std::size_t>(*source.joint)]} : 0.0;
  };
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  for (int i = link; i > 0; i = links[static_cast<std::size_t>(i)].parent) {
    const LinkDescription& l = links[static_cast<std::size_t>(i)];
    pose = Eigen::Translation3d(l.origin) * Eigen::AngleAxisd(angle(i), l.axis) * pose;
  }
  return pose;
}

Eigen::Vector3d principalInertia(const LinkDescription& link) {
  const double m = link.mass;
  const auto box = [m](const Eigen::Vector3d& half) -> Eigen::Vector3d {
    const Eigen::Vector3d l2 = (2.0 * half).cwiseAbs2();
    return Eigen::Vector3d(l2.y() + l2.z(), l2.x() + l2.z(), l2.x() + l2.y()) * (m / 12.0);
  };
  const Eigen::Vector3d& size = link.shape.size;
  switch (link.shape.kind) {
    case ShapeDescription::Kind::Box:
      return box(size);
    case ShapeDescription::Kind::Sphere:
      return Eigen::Vector3d::Constant(0.4 * m * size.x() * size.x());
    case ShapeDescription::Kind::CapsuleX:
      return box({size.x() + size.y(), size.x(), size.x()});
    case ShapeDescription::Kind::CapsuleZ:
      return box({size.x(), size.x(), size.x() + size.y()});
    case ShapeDescription::Kind::None:
      break;
  }
  return Eigen::Vector3d::Constant(0.4 * m * 0.02 * 0.02);
}

double RobotDescription::totalMass() const {
  double m = 0.0;
  for (const auto& l : links)
    m += l.mass;
  return m;
}

int RobotDescription::linkIndex(const std::string& linkName) const {
  for (std::size_t i = 0; i < links.size(); ++i) {
    if (links[i].name == linkName) return static_cast<int>(i);
  }
  return -1;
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

const motion::KeyframeSequence& RobotDescription::motion(const std::string& motionName) const {
  auto it = motions.find(motionName);
  if (it == motions.end()) {
    std::string known;
    for (const auto& [n, m] : motions)
      known += (known.empty() ? "" : ", ") + n;
    throw std::out_of_range("robot '" + name + "' has no motion '" + motionName + "' (motions: " + known +
                            ")");
  }
  return it->second;
}

motion::KeyframeAngles RobotDescription::maxSpeeds() const {
  motion::KeyframeAngles speed{};
  for (std::size_t j = 0; j < kJointCount; ++j)
    speed[j] = joints[j].maxSpeed;
  return speed;
}

float RobotDescription::clamp(Joint j, float angle) const {
  const JointDescription& lim = joints[static_cast<std::size_t>(j)];
  return std::clamp(angle, lim.lower, lim.upper);
}

}  // namespace splkit
