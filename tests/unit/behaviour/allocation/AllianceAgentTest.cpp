#include "behaviour/allocation/AllianceAgent.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include "behaviour/allocation/TeamWorld.h"

namespace splkit::alloc {
namespace {

constexpr double kDt = 0.05;

Robot robotAt(double x, double y, double speed = 0.25) {
  Robot r;
  r.position = Eigen::Vector2d(x, y);
  r.speed = speed;
  return r;
}

Task taskAt(double x, double y) {
  Task t;
  t.target = Eigen::Vector2d(x, y);
  return t;
}

Delivery heartbeat(int from, int task) {
  Heartbeat hb;
  hb.task = AllianceAgent::taskId(task);
  return Delivery{from, TeamMessage{hb}};
}

// One agent driven by hand: the robot stands still, the inbox is what the test says.
struct Driven {
  Instance inst;
  std::vector<bool> done;
  AllianceAgent agent;
  double now = 0;
  std::vector<Payload> out;

  Driven(Instance instance, int index, AllianceParams params)
      : inst(std::move(instance)),
        done(inst.tasks.size(), false),
        agent(index, static_cast<int>(inst.robots.size()), inst.criteriaWeights, criterionScales(inst),
              params) {}

  void step(std::vector<Delivery> inbox = {}) {
    out.clear();
    AgentSense sense{now, 0, inst.robots[0], &inst.tasks, &done};
    agent.step(sense, inbox, out);
    now += kDt;
  }
  // Steps until `t` (exclusive), `from` sending a heartbeat about `task` every 0.5 s (from < 0: nobody).
  void runUntil(double t, int from = -1, int task = 0) {
    while (now < t - 1e-9) {
      std::vector<Delivery> inbox;
      if (from >= 0 && static_cast<int>(std::lround(now / kDt)) % 10 == 0)
        inbox.push_back(heartbeat(from, task));
      step(std::move(inbox));
    }
  }
};

Instance threeRobotsOneTask() {
  Instance inst;
  inst.robots = {robotAt(0, 0), robotAt(1, 1), robotAt(2, 2)};
  inst.tasks = {taskAt(3, 0)};
  return inst;
}

std::unique_ptr<TeamWorld> world(const Instance& inst, WorldConfig config, AllianceParams params = {}) {
  auto w = std::make_unique<TeamWorld>(inst, config);
  const int n = static_cast<int>(inst.robots.size());
  const Eigen::Vector3d scales = criterionScales(inst);
  for (int i = 0; i < n; ++i)
    w->addAgent(std::make_unique<AllianceAgent>(i, n, inst.criteriaWeights, scales, params));
  return w;
}

TEST(AllianceAgent, HeartbeatTaskIdsRoundTrip) {
  EXPECT_EQ(AllianceAgent::taskId(0), (TaskId{1, 1}));
  EXPECT_EQ(AllianceAgent::taskIndex(AllianceAgent::taskId(7)), 7);
  EXPECT_EQ(AllianceAgent::taskIndex(TaskId{2, 3}), -1);
}

// Whichever index it has, the robot that suits the task better (nearer, same speed) gets impatient first,
// and the other one hears it before its own threshold and never starts.
TEST(AllianceAgent, BetterSuitedRobotActivatesFirstAndAlone) {
  for (const bool nearIsFirst : {true, false}) {
    SCOPED_TRACE(nearIsFirst);
    Instance inst;
    const Robot nearRobot = robotAt(1, 0), farRobot = robotAt(-3, 0);
    inst.robots =
        nearIsFirst ? std::vector<Robot>{nearRobot, farRobot} : std::vector<Robot>{farRobot, nearRobot};
    inst.tasks = {taskAt(3, 0)};
    const int nearIndex = nearIsFirst ? 0 : 1;
    WorldConfig config;
    config.move = false;
    auto w = world(inst, config);
    double activatedAt = -1;
    for (double t = kDt; t < 15; t += kDt) {
      w->runUntil(t);
      if (activatedAt < 0 && w->agent(nearIndex).activeTask() == 0) activatedAt = w->now();
      ASSERT_EQ(w->agent(1 - nearIndex).activeTask(), -1) << "at " << w->now();
    }
    EXPECT_EQ(w->agent(nearIndex).activeTask(), 0);
    // theta / (fastRate * fitness) after the start, within a step.
    const auto& a = dynamic_cast<const AllianceAgent&>(w->agent(nearIndex));
    const double expected = a.params().theta / (a.params().fastRate * a.fitness(0));
    EXPECT_NEAR(activatedAt, expected, 2 * kDt);
    EXPECT_DOUBLE_EQ(w->conflictFreeFraction(), 1.0);
  }
}

TEST(AllianceAgent, MotivationGrowsFastWhileNobodyPerformsTheTask) {
  Driven d(threeRobotsOneTask(), 0, AllianceParams{.theta = 100});
  d.runUntil(1.0);
  const double fast = d.agent.params().fastRate * d.agent.fitness(0);
  // Steps at 0, 0.05, .., 0.95: 19 increments of dt.
  EXPECT_NEAR(d.agent.motivation(0), fast * 19 * kDt, 1e-9);
}

TEST(AllianceAgent, ImpatienceResetsOnTheFirstMessageFromEachNewPerformer) {
  const AllianceParams params{.theta = 100};
  Driven d(threeRobotsOneTask(), 0, params);
  d.runUntil(1.0);
  ASSERT_GT(d.agent.motivation(0), 0.1);

  d.step({heartbeat(1, 0)});
  EXPECT_DOUBLE_EQ(d.agent.motivation(0), 0.0) << "first message from robot 1 about task 0";
  // Robot 1 keeps reporting: no further reset, and the motivation grows at the slow rate.
  d.runUntil(3.0, 1);
  EXPECT_NEAR(d.agent.motivation(0), d.agent.params().slowRate * (3.0 - 1.05), 1e-9);

  d.step({heartbeat(2, 0)});
  EXPECT_DOUBLE_EQ(d.agent.motivation(0), 0.0) << "first message from robot 2 about task 0";
  d.runUntil(4.0, 1);
  EXPECT_GT(d.agent.motivation(0), 0.0);

  // Robot 1 silent for longer than tau, then back: it is newly performing again.
  d.runUntil(4.0 + params.tau + 0.5);
  const double before = d.agent.motivation(0);
  ASSERT_GT(before, 0.0);
  d.step({heartbeat(1, 0)});
  EXPECT_DOUBLE_EQ(d.agent.motivation(0), 0.0);
}

TEST(AllianceAgent, ImpatienceSwitchesBackToFastTauAfterTheLastMessage) {
  const AllianceParams params{.theta = 100};
  Driven d(threeRobotsOneTask(), 0, params);
  d.step({heartbeat(1, 0)});  // t = 0
  d.runUntil(params.tau - kDt / 2);
  EXPECT_NEAR(d.agent.motivation(0), d.agent.params().slowRate * (d.now - kDt), 1e-9);
  const double atTau = d.agent.motivation(0);
  d.runUntil(params.tau + 1.0);
  const double fast = d.agent.deltaFast(0);
  EXPECT_NEAR(d.agent.motivation(0) - atTau, fast * 1.0, fast * kDt + 1e-9);
}

// Activates robot 0 alone (nobody else heard); returns false if it never does.
bool activate(Driven& d) {
  while (d.agent.activeTask() < 0 && d.now < 20)
    d.step();
  return d.agent.activeTask() == 0;
}

TEST(AllianceAgent, AcquiescesAfterPsiWhenAnotherRobotPerformsTheTask) {
  const AllianceParams params{};
  Driven d(threeRobotsOneTask(), 0, params);
  ASSERT_TRUE(activate(d));
  ASSERT_EQ(d.out.size(), 1u) << "activation is announced at once";
  const double start = d.agent.activeSince();
  const double psi = d.agent.activePsi();
  EXPECT_DOUBLE_EQ(psi, params.psi * std::min(d.agent.fitness(0), 4.0));

  // Robot 1 performs the task too from the next step on (a heartbeat every 0.5 s): this robot holds the
  // task until psi has passed and yields at the first of robot 1's heartbeats after that.
  double yieldedAt = -1;
  while (yieldedAt < 0 && d.now < start + psi + 2) {
    const double t = d.now;
    d.runUntil(t + kDt / 2, 1);
    if (d.agent.activeTask() == -1) yieldedAt = t;
  }
  EXPECT_GT(yieldedAt, start + psi);
  EXPECT_LE(yieldedAt, start + psi + params.broadcastPeriod + 1e-9);
  EXPECT_NEAR(std::remainder(yieldedAt, params.broadcastPeriod), 0.0, 1e-9) << "on a heartbeat";
  EXPECT_DOUBLE_EQ(d.agent.motivation(0), 0.0);
  // While robot 1 goes on, its motivation only creeps up at the slow rate.
  d.runUntil(d.now + 2.0, 1);
  EXPECT_EQ(d.agent.activeTask(), -1);
  EXPECT_LT(d.agent.motivation(0), params.slowRate * 2.0 + 1e-9);
}

TEST(AllianceAgent, KeepsTheTaskAloneAndDoesNotYieldToATeammateThatHasGoneSilent) {
  const AllianceParams params{};
  Driven alone(threeRobotsOneTask(), 0, params);
  ASSERT_TRUE(activate(alone));
  const double psi = alone.agent.activePsi();
  alone.runUntil(alone.agent.activeSince() + psi + 3);
  EXPECT_EQ(alone.agent.activeTask(), 0);

  // Robot 1 performed the task alongside, then yielded (went silent) a step before psi ran out: its last
  // heartbeats are recent, but nobody performs the task except this robot.
  Driven d(threeRobotsOneTask(), 0, params);
  ASSERT_TRUE(activate(d));
  const double start = d.agent.activeSince();
  while (d.now < start + psi - kDt / 2)
    d.step({heartbeat(1, 0)});
  d.runUntil(start + psi + 3);
  EXPECT_EQ(d.agent.activeTask(), 0);
}

// Every activation is announced in its own step, not at the next periodic heartbeat: here the robot yields
// task 0 to robot 1 and starts task 1 (equally near) between its slow periodic heartbeats.
TEST(AllianceAgent, AnnouncesEveryActivationAtOnce) {
  Instance inst = threeRobotsOneTask();
  inst.tasks = {taskAt(0, 0), taskAt(0.01, 0)};
  Driven d(inst, 0, AllianceParams{.broadcastPeriod = 2.0});
  ASSERT_TRUE(activate(d));
  ASSERT_EQ(d.out.size(), 1u);
  while (d.agent.activeTask() == 0 && d.now < 20)
    d.runUntil(d.now + kDt / 2, 1, 0);
  while (d.agent.activeTask() != 1 && d.now < 20)
    d.runUntil(d.now + kDt / 2, 1, 0);
  ASSERT_EQ(d.agent.activeTask(), 1);
  ASSERT_EQ(d.out.size(), 1u);
  EXPECT_EQ(std::get<Heartbeat>(std::get<TeamMessage>(d.out[0])).task, AllianceAgent::taskId(1));
}

TEST(AllianceAgent, GivesUpAfterLambdaEvenAlone) {
  const AllianceParams params{.lambda = 5};
  Driven d(threeRobotsOneTask(), 0, params);
  ASSERT_TRUE(activate(d));
  const double start = d.agent.activeSince();
  d.runUntil(start + 5 - kDt / 2);
  EXPECT_EQ(d.agent.activeTask(), 0);
  d.runUntil(start + 5 + 1.5 * kDt);
  EXPECT_EQ(d.agent.activeTask(), -1);
}

TEST(AllianceAgent, BroadcastsWhilePerformingAndStopsWhenDone) {
  Driven d(threeRobotsOneTask(), 0, AllianceParams{});
  std::size_t heartbeats = 0;
  while (d.now < 5) {
    d.step();
    for (const Payload& p : d.out) {
      const auto& hb = std::get<Heartbeat>(std::get<TeamMessage>(p));
      EXPECT_EQ(hb.task, AllianceAgent::taskId(0));
      ++heartbeats;
    }
  }
  ASSERT_EQ(d.agent.activeTask(), 0);
  const double performed = 5 - d.agent.activeSince();
  EXPECT_NEAR(static_cast<double>(heartbeats), 1 + performed / d.agent.params().broadcastPeriod, 1.0);
  d.done[0] = true;
  d.step();
  EXPECT_EQ(d.agent.activeTask(), -1);
  EXPECT_TRUE(d.out.empty());
  d.runUntil(10);
  EXPECT_DOUBLE_EQ(d.agent.motivation(0), 0.0) << "no sensory feedback, no motivation";
}

TEST(AllianceAgent, AnActiveTaskSuppressesTheOthers) {
  Instance inst = threeRobotsOneTask();
  inst.tasks.push_back(taskAt(-3, 0));
  Driven d(inst, 0, AllianceParams{});
  while (d.agent.activeTask() < 0 && d.now < 20)
    d.step();
  ASSERT_GE(d.agent.activeTask(), 0);
  const int other = 1 - d.agent.activeTask();
  d.runUntil(d.now + 10);
  EXPECT_DOUBLE_EQ(d.agent.motivation(other), 0.0);
}

// Robot 0 suits the task best and performs it; it goes silent. Robot 1 has been impatient at the slow rate
// since robot 0 started; tau after the last heartbeat its impatience becomes fast and it starts within its
// activation time theta / (fastRate * fitness).
TEST(AllianceAgent, DeadRobotsTaskIsTakenOverAfterTauPlusTheActivationTime) {
  Instance inst;
  inst.robots = {robotAt(2, 0), robotAt(-2, 0), robotAt(-4, 2)};
  inst.tasks = {taskAt(4.4, 0)};
  WorldConfig config;
  config.duration = 30;
  config.failures = {Failure{.at = 4.0, .robot = 0, .kind = Failure::Kind::Silent}};
  const AllianceParams params{};
  auto w = world(inst, config, params);
  w->runUntil(3.9);
  ASSERT_EQ(w->agent(0).activeTask(), 0);
  ASSERT_FALSE(w->done()[0]);
  // Robot 1 stands still while idle, so its fitness now is its fitness when it takes over.
  const double activation =
      params.theta / (params.fastRate * dynamic_cast<const AllianceAgent&>(w->agent(1)).fitness(0));
  w->runUntil(20);
  const std::vector<double> r = w->recoveries();
  ASSERT_EQ(r.size(), 1u);
  EXPECT_GT(r[0], params.tau - params.broadcastPeriod);
  EXPECT_LE(r[0], params.tau + activation + 2 * kDt);
  EXPECT_EQ(w->agent(2).activeTask(), -1) << "the third robot heard robot 1 start and stayed out";
}

// A robot that keeps talking but cannot move keeps its task only as long as its teammates' patience:
// theta / slowRate after their impatience reset, one of them starts, and the stuck one, which has
// performed for longer than psi, yields at once.
TEST(AllianceAgent, StuckRobotIsRelievedAfterTheSlowImpatience) {
  Instance inst;
  inst.robots = {robotAt(1.5, 0, 0.35), robotAt(1.6, 1.0, 0.25)};
  inst.tasks = {taskAt(3, 0)};
  WorldConfig config;
  config.duration = 60;
  const double stuckAt = 3.0;
  config.failures = {Failure{.at = stuckAt, .robot = 0, .kind = Failure::Kind::Stuck}};
  const AllianceParams params{.slowRate = 0.2};  // 5 s of patience
  auto w = world(inst, config, params);
  w->runUntil(stuckAt - kDt);
  ASSERT_EQ(w->agent(0).activeTask(), 0);
  ASSERT_EQ(w->agent(1).activeTask(), -1);
  const double startedAt = dynamic_cast<const AllianceAgent&>(w->agent(0)).activeSince();
  double relievedAt = -1, yieldedAt = -1;
  while (w->now() < config.duration && !w->done()[0]) {
    w->runUntil(w->now() + kDt);
    if (relievedAt < 0 && w->agent(1).activeTask() == 0) relievedAt = w->now();
    if (relievedAt >= 0 && yieldedAt < 0 && w->agent(0).activeTask() == -1) yieldedAt = w->now();
  }
  // Robot 1 reset its motivation on robot 0's first heartbeat, one radio hop (a step) after robot 0 started.
  ASSERT_GT(relievedAt, 0);
  EXPECT_NEAR(relievedAt, startedAt + kDt + params.theta / params.slowRate, 3 * kDt);
  EXPECT_NEAR(w->recoveries()[0], relievedAt - stuckAt, 2 * kDt);
  EXPECT_NEAR(yieldedAt, relievedAt, 2 * kDt) << "the stuck robot yields as soon as it hears robot 1";
  EXPECT_TRUE(w->done()[0]);
}

// The two teammates of the stuck robot were reset by the same heartbeat and run out of patience in the
// same step; both start, the stuck robot (performing for longer than its psi) yields at once, and of the
// two the worse-suited one yields first (its psi is shorter), leaving the task to the better one.
TEST(AllianceAgent, TeammatesRelievingAStuckRobotTogetherLeaveItToTheBetterSuited) {
  Instance inst;
  inst.robots = {robotAt(2, 0, 0.35), robotAt(0, 0.5), robotAt(-3, -1)};
  inst.tasks = {taskAt(3.5, 0)};
  WorldConfig config;
  config.duration = 60;
  config.failures = {Failure{.at = 3.0, .robot = 0, .kind = Failure::Kind::Stuck}};
  auto w = world(inst, config);
  w->runUntil(2.95);
  ASSERT_EQ(w->agent(0).activeTask(), 0);
  double firstAt = -1, secondAt = -1, worseYieldedAt = -1, stuckYieldedAt = -1, worsePsi = 0;
  while (w->now() < 40 && (worseYieldedAt < 0 || w->now() < worseYieldedAt + 2)) {
    w->runUntil(w->now() + kDt);
    if (firstAt < 0 && w->agent(1).activeTask() == 0) firstAt = w->now();
    if (secondAt < 0 && w->agent(2).activeTask() == 0) {
      secondAt = w->now();
      worsePsi = dynamic_cast<const AllianceAgent&>(w->agent(2)).activePsi();
    }
    if (secondAt > 0 && worseYieldedAt < 0 && w->agent(2).activeTask() == -1) worseYieldedAt = w->now();
    if (firstAt > 0 && stuckYieldedAt < 0 && w->agent(0).activeTask() == -1) stuckYieldedAt = w->now();
    if (firstAt > 0) {
      ASSERT_EQ(w->agent(1).activeTask(), 0) << "the better one keeps it, at " << w->now();
    }
  }
  ASSERT_GT(firstAt, 0);
  ASSERT_GT(secondAt, 0);
  EXPECT_NEAR(firstAt, secondAt, kDt);
  EXPECT_NEAR(stuckYieldedAt, firstAt, 2 * kDt);
  ASSERT_GT(worseYieldedAt, 0);
  // At the first heartbeat of the better one after psi ran out.
  EXPECT_GT(worseYieldedAt - secondAt, worsePsi);
  EXPECT_LE(worseYieldedAt - secondAt, worsePsi + AllianceParams{}.broadcastPeriod + 2 * kDt);
}

TEST(AllianceAgent, RejectsBadParameters) {
  const Eigen::Vector3d wts(0.7, 0.2, 0.1), s(1, 1, 1);
  EXPECT_THROW(AllianceAgent(3, 3, wts, s), std::invalid_argument);
  EXPECT_THROW(AllianceAgent(0, 3, wts, s, AllianceParams{.tau = 0}), std::invalid_argument);
  EXPECT_THROW(AllianceAgent(0, 3, wts, s, AllianceParams{.slowRate = -1}), std::invalid_argument);
  EXPECT_THROW(AllianceAgent(0, 3, wts, Eigen::Vector3d(0, 1, 1)), std::invalid_argument);
}

}  // namespace
}  // namespace splkit::alloc
