#pragma once

// Localisation in the perception thread: the walk's odometry and each camera's percepts (vision.top,
// vision.bottom, each frame once) into the Localiser, with the game's state for the field's symmetry, the
// team ball (a cycle old, from planning) against the own ball (a cycle old, from WorldModel, which reads
// this module's pose), and the body's fall state. Writes localisation.pose in the own team's field frame.
// Each robot's filter draws from its own stream: the seed parameter mixed with its team and player.

#include "framework/Module.h"
#include "modules/motion/MotionKeys.h"
#include "modules/perception/PerceptionKeys.h"
#include "modules/teamcomm/Identity.h"
#include "modules/teamcomm/TeamCommKeys.h"
#include "perception/localisation/Localiser.h"

#include <array>
#include <memory>

namespace splkit {

class Localisation final : public Module {
 public:
  static constexpr const char* kName = "Localisation";
  static constexpr const char* kDescription =
      "The robot's pose on the field from odometry and percepts (localisation.pose): particle and "
      "Kalman filters";

  Localisation();
  void init() override;
  void cycle() override;

 private:
  void takeGame();
  void takeBody();
  void takeFrame(Input<vision::CameraPercepts>& in, std::uint64_t& lastSequence);

  Input<vision::CameraPercepts> top_{this, keys::visionTop, Need::Optional};
  Input<vision::CameraPercepts> bottom_{this, keys::visionBottom, Need::Optional};
  Input<motion::Odometry> odometry_{this, keys::odometry, Need::Optional};
  Input<motion::MotionStatus> status_{this, keys::motionStatus, Need::Optional};
  Input<GameControlData> game_{this, keys::gameControllerData, Need::Optional};
  Input<worldmodel::TeamBallEstimate> teamBall_{this, keys::teamBall, Need::Optional};
  Input<worldmodel::BallEstimate> ownBall_{this, keys::worldBall, Need::Previous};
  Output<localisation::PoseEstimate> pose_{this, keys::localisationPose};

  Parameter<localisation::LocaliserParameters> filter_{
      this, "filter", {}, "The localiser's tunables (perception/localisation/Localiser.h)"};
  Parameter<int> seed_{this, "seed", 1, "Seed of the particle filter, mixed with the robot's identity",
                       0,    1 << 30};
  // Where the team placed the robot, when it knows (its configuration's placement): the belief starts
  // there instead of anywhere in the own half.
  Parameter<bool> startKnown_{this, "start_known", false, "Start from start_pose rather than the own half"};
  Parameter<std::array<double, 3>> startPose_{
      this, "start_pose", {0.0, 0.0, 0.0}, "Start pose [x, y, theta] (m, rad) in the own team's field frame"};
  Parameter<std::array<double, 2>> startSigma_{
      this, "start_sigma", {0.2, 0.2}, "Start uncertainty [position m, heading rad]"};

  std::unique_ptr<localisation::Localiser> localiser_;
  RobotIdentity identity_;
  std::uint64_t lastTop_ = 0, lastBottom_ = 0, lastOdometry_ = 0;
};

}  // namespace splkit
