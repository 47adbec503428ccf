#pragma once

// Plays a planned kick, one control cycle at a time: the weight moves onto the standing foot with both
// feet down, the kicking leg follows its quintic splines while the standing leg keeps the centre of mass
// over its sole every cycle (KickStance::balance, so the torso's small moves stay balanced between the
// knots too), and the weight moves back onto both feet. The result is the stand's joint angles with the
// legs replaced; head and arms stay as the stand has them.

#include <optional>

#include "motion/kick/KickPlanner.h"

namespace splkit::motion {

enum class KickPhase { Idle, Shift, Kick, Unshift };

class KickEngine {
 public:
  KickEngine(const BodyModel& model, const KickParameters& params, const JointAngles& stand);

  const KickPlanner& planner() const { return planner_; }
  KickPlan plan(const KickRequest& r) const { return planner_.plan(r); }
  // Starts a plan that is ok (false, and nothing changes, for one that is not).
  bool start(const KickPlan& plan);
  // The joints `dt` s later (the first call after start gives the start's); the stand when idle.
  JointAngles cycle(double dt);
  // Abandons the kick (a fall); the next cycle returns the stand.
  void stop();

  KickPhase phase() const;
  bool active() const { return plan_.has_value(); }
  double elapsed() const { return elapsed_; }
  double duration() const { return plan_ ? plan_->trajectory.end : 0.0; }
  double progress() const;
  // True once the contact knot has been passed in this kick.
  bool struck() const { return plan_ && elapsed_ >= plan_->trajectory.contact; }
  const std::optional<KickPlan>& current() const { return plan_; }

 private:
  JointAngles at(double t);

  KickPlanner planner_;
  std::optional<KickPlan> plan_;
  double elapsed_ = -1.0;
  Eigen::Vector2d torso_ = Eigen::Vector2d::Zero();
};

}  // namespace splkit::motion
