#pragma once

// The kinematic stand-in for a robot, for team-level experiments many times faster than real time. The
// torso follows the commanded walk velocity (with seeded noise and slip) at its standing height; the
// joints are posed as commanded (at their speed limits, no dynamics); the body is a kinematic Bullet
// collider, so it pushes the ball, and robots are kept apart by a separation step. A push makes it fall:
// it lies for a while and gets up by itself. It does not replace the dynamic robot: nothing here can
// trip, slip off a ball or be knocked over by physics.
//
// The separation step is plain geometry: robots are circles of `radius` on the carpet.

#include <memory>

#include "framework/Random.h"
#include "modules/robot/RobotDescription.h"
#include "modules/sim/SimEmbodiment.h"
#include "modules/sim/SimRobot.h"
#include "modules/sim/SimWorld.h"

class btRigidBody;

namespace splkit {

struct KinematicOptions {
  double velocityNoise = 0.05;                   // sigma of the multiplicative speed error, per body cycle
  double slip = 0.03;                            // fraction of the commanded motion lost on the carpet
  Eigen::Vector3d maxVelocity{0.25, 0.15, 1.0};  // vx, vy m/s, vtheta rad/s
  double getUpSeconds = 6.0;                     // lying after a fall, then standing again
  double radius = 0.12;                          // footprint for robot-robot separation
  std::uint64_t seed = 1;
};

class KinematicRobot final : public SimEmbodiment {
 public:
  KinematicRobot(SimWorld& world, const RobotDescription& robot, const SimRobotPlacement& placement,
                 const KinematicOptions& options = {});
  ~KinematicRobot() override;
  KinematicRobot(const KinematicRobot&) = delete;
  KinematicRobot& operator=(const KinematicRobot&) = delete;

  const char* fidelity() const override { return "kinematic"; }
  void command(const ActuatorFrame& command) override;
  void walk(const Eigen::Vector3d& velocity) override;
  bool followsWalkVelocity() const override { return true; }

  JointArray<float> jointPositions() const override { return joints_; }
  Eigen::Isometry3d torsoPose() const override;
  Eigen::Vector3d torsoVelocity() const override;
  Eigen::Vector3d torsoAngularVelocity() const override;
  Eigen::Isometry3d linkPose(const std::string& link) const override;
  bool fallen() const override { return lyingFor_ > 0.0; }
  ContactSense contacts() const override;
  void teleport(const Eigen::Vector2d& position, double yaw) override;
  void push(const Eigen::Vector3d& impulse) override;

  Eigen::Vector3d groundPose() const { return {position_.x(), position_.y(), yaw_}; }
  double radius() const { return options_.radius; }
  // Moves overlapping robots apart along the line between them (half each), in list order, then out
  // of the goals' posts and nets (kinematic colliders do not collide with static ones in Bullet).
  static void separate(const std::vector<KinematicRobot*>& robots, const FieldDescription& field);

 private:
  void update(double dt);  // every physics step
  void updateHeight();
  void move(double dt);
  void placeCollider();

  SimWorld& world_;
  RobotDescription robot_;
  KinematicOptions options_;
  Random random_;
  struct Parts;
  std::unique_ptr<Parts> parts_;
  ActuatorFrame command_{};
  JointArray<float> joints_{};
  Eigen::Vector3d walk_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity_ = Eigen::Vector3d::Zero();  // actual, torso frame
  Eigen::Vector2d position_ = Eigen::Vector2d::Zero();
  double yaw_ = 0.0;
  double standingHeight_ = 0.0;  // torso origin above the ground in the current pose
  double lyingFor_ = 0.0;        // seconds left lying
  double fallDirection_ = 0.0;   // yaw of the fall in the field frame
  double noiseScale_ = 1.0;
  double sinceNoise_ = 0.0;
  std::size_t preStep_ = 0;
};

}  // namespace splkit
