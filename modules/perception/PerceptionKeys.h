#pragma once

// The memory keys perception publishes. Vision (camera mode) and truth perception write the same keys
// with the same types, so everything downstream is the same in both modes.

#include "framework/KeyName.h"
#include "perception/localisation/PoseEstimate.h"
#include "perception/vision/Percepts.h"
#include "perception/worldmodel/WorldTypes.h"

namespace splkit::keys {

inline constexpr KeyName<vision::CameraPercepts> visionTop{"vision.top"};
inline constexpr KeyName<vision::CameraPercepts> visionBottom{"vision.bottom"};
// The robot's pose in its own team's field frame (perception thread, Localisation).
inline constexpr KeyName<localisation::PoseEstimate> localisationPose{"localisation.pose"};
// The world model: its own ball and the robots its cameras saw (perception thread, WorldModel), and the
// team's view, fused with the teammates' messages (planning thread, TeamModel).
inline constexpr KeyName<worldmodel::BallEstimate> worldBall{"world.ball"};
inline constexpr KeyName<worldmodel::ObstacleList> worldRobotsSeen{"world.robots_seen"};
inline constexpr KeyName<worldmodel::TeamBallEstimate> teamBall{"world.team_ball"};
inline constexpr KeyName<worldmodel::ObstacleList> worldObstacles{"world.obstacles"};

}  // namespace splkit::keys
