// The kick's compute cost against the action thread's 12 ms cycle: planning a kick (both feet tried, as
// MotionEngine does with foot "either") in the cycle that starts it, and one cycle of playing it (the
// spline and the standing leg's balance), each against the whole body's forward kinematics in the same
// run. Steady clock, one core, median and worst of many repetitions.

#include <chrono>
#include <cmath>
#include <cstdio>
#include <vector>

#include "modules/app/bench/BenchKickCost.h"
#include "motion/kick/KickEngine.h"
#include "motion/kinematics/ForwardKinematics.h"

namespace splkit {

namespace {

using KickClock = std::chrono::steady_clock;

double kickMicros(KickClock::time_point a, KickClock::time_point b) {
  return std::chrono::duration<double, std::micro>(b - a).count();
}

// Plans every request `rounds` times; the time of each plan, and how many were ok.
std::vector<double> timePlans(const motion::KickPlanner& planner,
                              const std::vector<motion::KickRequest>& requests, int rounds, int& ok) {
  std::vector<double> us;
  for (int r = 0; r < rounds; ++r) {
    for (const motion::KickRequest& q : requests) {
      const auto t0 = KickClock::now();
      const motion::KickPlan p = planner.plan(q);
      us.push_back(kickMicros(t0, KickClock::now()));
      ok += r == 0 && p.ok ? 1 : 0;
    }
  }
  return us;
}

// Plays a forward kick to its end `rounds` times, timing every cycle.
std::vector<double> timeCycles(motion::KickEngine& engine, const motion::KickPlan& plan, int rounds,
                               double& sink) {
  std::vector<double> us;
  for (int r = 0; r < rounds; ++r) {
    engine.start(plan);
    while (engine.active()) {
      const auto t0 = KickClock::now();
      sink += engine.cycle(0.012)[9];
      us.push_back(kickMicros(t0, KickClock::now()));
    }
  }
  return us;
}

}  // namespace

void benchKickCost(const BenchOptions& options, const motion::BodyModel& model,
                   const motion::JointAngles& stand, nlohmann::json& out) {
  motion::KickEngine engine(model, motion::KickParameters{}, stand);
  const motion::KickPlanner& planner = engine.planner();
  std::vector<motion::KickRequest> requests;
  for (const double deg : {0.0, 45.0, -45.0, 90.0}) {
    const Eigen::Vector2d d(std::cos(deg * M_PI / 180), std::sin(deg * M_PI / 180));
    const motion::Side foot =
        deg == 0.0 ? motion::Side::Left : planner.preferredFoot(Eigen::Vector2d::Zero(), d);
    const Eigen::Vector2d ball = planner.nominalBall(foot, d);
    requests.push_back({ball, ball + 2.0 * d, motion::KickFoot::Auto});
  }
  const int rounds = options.quick ? 3 : 50;
  int ok = 0;
  const std::vector<double> plans = timePlans(planner, requests, rounds, ok);
  const motion::KickPlan forward = planner.plan(requests[0]);
  double sink = 0.0;
  const std::vector<double> cycles =
      forward.ok ? timeCycles(engine, forward, rounds, sink) : std::vector<double>{};
  // The baseline: forward kinematics of every link, in the same run.
  motion::JointAngles q = stand;
  motion::Poses poses;
  std::vector<double> fk;
  for (int i = 0; i < 20000; ++i) {
    q[9] = stand[9] + 0.001 * (i % 7);
    const auto t0 = KickClock::now();
    motion::linkPoses(model, q, poses);
    fk.push_back(kickMicros(t0, KickClock::now()));
    sink += poses.back().translation().x();
  }
  const double fkUs = percentile(fk, 0.5);
  out["kick_plan_us"] = percentile(plans, 0.5);
  out["kick_plan_us_max"] = percentile(plans, 1.0);
  out["kick_cycle_us"] = percentile(cycles, 0.5);
  out["kick_cycle_us_max"] = percentile(cycles, 1.0);
  out["kick_fk_all_links_us"] = fkUs;
  out["kick_plan_over_fk"] = out["kick_plan_us"].get<double>() / fkUs;
  out["kick_plan_budget_fraction"] = out["kick_plan_us_max"].get<double>() / 12000.0;
  std::printf(
      "  kick_plan_us %.0f (max %.0f; %d of %zu plans ok; %.1f %% of the 12 ms cycle at worst), "
      "kick_cycle_us %.1f (max %.1f); whole-body FK %.2f us: plan %.0fx, cycle %.1fx%s\n",
      out["kick_plan_us"].get<double>(), out["kick_plan_us_max"].get<double>(), ok, requests.size(),
      100.0 * out["kick_plan_budget_fraction"].get<double>(), out["kick_cycle_us"].get<double>(),
      out["kick_cycle_us_max"].get<double>(), fkUs, out["kick_plan_over_fk"].get<double>(),
      out["kick_cycle_us"].get<double>() / fkUs, sink == 1.2345 ? " " : "");
}

}  // namespace splkit
