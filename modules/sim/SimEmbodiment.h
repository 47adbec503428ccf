#pragma once

// What the simulated body (SimBody) needs of a robot in the world, whichever fidelity moves it: the
// articulated Bullet robot (SimRobot, dynamic) or the kinematic stand-in (KinematicRobot). Everything
// here is ground truth; SimBody turns it into noisy sensor frames.

#include <Eigen/Geometry>
#include <array>

#include "framework/Body.h"

namespace splkit {

struct ContactSense {
  std::array<float, 2 * kFsrPerFoot> fsr{};  // kg: left FL, FR, RL, RR, then right
  std::array<bool, 4> bumpers{};             // left foot left, right; right foot left, right
};

class SimEmbodiment {
 public:
  virtual ~SimEmbodiment() = default;
  virtual const char* fidelity() const = 0;  // "dynamic" or "kinematic"
  virtual void command(const ActuatorFrame& command) = 0;
  // The walk velocity (vx, vy m/s, vtheta rad/s, torso frame) a kinematic robot follows; a dynamic one
  // walks only through its joints and ignores this.
  virtual void walk(const Eigen::Vector3d& /*velocity*/) {}
  virtual bool followsWalkVelocity() const { return false; }

  virtual JointArray<float> jointPositions() const = 0;
  virtual Eigen::Isometry3d torsoPose() const = 0;  // field frame
  virtual Eigen::Vector3d torsoVelocity() const = 0;
  virtual Eigen::Vector3d torsoAngularVelocity() const = 0;  // field frame
  // A link's pose in the field frame, by link name (the cameras hang on HeadPitch).
  virtual Eigen::Isometry3d linkPose(const std::string& link) const = 0;
  virtual bool fallen() const = 0;
  virtual ContactSense contacts() const = 0;

  // Moves the robot to (x, y, yaw) on the carpet, standing, at rest (kidnap, penalty removal and return).
  virtual void teleport(const Eigen::Vector2d& position, double yaw) = 0;
  // A push at the torso (a scripted fall): an impulse in N s, field frame.
  virtual void push(const Eigen::Vector3d& impulse) = 0;
};

}  // namespace splkit
