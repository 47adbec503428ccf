#pragma once

// The kick engine as a motion: motion/kick's KickEngine started from the walk's stand, with the checks a
// kick must pass before it starts (upright, still) and the answer for each kick id: played, or refused
// with the reason and the alignment the planner must make.

#include <cstdint>
#include <string>

#include "framework/Body.h"
#include "motion/MotionRequest.h"
#include "motion/kick/KickEngine.h"

namespace splkit {

class KickMotion {
 public:
  // `stand`: the walk's stand, which every kick starts and ends in.
  KickMotion(motion::BodyModel model, const motion::KickParameters& params, const motion::JointAngles& stand);
  KickMotion(const KickMotion&) = delete;  // the engine refers to the model held here
  KickMotion& operator=(const KickMotion&) = delete;

  struct Check {
    bool upright = true;    // not falling or fallen (the fall engine's state)
    double tilt = 0.0;      // rad, torso from upright
    double rotation = 0.0;  // rad/s, gyro magnitude
  };
  // Fed each cycle (`rotation` the gyro's magnitude, rad/s; `t` seconds) while the robot holds the kick's
  // stand: true once the kick may start. Within seconds of a walk (`afterWalk`) the robot must first come
  // to rest, or the swing pushes it over: kicked as soon as the stand was reached after walking on the
  // spot, 12 of 51 seeds fell, 0 of 51 with the wait (until the rate is down, or the longest wait is over:
  // start's checks decide then). A robot that stood still kicks at once: such kicks were measured so, and
  // started 0.1 s later the left foot's 1 m kicks went 1.6-2.0 m (the stand kick is sensitive to the
  // phase of the stand's small sway, docs/benchmarks.md).
  bool settled(double rotation, double t, bool afterWalk);
  // The stand is not held (yet): the next settled() starts the wait afresh.
  void unsettle() { settleSince_ = -1.0; }
  // Plans and starts `kick`; false with the refusal (and the alignment) in status() when it cannot.
  bool start(const motion::KickCommand& kick, const Check& check);
  bool active() const { return engine_.active(); }
  // The next command while active (the last one ends in the stand).
  motion::JointAngles cycle(double dt) { return engine_.cycle(dt); }
  void stop() { engine_.stop(); }
  double progress() const { return engine_.progress(); }
  const motion::JointAngles& stand() const { return engine_.planner().stance().stand(); }

  // Fills the kick fields of the motion status.
  void report(motion::MotionStatus& status) const;
  // A kick has played to its end, `seconds` after it started.
  void finished(double seconds) { ++kicks_, lastSeconds_ = seconds; }

 private:
  void refuse(std::uint32_t id, std::string why, const Eigen::Vector3d& alignment = Eigen::Vector3d::Zero());

  motion::BodyModel model_;
  motion::KickEngine engine_;
  std::uint32_t answered_ = 0;
  std::string refusal_;
  Eigen::Vector3f alignment_ = Eigen::Vector3f::Zero();
  std::uint32_t kicks_ = 0;
  double lastSeconds_ = 0.0;
  double settleSince_ = -1.0, settleLast_ = 0.0, settleRate_ = 0.0;  // the wait, and its low-passed rate
};

}  // namespace splkit
