#pragma once

// The robot's link tree as plain data for the kinematics (modules/robot/KinematicModel.h fills it from the
// robot description). Conventions: SI units; x forward, y left, z up; every link frame is parallel to the
// torso's at zero joint angles, so a link is fully described by where its joint sits in the parent frame
// and the axis it turns about.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "motion/kinematics/Joints.h"

namespace splkit::motion {

// Joint angles in LoLA order (motion::joint), rad; the hands are open fractions.
using JointAngles = std::array<double, joint::Count>;

enum class Side { Left, Right };

struct BodyLink {
  std::string name;
  int parent = -1;    // index into BodyModel::links; -1 for the torso
  int joint = -1;     // LoLA index 0..24 of the joint moving it, -1 for the torso and geared links
  int gearedTo = -1;  // link whose joint angle this one copies (RHipYawPitch copies LHipYawPitch), -1
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();  // joint position in the parent frame
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();   // joint axis (finalize() normalises it)
  Eigen::Vector3d com = Eigen::Vector3d::Zero();     // centre of mass in the link frame
  double mass = 0.0;
  // Principal moments of inertia about the centre of mass, along the link's axes (kg m^2); zero treats
  // the link as a point mass.
  Eigen::Vector3d inertia = Eigen::Vector3d::Zero();
};

// What the analytic leg solver needs, found by name and checked by BodyModel::finalize().
struct LegChain {
  // HipYawPitch, HipRoll, HipPitch, KneePitch, AnklePitch, AnkleRoll.
  std::array<int, 6> links{};
  std::array<int, 6>
      joints{};  // whose angle (and limits) each link uses; the right hip yaw gives LHipYawPitch
  Eigen::Vector3d hip = Eigen::Vector3d::Zero();       // HipYawPitch joint in the torso frame
  Eigen::Vector3d yawAxis = Eigen::Vector3d::UnitZ();  // tilted hip yaw axis, torso frame
  double thigh = 0.0;                                  // hip to knee, m
  double tibia = 0.0;                                  // knee to ankle, m
};

// ShoulderPitch, ShoulderRoll, ElbowYaw, ElbowRoll, WristYaw; empty (links[0] == -1) if not described.
struct ArmChain {
  std::array<int, 5> links{-1, -1, -1, -1, -1};
  std::array<int, 5> joints{-1, -1, -1, -1, -1};
};

struct BodyModel {
  // A fixed bound lets the hot paths keep link frames on the stack instead of the heap.
  static constexpr std::size_t kMaxLinks = 64;

  std::vector<BodyLink> links;  // torso first, parents before children
  JointAngles lower{}, upper{}, maxSpeed{};
  // Centre of the sole in the left AnkleRoll link frame (the right one mirrors y). NAO: FootHeight 45.19 mm
  // below the ankle, 20 mm ahead of it.
  Eigen::Vector3d soleInFoot{0.02, 0.0, -0.04519};
  // Half length and half width of the sole (the foot box's top view, centred on soleInFoot): B-Human's
  // 80 / 44.4 mm.
  Eigen::Vector2d soleHalfSize{0.08, 0.0444};
  // The hand point in the left WristYaw link frame (right mirrors y): FACTS HandOffsetX / HandOffsetZ.
  Eigen::Vector3d handOffset{0.05775, 0.0, 0.01231};

  // Derived by finalize().
  std::array<LegChain, 2> legs{};  // indexed by Side
  std::array<ArmChain, 2> arms{};
  int headYawLink = -1, headPitchLink = -1;  // -1 if the model has no head

  int linkIndex(const std::string& name) const;  // -1 if none
  double totalMass() const;
  // Checks the tree and derives the chains; throws std::invalid_argument naming what is wrong.
  void finalize();

  const LegChain& leg(Side s) const { return legs[s == Side::Left ? 0 : 1]; }
  const ArmChain& arm(Side s) const { return arms[s == Side::Left ? 0 : 1]; }
  // The joint index whose angle moves link i (its own, or its gear source's), -1 for none.
  int angleIndex(int i) const {
    const BodyLink& l = links[static_cast<std::size_t>(i)];
    return l.gearedTo >= 0 ? links[static_cast<std::size_t>(l.gearedTo)].joint : l.joint;
  }
  double clamp(int j, double angle) const;  // to [lower, upper]; NaN becomes the value nearest to 0
};

// Mirrors a left-side vector to the given side (y flips for the right).
inline Eigen::Vector3d sided(Side s, Eigen::Vector3d v) {
  if (s == Side::Right) v.y() = -v.y();
  return v;
}

}  // namespace splkit::motion
