#pragma once

// A NAO (or any robot the description gives) in the Bullet world: a floating-base btMultiBody built
// from the robot description's link tree, with primitive collision shapes, joint limits, the geared
// HipYawPitch pair, and a position servo per joint: a velocity motor that drives toward the target,
// clamped to the joint's no-load speed, with its torque capped at stiffness x the joint's maximum
// torque (stiffness 0 is limp). Joints without a link (the hands) are servoed kinematically.

#include <Eigen/Geometry>
#include <memory>

#include "framework/Body.h"
#include "modules/robot/RobotDescription.h"
#include "modules/sim/SimWorld.h"

class btMultiBody;

namespace splkit {

struct SimRobotPlacement {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  // field frame
  double yaw = 0.0;
  std::string pose;  // key pose to start in (empty: all joints 0)
};

class SimRobot {
 public:
  SimRobot(SimWorld& world, const RobotDescription& robot, const SimRobotPlacement& placement);
  ~SimRobot();
  SimRobot(const SimRobot&) = delete;
  SimRobot& operator=(const SimRobot&) = delete;

  // Joint targets and stiffness, used from the next physics step on. Non-finite entries are ignored.
  void command(const ActuatorFrame& command);
  // Called by the world loop before every physics step.
  void applyServos(double dt);

  JointArray<float> jointPositions() const;
  // The angle of the joint moving a link, by the link's name (also links no LoLA joint names, like
  // RHipYawPitch); throws std::out_of_range for an unknown link or the torso.
  double linkJointPosition(const std::string& link) const;
  Eigen::Isometry3d torsoPose() const;  // field frame, ground truth
  Eigen::Vector3d torsoVelocity() const;
  Eigen::Vector3d torsoAngularVelocity() const;
  // The torso's z axis tilted more than 60 degrees from vertical.
  bool fallen() const;
  double totalMass() const { return robot_.totalMass(); }

 private:
  struct Parts;
  SimWorld& world_;
  RobotDescription robot_;
  std::unique_ptr<Parts> parts_;
  ActuatorFrame command_{};
  JointArray<float> virtualJoints_{};  // joints without a link
};

}  // namespace splkit
