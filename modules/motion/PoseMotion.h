#pragma once

// Plays named key poses from the robot description (stand, crouch, ...) on request, smoothly and within
// joint speed limits, and takes the body to its safe stance when the controller's watchdog reports that
// planning or perception stopped.

#include <optional>

#include "framework/Body.h"
#include "framework/Controller.h"
#include "framework/Module.h"
#include "modules/robot/RobotDescription.h"
#include "motion/MotionRequest.h"
#include "motion/PoseInterpolator.h"

namespace splkit {

class PoseMotion final : public Module {
 public:
  PoseMotion();
  void init() override;
  void cycle() override;

 private:
  void play(const std::string& pose, double duration, const JointArray<float>& from);
  void stopWalking();  // a body that walks by velocity is told to stand still

  Input<SensorFrame> sensors_{this, "body.sensors"};
  Input<motion::MotionRequest> request_{this, "motion.request"};
  Input<WatchdogStatus> watchdog_{this, kWatchdogKey, Need::Optional};
  Output<ActuatorFrame> command_{this, "motion.command"};
  Output<motion::MotionStatus> status_{this, "motion.status"};
  Parameter<std::string> safePose_{this, "safe_pose", "crouch", "Pose taken when the watchdog trips"};
  Parameter<double> safeDuration_{
      this, "safe_duration", 1.0, "Seconds (at least) to reach the safe pose", 0.1, 10.0};
  Parameter<float> stiffness_{this, "stiffness", 0.8f, "Joint stiffness while playing poses", 0.0f, 1.0f};

  RobotDescription robot_;
  Eigen::VectorXf maxSpeed_;
  motion::PoseInterpolator move_;
  std::string pose_;
  Time moveStart_ = 0;
  bool safe_ = false;
  std::string rejected_;
  bool isWalking_ = false;
  bool walkRefused_ = false;
  Eigen::Vector3f walking_ = Eigen::Vector3f::Zero();
};

}  // namespace splkit
