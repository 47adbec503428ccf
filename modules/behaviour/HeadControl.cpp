#include "modules/behaviour/HeadControl.h"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <limits>

#include "field/FieldDescription.h"
#include "framework/Services.h"

namespace splkit {

namespace {

// The landmarks a glance can check the pose against: the goal posts, the centre circle, the penalty
// marks and the L corners (the field's and the goal and penalty areas').
std::vector<Eigen::Vector2d> glanceLandmarks(const FieldDescription& field) {
  std::vector<Eigen::Vector2d> out = field.goalPosts();
  out.push_back(field.centreCircleCentre());
  for (const Eigen::Vector2d& mark : field.penaltyMarks())
    out.push_back(mark);
  for (const FieldIntersection& i : field.intersections())
    if (i.type == IntersectionType::L) out.push_back(i.point);
  return out;
}

}  // namespace

HeadControl::HeadControl() : Module(kName, kDescription) {}

void HeadControl::init() {
  policy_.emplace(policyParameters_());
  const Services* services = environment().services;
  if (const auto* field = services != nullptr ? services->find<const FieldDescription>() : nullptr)
    landmarks_ = glanceLandmarks(*field);
}

behaviour::HeadPolicyInput HeadControl::policyInput(double now, const localisation::PoseEstimate* pose,
                                                    const worldmodel::BallEstimate* ball,
                                                    const worldmodel::TeamBallEstimate* teamBall,
                                                    const motion::MotionStatus* status,
                                                    const std::vector<Eigen::Vector2d>& landmarksOnField) {
  behaviour::HeadPolicyInput in;
  in.time = now;
  if (ball != nullptr && ball->known) {
    in.ballKnown = true;
    in.ballInRobot = ball->positionInRobot;
    // The estimate's age as of its own time, plus the time since (it comes from another thread).
    in.ballAge = ball->age + std::max(0.0, now - toSeconds(ball->time));
  }
  const bool posed = pose != nullptr && pose->valid && pose->pose.allFinite() && pose->covariance.allFinite();
  in.poseSigma = in.headingSigma = std::numeric_limits<double>::infinity();
  if (posed) {
    const Eigen::Matrix2d xy = pose->covariance.topLeftCorner<2, 2>();
    in.poseSigma =
        std::sqrt(std::max(0.0, Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(xy).eigenvalues().maxCoeff()));
    in.headingSigma = std::sqrt(std::max(0.0, pose->covariance(2, 2)));
    const Eigen::Rotation2Dd toRobot(-pose->pose.z());
    const Eigen::Vector2d at = pose->pose.head<2>();
    if (teamBall != nullptr && teamBall->known) {
      in.teamBallKnown = true;
      in.teamBallInRobot = toRobot * (teamBall->position - at);
    }
    for (const Eigen::Vector2d& l : landmarksOnField)
      in.landmarksInRobot.push_back(toRobot * (l - at));
  }
  if (status != nullptr)
    in.upright = !(status->mode == "fall" || status->mode == "lying" || status->mode == "getup");
  return in;
}

motion::HeadRequest HeadControl::headRequest(const behaviour::HeadCommand& command, double bottomWithin) {
  motion::HeadRequest r;
  if (!command.lookAt || !command.target.allFinite()) {
    r.mode = motion::HeadRequest::Mode::Scan;
    return r;
  }
  r.mode = motion::HeadRequest::Mode::LookAt;
  r.target = command.target.cast<float>();
  r.camera = command.target.head<2>().norm() < bottomWithin ? 1 : 0;
  return r;
}

void HeadControl::cycle() {
  const behaviour::HeadPolicyInput in = policyInput(toSeconds(now()), pose_().get(), ball_().get(),
                                                    teamBall_().get(), status_().get(), landmarks_);
  request_.set(headRequest(policy_->decide(in), bottomWithin_()));
}

}  // namespace splkit
