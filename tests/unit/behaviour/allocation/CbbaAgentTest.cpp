#include "behaviour/allocation/CbbaAgent.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <memory>
#include <set>
#include <vector>

#include "behaviour/allocation/Greedy.h"
#include "behaviour/allocation/TeamWorld.h"

namespace splkit::alloc {
namespace {

constexpr double kNever = -std::numeric_limits<double>::infinity();

Robot cbbaRobotAt(double x, double y, double speed = 0.25) {
  Robot r;
  r.position = Eigen::Vector2d(x, y);
  r.speed = speed;
  return r;
}

Task cbbaTaskAt(double x, double y) {
  Task t;
  t.target = Eigen::Vector2d(x, y);
  return t;
}

// Every agent steps at the same instants and every message reaches every other agent at the next step:
// the perfect radio CBBA's convergence results assume, without the world's movement.
class PerfectTeam {
 public:
  PerfectTeam(Instance instance, CbbaParams params) : instance_(std::move(instance)) {
    const int n = static_cast<int>(instance_.robots.size());
    const Eigen::Vector3d scales = criterionScales(instance_);
    for (int i = 0; i < n; ++i) {
      agents_.push_back(std::make_unique<CbbaAgent>(i, n, instance_.criteriaWeights, scales, params));
    }
    inbox_.resize(static_cast<std::size_t>(n));
    done_.assign(instance_.tasks.size(), false);
  }

  void step() {
    std::vector<std::vector<Delivery>> next(agents_.size());
    for (std::size_t i = 0; i < agents_.size(); ++i) {
      AgentSense sense;
      sense.now = now_;
      sense.index = static_cast<int>(i);
      sense.robot = instance_.robots[i];
      sense.tasks = &instance_.tasks;
      sense.done = &done_;
      std::vector<Payload> out;
      agents_[i]->step(sense, inbox_[i], out);
      for (const Payload& p : out) {
        for (std::size_t to = 0; to < agents_.size(); ++to) {
          if (to != i) next[to].push_back(Delivery{static_cast<int>(i), p});
        }
      }
    }
    inbox_ = std::move(next);
    now_ += 0.05;
  }
  void steps(int count) {
    for (int k = 0; k < count; ++k)
      step();
  }

  CbbaAgent& agent(std::size_t i) { return *agents_[i]; }
  std::size_t size() const { return agents_.size(); }
  const Instance& instance() const { return instance_; }

 private:
  Instance instance_;
  std::vector<std::unique_ptr<CbbaAgent>> agents_;
  std::vector<std::vector<Delivery>> inbox_;
  std::vector<bool> done_;
  double now_ = 0;
};

// Every agent's table names the same winners, and every task a robot holds is one the tables give it.
void expectConflictFree(PerfectTeam& team) {
  const std::vector<int>& reference = team.agent(0).winners();
  std::set<int> held;
  for (std::size_t i = 0; i < team.size(); ++i) {
    EXPECT_EQ(team.agent(i).winners(), reference) << "robot " << i << " disagrees";
    for (int j : team.agent(i).plan()) {
      EXPECT_TRUE(held.insert(j).second) << "task " << j << " is in two plans";
      EXPECT_EQ(reference[static_cast<std::size_t>(j)], static_cast<int>(i));
    }
  }
  for (std::size_t j = 0; j < reference.size(); ++j) {
    if (reference[j] >= 0) {
      EXPECT_TRUE(held.count(static_cast<int>(j))) << "task " << j << " won but in no plan";
    }
  }
}

TEST(CbbaAgent, TwoByTwoFindsTheClearOptimumWhichIsNotTheIdentity) {
  Instance inst;
  inst.robots = {cbbaRobotAt(-3, 0), cbbaRobotAt(3, 0)};
  inst.tasks = {cbbaTaskAt(2.5, 0.5), cbbaTaskAt(-2.5, -0.5)};
  const Eigen::MatrixXd cost = utilityCosts(inst);
  const double crossed = cost(0, 1) + cost(1, 0);
  const double straight = cost(0, 0) + cost(1, 1);
  ASSERT_LT(crossed * 3, straight) << "the optimum must be clear for this test to mean anything";

  PerfectTeam team(inst, CbbaParams{});
  team.steps(10);
  EXPECT_EQ(team.agent(0).activeTask(), 1);
  EXPECT_EQ(team.agent(1).activeTask(), 0);
  expectConflictFree(team);
}

TEST(CbbaAgent, TwoByTwoThroughTheWorldHoldsTheOptimumFromTheStart) {
  Instance inst;
  inst.robots = {cbbaRobotAt(-3, 0), cbbaRobotAt(3, 0)};
  inst.tasks = {cbbaTaskAt(2.5, 0.5), cbbaTaskAt(-2.5, -0.5)};
  WorldConfig config;
  config.move = false;
  config.duration = 3;
  TeamWorld world(inst, config);
  const Eigen::Vector3d scales = criterionScales(inst);
  for (int i = 0; i < 2; ++i)
    world.addAgent(std::make_unique<CbbaAgent>(i, 2, inst.criteriaWeights, scales));
  world.run();
  EXPECT_EQ(world.agent(0).activeTask(), 1);
  EXPECT_EQ(world.agent(1).activeTask(), 0);
  EXPECT_DOUBLE_EQ(world.conflictFreeFraction(), 1.0);
}

// With one task per robot CBBA converges to the sequential greedy auction: the best remaining (robot, task)
// pair first. On random instances that is the project's globalGreedy of the same yardstick.
TEST(CbbaAgent, BundleOfOneConvergesToTheSequentialGreedyAssignment) {
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    SCOPED_TRACE(seed);
    const int tasks = seed % 2 == 0 ? 4 : 6;
    const Instance inst = randomInstance(4, tasks, seed);
    PerfectTeam team(inst, CbbaParams{});
    team.steps(30);
    expectConflictFree(team);
    const Assignment greedy = globalGreedy(utilityCosts(inst));
    EXPECT_EQ(team.agent(0).winners(), greedy);
    for (std::size_t i = 0; i < team.size(); ++i)
      EXPECT_LE(team.agent(i).plan().size(), 1u);
  }
}

TEST(CbbaAgent, LargerBundlesCoverEveryTaskWithoutConflictAndNonIncreasingBids) {
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    SCOPED_TRACE(seed);
    const Instance inst = randomInstance(3, 7, seed);
    PerfectTeam team(inst, CbbaParams{.bundleSize = 3});
    team.steps(60);
    expectConflictFree(team);
    std::size_t held = 0;
    for (std::size_t i = 0; i < team.size(); ++i) {
      const CbbaAgent& a = team.agent(i);
      held += a.bundle().size();
      EXPECT_LE(a.bundle().size(), 3u);
      for (std::size_t b = 1; b < a.bundle().size(); ++b) {
        EXPECT_LE(a.winningBids()[static_cast<std::size_t>(a.bundle()[b])],
                  a.winningBids()[static_cast<std::size_t>(a.bundle()[b - 1])]);
      }
      std::vector<int> sortedPath = a.plan(), sortedBundle = a.bundle();
      std::sort(sortedPath.begin(), sortedPath.end());
      std::sort(sortedBundle.begin(), sortedBundle.end());
      EXPECT_EQ(sortedPath, sortedBundle);
    }
    EXPECT_EQ(held, inst.tasks.size());
  }
}

TEST(CbbaAgent, PathInsertionOrdersTheTasksAlongTheWay) {
  Instance inst;
  inst.robots = {cbbaRobotAt(0, 0)};
  inst.tasks = {cbbaTaskAt(3, 0), cbbaTaskAt(1, 0), cbbaTaskAt(2, 0)};
  PerfectTeam team(inst, CbbaParams{.bundleSize = 3});
  team.step();
  EXPECT_EQ(team.agent(0).bundle(), (std::vector<int>{1, 2, 0}));
  EXPECT_EQ(team.agent(0).plan(), (std::vector<int>{1, 2, 0}));
  EXPECT_EQ(team.agent(0).activeTask(), 1);
}

// Path insertion can give a later task a higher marginal score than an earlier one: task 1 lies just past
// task 0, so after task 0 it costs little distance and energy. Its bid is capped at task 0's bid.
TEST(CbbaAgent, BidsAreWarpedSoTheyNeverIncreaseAlongTheBundle) {
  Instance inst;
  inst.robots = {cbbaRobotAt(0, 0)};
  inst.tasks = {cbbaTaskAt(3, 0), cbbaTaskAt(3.1, 0), cbbaTaskAt(-3, 3)};
  const Eigen::Vector3d scales = criterionScales(inst);
  const CbbaParams params{.bundleSize = 2};
  CbbaAgent agent(0, 1, inst.criteriaWeights, scales, params);
  std::vector<bool> done(3, false);
  std::vector<Payload> out;
  agent.step(AgentSense{0.0, 0, inst.robots[0], &inst.tasks, &done}, {}, out);
  ASSERT_EQ(agent.bundle(), (std::vector<int>{0, 1}));
  const Costs first = taskCosts(inst.robots[0], inst.tasks[0]);
  const double raw = params.scoreOffset -
                     scalarCost(taskCosts(inst.robots[0], inst.tasks[0].target, first[0], inst.tasks[1]),
                                inst.criteriaWeights, scales);
  ASSERT_GT(raw, agent.winningBids()[0]) << "the instance must break diminishing marginal gain";
  EXPECT_DOUBLE_EQ(agent.winningBids()[1], agent.winningBids()[0]);
}

// The holder's bid on the task it walks to follows its score up as it gets nearer, never down.
TEST(CbbaAgent, TheActiveBidRisesAsTheRobotApproachesAndNeverFalls) {
  Instance inst;
  inst.robots = {cbbaRobotAt(0, 0)};
  inst.tasks = {cbbaTaskAt(4, 0)};
  CbbaAgent agent(0, 1, inst.criteriaWeights, criterionScales(inst));
  std::vector<bool> done(1, false);
  std::vector<Payload> out;
  auto bidFrom = [&](double x, double t) {
    AgentSense sense{t, 0, cbbaRobotAt(x, 0), &inst.tasks, &done};
    agent.step(sense, {}, out);
    return agent.winningBids()[0];
  };
  const double start = bidFrom(0, 0);
  const double nearer = bidFrom(2, 0.05);
  EXPECT_GT(nearer, start);
  EXPECT_DOUBLE_EQ(bidFrom(-1, 0.1), nearer) << "pushed back: the bid stays";
}

// The bundle of robot 0 is tasks 1, 2, 0 (nearest first along a line). Robot 1 outbids it on task 2: task 2
// goes, and so does task 0, added after it (its bid assumed the path through task 2); task 1 stays.
TEST(CbbaAgent, OutbidTaskIsReleasedWithEveryTaskAddedAfterIt) {
  Instance inst;
  inst.robots = {cbbaRobotAt(0, 0), cbbaRobotAt(5, 5)};
  inst.tasks = {cbbaTaskAt(3, 0), cbbaTaskAt(1, 0), cbbaTaskAt(2, 0)};
  const Eigen::Vector3d scales = criterionScales(inst);
  CbbaAgent agent(0, 2, inst.criteriaWeights, scales, CbbaParams{.bundleSize = 3});
  std::vector<bool> done(3, false);
  AgentSense sense{0.0, 0, inst.robots[0], &inst.tasks, &done};
  std::vector<Payload> out;
  agent.step(sense, {}, out);
  ASSERT_EQ(agent.bundle(), (std::vector<int>{1, 2, 0}));
  const double keptBid = agent.winningBids()[1];

  BundleMessage m;
  m.winningBids = {0, 0, 100};
  m.winners = {-1, -1, 1};
  m.timestamps = {kNever, 0.1};
  m.sentAt = 0.1;
  agent.receive(1, m, 0.12);
  EXPECT_EQ(agent.bundle(), (std::vector<int>{1}));
  EXPECT_EQ(agent.plan(), (std::vector<int>{1}));
  EXPECT_EQ(agent.winners(), (std::vector<int>{-1, 0, 1}));
  EXPECT_DOUBLE_EQ(agent.winningBids()[0], 0.0);
  EXPECT_DOUBLE_EQ(agent.winningBids()[1], keptBid);
  EXPECT_DOUBLE_EQ(agent.winningBids()[2], 100.0);

  // The next bundle phase bids on task 0 again, from the shorter path, and leaves task 2 to robot 1.
  out.clear();
  sense.now = 0.15;
  agent.step(sense, {}, out);
  EXPECT_EQ(agent.bundle(), (std::vector<int>{1, 0}));
  EXPECT_EQ(agent.winners()[2], 1);
  ASSERT_EQ(out.size(), 1u) << "a changed bundle is broadcast at once";
  EXPECT_EQ(std::get<BundleMessage>(out[0]).winners, (std::vector<int>{0, 0, 1}));
}

TEST(CbbaAgent, OutbiddingTheFirstTaskEmptiesTheBundleThroughStep) {
  Instance inst;
  inst.robots = {cbbaRobotAt(0, 0), cbbaRobotAt(5, 5)};
  inst.tasks = {cbbaTaskAt(1, 0), cbbaTaskAt(2, 0)};
  const Eigen::Vector3d scales = criterionScales(inst);
  CbbaAgent agent(0, 2, inst.criteriaWeights, scales, CbbaParams{.bundleSize = 2});
  std::vector<bool> done(2, false);
  AgentSense sense{0.0, 0, inst.robots[0], &inst.tasks, &done};
  std::vector<Payload> out;
  agent.step(sense, {}, out);
  ASSERT_EQ(agent.bundle(), (std::vector<int>{0, 1}));
  // Robot 1 wins both with bids robot 0 cannot match: nothing is left to bid on.
  BundleMessage m{{100, 90}, {1, 1}, {kNever, 0.05}, 0.05};
  const std::vector<Delivery> inbox{Delivery{1, m}};
  sense.now = 0.05;
  agent.step(sense, inbox, out);
  EXPECT_TRUE(agent.bundle().empty());
  EXPECT_EQ(agent.activeTask(), -1);
  EXPECT_EQ(agent.winners(), (std::vector<int>{1, 1}));
}

// Between periodic broadcasts a robot speaks at once when its table changed or a teammate claims one of
// its tasks with a losing bid (that teammate would otherwise walk to the task for up to a period).
TEST(CbbaAgent, BroadcastsAtOnceOnNewsOrAContradictionOtherwiseOnlyPeriodically) {
  Instance inst;
  inst.robots = {cbbaRobotAt(0, 0), cbbaRobotAt(5, 5), cbbaRobotAt(-5, 5)};
  inst.tasks = {cbbaTaskAt(1, 0), cbbaTaskAt(-4, 4)};
  const Eigen::Vector3d scales = criterionScales(inst);
  CbbaAgent agent(0, 3, inst.criteriaWeights, scales);
  std::vector<bool> done(2, false);
  AgentSense sense{0.0, 0, inst.robots[0], &inst.tasks, &done};
  std::vector<Payload> out;
  agent.step(sense, {}, out);
  ASSERT_EQ(agent.bundle(), (std::vector<int>{0}));
  ASSERT_EQ(out.size(), 1u);

  auto stepAt = [&](double t, std::vector<Delivery> inbox) {
    out.clear();
    sense.now = t;
    agent.step(sense, inbox, out);
    return out.size();
  };
  EXPECT_EQ(stepAt(0.05, {}), 0u) << "nothing new";
  const double mine = agent.winningBids()[0];
  EXPECT_EQ(stepAt(0.10, {Delivery{1, BundleMessage{{mine, 0}, {0, -1}, {0.0, 0.1, kNever}, 0.1}}}), 0u)
      << "a teammate agreeing";
  EXPECT_EQ(stepAt(0.15, {Delivery{1, BundleMessage{{0.5, 0}, {1, -1}, {kNever, 0.15, kNever}, 0.15}}}), 1u)
      << "a teammate claiming this robot's task with a losing bid";
  EXPECT_EQ(agent.winners()[0], 0);
  EXPECT_EQ(stepAt(0.20, {Delivery{2, BundleMessage{{0, 9.9}, {-1, 2}, {kNever, kNever, 0.2}, 0.2}}}), 1u)
      << "news of another task's winner";
  EXPECT_EQ(agent.winners()[1], 2);
  EXPECT_EQ(stepAt(0.25, {}), 0u);
  EXPECT_EQ(stepAt(0.50, {}), 0u) << "a period after the first broadcast, but not after the last (0.20)";
  EXPECT_EQ(stepAt(0.70, {}), 1u);
}

// One table row at a time, robot 0 receiving. A long timeout keeps the staleness extension out of the way.
class CbbaRules : public ::testing::Test {
 protected:
  CbbaParams params{.bundleSize = 1, .broadcastPeriod = 0.5, .scoreOffset = 10, .staleTimeout = 1000};
  Instance inst = [] {
    Instance i;
    i.robots = {cbbaRobotAt(0, 0), cbbaRobotAt(1, 1), cbbaRobotAt(2, 2), cbbaRobotAt(3, 3)};
    i.tasks = {cbbaTaskAt(4, 0)};
    return i;
  }();
  CbbaAgent agent{0, 4, inst.criteriaWeights, criterionScales(inst), params};

  // A message in which `from` believes `winner` won task 0 with `bid`, with the stamps given.
  static BundleMessage claim(double bid, int winner, std::vector<double> stamps, double sentAt) {
    return BundleMessage{{bid}, {winner}, std::move(stamps), sentAt};
  }
  void bidOnce() {
    std::vector<bool> done(1, false);
    std::vector<Payload> out;
    agent.step(AgentSense{0.0, 0, inst.robots[0], &inst.tasks, &done}, {}, out);
    ASSERT_EQ(agent.winners()[0], 0);
  }
};

TEST_F(CbbaRules, SenderClaimingItselfTakesTheTaskOnlyWithAHigherBid) {
  bidOnce();
  const double mine = agent.winningBids()[0];
  agent.receive(1, claim(mine - 1, 1, {kNever, 1, kNever, kNever}, 1), 1);
  EXPECT_EQ(agent.winners()[0], 0);
  EXPECT_TRUE(agent.bundle() == std::vector<int>{0});
  agent.receive(1, claim(mine + 1, 1, {kNever, 2, kNever, kNever}, 2), 2);
  EXPECT_EQ(agent.winners()[0], 1);
  EXPECT_DOUBLE_EQ(agent.winningBids()[0], mine + 1);
  EXPECT_TRUE(agent.bundle().empty());
}

TEST_F(CbbaRules, EqualBidsGoToTheLowerIndex) {
  bidOnce();
  const double mine = agent.winningBids()[0];
  agent.receive(1, claim(mine, 1, {kNever, 1, kNever, kNever}, 1), 1);
  EXPECT_EQ(agent.winners()[0], 0);
}

TEST_F(CbbaRules, SenderClaimingItselfReplacesAThirdPartyWithAHigherBidOrFresherNews) {
  agent.receive(2, claim(5, 2, {kNever, kNever, 1, kNever}, 1), 1);
  ASSERT_EQ(agent.winners()[0], 2);
  agent.receive(1, claim(4, 1, {kNever, 2, 0.5, kNever}, 2), 2);  // lower, older news of 2: leave
  EXPECT_EQ(agent.winners()[0], 2);
  agent.receive(1, claim(6, 1, {kNever, 3, 0.5, kNever}, 3), 3);  // higher: update
  EXPECT_EQ(agent.winners()[0], 1);

  CbbaAgent other(0, 4, inst.criteriaWeights, criterionScales(inst), params);
  other.receive(2, claim(5, 2, {kNever, kNever, 1, kNever}, 1), 1);
  other.receive(1, claim(4, 1, {kNever, 2, 1.5, kNever}, 2), 2);  // lower, but newer news of 2: update
  EXPECT_EQ(other.winners()[0], 1);
  EXPECT_DOUBLE_EQ(other.winningBids()[0], 4.0);
}

TEST_F(CbbaRules, SenderSayingTheReceiverWonResetsABeliefInTheSender) {
  agent.receive(1, claim(5, 1, {kNever, 1, kNever, kNever}, 1), 1);
  ASSERT_EQ(agent.winners()[0], 1);
  agent.receive(1, claim(6, 0, {kNever, 2, kNever, kNever}, 2), 2);
  EXPECT_EQ(agent.winners()[0], -1);
  EXPECT_DOUBLE_EQ(agent.winningBids()[0], 0.0);
}

TEST_F(CbbaRules, SenderKnowingNoWinnerUpdatesABeliefInTheSender) {
  agent.receive(1, claim(5, 1, {kNever, 1, kNever, kNever}, 1), 1);
  ASSERT_EQ(agent.winners()[0], 1);
  agent.receive(1, claim(0, -1, {kNever, 2, kNever, kNever}, 2), 2);
  EXPECT_EQ(agent.winners()[0], -1);
}

TEST_F(CbbaRules, SenderKnowingNoWinnerLeavesAThirdPartyUnlessItsNewsIsFresher) {
  agent.receive(2, claim(5, 2, {kNever, kNever, 1, kNever}, 1), 1);
  ASSERT_EQ(agent.winners()[0], 2);
  agent.receive(1, claim(0, -1, {kNever, 2, 0.5, kNever}, 2), 2);  // older news of robot 2
  EXPECT_EQ(agent.winners()[0], 2);
  agent.receive(1, claim(0, -1, {kNever, 3, 1.5, kNever}, 3), 3);  // newer news of robot 2
  EXPECT_EQ(agent.winners()[0], -1);
}

TEST_F(CbbaRules, ThirdPartyWinnerReplacesAnotherOnlyWithFresherNewsOfBoth) {
  agent.receive(2, claim(5, 2, {kNever, kNever, 1, kNever}, 1), 1);
  ASSERT_EQ(agent.winners()[0], 2);
  // Robot 1 says robot 3 won with a lower bid, and its news of robot 2 is older than mine: leave.
  agent.receive(1, claim(4, 3, {kNever, 2, 0.5, 1.5}, 2), 2);
  EXPECT_EQ(agent.winners()[0], 2);
  EXPECT_DOUBLE_EQ(agent.winningBids()[0], 5.0);
  // Now its news of both 2 and 3 is newer than mine: update, although the bid is lower.
  agent.receive(1, claim(4, 3, {kNever, 3, 1.8, 2.5}, 3), 3);
  EXPECT_EQ(agent.winners()[0], 3);
  EXPECT_DOUBLE_EQ(agent.winningBids()[0], 4.0);
}

TEST_F(CbbaRules, ThirdPartyWinnerWithAHigherBidAndFresherNewsOfItReplacesAnother) {
  agent.receive(2, claim(5, 2, {kNever, kNever, 1, kNever}, 1), 1);
  agent.receive(1, claim(6, 3, {kNever, 2, 0.5, 1.5}, 2), 2);
  EXPECT_EQ(agent.winners()[0], 3);
  EXPECT_DOUBLE_EQ(agent.winningBids()[0], 6.0);
}

TEST_F(CbbaRules, ResetWhenTheSenderHasNewerNewsOfMyWinnerButOlderOfItsOwn) {
  agent.receive(2, claim(5, 2, {kNever, kNever, 1, kNever}, 1), 1);
  agent.receive(3, claim(0, -1, {kNever, kNever, kNever, 3}, 3), 3);  // fresh news of robot 3, no claim
  ASSERT_EQ(agent.winners()[0], 2);
  // Robot 1: "robot 3 won" from news of 3 older than mine (2 < 3), news of 2 newer than mine (1.5 > 1).
  agent.receive(1, claim(6, 3, {kNever, 4, 1.5, 2}, 4), 4);
  EXPECT_EQ(agent.winners()[0], -1);
  EXPECT_DOUBLE_EQ(agent.winningBids()[0], 0.0);
}

TEST_F(CbbaRules, BeliefInTheSenderFollowsItsNewerNewsOfTheThirdWinnerElseResets) {
  agent.receive(1, claim(5, 1, {kNever, 1, kNever, kNever}, 1), 1);
  agent.receive(2, claim(0, -1, {kNever, kNever, 2, kNever}, 2), 2);  // my news of robot 2: time 2
  ASSERT_EQ(agent.winners()[0], 1);
  agent.receive(1, claim(7, 2, {kNever, 3, 3, kNever}, 3), 3);  // newer news of robot 2: update
  EXPECT_EQ(agent.winners()[0], 2);
  EXPECT_DOUBLE_EQ(agent.winningBids()[0], 7.0);

  CbbaAgent other(0, 4, inst.criteriaWeights, criterionScales(inst), params);
  other.receive(1, claim(5, 1, {kNever, 1, kNever, kNever}, 1), 1);
  other.receive(2, claim(0, -1, {kNever, kNever, 2, kNever}, 2), 2);
  other.receive(1, claim(7, 2, {kNever, 3, 1, kNever}, 3), 3);  // older news of robot 2: reset
  EXPECT_EQ(other.winners()[0], -1);
}

TEST(CbbaAgent, AClaimForARobotNobodyHasHeardOfWithinTheTimeoutIsNoClaim) {
  Instance inst;
  inst.robots = {cbbaRobotAt(0, 0), cbbaRobotAt(1, 1), cbbaRobotAt(2, 2)};
  inst.tasks = {cbbaTaskAt(4, 0)};
  const CbbaParams params{.staleTimeout = 1.0};
  CbbaAgent agent(0, 3, inst.criteriaWeights, criterionScales(inst), params);
  // Robot 2 still believes robot 1 won, from news of robot 1 that is 4 s old.
  agent.receive(2, BundleMessage{{5}, {1}, {kNever, 1.0, 5.0}, 5.0}, 5.0);
  EXPECT_EQ(agent.winners()[0], -1);
  CbbaAgent fresh(0, 3, inst.criteriaWeights, criterionScales(inst), params);
  fresh.receive(2, BundleMessage{{5}, {1}, {kNever, 4.5, 5.0}, 5.0}, 5.0);
  EXPECT_EQ(fresh.winners()[0], 1);
}

TEST_F(CbbaRules, TimestampsBecomeTheNewestKnownAndLateMessagesAreIgnored) {
  agent.receive(1, claim(5, 1, {kNever, 2, 1.5, kNever}, 2), 2.03);
  EXPECT_DOUBLE_EQ(agent.timestamps()[1], 2.0);
  EXPECT_DOUBLE_EQ(agent.timestamps()[2], 1.5);
  EXPECT_EQ(agent.timestamps()[3], kNever);
  // Overtaken on the radio by the message above: would roll robot 1's claim back.
  agent.receive(1, claim(0, -1, {kNever, 1, kNever, kNever}, 1), 2.05);
  EXPECT_EQ(agent.winners()[0], 1);
  EXPECT_DOUBLE_EQ(agent.timestamps()[1], 2.0);
}

Instance lineInstance() {
  Instance inst;
  inst.robots = {cbbaRobotAt(-1, 0, 0.3), cbbaRobotAt(-4, 0, 0.2)};
  inst.tasks = {cbbaTaskAt(3, 0)};
  return inst;
}

// The staleness extension: robot 0 holds the task and goes silent at t = 2; robot 1 takes the task once
// robot 0's newest stamp is staleTimeout old, i.e. staleTimeout after its last broadcast.
TEST(CbbaAgent, SilentWinnerIsDroppedAfterTheStaleTimeout) {
  for (const double timeout : {1.0, 2.2}) {
    SCOPED_TRACE(timeout);
    const Instance inst = lineInstance();
    WorldConfig config;
    config.duration = 10;
    config.failures = {Failure{.at = 2.0, .robot = 0, .kind = Failure::Kind::Silent}};
    TeamWorld world(inst, config);
    const Eigen::Vector3d scales = criterionScales(inst);
    const CbbaParams params{.staleTimeout = timeout};
    for (int i = 0; i < 2; ++i)
      world.addAgent(std::make_unique<CbbaAgent>(i, 2, inst.criteriaWeights, scales, params));
    world.runUntil(1.9);
    ASSERT_EQ(world.agent(0).activeTask(), 0);
    ASSERT_EQ(world.agent(1).activeTask(), -1);
    world.runUntil(8);
    const std::vector<double> r = world.recoveries();
    ASSERT_EQ(r.size(), 1u);
    // The last broadcast was at most one period before the failure.
    EXPECT_GT(r[0], timeout - params.broadcastPeriod);
    EXPECT_LE(r[0], timeout + 2 * config.dt);
  }
}

TEST(CbbaAgent, WithoutTheStalenessExtensionASilentWinnerKeepsItsTask) {
  const Instance inst = lineInstance();
  WorldConfig config;
  config.duration = 10;
  config.failures = {Failure{.at = 2.0, .robot = 0, .kind = Failure::Kind::Silent}};
  TeamWorld world(inst, config);
  const Eigen::Vector3d scales = criterionScales(inst);
  for (int i = 0; i < 2; ++i) {
    world.addAgent(
        std::make_unique<CbbaAgent>(i, 2, inst.criteriaWeights, scales, CbbaParams{.staleTimeout = 1e6}));
  }
  world.run();
  EXPECT_LT(world.recoveries()[0], 0);
  EXPECT_FALSE(world.done()[0]);
}

// The limitation the comparison must show: a robot that cannot move keeps talking and keeps winning.
TEST(CbbaAgent, StuckWinnerKeepsItsTaskForever) {
  const Instance inst = lineInstance();
  WorldConfig config;
  config.duration = 30;
  config.failures = {Failure{.at = 2.0, .robot = 0, .kind = Failure::Kind::Stuck}};
  TeamWorld world(inst, config);
  const Eigen::Vector3d scales = criterionScales(inst);
  for (int i = 0; i < 2; ++i)
    world.addAgent(std::make_unique<CbbaAgent>(i, 2, inst.criteriaWeights, scales));
  world.run();
  EXPECT_LT(world.recoveries()[0], 0);
  EXPECT_FALSE(world.done()[0]);
  EXPECT_EQ(world.agent(0).activeTask(), 0);
}

// When a robot finishes a task it bids for the rest and may take a task from a teammate that is already
// walking to it; that teammate learns it one radio hop later. Such a double holding must end within that
// hop (two steps here), never last.
TEST(CbbaAgent, MovingTeamFinishesEveryTaskAndConflictsEndWithinOneRadioHop) {
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    SCOPED_TRACE(seed);
    const Instance inst = randomInstance(3, 6, seed);
    WorldConfig config;
    config.duration = 200;
    config.seed = seed;
    TeamWorld world(inst, config);
    const Eigen::Vector3d scales = criterionScales(inst);
    for (int i = 0; i < 3; ++i)
      world.addAgent(std::make_unique<CbbaAgent>(i, 3, inst.criteriaWeights, scales));
    int run = 0, longest = 0;
    while (world.now() < config.duration &&
           !std::all_of(world.done().begin(), world.done().end(), [](bool d) { return d; })) {
      world.runUntil(world.now() + config.dt);
      std::vector<int> holders(inst.tasks.size(), 0);
      for (int i = 0; i < 3; ++i) {
        const int j = world.agent(i).activeTask();
        if (j >= 0 && !world.done()[static_cast<std::size_t>(j)]) ++holders[static_cast<std::size_t>(j)];
      }
      run = std::any_of(holders.begin(), holders.end(), [](int h) { return h > 1; }) ? run + 1 : 0;
      longest = std::max(longest, run);
    }
    EXPECT_TRUE(std::all_of(world.done().begin(), world.done().end(), [](bool d) { return d; }));
    EXPECT_LE(longest, 2);
  }
}

TEST(CbbaAgent, LossyRadioStillEndsConflictFree) {
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    SCOPED_TRACE(seed);
    const Instance inst = randomInstance(4, 4, seed);
    WorldConfig config;
    config.move = false;
    config.duration = 20;
    config.seed = seed;
    config.network.loss = 0.3;
    TeamWorld world(inst, config);
    const Eigen::Vector3d scales = criterionScales(inst);
    for (int i = 0; i < 4; ++i)
      world.addAgent(std::make_unique<CbbaAgent>(i, 4, inst.criteriaWeights, scales));
    world.run();
    const Assignment greedy = globalGreedy(utilityCosts(inst));
    for (int i = 0; i < 4; ++i) {
      const int j = world.agent(i).activeTask();
      ASSERT_GE(j, 0);
      EXPECT_EQ(greedy[static_cast<std::size_t>(j)], i);
    }
  }
}

TEST(CbbaAgent, RejectsBadParameters) {
  const Eigen::Vector3d w(0.7, 0.2, 0.1), s(1, 1, 1);
  EXPECT_THROW(CbbaAgent(2, 2, w, s), std::invalid_argument);
  EXPECT_THROW(CbbaAgent(0, 2, w, s, CbbaParams{.bundleSize = 0}), std::invalid_argument);
  EXPECT_THROW(CbbaAgent(0, 2, w, s, CbbaParams{.broadcastPeriod = 0}), std::invalid_argument);
  EXPECT_THROW(CbbaAgent(0, 2, w, Eigen::Vector3d(1, 0, 1)), std::invalid_argument);
  EXPECT_THROW(CbbaAgent(0, 2, Eigen::Vector2d(1, 0), s), std::invalid_argument);
}

}  // namespace
}  // namespace splkit::alloc
