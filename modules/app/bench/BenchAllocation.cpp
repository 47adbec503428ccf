// splkit bench allocation: the hybrid allocator (AHP auctions, capability filter, behaviour layer)
// against nearest-robot greedy, global greedy, the Hungarian optimum, pure ALLIANCE and CBBA, on the same
// instances and seeds in the TeamWorld (behaviour/allocation/TeamWorld.h), plus ablations of the hybrid.
//
// Scenarios: static assignment (n robots, n tasks, n = 3, 5, 7, and 20, 50 for scale), silent robot
// death, a robot stuck but still talking, and message loss 0-50 % with delay. The yardstick for cost is
// the AHP-weighted utility of Problem.h; its Hungarian optimum is the reference of every cost ratio.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <memory>
#include <numeric>
#include <string>
#include <vector>

#include "behaviour/allocation/AllianceAgent.h"
#include "behaviour/allocation/CbbaAgent.h"
#include "behaviour/allocation/Greedy.h"
#include "behaviour/allocation/Hungarian.h"
#include "behaviour/allocation/WorldAgents.h"
#include "modules/app/bench/Benchmarks.h"

namespace splkit {

// A named namespace rather than an anonymous one: its using-directive must not reach the files a unity
// build puts after this one (alloc::EventKind and splkit::EventKind would clash there).
namespace allocation_bench {

using namespace alloc;

// Times every step of the agent it wraps: an allocator's computing cost per robot.
class TimedAgent final : public Agent {
 public:
  explicit TimedAgent(std::unique_ptr<Agent> inner) : inner_(std::move(inner)) {}
  // alloc::Delivery spelled out: framework/Events.h's splkit::Delivery is visible too in a unity build.
  void step(const AgentSense& sense, std::span<const alloc::Delivery> inbox,
            std::vector<Payload>& out) override {
    const auto start = std::chrono::steady_clock::now();
    inner_->step(sense, inbox, out);
    seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  int activeTask() const override { return inner_->activeTask(); }
  std::vector<int> plan() const override { return inner_->plan(); }
  std::vector<int> completedTasks() const override { return inner_->completedTasks(); }
  double subsumption() const override { return inner_->subsumption(); }
  double seconds() const { return seconds_; }

 private:
  std::unique_ptr<Agent> inner_;
  double seconds_ = 0;
};

struct Allocator {
  std::string name;
  std::function<void(TeamWorld&, const Instance&)> populate;  // adds one agent per robot
};

HybridParams hybridParams(const std::string& variant) {
  HybridParams p;
  if (variant == "weighted_sum") p.useAhp = false;
  if (variant == "no_behaviour") p.useBehaviourLayer = false;
  if (variant == "exact") p.ahp.ratios = ahp::RatioMode::Exact;
  if (variant == "no_joint") p.jointAward = false;
  return p;
}

// The hybrid: task j is in robot (j mod n)'s task list, so every robot is an auctioneer. Without the
// capability matrix ("no_capability"), robots that cannot do a task bid anyway (see incapable below).
Allocator hybrid(const std::string& name, const std::string& variant, const std::vector<int>* incapable) {
  return {name, [variant, incapable](TeamWorld& world, const Instance& inst) {
            auto index = std::make_shared<TaskIndex>();
            std::vector<HybridAgent*> agents;
            const int n = static_cast<int>(inst.robots.size());
            for (int i = 0; i < n; ++i) {
              auto a = std::make_unique<HybridAgent>(
                  i, hybridParams(variant), std::vector<TaskKind>{TaskKind{"reach", inst.criteriaWeights}},
                  index);
              if (variant != "no_capability" && incapable != nullptr &&
                  std::find(incapable->begin(), incapable->end(), i) != incapable->end()) {
                a->setBidKinds(0);  // the capability matrix: this robot cannot walk, so it does not bid
              }
              agents.push_back(a.get());
              world.addAgent(std::make_unique<TimedAgent>(std::move(a)));
            }
            for (std::size_t j = 0; j < inst.tasks.size(); ++j) {
              agents[j % agents.size()]->auction(static_cast<int>(j), inst.tasks[j]);
            }
          }};
}

Allocator implicit(const std::string& name, Solver solver) {
  return {name, [solver](TeamWorld& world, const Instance& inst) {
            const Eigen::Vector3d scales = criterionScales(inst);
            const int n = static_cast<int>(inst.robots.size());
            for (int i = 0; i < n; ++i) {
              world.addAgent(std::make_unique<TimedAgent>(
                  std::make_unique<ImplicitAgent>(i, n, inst.criteriaWeights, scales, solver)));
            }
          }};
}

std::vector<Allocator> allocators(const std::vector<int>* incapable) {
  std::vector<Allocator> list;
  list.push_back(hybrid("hybrid", "", incapable));
  list.push_back(
      implicit("nearest_greedy", [](const Instance& i, const Eigen::MatrixXd&) { return nearestGreedy(i); }));
  list.push_back(
      implicit("global_greedy", [](const Instance&, const Eigen::MatrixXd& u) { return globalGreedy(u); }));
  list.push_back(implicit("hungarian",
                          [](const Instance&, const Eigen::MatrixXd& u) { return hungarian(u).assignment; }));
  list.push_back({"alliance", [](TeamWorld& world, const Instance& inst) {
                    const Eigen::Vector3d scales = criterionScales(inst);
                    const int n = static_cast<int>(inst.robots.size());
                    for (int i = 0; i < n; ++i) {
                      world.addAgent(std::make_unique<TimedAgent>(
                          std::make_unique<AllianceAgent>(i, n, inst.criteriaWeights, scales)));
                    }
                  }});
  list.push_back({"cbba", [](TeamWorld& world, const Instance& inst) {
                    const Eigen::Vector3d scales = criterionScales(inst);
                    const int n = static_cast<int>(inst.robots.size());
                    for (int i = 0; i < n; ++i) {
                      world.addAgent(std::make_unique<TimedAgent>(
                          std::make_unique<CbbaAgent>(i, n, inst.criteriaWeights, scales)));
                    }
                  }});
  list.push_back(hybrid("hybrid_weighted_sum", "weighted_sum", incapable));
  list.push_back(hybrid("hybrid_no_behaviour", "no_behaviour", incapable));
  list.push_back(hybrid("hybrid_no_capability", "no_capability", incapable));
  list.push_back(hybrid("hybrid_exact", "exact", incapable));
  list.push_back(hybrid("hybrid_no_joint_award", "no_joint", incapable));
  return list;
}

double mean(const std::vector<double>& v) {
  return v.empty() ? std::nan("") : std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
}

// Robots on their own half, tasks on the other: every task takes a while, so a failure at t = 4 s hits a
// robot on its way.
Instance farInstance(int robots, int tasks, std::uint64_t seed) {
  Instance inst = randomInstance(robots, tasks, seed);
  for (Robot& r : inst.robots)
    r.position.x() = -4.5 + (r.position.x() + 4.5) * (3.5 / 9.0);
  for (Task& t : inst.tasks)
    t.target.x() = 1.0 + (t.target.x() + 4.5) * (3.5 / 9.0);
  return inst;
}

struct StaticResult {
  double ratio = 0;
  double messagesPerTask = 0;
  double settleSeconds = 0;
  double maxRobotMs = 0;  // the busiest robot's computing time over the run
};

// Static assignment: robots stay put; the allocation is what the robots' plans say after `seconds`.
StaticResult runStatic(const Allocator& a, const Instance& given, std::uint64_t seed, double seconds) {
  // Nobody completes anything in the static problem: a robot that starts on a task would otherwise finish
  // it at once and take a second one, which the one-task-per-robot optimum cannot match.
  Instance inst = given;
  for (Task& t : inst.tasks)
    t.radius = 0.0;
  WorldConfig wc;
  wc.move = false;
  wc.duration = seconds;
  wc.seed = seed;
  wc.traceEvery = 1e9;
  TeamWorld world(inst, wc);
  a.populate(world, inst);
  const Eigen::MatrixXd u = utilityCosts(inst);
  const Solution opt = hungarian(u);
  std::vector<std::vector<int>> last = world.decidedPlans();
  double settled = 0;
  std::size_t messagesAtSettle = 0;
  while (world.now() < seconds - 1e-9) {
    world.runUntil(world.now() + wc.dt);
    std::vector<std::vector<int>> plans = world.decidedPlans();
    if (plans != last) {
      last = std::move(plans);
      settled = world.now();
      messagesAtSettle = world.messagesSent();
    }
  }
  StaticResult r;
  const double penalty = 2.0 * (u.size() > 0 ? u.maxCoeff() : 1.0);
  const double cost = planCost(inst, last, criterionScales(inst), penalty);
  r.ratio = opt.cost > 0 ? cost / opt.cost : 1.0;
  r.messagesPerTask = inst.tasks.empty() ? 0.0 : double(messagesAtSettle) / double(inst.tasks.size());
  r.settleSeconds = settled;
  for (int i = 0; i < static_cast<int>(inst.robots.size()); ++i) {
    r.maxRobotMs = std::max(r.maxRobotMs, static_cast<TimedAgent&>(world.agent(i)).seconds() * 1e3);
  }
  return r;
}

struct DynamicResult {
  double recovery = -1;  // s; -1: never
  double expected = 0;   // s: the failed robot's expected time for its whole task
  double conflictFree = 1;
  bool allDone = false;
  double finishSeconds = 0;
  std::size_t messages = 0;
};

DynamicResult runDynamic(const Allocator& a, const Instance& inst, std::uint64_t seed,
                         const WorldConfig& base) {
  WorldConfig wc = base;
  wc.seed = seed;
  wc.traceEvery = 1e9;
  TeamWorld world(inst, wc);
  a.populate(world, inst);
  world.run();
  DynamicResult r;
  const auto rec = world.recoveries();
  const auto failed = world.failures();
  if (!rec.empty()) {
    r.recovery = rec.front();
    const auto [robot, task] = failed.front();
    if (robot >= 0 && task >= 0) {
      const Robot& rb = inst.robots[static_cast<std::size_t>(robot)];
      r.expected = (inst.tasks[static_cast<std::size_t>(task)].target - rb.position).norm() / rb.speed;
    }
  }
  r.conflictFree = world.conflictFreeFraction();
  r.allDone = std::all_of(world.done().begin(), world.done().end(), [](bool d) { return d; });
  r.finishSeconds = world.now();
  r.messages = world.messagesSent();
  return r;
}

using PerAllocator = std::map<std::string, nlohmann::json>;

// Static assignment: n robots and n tasks, the cost against the optimum and the messages per auction.
void benchStatic(const std::vector<Allocator>& list, int seeds, PerAllocator& perAllocator) {
  std::map<std::string, std::vector<double>> ratios, messages;
  for (int n : {3, 5, 7}) {
    for (const Allocator& a : list) {
      std::vector<double> r, m;
      for (int s = 1; s <= seeds; ++s) {
        const Instance inst = randomInstance(n, n, static_cast<std::uint64_t>(1000 * n + s));
        const StaticResult res = runStatic(a, inst, static_cast<std::uint64_t>(s), 3.0);
        r.push_back(res.ratio);
        m.push_back(res.messagesPerTask);
      }
      ratios[a.name].insert(ratios[a.name].end(), r.begin(), r.end());
      messages[a.name].insert(messages[a.name].end(), m.begin(), m.end());
      perAllocator[a.name]["static_n" + std::to_string(n)] = {{"cost_ratio_mean", mean(r)},
                                                              {"cost_ratio_p95", percentile(r, 0.95)},
                                                              {"messages_per_auction", mean(m)}};
    }
    std::printf("  static n=%d done\n", n);
  }
  for (const Allocator& a : list) {
    perAllocator[a.name]["cost_ratio_mean"] = mean(ratios[a.name]);
    perAllocator[a.name]["cost_ratio_p95"] = percentile(ratios[a.name], 0.95);
    perAllocator[a.name]["messages_per_auction"] = mean(messages[a.name]);
  }
}

// Scale: 20 and 50 robots, as many tasks; alloc_ms_50x50 is the busiest robot's computing time for the
// whole 50 x 50 allocation.
void benchScale(const BenchOptions& options, const std::vector<Allocator>& list, PerAllocator& perAllocator) {
  for (int n : {20, 50}) {
    const int scaleSeeds = options.quick ? 1 : (n == 20 ? 5 : 3);
    for (const Allocator& a : list) {
      if (a.name.rfind("hybrid_", 0) == 0) continue;  // ablations only at the headline sizes
      std::vector<double> r, ms;
      for (int s = 1; s <= scaleSeeds; ++s) {
        const Instance inst = randomInstance(n, n, static_cast<std::uint64_t>(1000 * n + s));
        const StaticResult res = runStatic(a, inst, static_cast<std::uint64_t>(s), 3.0);
        r.push_back(res.ratio);
        ms.push_back(res.maxRobotMs);
      }
      perAllocator[a.name]["static_n" + std::to_string(n)] = {{"cost_ratio_mean", mean(r)},
                                                              {"robot_ms", mean(ms)}};
      if (n == 50) perAllocator[a.name]["alloc_ms_50x50"] = mean(ms);
    }
    std::printf("  static n=%d done\n", n);
  }
}

// Failures: five robots, three tasks on the far half; the holder of task 0 fails at 4 s.
void benchFailures(const std::vector<Allocator>& list, int dynSeeds, PerAllocator& perAllocator) {
  for (const bool stuck : {false, true}) {
    for (const Allocator& a : list) {
      std::vector<double> rec, expected, ratio;
      int never = 0;
      for (int s = 1; s <= dynSeeds; ++s) {
        const Instance inst = farInstance(5, 3, static_cast<std::uint64_t>(500 + s));
        WorldConfig wc;
        wc.duration = 60;
        wc.network.delay = 0.03;
        wc.network.jitter = 0.04;
        wc.failures.push_back(Failure{4.0, -1, 0, stuck ? Failure::Kind::Stuck : Failure::Kind::Silent});
        const DynamicResult d = runDynamic(a, inst, static_cast<std::uint64_t>(s), wc);
        if (d.recovery < 0) {
          ++never;
          continue;
        }
        rec.push_back(d.recovery);
        expected.push_back(d.expected);
        ratio.push_back(d.expected > 0 ? d.recovery / d.expected : std::nan(""));
      }
      const std::string key = stuck ? "recovery_stuck_s" : "recovery_silent_s";
      perAllocator[a.name][key] = rec.empty() ? nlohmann::json(nullptr) : nlohmann::json(mean(rec));
      perAllocator[a.name][key + "_p95"] =
          rec.empty() ? nlohmann::json(nullptr) : nlohmann::json(percentile(rec, 0.95));
      perAllocator[a.name][key + "_never"] = never;
      if (stuck) {
        perAllocator[a.name]["stuck_task_expected_s"] = mean(expected);
        perAllocator[a.name]["recovery_stuck_over_expected"] =
            rec.empty() ? nlohmann::json(nullptr) : nlohmann::json(mean(ratio));
      }
    }
    std::printf("  %s done\n", stuck ? "stuck robot" : "silent robot");
  }
}

// A robot that cannot walk (robot 0, its legs' feedback says so from the start): the capability matrix
// keeps it out of the auctions; without it, the robot may win a task and stand still on it.
void benchIncapable(int dynSeeds, PerAllocator& perAllocator) {
  const std::vector<int> incapable{0};
  for (const Allocator& a : allocators(&incapable)) {
    std::vector<double> finish;
    int done = 0;
    for (int s = 1; s <= dynSeeds; ++s) {
      Instance inst = farInstance(5, 3, static_cast<std::uint64_t>(900 + s));
      inst.robots[0].position = inst.tasks[0].target - Eigen::Vector2d(1.5, 0.0);  // the nearest robot
      WorldConfig wc;
      wc.duration = 60;
      wc.failures.push_back(Failure{0.0, 0, -1, Failure::Kind::Stuck});
      const DynamicResult d = runDynamic(a, inst, static_cast<std::uint64_t>(s), wc);
      if (d.allDone) ++done;
      finish.push_back(d.allDone ? d.finishSeconds : wc.duration);
    }
    perAllocator[a.name]["incapable_robot_finish_s"] = mean(finish);
    perAllocator[a.name]["incapable_robot_all_done_fraction"] = double(done) / dynSeeds;
  }
  std::printf("  incapable robot done\n");
}

// Message loss with delay: five robots, three tasks, no failure.
void benchLoss(const std::vector<Allocator>& list, int dynSeeds, PerAllocator& perAllocator) {
  for (const double loss : {0.0, 0.1, 0.2, 0.3, 0.4, 0.5}) {
    for (const Allocator& a : list) {
      std::vector<double> cf, finish;
      int done = 0;
      for (int s = 1; s <= dynSeeds; ++s) {
        const Instance inst = farInstance(5, 3, static_cast<std::uint64_t>(700 + s));
        WorldConfig wc;
        wc.duration = 60;
        wc.network.loss = loss;
        wc.network.delay = 0.1;
        wc.network.jitter = 0.1;
        const DynamicResult d = runDynamic(a, inst, static_cast<std::uint64_t>(s), wc);
        cf.push_back(d.conflictFree);
        if (d.allDone) ++done, finish.push_back(d.finishSeconds);
      }
      char key[32];
      std::snprintf(key, sizeof key, "loss_%02d", static_cast<int>(std::lround(loss * 100)));
      perAllocator[a.name][key] = {
          {"conflict_free", mean(cf)},
          {"all_done_fraction", double(done) / dynSeeds},
          {"finish_s", finish.empty() ? nlohmann::json(nullptr) : nlohmann::json(mean(finish))}};
      if (std::abs(loss - 0.3) < 1e-9) perAllocator[a.name]["conflict_free_at_30pct_loss"] = mean(cf);
    }
    std::printf("  loss %.0f %% done\n", loss * 100);
  }
}

// One AHP decision for 7 bidders and 3 criteria, against the weighted sum (the same decision without
// pairwise matrices) as the baseline.
void benchDecision(const BenchOptions& options, PerAllocator& perAllocator, nlohmann::json& out) {
  Eigen::MatrixXd costs(7, 3);
  for (int i = 0; i < 7; ++i)
    costs.row(i) << 3.0 + i * 1.7, 10.0 - i, 2.0 + (i % 3);
  const Eigen::VectorXd w = Eigen::Vector3d(0.7482, 0.1804, 0.0714);
  const ahp::Settings settings;
  const int reps = options.quick ? 20000 : 200000;
  double sink = 0;
  auto t0 = std::chrono::steady_clock::now();
  for (int r = 0; r < reps; ++r) {
    costs(r % 7, 0) += 1e-9;
    sink += ahp::evaluate(w, costs, settings).fitness(0);
  }
  const double ahpUs =
      std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count() / reps;
  t0 = std::chrono::steady_clock::now();
  for (int r = 0; r < reps; ++r) {
    costs(r % 7, 0) += 1e-9;
    const Eigen::RowVector3d m = costs.colwise().mean();
    Eigen::VectorXd f = -(costs.array().rowwise() / m.array()).matrix() * w;
    sink += f(0);
  }
  const double sumUs =
      std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count() / reps;
  perAllocator["hybrid"]["decision_us_7"] = ahpUs;
  perAllocator["hybrid_weighted_sum"]["decision_us_7"] = sumUs;
  out["decision_ahp_over_weighted_sum"] = sumUs > 0 ? ahpUs / sumUs : std::nan("");
  if (sink == 42.0) std::printf(" ");  // keeps the loops from being optimised away
}

void printTable(const std::vector<Allocator>& list, PerAllocator& perAllocator) {
  auto fmt = [](const nlohmann::json& j, const char* key) {
    char b[32];
    if (!j.contains(key) || j[key].is_null()) return std::string("-");
    std::snprintf(b, sizeof b, "%.3g", j[key].get<double>());
    return std::string(b);
  };
  std::printf("\n%-22s %8s %8s %8s %8s %8s %8s %8s %9s\n", "allocator", "ratio", "p95", "silent_s", "stuck_s",
              "cf@30%", "msg/auc", "dec_us7", "ms_50x50");
  for (const Allocator& a : list) {
    const nlohmann::json& j = perAllocator[a.name];
    std::printf("%-22s %8s %8s %8s %8s %8s %8s %8s %9s\n", a.name.c_str(), fmt(j, "cost_ratio_mean").c_str(),
                fmt(j, "cost_ratio_p95").c_str(), fmt(j, "recovery_silent_s").c_str(),
                fmt(j, "recovery_stuck_s").c_str(), fmt(j, "conflict_free_at_30pct_loss").c_str(),
                fmt(j, "messages_per_auction").c_str(), fmt(j, "decision_us_7").c_str(),
                fmt(j, "alloc_ms_50x50").c_str());
  }
}

}  // namespace allocation_bench

nlohmann::json benchAllocation(const BenchOptions& options) {
  using namespace allocation_bench;
  nlohmann::json out;
  const int seeds = options.quick ? 6 : 40;
  const int dynSeeds = options.quick ? 4 : 20;
  const std::vector<Allocator> list = allocators(nullptr);
  std::printf("bench allocation (%s): %d seeds per static size, %d per failure scenario\n",
              options.quick ? "quick" : "full", seeds, dynSeeds);
  PerAllocator perAllocator;
  for (const Allocator& a : list)
    perAllocator[a.name] = nlohmann::json::object();
  benchStatic(list, seeds, perAllocator);
  benchScale(options, list, perAllocator);
  benchFailures(list, dynSeeds, perAllocator);
  benchIncapable(dynSeeds, perAllocator);
  benchLoss(list, dynSeeds, perAllocator);
  benchDecision(options, perAllocator, out);
  for (const Allocator& a : list)
    out[a.name] = perAllocator[a.name];
  out["seeds_static"] = seeds;
  out["seeds_failure"] = dynSeeds;
  printTable(list, perAllocator);
  return out;
}

}  // namespace splkit
