#pragma once

// The action thread's motion: one module owns the joints and decides, each 12 ms body cycle, which engine
// drives them, making the hand-overs smooth (every engine starts from the last command, so nothing jumps).
//
//   PoseMotion  key poses (stand, sit, crouch, ...) and the walk's stand, within joint speed limits
//   WalkMotion  motion/walk's WalkEngine on (vx, vy, vtheta) requests; entered through the walk's stand
//   KickMotion  motion/kick's kick engine on kick requests; from the walk's stand (a walk stops first)
//   WalkToMotion walking to a target pose (motion/walk/WalkToPose) over the odometry: the walk request
//               it answers replaces the request's own
//   FallMotion  watches the IMU every cycle; protective fall, lying still, get-up (front or back)
//   safe        the controller's watchdog reports a stalled thread: stop walking, take the safe pose,
//               then soften the joints (safe_stiffness)
//
// Priority: the fall engine whenever it is busy, then the safe stance, then what is requested (a kick, a
// pose or the walk). The head
// (HeadMotion, motion/head) owns the two head joints, laid over whichever engine drives the body after it
// has written its command, except during a fall, lying, a get-up and the safe stance: the motion request's
// own head when it is not Auto, else motion.head_request; with neither, the body's engine keeps the head.
// Bodies that walk by velocity (the simulator's kinematic mode, BodyTraits) get the walk velocity as
// motion.walk_velocity instead, and the odometry is that velocity integrated (bodyWalkCycle).

#include <optional>

#include "framework/Body.h"
#include "framework/Controller.h"
#include "framework/Module.h"
#include "modules/body/BodyKeys.h"
#include "modules/motion/FallMotion.h"
#include "modules/motion/HeadMotion.h"
#include "modules/motion/KickMotion.h"
#include "modules/motion/MotionKeys.h"
#include "modules/motion/PoseMotion.h"
#include "modules/motion/WalkMotion.h"
#include "modules/motion/WalkToMotion.h"
#include "modules/robot/RobotDescription.h"
#include "motion/GyroBias.h"
#include "motion/MotionRequest.h"
#include "motion/walk/WalkParameters.h"

namespace splkit {

class MotionEngine final : public Module {
 public:
  static constexpr const char* kName = "MotionEngine";
  static constexpr const char* kDescription =
      "Key poses, the walk, fall protection and get-ups; safe stance on watchdog";

  MotionEngine();
  void init() override;
  void cycle() override;

  enum class Mode { Pose, ToWalk, Walk, Kick, Fall, Lying, GetUp, Safe };
  static const char* modeName(Mode m);

 private:
  // One cycle's facts, shared by the steps of cycle().
  struct Cycle {
    const SensorFrame& sensed;
    JointArray<float> from;  // the last command (or the measured joints before the first)
    double t;
  };
  void play(const std::string& pose, double duration, const JointArray<float>& from);
  void playTo(const motion::JointAngles& target, const std::string& name, double duration,
              const JointArray<float>& from);
  void fallCycle(const Cycle& c);
  void learnGyroBias(const SensorFrame& sensed);
  Eigen::Vector3d correctedGyro(const SensorFrame& sensed) const;  // the bias taken off
  double secondsSinceWalking() const;                              // infinite if it never walked
  void safeCycle(const Cycle& c);
  void requestCycle(const Cycle& c, const motion::MotionRequest* req);
  motion::Pose2D odometryPose() const;
  void bodyWalkCycle(const motion::MotionRequest* req);
  void integrateBodyWalk();
  void stopBodyWalking();
  void headCycle(const Cycle& c, const motion::MotionRequest* req, bool bodyBusy);
  void walkCycle(const Cycle& c, const motion::MotionRequest* req);
  bool kickCycle(const Cycle& c, const motion::MotionRequest* req);
  bool kickReady(const Cycle& c, const motion::MotionRequest& req);
  void kickStep(const Cycle& c);
  void walkStep(const Cycle& c, bool wantWalk, const motion::MotionRequest* req);
  void writePose();
  void writeStatus(double t);

  Input<SensorFrame> sensors_{this, keys::bodySensors};
  Input<motion::MotionRequest> request_{this, keys::motionRequest};
  Input<WatchdogStatus> watchdog_{this, kWatchdogKey, Need::Optional};
  Input<motion::HeadRequest> headRequest_{this, keys::headRequest, Need::Optional};
  Output<ActuatorFrame> command_{this, keys::motionCommand};
  Output<motion::MotionStatus> status_{this, keys::motionStatus};
  Output<motion::Odometry> odometry_{this, keys::odometry};
  Output<Eigen::Vector3f> bodyWalk_{this, keys::walkVelocity};

  Parameter<std::string> safePose_{this, "safe_pose", "crouch", "Pose taken when the watchdog trips"};
  Parameter<double> safeStiffness_{
      this, "safe_stiffness", 0.3, "Joint stiffness once the safe pose is reached", 0.0, 1.0};
  Parameter<double> safeDuration_{
      this, "safe_duration", 1.0, "Seconds (at least) to reach the safe pose", 0.1, 10.0};
  Parameter<float> stiffness_{this, "stiffness", 0.8f, "Joint stiffness while playing poses", 0.0f, 1.0f};
  Parameter<float> walkStiffness_{this, "walk_stiffness", 1.0f, "Leg stiffness while walking", 0.1f, 1.0f};
  Parameter<float> armStiffness_{this, "arm_stiffness", 0.4f, "Arm stiffness while walking", 0.0f, 1.0f};
  Parameter<double> toWalkDuration_{
      this, "to_walk_duration", 0.4, "Seconds (at least) from a pose into the walk's stand", 0.05, 5.0};
  Parameter<FallSettings> fallSettings_{this, "fall", {}, "Fall protection and get-ups"};
  Parameter<motion::WalkParameters> walkParameters_{
      this, "walk", {}, "The walk (motion/walk/WalkParameters.h); its cycle is the robot's"};
  Parameter<motion::WalkToPoseParameters> walkToParameters_{
      this, "walk_to", {}, "Walking to a pose (motion/walk/WalkToPose.h): tolerances, braking, turning"};
  Parameter<motion::InWalkKickParameters> walkKickParameters_{
      this, "walk_kick", {}, "In-walk kicks (motion/walk/InWalkKick.h): strike, timing, reach"};
  Parameter<motion::KickParameters> kickParameters_{
      this, "kick", {}, "The kick (motion/kick/KickPlanner.h): ball model, retraction, timing, balance"};
  Parameter<motion::HeadEngineParameters> head_{
      this, "head", {}, "The head over the body (motion/head/HeadEngine.h): speed and acceleration limits"};
  Parameter<double> standingHeight_{
      this, "standing_height", 0.32, "m; torso height for look-at while no joint angles are known", 0.1, 1.0};
  // The body that walks by velocity clamps it (modules/sim/KinematicRobot.h maxVelocity, which motion may
  // not include): the odometry integrates the clamped command, so these must match the body's.
  Parameter<double> bodyMaxVx_{
      this, "body_max_vx", 0.25, "m/s; a velocity-walking body's forward limit (odometry)", 0.01, 5.0};
  Parameter<double> bodyMaxVy_{
      this, "body_max_vy", 0.15, "m/s; a velocity-walking body's sideways limit (odometry)", 0.01, 5.0};
  Parameter<double> bodyMaxVtheta_{
      this, "body_max_vtheta", 1.0, "rad/s; a velocity-walking body's turn limit (odometry)", 0.01, 10.0};

  const RobotDescription* robot_ = nullptr;  // the robot model service (modules/assembly/RobotModels)
  bool bodyWalksByVelocity_ = false;
  std::optional<WalkMotion> walk_;
  std::optional<FallMotion> fall_;
  std::optional<KickMotion> kick_;
  std::optional<WalkToMotion> walkTo_;
  std::uint32_t answeredKick_ = 0;  // the last kick id started or refused
  Time lastKickCycle_ = 0;
  Time kickStarted_ = 0;
  std::optional<HeadMotion> headMotion_;
  PoseMotion pose_;
  Mode mode_ = Mode::Pose;
  std::string playing_;  // the pose or motion last started
  std::string rejected_;
  bool bodyWalking_ = false;
  Eigen::Vector3f bodyWalkVelocity_ = Eigen::Vector3f::Zero();
  Eigen::Vector3d bodyMoving_ = Eigen::Vector3d::Zero();  // what the body does with it: finite, clamped
  Time bodyWalkSince_ = 0;                                // integrated up to then
  motion::Odometry bodyOdometry_;
  Time lastHeadCycle_ = 0;
  Time lastCycle_ = 0;
  motion::GyroBias gyroBias_;
  Time walkedAt_ = -1;  // the last cycle in the walk, -1 before the first
  // Seconds after a walk in which the body still rocks from its stop: no gyro bias is learnt, and a
  // stand kick waits for it to settle (KickMotion::settled).
  static constexpr double kStillAfterWalk = 2.0;
};

}  // namespace splkit
