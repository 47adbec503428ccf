#pragma once

// The action thread's motion: one module decides, each 12 ms body cycle, which motion owns the joints and
// makes the hand-overs smooth (every motion starts from the last command, so nothing jumps).
//
//   key poses  stand, sit, crouch, ... from the robot description, within joint speed limits
//   walk       motion/walk's WalkEngine on (vx, vy, vtheta) requests; first into the walk's stand
//   fall       FallDetector watches the IMU every cycle; a predicted fall takes the protective pose
//              (low stiffness, arms placed), then the robot lies still and gets up (front or back)
//   safe       the controller's watchdog reports a stalled thread: stop walking, take the safe pose
//
// Bodies that walk by velocity (the simulator's kinematic mode) get the walk request handed on instead.

#include <optional>

#include "framework/Body.h"
#include "framework/Controller.h"
#include "framework/Module.h"
#include "modules/body/BodyKeys.h"
#include "modules/motion/MotionKeys.h"
#include "modules/robot/RobotDescription.h"
#include "motion/MotionRequest.h"
#include "motion/PoseInterpolator.h"
#include "motion/fall/FallDetector.h"
#include "motion/kinematics/BodyModel.h"
#include "motion/special/KeyframeMotion.h"
#include "motion/walk/WalkEngine.h"

namespace splkit {

class MotionEngine final : public Module {
 public:
  static constexpr const char* kName = "MotionEngine";
  static constexpr const char* kDescription =
      "Key poses, the walk, fall protection and get-ups; safe stance on watchdog";

  MotionEngine();
  void init() override;
  void cycle() override;

  enum class Mode { Pose, ToWalk, Walk, Fall, Lying, GetUp, Safe };
  static const char* modeName(Mode m);

 private:
  void play(const std::string& pose, double duration, const JointArray<float>& from);
  void playTo(const motion::JointAngles& target, const std::string& name, double duration,
              const JointArray<float>& from);
  bool playSequence(const std::string& name, const JointArray<float>& from, double now);
  void stopBodyWalking();
  void walkCycle(const SensorFrame& sensed, const motion::MotionRequest* req, const JointArray<float>& from);
  void fallCycle(const SensorFrame& sensed, const JointArray<float>& from, double t);
  void writeOdometry(const motion::Pose2D& enginePose);

  Input<SensorFrame> sensors_{this, keys::bodySensors};
  Input<motion::MotionRequest> request_{this, keys::motionRequest};
  Input<WatchdogStatus> watchdog_{this, kWatchdogKey, Need::Optional};
  Output<ActuatorFrame> command_{this, keys::motionCommand};
  Output<motion::MotionStatus> status_{this, keys::motionStatus};
  Output<motion::Odometry> odometry_{this, keys::odometry};

  Parameter<std::string> safePose_{this, "safe_pose", "crouch", "Pose taken when the watchdog trips"};
  Parameter<double> safeDuration_{
      this, "safe_duration", 1.0, "Seconds (at least) to reach the safe pose", 0.1, 10.0};
  Parameter<float> stiffness_{this, "stiffness", 0.8f, "Joint stiffness while playing poses", 0.0f, 1.0f};
  Parameter<float> walkStiffness_{this, "walk_stiffness", 1.0f, "Leg stiffness while walking", 0.1f, 1.0f};
  Parameter<float> armStiffness_{this, "arm_stiffness", 0.4f, "Arm stiffness while walking", 0.0f, 1.0f};
  Parameter<bool> fallProtection_{this, "fall_protection", true, "Detect falls, fall safely and get up"};
  Parameter<double> getUpDelay_{this, "getup_delay", 0.5, "Seconds lying still before getting up", 0.0, 10.0};
  Parameter<int> getUpAttempts_{this, "getup_attempts", 5, "Get-up tries before staying down", 0, 100};
  Parameter<double> toWalkDuration_{
      this, "to_walk_duration", 0.4, "Seconds (at least) from a pose into the walk's stand", 0.05, 5.0};
  // The walk (motion/walk/WalkParameters.h says what each does).
  Parameter<double> stepDuration_{this, "step_duration", 0.23, "Nominal step time, s", 0.1, 1.0};
  Parameter<double> stepHeight_{this, "step_height", 0.015, "Swing foot lift, m", 0.0, 0.08};
  Parameter<double> maxForward_{this, "max_forward", 0.3, "Forward speed limit, m/s", 0.0, 1.0};
  Parameter<double> maxBackward_{this, "max_backward", 0.15, "Backward speed limit, m/s", 0.0, 1.0};
  Parameter<double> maxSideways_{this, "max_sideways", 0.18, "Sideways speed limit, m/s", 0.0, 1.0};
  Parameter<double> maxTurn_{this, "max_turn", 1.2, "Turn rate limit, rad/s", 0.0, 4.0};
  Parameter<double> maxAcceleration_{this, "max_acceleration", 0.4, "Speed ramp, m/s^2", 0.01, 10.0};
  Parameter<double> zmpFraction_{this, "zmp_fraction", 0.2, "Sway: ZMP toward the support foot", 0.0, 1.5};
  Parameter<double> comOffsetX_{this, "com_offset_x", 0.0, "Centre of mass ahead of the stance, m", -0.05,
                                0.05};
  Parameter<double> torsoPitch_{this, "torso_pitch", 0.0, "Torso lean while walking, rad", -0.3, 0.5};
  Parameter<double> gyroPitchGain_{this, "gyro_pitch_gain", 0.04, "Ankle pitch per pitch rate", -1.0, 1.0};
  Parameter<double> gyroRollGain_{this, "gyro_roll_gain", 0.05, "Ankle roll per roll rate", -1.0, 1.0};
  Parameter<double> footSeparation_{this, "foot_separation", 0.1, "Stance width, m", 0.05, 0.3};

  RobotDescription robot_;
  motion::BodyModel model_;
  std::optional<motion::WalkEngine> walk_;
  motion::FallDetector fall_;
  motion::KeyframeMotion sequence_;
  Eigen::VectorXf maxSpeed_;
  std::array<float, kJointCount> maxSpeedArray_{};
  motion::PoseInterpolator move_;
  Mode mode_ = Mode::Pose;
  std::string pose_;
  Time moveStart_ = 0;
  std::string rejected_;
  bool bodyWalking_ = false;
  Eigen::Vector3f bodyWalk_ = Eigen::Vector3f::Zero();
  motion::Pose2D lastEnginePose_;
  motion::Pose2D odometryPose_;
  std::uint64_t steps_ = 0;
  double lyingSince_ = 0.0;
  int attempts_ = 0;
  int falls_ = 0;
  Time lastCycle_ = 0;
  Eigen::Vector3d gyroBias_ = Eigen::Vector3d::Zero();
};

}  // namespace splkit
