#pragma once

// A NAO (or any robot the description gives) in the Bullet world: a floating-base btMultiBody built
// from the robot description's link tree, with primitive collision shapes, joint limits, the geared
// HipYawPitch pair held 1:1 by a coupling row, and a position servo per joint (JointRows): a
// solver row that drives toward the target, clamped to the joint's no-load speed, with its torque capped
// at stiffness x the joint's maximum torque (stiffness 0 is limp). Joints without a link (the hands) are
// servoed kinematically. The servo rows and the contact rows against static objects take their
// responses from the robot's MassMatrix (see SimSolver).

#include <Eigen/Geometry>
#include <memory>

#include "framework/Body.h"
#include "modules/robot/RobotDescription.h"
#include "modules/sim/SimEmbodiment.h"
#include "modules/sim/SimWorld.h"

class btMultiBody;

namespace splkit {

// How a robot starts: standing, or lying on the ground the way it would after falling from standing at
// (position, yaw): on its front (belly down, the head toward yaw), on its back (the head away from yaw),
// or on its left or right side (that arm down, the head to the side).
enum class SimLying { None, Front, Back, Left, Right };

struct SimRobotPlacement {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  // field frame
  double yaw = 0.0;
  std::string pose;  // key pose to start in (empty: all joints 0)
  // Until the first command the robot holds its starting pose at this stiffness (a switched-on robot
  // placed on the field; LoLA keeps the previous command until a new one comes).
  float stiffness = 1.0f;
  // Where the unit-impulse responses of its servo rows and of its contact rows with static objects
  // (ground, goals) come from: the robot's mass matrix, built once per step (the default), or Bullet's
  // articulated-body pass per row (the slower reference the tests and `splkit bench sim` compare
  // against).
  bool bulletRowResponse = false;
  // Static friction on the soles: a sole's contact points keep where they first touched the carpet while
  // their friction stays inside the cone, and their friction rows pull them back there (Bullet's friction
  // anchors). Without, what the solver's iterations leave of each step's slide adds up: a standing robot
  // whose head scans turned 0.04 rad in 30 s. Off only for tests that compare runs to rounding (the
  // anchor's keep-or-replace test is a threshold that a rounding difference can flip).
  bool frictionAnchors = true;
  // Lying: the torso horizontal, lowered (in the pose) until its lowest point just touches the ground.
  SimLying lying = SimLying::None;
};

class SimRobot final : public SimEmbodiment {
 public:
  SimRobot(SimWorld& world, const RobotDescription& robot, const SimRobotPlacement& placement);
  ~SimRobot() override;
  SimRobot(const SimRobot&) = delete;
  SimRobot& operator=(const SimRobot&) = delete;

  // Joint targets and stiffness, used from the next physics step on. Non-finite entries are ignored.
  void command(const ActuatorFrame& command) override;
  const char* fidelity() const override { return "dynamic"; }
  // Called by the world loop before every physics step.
  void applyServos(double dt);

  JointArray<float> jointPositions() const override;
  // The angle of the joint moving a link, by the link's name (also links no LoLA joint names, like
  // RHipYawPitch); throws std::out_of_range for an unknown link or the torso.
  double linkJointPosition(const std::string& link) const;
  Eigen::Isometry3d torsoPose() const override;  // field frame, ground truth
  Eigen::Vector3d torsoVelocity() const override;
  Eigen::Vector3d torsoAngularVelocity() const override;
  Eigen::Isometry3d linkPose(const std::string& link) const override;
  // The torso's z axis tilted more than 60 degrees from vertical.
  bool fallen() const override;
  // FSRs from the normal forces of the last physics step's foot contacts, spread over the four sensors
  // of each foot by where the contact sits; bumpers from foot contacts with anything but the ground.
  ContactSense contacts() const override;
  void teleport(const Eigen::Vector2d& position, double yaw) override;
  void push(const Eigen::Vector3d& impulse) override;
  double totalMass() const { return robot_.totalMass(); }
  // The Bullet multibody behind it, for tests and tools that check the physics model itself.
  btMultiBody& bullet();

 private:
  struct Parts;
  SimWorld& world_;
  RobotDescription robot_;
  std::unique_ptr<Parts> parts_;
  ActuatorFrame command_{};
  JointArray<float> virtualJoints_{};  // joints without a link
  Eigen::Vector3d pendingImpulse_ = Eigen::Vector3d::Zero();

  void placeOnGround(const Eigen::Vector2d& position, double yaw, SimLying lying = SimLying::None);
  // The constructor's stages after the body is built: the start pose (joints and commands), and the
  // joint rows (servos and the hip coupling).
  void setStartPose(const SimRobotPlacement& placement);
  void addJointRows();
};

}  // namespace splkit
