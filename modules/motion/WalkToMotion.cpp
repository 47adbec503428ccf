#include "modules/motion/WalkToMotion.h"

namespace splkit {

motion::MotionRequest WalkToMotion::apply(const motion::MotionRequest& req, const motion::Pose2D& odometry) {
  const motion::WalkTarget& target = req.walkTo;
  if (!target.active || !target.pose.allFinite()) {
    clear();
    return req;
  }
  if (!active_ || target.id != id_ || target.pose != given_) {
    // A new target, or behaviour's correction of it: where it is now, in the frame the odometry keeps.
    anchor_ = odometry * motion::Pose2D(target.pose.x(), target.pose.y(), target.pose.z());
    id_ = target.id;
    given_ = target.pose;
    active_ = true;
    controller_.restart();
  }
  remaining_ = odometry.inverse() * anchor_;
  const motion::WalkToPoseStep step = controller_.step(remaining_);
  arrived_ = step.arrived;
  Eigen::Vector3d v = step.velocity;
  const double speed = v.head<2>().norm();
  if (target.maxSpeed > 0.0f && speed > target.maxSpeed) v.head<2>() *= target.maxSpeed / speed;
  motion::MotionRequest out = req;
  out.walk = !step.arrived;
  out.walkVelocity = v.cast<float>();
  return out;
}

void WalkToMotion::report(motion::MotionStatus& status, bool standing) const {
  if (!active_) return;
  status.walkToId = id_;
  status.walkToArrived = arrived_ && standing;
  status.walkToRemaining = Eigen::Vector3d(remaining_.x, remaining_.y, remaining_.theta).cast<float>();
}

}  // namespace splkit
