#include "motion/kinematics/BodyModel.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace splkit::motion {

namespace {

constexpr double kTol = 1e-6;

[[noreturn]] void fail(const std::string& what) {
  throw std::invalid_argument("BodyModel: " + what);
}

bool near(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return (a - b).norm() < kTol;
}

const char* sideName(int s) {
  return s == 0 ? "L" : "R";
}

// The analytic solvers rely on the NAO's joint layout; a model that differs must fail here, loudly, and
// not give wrong angles later.
void deriveLeg(BodyModel& m, int s) {
  static const char* const kNames[6] = {"HipYawPitch", "HipRoll",    "HipPitch",
                                        "KneePitch",   "AnklePitch", "AnkleRoll"};
  static const Eigen::Vector3d kAxes[6] = {Eigen::Vector3d::Zero(),  Eigen::Vector3d::UnitX(),
                                           Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitY(),
                                           Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitX()};
  LegChain& leg = m.legs[static_cast<std::size_t>(s)];
  for (int k = 0; k < 6; ++k) {
    const std::string name = std::string(sideName(s)) + kNames[k];
    const int i = m.linkIndex(name);
    if (i < 0) fail("missing leg link '" + name + "'");
    const BodyLink& l = m.links[static_cast<std::size_t>(i)];
    const int expectedParent = k == 0 ? 0 : leg.links[static_cast<std::size_t>(k - 1)];
    if (l.parent != expectedParent) {
      fail("leg link '" + name + "' must hang from '" +
           m.links[static_cast<std::size_t>(expectedParent)].name + "'");
    }
    if (k > 0 && !near(l.axis, kAxes[k]))
      fail("leg link '" + name + "' must turn about its " + (kAxes[k].x() > 0 ? "x" : "y") + " axis");
    const bool atParent = k == 1 || k == 2 || k == 5;
    if (atParent && !near(l.origin, Eigen::Vector3d::Zero())) {
      fail("leg link '" + name + "' must sit at its parent's origin");
    }
    const int j = m.angleIndex(i);
    if (j < 0) fail("leg link '" + name + "' is moved by no joint");
    leg.links[static_cast<std::size_t>(k)] = i;
    leg.joints[static_cast<std::size_t>(k)] = j;
  }
  const BodyLink& yaw = m.links[static_cast<std::size_t>(leg.links[0])];
  if (std::abs(yaw.axis.x()) > kTol) fail("the hip yaw axis of '" + yaw.name + "' must have no x part");
  leg.hip = yaw.origin;
  leg.yawAxis = yaw.axis;
  const Eigen::Vector3d thigh = m.links[static_cast<std::size_t>(leg.links[3])].origin;
  const Eigen::Vector3d tibia = m.links[static_cast<std::size_t>(leg.links[4])].origin;
  if (thigh.head<2>().norm() > kTol || !(thigh.z() < -kTol)) {
    fail(std::string("the ") + sideName(s) +
         " thigh must point straight down (got a zero-length or bent one)");
  }
  if (tibia.head<2>().norm() > kTol || !(tibia.z() < -kTol)) {
    fail(std::string("the ") + sideName(s) +
         " tibia must point straight down (got a zero-length or bent one)");
  }
  leg.thigh = -thigh.z();
  leg.tibia = -tibia.z();
}

void deriveArm(BodyModel& m, int s) {
  static const char* const kNames[5] = {"ShoulderPitch", "ShoulderRoll", "ElbowYaw", "ElbowRoll", "WristYaw"};
  ArmChain& arm = m.arms[static_cast<std::size_t>(s)];
  const int first = m.linkIndex(std::string(sideName(s)) + kNames[0]);
  if (first < 0) return;  // a model without arms is fine; only solveArm needs them
  for (int k = 0; k < 5; ++k) {
    const std::string name = std::string(sideName(s)) + kNames[k];
    const int i = m.linkIndex(name);
    if (i < 0) fail("missing arm link '" + name + "'");
    const int expectedParent = k == 0 ? 0 : arm.links[static_cast<std::size_t>(k - 1)];
    if (m.links[static_cast<std::size_t>(i)].parent != expectedParent) {
      fail("arm link '" + name + "' must hang from '" +
           m.links[static_cast<std::size_t>(expectedParent)].name + "'");
    }
    if (m.angleIndex(i) < 0) fail("arm link '" + name + "' is moved by no joint");
    arm.links[static_cast<std::size_t>(k)] = i;
    arm.joints[static_cast<std::size_t>(k)] = m.angleIndex(i);
  }
}

}  // namespace

int BodyModel::linkIndex(const std::string& name) const {
  for (std::size_t i = 0; i < links.size(); ++i) {
    if (links[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

double BodyModel::totalMass() const {
  double m = 0.0;
  for (const auto& l : links)
    m += l.mass;
  return m;
}

double BodyModel::clamp(int j, double angle) const {
  const auto k = static_cast<std::size_t>(j);
  if (std::isnan(angle)) return std::clamp(0.0, lower[k], upper[k]);
  return std::clamp(angle, lower[k], upper[k]);
}

void BodyModel::finalize() {
  if (links.empty()) fail("no links (the torso comes first)");
  if (links.size() > kMaxLinks) fail("more than " + std::to_string(kMaxLinks) + " links");
  if (links[0].parent != -1) fail("the first link '" + links[0].name + "' is the root and has no parent");
  std::array<bool, joint::Count> moved{};
  for (std::size_t i = 0; i < links.size(); ++i) {
    BodyLink& l = links[i];
    if (linkIndex(l.name) != static_cast<int>(i)) fail("link '" + l.name + "' appears twice");
    if (!(l.mass >= 0.0) || !std::isfinite(l.mass)) fail("link '" + l.name + "' has a bad mass");
    if (!l.origin.allFinite() || !l.com.allFinite()) fail("link '" + l.name + "' has a non-finite vector");
    if (i == 0) continue;
    if (l.parent < 0 || l.parent >= static_cast<int>(i)) {
      fail("link '" + l.name + "' must come after its parent (parents before children)");
    }
    const double n = l.axis.norm();
    if (!(n > 0.5 && n < 2.0)) fail("link '" + l.name + "' has no usable joint axis");
    l.axis /= n;
    if (l.joint >= joint::Count || l.joint < -1) fail("link '" + l.name + "' has a joint index out of range");
    if (l.gearedTo >= 0) {
      if (l.joint >= 0) fail("link '" + l.name + "' has a joint and is geared too");
      if (l.gearedTo >= static_cast<int>(i) || links[static_cast<std::size_t>(l.gearedTo)].joint < 0) {
        fail("link '" + l.name + "' is geared to a link without a joint (or one described later)");
      }
    }
    if (l.joint >= 0) {
      if (moved[static_cast<std::size_t>(l.joint)]) fail("joint of '" + l.name + "' moves two links");
      moved[static_cast<std::size_t>(l.joint)] = true;
    }
  }
  for (int j = 0; j < joint::Count; ++j) {
    const auto k = static_cast<std::size_t>(j);
    if (!(lower[k] <= upper[k])) fail("joint " + std::to_string(j) + " has lower limit above upper");
  }
  if (!soleInFoot.allFinite() || !handOffset.allFinite()) fail("sole or hand offset is not finite");
  deriveLeg(*this, 0);
  deriveLeg(*this, 1);
  deriveArm(*this, 0);
  deriveArm(*this, 1);
  headYawLink = linkIndex("HeadYaw");
  headPitchLink = linkIndex("HeadPitch");
  if ((headYawLink < 0) != (headPitchLink < 0)) fail("a head needs both 'HeadYaw' and 'HeadPitch'");
  if (headYawLink >= 0) {
    if (links[static_cast<std::size_t>(headYawLink)].parent != 0 ||
        links[static_cast<std::size_t>(headPitchLink)].parent != headYawLink) {
      fail("'HeadYaw' must hang from the torso and 'HeadPitch' from 'HeadYaw'");
    }
    if (angleIndex(headYawLink) < 0 || angleIndex(headPitchLink) < 0) fail("the head links need joints");
  }
}

}  // namespace splkit::motion
