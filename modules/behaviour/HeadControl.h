#pragma once

// Where the head looks, for the planning thread: behaviour/head's HeadPolicy on the robot's pose
// (localisation.pose), its own ball (world.ball), the team's ball (world.team_ball), whether it is upright
// (motion.status) and the field's landmarks (goal posts, the centre circle, the penalty marks, the
// corners, from the FieldDescription service), turned into motion.head_request for MotionEngine. Every
// input is optional: without a pose there is neither a team ball nor a landmark to look at, and without
// a ball the head scans.

#include <vector>

#include "behaviour/head/HeadPolicy.h"
#include "framework/Module.h"
#include "modules/motion/MotionKeys.h"
#include "modules/perception/PerceptionKeys.h"

namespace splkit {

class HeadControl final : public Module {
 public:
  static constexpr const char* kName = "HeadControl";
  static constexpr const char* kDescription =
      "Where the head looks: the ball, the team ball, the scan, landmark glances (motion.head_request)";

  HeadControl();
  void init() override;
  void cycle() override;

  // The policy's input from what the modules publish (any may be null); `now` s, run clock.
  static behaviour::HeadPolicyInput policyInput(double now, const localisation::PoseEstimate* pose,
                                                const worldmodel::BallEstimate* ball,
                                                const worldmodel::TeamBallEstimate* teamBall,
                                                const motion::MotionStatus* status,
                                                const std::vector<Eigen::Vector2d>& landmarksOnField);
  // The policy's command as a head request; the bottom camera looks at what is nearer than
  // `bottomWithin` m (the top one cannot pitch down far enough to centre it).
  static motion::HeadRequest headRequest(const behaviour::HeadCommand& command, double bottomWithin);

 private:
  Input<localisation::PoseEstimate> pose_{this, keys::localisationPose, Need::Optional};
  Input<worldmodel::BallEstimate> ball_{this, keys::worldBall, Need::Optional};
  Input<worldmodel::TeamBallEstimate> teamBall_{this, keys::teamBall, Need::Optional};
  Input<motion::MotionStatus> status_{this, keys::motionStatus, Need::Optional};
  Output<motion::HeadRequest> request_{this, keys::headRequest};

  Parameter<behaviour::HeadPolicyParameters> policyParameters_{
      this, "policy", {}, "The head policy (behaviour/head/HeadPolicy.h)"};
  Parameter<double> bottomWithin_{
      this, "bottom_camera_within", 1.0, "m; nearer targets are looked at with the bottom camera", 0.0, 10.0};

  std::optional<behaviour::HeadPolicy> policy_;
  std::vector<Eigen::Vector2d> landmarks_;  // field frame
};

}  // namespace splkit
