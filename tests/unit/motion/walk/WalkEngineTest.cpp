#include "motion/walk/WalkEngine.h"

#include <gtest/gtest.h>

#include <cmath>

#include "motion/kinematics/ForwardKinematics.h"
#include "tests/unit/motion/kinematics/NaoModel.h"

using namespace splkit;
using namespace splkit::motion;

namespace {

// Drives the engine with FSRs that behave like an ideal body: the support foot carries the weight and the
// swing foot takes it once it is down (after the swing's planned landing).
struct Rig {
  BodyModel model = test::naoModel();
  WalkParameters params;
  WalkEngine engine{model, params, test::naoStandPose()};
  double lastHeading = 0.0;
  WalkKickRequest kick;  // sent with every step()
  Rig() = default;
  explicit Rig(const WalkParameters& p) : params(p), engine(model, p, test::naoStandPose()) {}

  const WalkOutput& step(const Eigen::Vector3d& request, bool walk = true) {
    WalkInput in;
    in.walk = walk;
    in.request = request;
    in.kick = kick;
    const WalkOutput& o = engine.output();
    // The torso turns as planned (the gyro reports the plan's turn of the last cycle).
    in.gyro.z() = std::remainder(o.odometry.theta - lastHeading, 2 * M_PI) / params.cycleTime;
    lastHeading = o.odometry.theta;
    const bool landed = o.phase >= params.minStepFraction + 0.05;
    in.fsrLeft = o.leftSupport ? 4.0 : (landed ? 5.0 : 0.0);
    in.fsrRight = o.leftSupport ? (landed ? 5.0 : 0.0) : 4.0;
    return engine.cycle(in);
  }
  int cycles(double seconds) const { return static_cast<int>(std::lround(seconds / params.cycleTime)); }

  Eigen::Isometry3d ankle(const JointAngles& q, const char* link) const {
    return linkPose(model, q, model.linkIndex(link));
  }
};

}  // namespace

TEST(WalkEngine, ParametersAreValidatedByName) {
  WalkParameters p;
  EXPECT_EQ(p.validate(), "");
  // By the names configuration uses (the fields' visit()).
  p.stepDuration = -1.0;
  EXPECT_EQ(p.validate(), "step_duration = -1 is outside [0.1, 1]");
  p = WalkParameters();
  p.maxForward = std::nan("");
  EXPECT_NE(p.validate().find("max_forward"), std::string::npos);
  p = WalkParameters();
  p.cycleTime = 0.0;
  EXPECT_NE(p.validate().find("cycle_time"), std::string::npos);
  p = WalkParameters();
  p.minFootSeparation = 0.2;
  EXPECT_NE(p.validate().find("min_foot_separation"), std::string::npos);
  EXPECT_THROW(WalkEngine(test::naoModel(), p, test::naoStandPose()), std::invalid_argument);
}

TEST(WalkEngine, StandsStillUntilAskedAndItsStandIsTheStandPose) {
  Rig rig;
  const JointAngles stand = test::naoStandPose();
  // The walk's own stand is the key pose re-solved by IK: the same legs within a hundredth of a radian.
  for (int j = joint::LHipYawPitch; j <= joint::RAnkleRoll; ++j)
    EXPECT_NEAR(rig.engine.standAngles()[static_cast<std::size_t>(j)], stand[static_cast<std::size_t>(j)],
                0.01)
        << j;
  for (int i = 0; i < 50; ++i) {
    const WalkOutput& o = rig.step(Eigen::Vector3d(0.2, 0.0, 0.0), false);
    EXPECT_EQ(o.state, WalkState::Standing);
    EXPECT_EQ(o.q, rig.engine.standAngles());
  }
}

TEST(WalkEngine, WalksForwardAsFarAsTheOdometrySaysAndTheFeetAgree) {
  Rig rig;
  const double v = 0.2;
  JointAngles previous = rig.engine.standAngles();
  double maxJointStep = 0.0;  // over the joints' speed limits
  for (int i = 0; i < rig.cycles(10.0); ++i) {
    const WalkOutput& o = rig.step(Eigen::Vector3d(v, 0.0, 0.0));
    ASSERT_TRUE(o.reachable) << "cycle " << i;
    for (int j = joint::LHipYawPitch; j <= joint::RAnkleRoll; ++j)
      maxJointStep = std::max(
          maxJointStep, std::abs(o.q[static_cast<std::size_t>(j)] - previous[static_cast<std::size_t>(j)]) /
                            (rig.model.maxSpeed[static_cast<std::size_t>(j)] * rig.params.cycleTime));
    previous = o.q;
  }
  const WalkOutput& o = rig.engine.output();
  EXPECT_EQ(o.state, WalkState::Walking);
  EXPECT_NEAR(o.speed.x(), v, 1e-9);
  // 10 s minus the start (one step of sway) and the ramp (0.2 m/s at 0.4 m/s^2: 0.5 s, half lost).
  EXPECT_NEAR(o.odometry.x, v * (10.0 - 0.25 - 0.25), 0.12);
  EXPECT_NEAR(o.odometry.y, 0.0, 0.02);
  EXPECT_NEAR(o.odometry.theta, 0.0, 1e-9);
  EXPECT_NEAR(o.steps, 10.0 / (rig.params.stepDuration * (rig.params.minStepFraction + 0.05 + 0.012 / 0.25)),
              4);
  // No joint jumps: every joint near or within its no-load speed. (The swing knee peaks at about 1.04 times
  // it while the foot lifts 15 mm at 0.23 s steps; the servo clips that; a jump would be many times it.)
  EXPECT_LT(maxJointStep, 1.1);
}

TEST(WalkEngine, StopsWithTheFeetSideBySide) {
  Rig rig;
  for (int i = 0; i < rig.cycles(4.0); ++i)
    rig.step(Eigen::Vector3d(0.2, 0.0, 0.3));
  int cycles = 0;
  while (!rig.engine.standing() && cycles < rig.cycles(5.0)) {
    rig.step(Eigen::Vector3d::Zero(), false);
    ++cycles;
  }
  ASSERT_TRUE(rig.engine.standing()) << "still walking 5 s after the stop";
  const JointAngles& q = rig.engine.output().q;
  const Eigen::Isometry3d l = rig.ankle(q, "LAnkleRoll"), r = rig.ankle(q, "RAnkleRoll");
  EXPECT_NEAR(l.translation().x(), r.translation().x(), 1e-6);
  EXPECT_NEAR(l.translation().y() - r.translation().y(), rig.params.footSeparation, 1e-6);
  // Standing again means standing at the walk's stand.
  for (int j = joint::LHipYawPitch; j <= joint::RAnkleRoll; ++j)
    EXPECT_NEAR(q[static_cast<std::size_t>(j)], rig.engine.standAngles()[static_cast<std::size_t>(j)], 1e-6);
}

TEST(WalkEngine, TurnsAtTheRequestedRate) {
  Rig rig;
  for (int i = 0; i < rig.cycles(8.0); ++i)
    rig.step(Eigen::Vector3d(0.0, 0.0, 0.6));
  const WalkOutput& o = rig.engine.output();
  EXPECT_NEAR(o.speed.z(), 0.6, 1e-9);
  // 8 s minus the start and the ramp (0.6 rad/s at 2 rad/s^2: 0.3 s, half lost); heading wraps past pi.
  const double expected = 0.6 * (8.0 - 0.25 - 0.15);
  EXPECT_NEAR(std::remainder(o.odometry.theta - expected, 2 * M_PI), 0.0, 0.35);
  EXPECT_LT(std::hypot(o.odometry.x, o.odometry.y), 0.1);  // on the spot
}

TEST(WalkEngine, SidewaysStepsNeverBringTheFeetCloserThanTheStance) {
  Rig rig;
  double narrowest = 1.0;
  for (int i = 0; i < rig.cycles(6.0); ++i) {
    const WalkOutput& o = rig.step(Eigen::Vector3d(0.0, -0.15, 0.0));
    const Eigen::Isometry3d l = rig.ankle(o.q, "LAnkleRoll"), r = rig.ankle(o.q, "RAnkleRoll");
    narrowest = std::min(narrowest, l.translation().y() - r.translation().y());
  }
  EXPECT_GE(narrowest, rig.params.footSeparation - 1e-6);
  EXPECT_NEAR(rig.engine.output().odometry.y, -0.15 * (6.0 - 0.25 - 0.19), 0.12);
}

TEST(WalkEngine, RequestsAreLimitedToTheEllipsoidAndNonFiniteIsZero) {
  Rig rig;
  const Eigen::Vector3d within(0.1, 0.05, 0.2);
  EXPECT_TRUE(rig.engine.limit(within).isApprox(within));
  const Eigen::Vector3d far = rig.engine.limit(Eigen::Vector3d(1.0, 0.0, 0.0));
  EXPECT_NEAR(far.x(), rig.params.maxForward, 1e-12);
  const Eigen::Vector3d back = rig.engine.limit(Eigen::Vector3d(-1.0, 0.0, 0.0));
  EXPECT_NEAR(back.x(), -rig.params.maxBackward, 1e-12);
  const Eigen::Vector3d mixed = rig.engine.limit(Eigen::Vector3d(1.0, 1.0, 1.0));
  const double n = std::pow(mixed.x() / rig.params.maxForward, 2) +
                   std::pow(mixed.y() / rig.params.maxSideways, 2) +
                   std::pow(mixed.z() / rig.params.maxTurn, 2);
  EXPECT_NEAR(n, 1.0, 1e-9);
  EXPECT_TRUE(
      rig.engine.limit(Eigen::Vector3d(std::nan(""), INFINITY, 0.1)).isApprox(Eigen::Vector3d(0, 0, 0.1)));
  for (int i = 0; i < 100; ++i) {
    const WalkOutput& o = rig.step(Eigen::Vector3d(std::nan(""), 0.0, 0.0));
    for (double a : o.q)
      ASSERT_TRUE(std::isfinite(a));
  }
  EXPECT_NEAR(rig.engine.output().odometry.x, 0.0, 1e-9);
}

TEST(WalkEngine, SpeedRampsAtTheAccelerationLimit) {
  Rig rig;
  double previous = 0.0, biggest = 0.0;
  for (int i = 0; i < rig.cycles(3.0); ++i) {
    const WalkOutput& o = rig.step(Eigen::Vector3d(0.3, 0.0, 0.0));
    biggest = std::max(biggest, o.speed.x() - previous);
    previous = o.speed.x();
  }
  EXPECT_NEAR(previous, 0.3, 1e-9);
  // Per step at most maxAcceleration times the nominal step time.
  EXPECT_LE(biggest, rig.params.maxAcceleration * rig.params.stepDuration + 1e-12);
  EXPECT_GT(biggest, 0.0);
}

TEST(WalkEngine, TheSupportChangesWhenTheSwingFootTakesTheWeight) {
  Rig rig;
  // The swing foot never loads: every step lasts its maximum.
  WalkInput in;
  in.walk = true;
  int switches = 0;
  bool support = rig.engine.output().leftSupport;
  const int n = rig.cycles(5.0);
  for (int i = 0; i < n; ++i) {
    in.fsrLeft = rig.engine.output().leftSupport ? 4.0 : 0.0;
    in.fsrRight = rig.engine.output().leftSupport ? 0.0 : 4.0;
    const WalkOutput& o = rig.engine.cycle(in);
    if (i > 0 && o.leftSupport != support) ++switches;
    support = o.leftSupport;
  }
  EXPECT_NEAR(switches, 5.0 / (rig.params.maxStepFraction * rig.params.stepDuration), 2);
  // With the ideal body the step ends soon after landing: more steps in the same time.
  Rig ideal;
  for (int i = 0; i < n; ++i)
    ideal.step(Eigen::Vector3d::Zero());
  EXPECT_GT(ideal.engine.output().steps, switches + 3);
}

namespace {

// Walks forward at 0.15 m/s for `seconds` with `rig`'s kick request: the most the left ankle leads the
// right (torso frame, m) and rises above it, over the cycles of the kick step (or all cycles without one).
struct KickWalk {
  double lead = 0.0, rise = 0.0;
};
KickWalk walkWithKick(Rig& rig, double seconds) {
  KickWalk w;
  for (int i = 0; i < rig.cycles(seconds); ++i) {
    const WalkOutput& o = rig.step(Eigen::Vector3d(0.15, 0.0, 0.0));
    if (rig.kick.active && !o.kick.kicking) continue;
    const Eigen::Vector3d l = rig.ankle(o.q, "LAnkleRoll").translation();
    const Eigen::Vector3d r = rig.ankle(o.q, "RAnkleRoll").translation();
    w.lead = std::max(w.lead, l.x() - r.x());
    w.rise = std::max(w.rise, l.z() - r.z());
  }
  return w;
}

}  // namespace

TEST(WalkEngine, AnInWalkKickIsAPreStepAndAKickStepWithoutStopping) {
  Rig rig;
  // The ball ahead in the left foot's lane, to go 2 m straight on.
  rig.kick = {true, 7, {0.45, 0.05}, {2.45, 0.05}, 0};
  const KickWalk w = walkWithKick(rig, 6.0);
  const WalkOutput& o = rig.engine.output();
  EXPECT_EQ(o.kick.id, 7u);
  EXPECT_EQ(o.kick.kicks, 1);
  EXPECT_EQ(o.kick.refusal, "");
  EXPECT_FALSE(o.kick.pending);
  EXPECT_EQ(o.state, WalkState::Walking);  // it never stopped
  InWalkKick kicks(rig.model, InWalkKickParameters(), rig.params.footSeparation);
  WalkKickPlan plan;
  std::string why;
  ASSERT_TRUE(kicks.plan(Side::Left, {1.0, 0.0}, 2.0, plan, why));
  EXPECT_NEAR(o.kick.seconds, plan.duration(), 2 * rig.params.cycleTime);
  EXPECT_NEAR(o.kick.preStepSeconds, rig.params.stepDuration, 0.1);
  // The left foot swung through the ball and past it at the kick's lift; the walk alone does neither.
  EXPECT_GT(w.lead, plan.follow.x() - 0.01);
  EXPECT_GT(w.rise, 0.8 * plan.lift);
  Rig plain;
  const KickWalk none = walkWithKick(plain, 6.0);
  EXPECT_LT(none.lead, 0.6 * w.lead);
  EXPECT_LT(none.rise, 0.6 * w.rise);
}

TEST(WalkEngine, AnInWalkKickOutOfReachIsRefusedAndADroppedOneForgotten) {
  Rig rig;
  rig.kick = {true, 3, {-0.5, 0.05}, {1.5, 0.05}, 1};  // behind: never within a step's reach
  walkWithKick(rig, InWalkKickParameters().waitTime + 1.0);
  const WalkOutput& o = rig.engine.output();
  EXPECT_EQ(o.kick.id, 3u);
  EXPECT_EQ(o.kick.kicks, 0);
  EXPECT_NE(o.kick.refusal.find("reach"), std::string::npos) << o.kick.refusal;
  EXPECT_EQ(o.state, WalkState::Walking);
  // Dropped while it waits: no kick, no refusal.
  Rig dropped;
  dropped.kick = {true, 4, {-0.5, 0.05}, {1.5, 0.05}, 0};
  walkWithKick(dropped, 1.0);
  EXPECT_TRUE(dropped.engine.output().kick.pending);
  dropped.kick.active = false;
  walkWithKick(dropped, 0.1);
  EXPECT_FALSE(dropped.engine.output().kick.pending);
  EXPECT_EQ(dropped.engine.output().kick.refusal, "");
}

TEST(WalkEngine, AWalkThatStopsBeforeItsKickRefusesItAndTakesTheNextKick) {
  Rig rig;
  // Walking on the spot, the ball in reach at once: the pre-step starts, then the walk is stopped.
  rig.kick = {true, 5, {0.20, 0.05}, {2.2, 0.05}, 0};
  JointAngles last = rig.engine.output().q;
  double biggestJump = 0.0;
  for (int i = 0; i < rig.cycles(4.0); ++i) {
    const WalkOutput& o = rig.step(Eigen::Vector3d::Zero(), i < 35);
    for (std::size_t j = 0; j < o.q.size(); ++j)
      biggestJump = std::max(biggestJump, std::abs(o.q[j] - last[j]));
    last = o.q;
  }
  const WalkOutput& o = rig.engine.output();
  EXPECT_EQ(o.state, WalkState::Standing);
  EXPECT_EQ(o.kick.id, 5u);
  EXPECT_FALSE(o.kick.pending);
  EXPECT_FALSE(o.kick.kicking);
  if (o.kick.kicks == 0) {
    EXPECT_NE(o.kick.refusal.find("stopped"), std::string::npos) << o.kick.refusal;
  }
  EXPECT_LT(biggestJump, 0.1);  // no foot snapped back from mid-air
  // The next id is taken and kicked.
  rig.kick = {true, 6, {0.45, 0.05}, {2.45, 0.05}, 0};
  walkWithKick(rig, 6.0);
  EXPECT_EQ(rig.engine.output().kick.id, 6u);
  EXPECT_EQ(rig.engine.output().kick.refusal, "");
  EXPECT_GE(rig.engine.output().kick.kicks, 1);
}

TEST(WalkEngine, ANewKickIdSupersedesOneStillWaiting) {
  Rig rig;
  rig.kick = {true, 3, {-0.5, 0.05}, {1.5, 0.05}, 0};  // never within reach
  walkWithKick(rig, 1.0);
  EXPECT_TRUE(rig.engine.output().kick.pending);
  rig.kick = {true, 4, {0.45, 0.05}, {2.45, 0.05}, 0};
  walkWithKick(rig, InWalkKickParameters().waitTime - 1.0);  // before the first would have timed out
  EXPECT_EQ(rig.engine.output().kick.id, 4u);
  EXPECT_EQ(rig.engine.output().kick.kicks, 1);
}

TEST(WalkEngine, ARefusalOfAnotherIdPlaysOutAKickStepUnderWay) {
  // Two walks in lockstep into the same kick; one is told mid-strike that another id is refused.
  Rig rig, same;
  rig.kick = same.kick = {true, 5, {0.45, 0.05}, {2.45, 0.05}, 0};
  const Eigen::Vector3d v(0.15, 0.0, 0.0);
  int i = 0;
  while (!rig.engine.output().kick.kicking && i++ < rig.cycles(6.0))
    rig.step(v), same.step(v);
  ASSERT_TRUE(rig.engine.output().kick.kicking);
  rig.step(v), same.step(v);  // into the strike
  rig.kick.active = same.kick.active = false;
  rig.engine.refuseKick(9, "no walk");  // as MotionEngine answers an in-walk kick without a walk
  EXPECT_TRUE(rig.engine.output().kick.kicking);
  for (int k = 0; k < rig.cycles(1.0); ++k) {
    const WalkOutput &a = rig.step(v), &b = same.step(v);
    ASSERT_EQ(a.q, b.q) << "cycle " << k;  // the kicking foot was not pulled out of its strike
  }
  const WalkOutput& o = rig.engine.output();
  EXPECT_EQ(o.kick.kicks, 1);
  EXPECT_EQ(o.kick.id, 9u);
  EXPECT_EQ(o.kick.refusal, "no walk");
  EXPECT_FALSE(o.kick.pending);
}
