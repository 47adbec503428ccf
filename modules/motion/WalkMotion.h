#pragma once

// The walk engine as a motion: motion/walk's WalkEngine, started from the joints' last command, with the
// step count and the odometry summed over its restarts (the engine restarts its frame when it is reset),
// each cycle's planned motion scaled by the odometry calibration.

#include <cstdint>

#include "framework/Body.h"
#include "motion/MotionRequest.h"
#include "motion/kinematics/BodyModel.h"
#include "motion/walk/WalkEngine.h"

namespace splkit {

class WalkMotion {
 public:
  WalkMotion(const motion::BodyModel& model, const motion::WalkParameters& params,
             const motion::JointAngles& stand, const motion::InWalkKickParameters& kick);
  // The pose the walk starts and stops in.
  const motion::JointAngles& standAngles() const { return walk_.standAngles(); }
  // Takes the joints standing, at `from` (into the walk, or out of it when something else takes over).
  void reset(const JointArray<float>& from);
  const motion::WalkOutput& cycle(const motion::WalkInput& in);
  const motion::WalkOutput& output() const { return walk_.output(); }
  void refuseKick(std::uint32_t id, const std::string& why) { walk_.refuseKick(id, why); }
  motion::Odometry odometry() const;

 private:
  motion::WalkEngine walk_;
  double scaleX_ = 1.0, scaleY_ = 1.0, slipBack_ = 0.0;  // the odometry calibration (WalkParameters)
  motion::Pose2D lastEnginePose_;
  motion::Pose2D odometryPose_;
  std::uint64_t steps_ = 0;
};

}  // namespace splkit
