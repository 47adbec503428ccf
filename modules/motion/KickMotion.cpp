#include "modules/motion/KickMotion.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace splkit {

namespace {

// The most a robot may lean or turn and still start a kick: one leg will carry it, and a robot already
// swaying would be pushed over by the swing.
constexpr double kKickMaxTilt = 0.15;     // rad
constexpr double kKickMaxRotation = 0.5;  // rad/s
// Settling in the stand before a kick: the gyro's magnitude, low-passed over kSettleFilter s, must fall
// below kSettleRate (the noise alone is about 0.01), after kSettleMin s and within kSettleMax s.
constexpr double kSettleRate = 0.03;                                       // rad/s
constexpr double kSettleFilter = 0.1, kSettleMin = 0.3, kSettleMax = 1.5;  // s

}  // namespace

KickMotion::KickMotion(motion::BodyModel model, const motion::KickParameters& params,
                       const motion::JointAngles& stand)
    : model_(std::move(model)), engine_(model_, params, stand) {}

void KickMotion::refuse(std::uint32_t id, std::string why, const Eigen::Vector3d& alignment) {
  answered_ = id;
  refusal_ = std::move(why);
  alignment_ = alignment.cast<float>();
}

bool KickMotion::settled(double rotation, double t, bool afterWalk) {
  if (!afterWalk) return true;
  if (!std::isfinite(rotation)) rotation = kKickMaxRotation;  // a broken reading is no sign of rest
  if (settleSince_ < 0.0) {
    settleSince_ = settleLast_ = t;
    settleRate_ = rotation;
    return false;
  }
  settleRate_ += std::clamp((t - settleLast_) / kSettleFilter, 0.0, 1.0) * (rotation - settleRate_);
  settleLast_ = t;
  const double waited = t - settleSince_;
  return (waited >= kSettleMin && settleRate_ < kSettleRate) || waited >= kSettleMax;
}

bool KickMotion::start(const motion::KickCommand& kick, const Check& check) {
  unsettle();
  char buf[96];
  if (!check.upright) {
    refuse(kick.id, "not upright");
    return false;
  }
  if (!(check.tilt <= kKickMaxTilt) || !(check.rotation <= kKickMaxRotation)) {
    std::snprintf(buf, sizeof buf, "not stable (tilt %.2f rad, turning %.2f rad/s)", check.tilt,
                  check.rotation);
    refuse(kick.id, buf);
    return false;
  }
  motion::KickRequest r;
  r.ball = kick.ball.cast<double>();
  r.target = kick.target.cast<double>();
  r.foot = kick.foot == 1   ? motion::KickFoot::Left
           : kick.foot == 2 ? motion::KickFoot::Right
                            : motion::KickFoot::Auto;
  const motion::KickPlan plan = engine_.plan(r);
  if (!plan.ok) {
    refuse(kick.id, plan.refusal, plan.alignment);
    return false;
  }
  engine_.start(plan);
  refuse(kick.id, "");
  return true;
}

void KickMotion::report(motion::MotionStatus& status) const {
  status.kickId = answered_;
  status.kicking = engine_.active();
  status.kicks = kicks_;
  status.kickSeconds = static_cast<float>(lastSeconds_);
  status.kickRefusal = refusal_;
  status.kickAlignment = alignment_;
}

}  // namespace splkit
