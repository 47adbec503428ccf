#include "modules/motion/WalkMotion.h"

#include <algorithm>
#include <cmath>

#include "modules/motion/JointVectors.h"

namespace splkit {

WalkMotion::WalkMotion(const motion::BodyModel& model, const motion::WalkParameters& params,
                       const motion::JointAngles& stand, const motion::InWalkKickParameters& kick)
    : walk_(model, params, stand, kick),
      scaleX_(params.odometryScaleX),
      scaleY_(params.odometryScaleY),
      slipBack_(params.odometrySlipBack) {}

void WalkMotion::reset(const JointArray<float>& from) {
  walk_.reset(joints::toAngles(from));
  lastEnginePose_ = walk_.output().odometry;
}

const motion::WalkOutput& WalkMotion::cycle(const motion::WalkInput& in) {
  const int before = walk_.output().steps;
  const motion::WalkOutput& out = walk_.cycle(in);
  steps_ += static_cast<std::uint64_t>(std::max(0, out.steps - before));
  motion::Pose2D moved = lastEnginePose_.inverse() * out.odometry;
  // The body slips back by a share of the way stepped forward or backward (measured: docs/motion.md), so
  // forward walks cover less than planned and backward ones more.
  moved.x = scaleX_ * moved.x - slipBack_ * std::abs(moved.x);
  moved.y *= scaleY_;
  odometryPose_ = odometryPose_ * moved;
  lastEnginePose_ = out.odometry;
  return out;
}

motion::Odometry WalkMotion::odometry() const {
  return {Eigen::Vector3f(static_cast<float>(odometryPose_.x), static_cast<float>(odometryPose_.y),
                          static_cast<float>(odometryPose_.theta)),
          steps_};
}

}  // namespace splkit
