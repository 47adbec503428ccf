#pragma once

// Walking to a pose as a motion: the request's target (robot frame when given) held in the odometry
// frame, and each cycle's walk request from motion/walk's WalkToPose for where the target still is.
// Works for any body with odometry: the walk engine's, or a velocity-walking body's integrated command.

#include <cstdint>

#include "motion/MotionRequest.h"
#include "motion/walk/WalkToPose.h"

namespace splkit {

class WalkToMotion {
 public:
  explicit WalkToMotion(const motion::WalkToPoseParameters& params) : controller_(params) {}
  // The request with its walk (and velocity) replaced by what takes the robot to its walkTo target,
  // `odometry` being where the robot is now in the odometry frame. A request without an active, finite
  // target passes unchanged (and forgets the target).
  motion::MotionRequest apply(const motion::MotionRequest& req, const motion::Pose2D& odometry);
  // No target any more (the request does not walk to a pose).
  void clear() { active_ = arrived_ = false; }
  // The walk-to fields of the status; `standing`: the robot is not walking.
  void report(motion::MotionStatus& status, bool standing) const;

 private:
  motion::WalkToPose controller_;
  bool active_ = false;
  std::uint32_t id_ = 0;
  Eigen::Vector3f given_ = Eigen::Vector3f::Zero();
  motion::Pose2D anchor_;  // the target in the odometry frame
  motion::Pose2D remaining_;
  bool arrived_ = false;
};

}  // namespace splkit
