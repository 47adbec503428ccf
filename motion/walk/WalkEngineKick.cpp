// The walk engine's in-walk kicks (InWalkKick): taking a kick request, the pre-step that places the
// standing foot by the ball, and the kick step.

#include <algorithm>
#include <cmath>

#include "motion/walk/WalkEngine.h"

namespace splkit::motion {

namespace {
Eigen::Vector2d inFrame(const Pose2D& frame, const Eigen::Vector2d& p) {
  const Pose2D rel = frame.inverse() * Pose2D(p.x(), p.y(), 0.0);
  return {rel.x, rel.y};
}

Eigen::Vector2d outOfFrame(const Pose2D& frame, const Eigen::Vector2d& p) {
  const Pose2D abs = frame * Pose2D(p.x(), p.y(), 0.0);
  return {abs.x, abs.y};
}
}  // namespace

double WalkEngine::latestStepEnd() const {
  return kickStep_ ? stepT_ + (p_.maxStepFraction - 1.0) * p_.stepDuration
                   : p_.maxStepFraction * p_.stepDuration;
}

void WalkEngine::dropKick(const std::string& why) {
  if (!kick_.active) return;
  const std::uint32_t id = kick_.id;
  kick_ = PendingKick();
  if (kickStep_) kickStep_ = false, stepT_ = p_.stepDuration, stepZmp_ = p_.zmpFraction;
  answerRefused(id, why);
}

void WalkEngine::refuseKick(std::uint32_t id, const std::string& why) {
  // A kick still to come is superseded; one in its kick step plays out (cut short, its foot would jump).
  if (kick_.active && kick_.stage != PendingKick::Stage::KickStep)
    dropKick("superseded by kick " + std::to_string(id));
  answerRefused(id, why);
}

void WalkEngine::answerRefused(std::uint32_t id, const std::string& why) {
  kickStatus_.id = id;
  kickStatus_.pending = kick_.active;  // only a kick step playing out
  kickStatus_.kicking = kick_.active && kickStep_;
  kickStatus_.refusal = why;
  out_.kick = kickStatus_;
}

// A new id is anchored in the odometry frame (from the robot frame this cycle); a changed ball re-anchors
// a kick still waiting; the request dropped while waiting drops the kick.
void WalkEngine::takeKick(const WalkKickRequest& r) {
  if (kick_.active && kick_.stage == PendingKick::Stage::Waiting) {
    if (!r.active) {
      kick_ = PendingKick();
      kickStatus_.pending = false;
    } else if (r.id != kick_.id) {
      dropKick("superseded by kick " + std::to_string(r.id));
    } else if (r.ball != kick_.given && r.ball.allFinite()) {
      kick_.given = r.ball, kick_.ball = outOfFrame(torso_, r.ball);
    }
  }
  if (kick_.active && kick_.stage == PendingKick::Stage::Waiting) {
    kick_.waited += p_.cycleTime;
    if (kick_.waited > inWalkKick_.parameters().waitTime)
      dropKick("the ball did not come within reach of a step");
  }
  if (r.active && r.id != kickStatus_.id && !kick_.active) {
    kickStatus_.id = r.id;
    kickStatus_.refusal.clear();
    const Eigen::Vector2d direction = r.target - r.ball;
    if (!r.ball.allFinite() || !r.target.allFinite()) return answerRefused(r.id, "ball or target not finite");
    PendingKick k;
    k.active = true;
    k.id = r.id;
    k.given = r.ball;
    k.ball = outOfFrame(torso_, r.ball);
    k.target = outOfFrame(torso_, r.target);
    k.foot = r.foot == 1 ? Side::Left : r.foot == 2 ? Side::Right : InWalkKick::footFor(r.ball, direction);
    std::string why;
    if (!inWalkKick_.plan(k.foot, direction, direction.norm(), k.plan, why)) return answerRefused(r.id, why);
    kick_ = k;
    kickStatus_.pending = true;
  }
  out_.kick = kickStatus_;
}

// At a step's start: the kick step after its pre-step, or the pre-step when the ball is within reach of
// it (and the foot that will stand is the one swinging now). Any other step is the walk's own.
void WalkEngine::planKickStep(const Pose2D& support, bool moving) {
  stepT_ = p_.stepDuration;
  stepZmp_ = p_.zmpFraction;
  kickStep_ = false;
  if (!kick_.active) return;
  if (kick_.stage == PendingKick::Stage::PreStep) {
    // The strike goes where the ball is (by odometry), within limits; the landing stays.
    const Eigen::Vector2d miss = inFrame(support, kick_.ball) - kick_.plan.ball;
    const double most = inWalkKick_.parameters().strikeShift;
    kick_.plan.shift(miss.cwiseMax(-most).cwiseMin(most));
    swingTarget_ = support * Pose2D(kick_.plan.land.x(), kick_.plan.land.y(), kick_.plan.yaw);
    stepT_ = kick_.plan.duration();
    stepZmp_ = inWalkKick_.parameters().zmpFraction;
    kickStep_ = true;
    kick_.stage = PendingKick::Stage::KickStep;
    kickStatus_.kicking = true;
    kickStatus_.clipped = kick_.plan.clipped;
    return;
  }
  const Side swinging = swingLeft_ ? Side::Left : Side::Right;
  if (moving && kick_.stage == PendingKick::Stage::Waiting && swinging != kick_.foot && planPreStep(support))
    kick_.stage = PendingKick::Stage::PreStep;
}

// The pre-step: the swinging foot goes where it must stand for the kick, if a step reaches there.
bool WalkEngine::planPreStep(const Pose2D& support) {
  const Eigen::Vector2d direction = inFrame(Pose2D(0.0, 0.0, support.theta), kick_.target - kick_.ball);
  WalkKickPlan plan;
  std::string why;
  if (!inWalkKick_.plan(kick_.foot, direction, direction.norm(), plan, why)) return false;
  Pose2D standing;
  if (!inWalkKick_.placeStanding(support, inWalkKick_.standingFootFor(plan, kick_.ball, support.theta),
                                 kick_.foot, standing))
    return false;
  kick_.plan = plan;
  swingTarget_ = standing;
  kickStatus_.preStepSeconds = 0.0;
  return true;
}

void WalkEngine::finishKick() {
  ++kickStatus_.kicks;
  kickStatus_.seconds = t_;
  kickStatus_.pending = kickStatus_.kicking = false;
  kick_ = PendingKick();
  out_.kick = kickStatus_;
}

}  // namespace splkit::motion
