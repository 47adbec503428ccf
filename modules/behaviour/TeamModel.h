#pragma once

// The team's view in the planning thread, and what this robot tells its team:
// - teamcomm.self (RobotStateMessage): the pose estimate (localisation.pose) and its confidence, the own
//   ball on the field with its age and velocity (world.ball, only while the pose is valid), fallen from
//   motion.status. An invalid or non-finite pose is never sent: the last good pose goes out at confidence
//   0 (the origin before there was one), without a ball, so teammates give it no weight.
// - world.team_ball: worldmodel::fuseTeamBall of the own ball and the teammates' last reported balls
//   (teamcomm.teammates), each rolled on by its velocity and the field's rolling deceleration to now (the
//   ball's age grows by the time since it was heard). Penalised teammates (gamecontroller.data) are off
//   the field and left out.
// - world.obstacles: the robots seen (world.robots_seen) merged with the teammates' reported poses by
//   worldmodel::ObstacleModel.
// The team message types (teamcomm/) are turned into the world model's here: perception may not include
// teamcomm. Teammates are read as Need::Previous: TeamComm, which writes them, reads teamcomm.self, so it
// runs after this module, and the teammates seen are those of its last cycle.

#include <optional>
#include <vector>

#include "framework/Module.h"
#include "modules/motion/MotionKeys.h"
#include "modules/perception/PerceptionKeys.h"
#include "modules/teamcomm/Identity.h"
#include "modules/teamcomm/TeamCommKeys.h"
#include "perception/worldmodel/ObstacleModel.h"
#include "perception/worldmodel/TeamBall.h"

namespace splkit {

class TeamModel final : public Module {
 public:
  static constexpr const char* kName = "TeamModel";
  static constexpr const char* kDescription =
      "The team ball, the obstacles and what the robot tells its team (world.team_ball, world.obstacles, "
      "teamcomm.self) from the pose, the own ball and the teammates' messages";

  TeamModel();
  void init() override;
  void cycle() override;

  std::uint64_t posesWithheld() const { return posesWithheld_; }  // invalid or non-finite poses not sent

 private:
  bool poseUsable() const;
  bool fallen() const;
  bool penalised(int player) const;
  RobotStateMessage selfMessage(double now);
  std::optional<worldmodel::TeammateBall> ownBall(double now) const;
  std::vector<worldmodel::TeammateBall> teammateBalls(double now) const;
  double ownBallRestingFor(double now) const;
  worldmodel::ObstacleList obstacles(double now);

  Input<localisation::PoseEstimate> pose_{this, keys::localisationPose, Need::Optional};
  Input<worldmodel::BallEstimate> ball_{this, keys::worldBall, Need::Optional};
  Input<worldmodel::ObstacleList> robotsSeen_{this, keys::worldRobotsSeen, Need::Optional};
  Input<Teammates> teammates_{this, keys::teammates, Need::Previous};
  // Previous: GameController reads teamcomm.self for its return packets, so it cannot also order first.
  Input<GameControlData> game_{this, keys::gameControllerData, Need::Previous};
  Input<motion::MotionStatus> status_{this, keys::motionStatus, Need::Optional};
  Output<worldmodel::TeamBallEstimate> teamBall_{this, keys::teamBall};
  Output<worldmodel::ObstacleList> obstacles_{this, keys::worldObstacles};
  Output<RobotStateMessage> self_{this, keys::teamSelf};

  Parameter<worldmodel::TeamBallParameters> teamBallParameters_{
      this, "team_ball", {}, "The team ball's fusion (perception/worldmodel/TeamBall.h)"};
  Parameter<worldmodel::ObstacleParameters> obstacleParameters_{
      this, "obstacles", {}, "The obstacles' merging (perception/worldmodel/ObstacleModel.h)"};

  std::optional<RobotIdentity> identity_;
  std::optional<worldmodel::ObstacleModel> model_;  // made once, cleared every cycle
  std::optional<Eigen::Vector3d> lastGoodPose_;
  double rollingDeceleration_ = 0.33;  // m/s^2, the field's (FieldDescription) when the run has one
  std::uint64_t posesWithheld_ = 0;
};

}  // namespace splkit
