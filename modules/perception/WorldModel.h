#pragma once

// The world model in the perception thread: the robot's own ball (worldmodel::BallFilter) and the robots
// its cameras saw (worldmodel::ObstacleModel), written every cycle as world.ball and world.robots_seen.
// Each camera's percepts (vision.top, vision.bottom) are taken once, by their sequence, top before bottom;
// before each frame the ball is moved on to the frame's capture time and by the walk's odometry since
// the last prediction (the step between successive motion.odometry values, in the robot frame), and
// after the frames on to the cycle's time. The field positions come from localisation.pose (the last
// valid one; none yet: the ball's field position is its robot-frame one, and robots seen are not placed).
// While the robot falls or lies (motion.status) its cameras' percepts are not used: their camera pose is
// unknown. The rolling deceleration is the field model's ball (the FieldDescription service). Own robots
// are told from opponents by the jerseys of our team in gamecontroller.data (RobotIdentity's team).
// A frame whose camera (its recorded view) should have shown the known ball and did not tells the filter
// so (BallFilter::missed): the ball's predicted centre in the image clear of the border, within the
// filter's expectWithin, its place certain to a few decimetres, and no robot the model knows in between.

#include <array>
#include <optional>

#include "framework/Module.h"
#include "modules/motion/MotionKeys.h"
#include "modules/perception/PerceptionKeys.h"
#include "modules/teamcomm/Identity.h"
#include "modules/teamcomm/TeamCommKeys.h"
#include "perception/worldmodel/BallFilter.h"
#include "perception/worldmodel/ObstacleModel.h"

namespace splkit {

class WorldModel final : public Module {
 public:
  static constexpr const char* kName = "WorldModel";
  static constexpr const char* kDescription =
      "The own ball and the robots seen (world.ball, world.robots_seen) from the percepts, the odometry "
      "and the pose";

  WorldModel();
  void init() override;
  void cycle() override;

  std::uint64_t framesTaken() const { return framesTaken_; }
  std::uint64_t odometryRejected() const { return odometryRejected_; }

 private:
  void takeOdometry();
  void takePose();
  void takeFrame(const vision::CameraPercepts& frame, bool camerasUsable);
  void advanceTo(double t);
  bool ballExpected(const vision::CameraPercepts& frame, double t) const;
  bool hiddenByRobot(const Eigen::Vector2d& ballInRobot, double t) const;
  bool camerasUsable() const;
  std::array<vision::JerseyColour, 2> ownColours() const;

  Input<vision::CameraPercepts> top_{this, keys::visionTop, Need::Optional};
  Input<vision::CameraPercepts> bottom_{this, keys::visionBottom, Need::Optional};
  Input<motion::Odometry> odometry_{this, keys::odometry, Need::Optional};
  // Optional: in the perception thread after Localisation, so this cycle's pose; from another thread
  // the snapshot of its last publish.
  Input<localisation::PoseEstimate> pose_{this, keys::localisationPose, Need::Optional};
  Input<motion::MotionStatus> status_{this, keys::motionStatus, Need::Optional};
  Input<GameControlData> game_{this, keys::gameControllerData, Need::Optional};
  Output<worldmodel::BallEstimate> ball_{this, keys::worldBall};
  Output<worldmodel::ObstacleList> robotsSeen_{this, keys::worldRobotsSeen};

  Parameter<worldmodel::BallFilterParameters> ballParameters_{
      this, "ball", {}, "The ball filter (perception/worldmodel/BallFilter.h)"};
  Parameter<worldmodel::ObstacleParameters> robotParameters_{
      this, "robots", {}, "The robots seen (perception/worldmodel/ObstacleModel.h)"};

  std::optional<worldmodel::BallFilter> filter_;
  std::optional<worldmodel::ObstacleModel> obstacles_;
  std::optional<RobotIdentity> identity_;
  std::optional<Eigen::Vector3d> lastOdometry_;
  std::uint64_t lastOdometrySteps_ = 0, odometrySequence_ = 0, odometryRejected_ = 0;
  localisation::Pose2 pendingStep_;                        // odometry not yet handed to the ball filter
  std::optional<double> filterTime_;                       // s: what the ball filter has been predicted to
  std::array<std::optional<std::uint64_t>, 2> lastFrame_;  // the sequence of the last frame taken
  std::uint64_t framesTaken_ = 0;
  std::optional<localisation::Pose2> lastPose_;  // the last valid localisation.pose
  double ballRadius_ = 0.05;                     // m, the field model's ball
};

}  // namespace splkit
