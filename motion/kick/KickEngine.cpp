#include "motion/kick/KickEngine.h"

#include <algorithm>

#include "motion/PoseInterpolator.h"

namespace splkit::motion {

KickEngine::KickEngine(const BodyModel& model, const KickParameters& params, const JointAngles& stand)
    : planner_(model, params, stand) {}

bool KickEngine::start(const KickPlan& plan) {
  if (!plan.ok) return false;
  plan_ = plan;
  elapsed_ = -1.0;
  torso_ = planner_.stance().standTorso();
  return true;
}

void KickEngine::stop() {
  plan_.reset();
  elapsed_ = -1.0;
}

KickPhase KickEngine::phase() const {
  if (!plan_) return KickPhase::Idle;
  const KickTrajectory& tr = plan_->trajectory;
  if (elapsed_ < tr.shiftEnd) return KickPhase::Shift;
  return elapsed_ < tr.singleEnd ? KickPhase::Kick : KickPhase::Unshift;
}

double KickEngine::progress() const {
  if (!plan_) return 0.0;
  return std::clamp(elapsed_ / plan_->trajectory.end, 0.0, 1.0);
}

JointAngles KickEngine::cycle(double dt) {
  if (!plan_) return planner_.stance().stand();
  elapsed_ = elapsed_ < 0 ? 0.0 : elapsed_ + dt;
  const JointAngles q = at(elapsed_);
  if (elapsed_ >= plan_->trajectory.end) plan_.reset();
  return q;
}

JointAngles KickEngine::at(double t) {
  const KickStance& stance = planner_.stance();
  const KickTrajectory& tr = plan_->trajectory;
  JointAngles q = stance.stand();
  if (t < tr.shiftEnd || t >= tr.singleEnd) {
    // Double support: the torso along a smoothstep between the stand and the shifted stance.
    const double u = t < tr.shiftEnd ? t / tr.shiftEnd : 1.0 - (t - tr.singleEnd) / (tr.end - tr.singleEnd);
    torso_ = smoothstep5(std::clamp(u, 0.0, 1.0)) * tr.shiftedTorso;
    stance.placeLegs(torso_, q);
    return q;
  }
  LegVector leg;
  for (int k = 0; k < 5; ++k)
    leg[k] = tr.leg[static_cast<std::size_t>(k)].position(t);
  setLegVector(stance.model(), tr.kick, leg, q);
  stance.balance(other(tr.kick), q, torso_);
  return q;
}

}  // namespace splkit::motion
