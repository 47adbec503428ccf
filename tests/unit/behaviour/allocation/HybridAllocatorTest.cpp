#include "behaviour/allocation/HybridAllocator.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "behaviour/allocation/Hungarian.h"
#include "behaviour/allocation/WorldAgents.h"

namespace splkit::alloc {
namespace {

std::vector<TaskKind> reachKind() {
  return {TaskKind{"reach", Eigen::Vector3d(0.7482, 0.1804, 0.0714)}};
}

SelfState at(std::uint8_t player, double x, double y, double speed = 0.25) {
  SelfState s;
  s.player = player;
  s.robot.position = Eigen::Vector2d(x, y);
  s.robot.speed = speed;
  return s;
}

template <class T>
std::vector<T> sentOf(const std::vector<Outgoing>& out) {
  std::vector<T> r;
  for (const Outgoing& o : out) {
    if (const auto* m = std::get_if<T>(&o.message)) r.push_back(*m);
  }
  return r;
}

bool logged(const HybridAllocator& a, AllocationEventKind kind, const std::string& detail = {}) {
  return std::any_of(a.events().begin(), a.events().end(), [&](const AllocationEvent& e) {
    return e.kind == kind && (detail.empty() || e.detail.find(detail) != std::string::npos);
  });
}

Bid bidFor(const TaskId& task, int round, std::uint8_t auctioneer, double time, double energy, double dist) {
  Bid b;
  b.task = task;
  b.round = static_cast<std::uint8_t>(round);
  b.auctioneer = auctioneer;
  b.costs.count = 3;
  b.costs.value = {
      static_cast<float>(time), static_cast<float>(energy), static_cast<float>(dist), 0, 0, 0, 0};
  return b;
}

TEST(HybridAllocator, AuctioneerAnnouncesBidsAndAwardsTheAhpWinner) {
  HybridAllocator a(1, HybridParams{}, reachKind());
  const Task site{Eigen::Vector2d(4.0, 0.0), 0.2};
  const TaskId id = a.addTask(0, site);
  std::vector<Outgoing> out;
  a.step(0.0, at(1, -4.0, 0.0), {}, out);
  ASSERT_EQ(sentOf<TaskAnnouncement>(out).size(), 1u);
  ASSERT_EQ(sentOf<Bid>(out).size(), 1u) << "the auctioneer bids too, and says so";
  // Robot 3 is much nearer and faster: it should win by AHP.
  out.clear();
  const std::vector<Heard> bids{{2, bidFor(id, 0, 1, 30.0, 8.0, 7.0)}, {3, bidFor(id, 0, 1, 4.0, 1.0, 1.0)}};
  a.step(0.1, at(1, -4.0, 0.0), bids, out);
  EXPECT_TRUE(sentOf<Award>(out).empty()) << "bidding is still open";
  out.clear();
  a.step(0.6, at(1, -4.0, 0.0), {}, out);
  const auto awards = sentOf<Award>(out);
  ASSERT_EQ(awards.size(), 1u);
  EXPECT_EQ(awards[0].winner, 3);
  EXPECT_EQ(awards[0].round, 0);
  ASSERT_EQ(a.decisions().size(), 1u);
  EXPECT_EQ(a.decisions()[0].bidders, (std::vector<int>{1, 2, 3}));
  EXPECT_EQ(a.active(), nullptr) << "the auctioneer did not win";
}

// The auctioneer's own monitoring (SPEC.md 7.2), alone: with the behaviour layer on, a ranked teammate
// takes over after gamma, before the auctioneer's ackTimeout (the next test covers that path).
TEST(HybridAllocator, MissedAcknowledgementReauctionsWithoutTheSilentWinner) {
  HybridParams p;
  p.useBehaviourLayer = false;
  HybridAllocator a(1, p, reachKind());
  const TaskId id = a.addTask(0, Task{Eigen::Vector2d(4.0, 0.0), 0.2});
  std::vector<Outgoing> out;
  a.step(0.0, at(1, -4.0, 0.0), {}, out);
  a.step(0.1, at(1, -4.0, 0.0), std::vector<Heard>{{2, bidFor(id, 0, 1, 3.0, 1.0, 1.0)}}, out);
  a.step(0.6, at(1, -4.0, 0.0), {}, out);
  ASSERT_EQ(sentOf<Award>(out).back().winner, 2);
  // Robot 2 never acknowledges: the award is repeated once, then the task is announced again.
  out.clear();
  double t = 0.6;
  while (t < 0.6 + p.ackTimeout - 0.05) {
    t += 0.05;
    a.step(t, at(1, -4.0, 0.0), {}, out);
  }
  EXPECT_EQ(sentOf<Award>(out).size(), 1u) << "one repeat of the award";
  EXPECT_TRUE(sentOf<TaskAnnouncement>(out).empty());
  out.clear();
  a.step(0.6 + p.ackTimeout + 0.06, at(1, -4.0, 0.0), {}, out);
  const auto again = sentOf<TaskAnnouncement>(out);
  ASSERT_EQ(again.size(), 1u);
  EXPECT_EQ(again[0].round, 1);
  EXPECT_TRUE(logged(a, AllocationEventKind::Failure, "no acknowledgement"));
  // Robot 2 bids again (cheapest by far), but it failed this task: the auctioneer itself gets it.
  const double t2 = 0.6 + p.ackTimeout + 0.1;
  a.step(t2, at(1, -4.0, 0.0), std::vector<Heard>{{2, bidFor(id, 1, 1, 1.0, 0.5, 0.5)}}, out);
  out.clear();
  a.step(t2 + p.biddingSeconds + 0.01, at(1, -4.0, 0.0), {}, out);
  ASSERT_FALSE(sentOf<Award>(out).empty());
  EXPECT_EQ(sentOf<Award>(out).back().winner, 1);
  ASSERT_NE(a.active(), nullptr);
  EXPECT_EQ(a.active()->task, id);
}

TEST(HybridAllocator, RankedTeammateTakesOverASilentHolderAfterGamma) {
  HybridParams p;
  HybridAllocator a(1, p, reachKind());
  const TaskId id = a.addTask(0, Task{Eigen::Vector2d(4.0, 0.0), 0.2});
  std::vector<Outgoing> out;
  a.step(0.0, at(1, -4.0, 0.0), {}, out);
  a.step(0.1, at(1, -4.0, 0.0), std::vector<Heard>{{2, bidFor(id, 0, 1, 3.0, 1.0, 1.0)}}, out);
  a.step(0.6, at(1, -4.0, 0.0), {}, out);
  ASSERT_EQ(sentOf<Award>(out).back().winner, 2);
  double tookAt = -1;
  for (double t = 0.65; t < 5.0 && tookAt < 0; t += 0.05) {
    out.clear();
    a.step(t, at(1, -4.0, 0.0), {}, out);
    if (a.active() != nullptr) tookAt = t;
  }
  // Robot 1 is second in the ranking, so it waits gamma after the last word from robot 2 (the award).
  EXPECT_NEAR(tookAt, 0.6 + p.gamma, 0.051);
  ASSERT_FALSE(sentOf<Award>(out).empty());
  EXPECT_EQ(sentOf<Award>(out).back().round, 1) << "a take-over is the next round";
  EXPECT_EQ(sentOf<Award>(out).back().winner, 1);
  EXPECT_TRUE(logged(a, AllocationEventKind::Failure, "holder silent"));
}

TEST(HybridAllocator, WinnerAcknowledgesPeriodicallyAndCompletes) {
  HybridParams p;
  HybridAllocator b(2, p, reachKind());
  const TaskId id{1, 1};
  TaskAnnouncement ann;
  ann.task = id;
  ann.criteria = 3;
  ann.hasTarget = true;
  ann.targetX = 0.0;
  ann.targetY = 0.0;
  ann.biddingSeconds = 0.5;
  std::vector<Outgoing> out;
  b.step(0.0, at(2, -1.0, 0.0), std::vector<Heard>{{1, ann}}, out);
  ASSERT_EQ(sentOf<Bid>(out).size(), 1u);
  const Bid bid = sentOf<Bid>(out)[0];
  EXPECT_EQ(bid.auctioneer, 1);
  EXPECT_NEAR(bid.costs.value[2], 1.0, 1e-3) << "distance criterion";
  EXPECT_NEAR(bid.costs.value[0], 1.0 / 0.25, 1e-2) << "time criterion";
  out.clear();
  b.step(0.6, at(2, -1.0, 0.0), std::vector<Heard>{{1, Award{id, 0, 2}}}, out);
  ASSERT_NE(b.active(), nullptr);
  EXPECT_EQ(sentOf<Heartbeat>(out).size(), 1u) << "acknowledges at once";
  out.clear();
  int beats = 0;
  for (double t = 0.65; t < 3.6; t += 0.05) {
    b.step(t, at(2, -1.0 + (t - 0.6) * 0.25, 0.0), {}, out);
  }
  beats = static_cast<int>(sentOf<Heartbeat>(out).size());
  EXPECT_GE(beats, 5);
  EXPECT_LE(beats, 7);
  const auto hb = sentOf<Heartbeat>(out);
  EXPECT_GT(hb.back().progress, hb.front().progress);
  out.clear();
  b.step(4.0, at(2, -0.1, 0.0), {}, out);  // within the radius
  EXPECT_GE(sentOf<Completion>(out).size(), 1u);
  EXPECT_EQ(b.active(), nullptr);
}

TEST(HybridAllocator, CapabilityFilterKeepsAnUnfitRobotFromBidding) {
  HybridAllocator b(2, HybridParams{}, reachKind());
  TaskAnnouncement ann;
  ann.task = {1, 1};
  ann.criteria = 3;
  ann.hasTarget = true;
  ann.biddingSeconds = 0.5;
  SelfState fallen = at(2, -1.0, 0.0);
  fallen.bidKinds = 0;  // the capability matrix says: cannot do kind 0
  std::vector<Outgoing> out;
  b.step(0.0, fallen, std::vector<Heard>{{1, ann}}, out);
  EXPECT_TRUE(sentOf<Bid>(out).empty());
}

// Two robots both perform the same task in the same round (a lost award): the higher player number
// yields through its subsumption. Hand-computed with alpha 2 s, slow 0.005/s, fast 2/s, threshold 1: the
// first message of robot 1's stream resets S at t = 0; S = 0.005 * 2 = 0.01 at alpha, then +2/s: S
// reaches 1 after 0.495 s more, at the 0.05 s step t = 2.50.
TEST(HybridAllocator, DuplicateHolderYieldsAfterAlphaThroughSubsumption) {
  HybridParams p;
  HybridAllocator b(2, p, reachKind());
  const TaskId id{1, 1};
  std::vector<Outgoing> out;
  b.step(0.0, at(2, -4.0, 0.0), std::vector<Heard>{{1, Award{id, 0, 2}}}, out);
  ASSERT_NE(b.active(), nullptr);
  double yieldedAt = -1;
  for (int i = 1; i <= 80 && yieldedAt < 0; ++i) {
    const double t = 0.05 * i;
    Heartbeat hb;
    hb.task = id;
    hb.round = 0;
    hb.progress = 0.1;
    out.clear();
    b.step(t, at(2, -4.0 + 0.01 * i, 0.0), std::vector<Heard>{{1, hb}}, out);
    if (b.active() == nullptr) yieldedAt = t;
    if (i == 39) {
      EXPECT_NEAR(b.subsumption(), 0.0098, 1e-3) << "slow impatience until alpha";
    }
  }
  EXPECT_NEAR(yieldedAt, 2.50, 0.051);
  EXPECT_TRUE(logged(b, AllocationEventKind::Yield, "a teammate performs it"));
}

TEST(HybridAllocator, LaterRoundTakesTheTaskFromItsHolder) {
  HybridAllocator b(2, HybridParams{}, reachKind());
  const TaskId id{1, 1};
  std::vector<Outgoing> out;
  b.step(0.0, at(2, -4.0, 0.0), std::vector<Heard>{{1, Award{id, 0, 2}}}, out);
  ASSERT_NE(b.active(), nullptr);
  b.step(0.1, at(2, -4.0, 0.0), std::vector<Heard>{{3, Award{id, 1, 3}}}, out);
  EXPECT_EQ(b.active(), nullptr);
}

struct Team {
  std::unique_ptr<TeamWorld> world;
  std::vector<HybridAgent*> agents;
};

Team reachTheGoal(const WorldConfig& wc, const Instance& inst, const HybridParams& p = {}) {
  Team t;
  t.world = std::make_unique<TeamWorld>(inst, wc);
  auto index = std::make_shared<TaskIndex>();
  for (int i = 0; i < static_cast<int>(inst.robots.size()); ++i) {
    auto a = std::make_unique<HybridAgent>(i, p, reachKind(), index);
    t.agents.push_back(a.get());
    t.world->addAgent(std::move(a));
  }
  for (std::size_t j = 0; j < inst.tasks.size(); ++j) {
    t.agents[j % t.agents.size()]->auction(static_cast<int>(j), inst.tasks[j]);
  }
  return t;
}

// Team-NUST's scenario: three robots, one goal; the AHP winner fails and the second-best by AHP takes
// over.
Instance threeRobots() {
  Instance inst;
  Robot a, b, c;
  a.position = {-4.0, 2.0}, a.speed = 0.15, a.energyPerMetre = 1.0;
  b.position = {-3.0, 0.0}, b.speed = 0.22, b.energyPerMetre = 0.6;
  c.position = {-1.0, -1.0}, c.speed = 0.30, c.energyPerMetre = 1.5;
  inst.robots = {a, b, c};
  inst.tasks = {Task{Eigen::Vector2d(3.5, 0.0), 0.2}};
  return inst;
}

std::vector<int> ahpOrder(const Instance& inst) {
  Eigen::MatrixXd costs(3, 3);
  for (int i = 0; i < 3; ++i) {
    const Costs c = taskCosts(inst.robots[static_cast<std::size_t>(i)], inst.tasks[0]);
    costs.row(i) << c[0], c[1], c[2];
  }
  const ahp::Evaluation e = ahp::evaluate(inst.criteriaWeights, costs, ahp::Settings{});
  std::vector<int> order{0, 1, 2};
  std::sort(order.begin(), order.end(), [&](int x, int y) { return e.fitness(x) > e.fitness(y); });
  return order;
}

TEST(HybridAllocator, SecondBestTakesOverWhenTheWinnerGoesSilent) {
  const Instance inst = threeRobots();
  const std::vector<int> order = ahpOrder(inst);
  WorldConfig wc;
  wc.duration = 80;
  wc.failures.push_back(Failure{5.0, order[0], -1, Failure::Kind::Silent});
  Team t = reachTheGoal(wc, inst);
  t.world->runUntil(4.9);
  ASSERT_EQ(t.agents[static_cast<std::size_t>(order[0])]->activeTask(), 0) << "the AHP winner performs it";
  t.world->run();
  ASSERT_EQ(t.world->recoveries().size(), 1u);
  const double recovery = t.world->recoveries()[0];
  EXPECT_GT(recovery, 0.0);
  EXPECT_LT(recovery, HybridParams{}.gamma + 0.5);
  EXPECT_TRUE(t.world->done()[0]);
  EXPECT_EQ(t.world->completedBy()[0], order[1]) << "the second-best by AHP completed it";
}

TEST(HybridAllocator, StuckButTalkingWinnerIsReplacedAndYields) {
  const Instance inst = threeRobots();
  const std::vector<int> order = ahpOrder(inst);
  WorldConfig wc;
  wc.duration = 80;
  wc.failures.push_back(Failure{5.0, order[0], -1, Failure::Kind::Stuck});
  Team t = reachTheGoal(wc, inst);
  t.world->run();
  const double recovery = t.world->recoveries().at(0);
  EXPECT_GT(recovery, HybridParams{}.stallSeconds - 0.5);
  EXPECT_LT(recovery, HybridParams{}.stallSeconds + HybridParams{}.gamma + 0.5);
  EXPECT_TRUE(t.world->done()[0]);
  EXPECT_EQ(t.world->completedBy()[0], order[1]);
  EXPECT_EQ(t.agents[static_cast<std::size_t>(order[0])]->activeTask(), -1) << "the stuck robot let go";
  EXPECT_GT(t.world->conflictFreeFraction(), 0.98);
}

TEST(HybridAllocator, AuctionsUnderLossStillGiveEveryTaskOneHolder) {
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    const Instance inst = randomInstance(5, 5, 100 + seed);
    WorldConfig wc;
    wc.move = false;
    wc.duration = 3.0;
    wc.seed = seed;
    wc.network.loss = 0.3;
    wc.network.delay = 0.05;
    wc.network.jitter = 0.05;
    Team t = reachTheGoal(wc, inst);
    t.world->run();
    std::vector<int> count(5, 0);
    for (const auto& plan : t.world->decidedPlans()) {
      for (int j : plan)
        ++count[static_cast<std::size_t>(j)];
    }
    for (int j = 0; j < 5; ++j)
      EXPECT_EQ(count[static_cast<std::size_t>(j)], 1) << "seed " << seed << " task " << j;
  }
}

TEST(HybridAllocator, StaticAssignmentIsNearTheHungarianOptimum) {
  std::vector<double> ratios;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const Instance inst = randomInstance(5, 5, 200 + seed);
    WorldConfig wc;
    wc.move = false;
    wc.duration = 3.0;
    Team t = reachTheGoal(wc, inst);
    t.world->run();
    const Eigen::MatrixXd u = utilityCosts(inst);
    const double opt = hungarian(u).cost;
    ratios.push_back(planCost(inst, t.world->decidedPlans(), criterionScales(inst), 2 * u.maxCoeff()) / opt);
  }
  double mean = 0;
  for (double r : ratios) {
    EXPECT_GE(r, 1.0 - 1e-9) << "nothing beats the optimum of one task per robot here";
    mean += r / static_cast<double>(ratios.size());
  }
  EXPECT_LT(mean, 1.2);
}

TEST(HybridAllocator, RunsAreDeterministic) {
  auto run = [] {
    const Instance inst = randomInstance(5, 3, 77);
    WorldConfig wc;
    wc.duration = 20;
    wc.network.loss = 0.2;
    wc.failures.push_back(Failure{3.0, -1, 0, Failure::Kind::Silent});
    Team t = reachTheGoal(wc, inst);
    t.world->run();
    std::vector<std::tuple<double, int, int>> log;
    for (auto* a : t.agents) {
      for (const auto& e : a->allocator().events())
        log.emplace_back(e.time, static_cast<int>(e.kind), e.robot);
    }
    return log;
  };
  EXPECT_EQ(run(), run());
}

}  // namespace
}  // namespace splkit::alloc
