#pragma once

// The robot model as data (config/robots/*.yaml): joints with limits, speeds and torques, named key
// poses, key frame motions and the link tree. Loaded once; bodies and motion modules take what they need
// from it, so another body can be described without code changes.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "framework/Body.h"
#include "framework/Config.h"
#include "motion/special/KeyframeMotion.h"

namespace splkit {

struct JointDescription {
  float lower = 0.0f;      // rad
  float upper = 0.0f;      // rad
  float maxSpeed = 1.0f;   // rad/s, no load
  float maxTorque = 0.0f;  // N m
};

struct ShapeDescription {
  enum class Kind { None, Box, Sphere, CapsuleX, CapsuleZ };
  Kind kind = Kind::None;
  Eigen::Vector3d size =
      Eigen::Vector3d::Zero();  // box: half extents; sphere: radius; capsule: radius, half length
  Eigen::Vector3d at = Eigen::Vector3d::Zero();  // in the link frame
};

// A rigid link of the body, moved by the joint it is named after (the torso has no joint).
struct LinkDescription {
  std::string name;
  int parent = -1;             // index into links; -1 for the torso
  std::optional<Joint> joint;  // the LoLA joint that moves it; none for the torso and geared joints
  int gearedTo = -1;           // index of the link whose joint angle this one copies
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();  // joint position in the parent link frame
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();   // unit joint axis, link frame
  double mass = 0.0;
  Eigen::Vector3d com = Eigen::Vector3d::Zero();  // link frame
  ShapeDescription shape;
};

// Principal moments of inertia of a link (kg m^2, link axes): its shape's with the link's mass, as the
// simulator's physics computes them (capsules as their bounding box, like Bullet), or a 2 cm sphere's
// for a link without a shape.
Eigen::Vector3d principalInertia(const LinkDescription& link);

struct RobotDescription {
  std::string name;
  Time cycleTime = fromMilliseconds(12);
  JointArray<JointDescription> joints{};
  std::map<std::string, JointArray<float>> poses;
  // Key frame sequences (`motions`: get-ups, protective fall poses), played by motion::KeyframeMotion.
  std::map<std::string, motion::KeyframeSequence> motions;
  std::vector<LinkDescription> links;  // torso first, parents before children; empty if not described

  double totalMass() const;
  int linkIndex(const std::string& name) const;  // -1 if none

  // Reads the `robot` section; every joint of the body interface must be described. Errors carry file:line.
  static RobotDescription fromConfig(const ConfigNode& robot);
  const JointArray<float>& pose(const std::string& name) const;  // std::out_of_range with the known names
  const motion::KeyframeSequence& motion(const std::string& name) const;  // likewise
  // Every joint's no-load speed (rad/s), as KeyframeMotion takes them.
  motion::KeyframeAngles maxSpeeds() const;
  float clamp(Joint j, float angle) const;
  // Every link's frame in the torso frame at joint angles q (geared links copy their source's angle).
  std::vector<Eigen::Isometry3d> linkPoses(const JointArray<float>& q) const;
  // One link's frame in the torso frame (walks its chain only).
  Eigen::Isometry3d linkPose(int link, const JointArray<float>& q) const;
};

}  // namespace splkit
