#pragma once
// A light multi-robot world for comparing allocators (bench allocation, tests): point robots on the field
// that walk straight to the task they perform, a broadcast radio with loss, delay and jitter, scripted
// failures (a robot goes silent and stops, or keeps talking but cannot move), and the measurements the
// allocation issue names (who holds which task over time, conflicts, take-over delays, messages).
//
// Every allocator runs as one Agent per robot and sees only what a robot would: its own state, the task
// list (positions of the tasks the team must do), the messages it received, and whether a task it knows
// of has been completed (a real robot learns that from the team's messages; the world tells every
// agent alike so no allocator is favoured). Deterministic for a seed.

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <variant>
#include <vector>

#include "behaviour/allocation/Problem.h"
#include "framework/Random.h"
#include "teamcomm/TeamMessage.h"

namespace splkit::alloc {

// CBBA's consensus message (Choi, Brunet, How 2009): per task the winning bid and winner this robot
// believes in, and per robot the time it last heard from it (the basis of the consensus rules).
struct BundleMessage {
  std::vector<double> winningBids;  // y_j (higher is better), one per task
  std::vector<int> winners;         // z_j, -1 for none
  std::vector<double> timestamps;   // s_k, one per robot
  double sentAt = 0;
};

// State a robot shares for implicit coordination (greedy, Hungarian: every robot computes the same
// assignment from what it knows of its teammates).
struct StateMessage {
  Robot robot;
  int task = -1;  // the task it performs
};

using Payload = std::variant<TeamMessage, BundleMessage, StateMessage>;
std::size_t payloadCount(const Payload& p);  // logical messages, for messages_per_auction

struct Delivery {
  int from = 0;  // robot index
  Payload payload;
};

struct AgentSense {
  double now = 0;
  int index = 0;  // robot index 0..n-1 (player number index + 1)
  Robot robot;
  const std::vector<Task>* tasks = nullptr;
  const std::vector<bool>* done = nullptr;  // per task
};

class Agent {
 public:
  virtual ~Agent() = default;
  virtual void step(const AgentSense& sense, std::span<const Delivery> inbox, std::vector<Payload>& out) = 0;
  // The task this robot performs now (-1: none).
  virtual int activeTask() const = 0;
  // Every task this robot holds, in the order it will do them (default: the active one).
  virtual std::vector<int> plan() const;
  // Tasks this robot completed by its own account (one it reached within the step it got it never shows
  // as active to the world).
  virtual std::vector<int> completedTasks() const { return {}; }
  // The behaviour layer's subsumption of the active task, for plots (0 where there is none).
  virtual double subsumption() const { return 0.0; }
};

struct NetworkModel {
  double loss = 0.0;     // per receiver, independent
  double delay = 0.02;   // s
  double jitter = 0.01;  // s, uniform in [0, jitter]
};

struct Failure {
  enum class Kind { Silent, Stuck };
  double at = 0;
  int robot = 0;  // index; -1: whichever robot holds `task` at that time (none holds it: no failure)
  int task = -1;
  Kind kind = Kind::Silent;
};

struct WorldConfig {
  double dt = 0.05;  // s per step
  double duration = 30;
  bool move = true;  // false: robots stay where they are (static assignment)
  NetworkModel network;
  std::vector<Failure> failures;
  std::uint64_t seed = 1;
  double traceEvery = 0.25;  // s between trace samples
};

struct TraceSample {
  double t = 0;
  std::vector<int> active;           // per robot
  std::vector<double> distanceToGo;  // per robot, to its active task's target (0 when idle)
  std::vector<double> timeLeft;      // distanceToGo / speed
  std::vector<double> energySpent;   // per robot, cumulated
  std::vector<double> subsumption;   // per robot
};

// The common yardstick over whole plans: each robot does its tasks in order, a task's costs counted from
// where the previous one ended and after the time it took (so a second task waits for the first). Tasks
// in no plan cost `unassignedPenalty` each; a task in two plans counts once, with its first holder.
double planCost(const Instance& instance, const std::vector<std::vector<int>>& plans,
                const Eigen::Vector3d& scales, double unassignedPenalty);

class TeamWorld {
 public:
  TeamWorld(Instance instance, WorldConfig config);
  void addAgent(std::unique_ptr<Agent> agent);  // one per robot, in robot order

  // Runs until duration, or until every task is done (when robots move).
  void run();
  // Runs up to time t (s).
  void runUntil(double t);

  double now() const { return now_; }
  const Instance& instance() const { return instance_; }
  const std::vector<bool>& done() const { return done_; }
  const std::vector<int>& completedBy() const { return completedBy_; }  // robot index, -1
  // Every robot's plan now, with the tasks it completed first: the allocation as decided.
  std::vector<std::vector<int>> decidedPlans() const;
  Agent& agent(int i) { return *agents_.at(static_cast<std::size_t>(i)); }
  const std::vector<TraceSample>& trace() const { return trace_; }

  // Messages broadcast so far (logical messages).
  std::size_t messagesSent() const { return messages_; }
  // Fraction of steps in which no task was performed by two robots that are still talking.
  double conflictFreeFraction() const {
    return steps_ == 0 ? 1.0 : 1.0 - double(conflictSteps_) / double(steps_);
  }
  // For each failure: seconds from the failure until another working robot held the failed robot's
  // active task (in its plan); negative: never within the run, or the failed robot held no task.
  std::vector<double> recoveries() const;
  // For each failure: the failed robot's expected time to finish its task from where it failed.
  std::vector<double> expectedDurations() const;
  // For each failure: the robot that failed and the task it held (-1: none).
  std::vector<std::pair<int, int>> failures() const;
  // Per task: the first time some robot performed it (-1: never).
  const std::vector<double>& firstHeld() const { return firstHeld_; }

 private:
  struct InFlight {
    double at = 0;
    int to = 0;
    int from = 0;
    std::uint64_t order = 0;
    Payload payload;
  };
  void stepOnce();
  void applyFailures();
  void deliverDue();
  void moveRobots();
  void stepAgents();
  void measure();
  void recordTrace();
  double uniform();

  Instance instance_;
  WorldConfig config_;
  std::vector<std::unique_ptr<Agent>> agents_;
  std::vector<Robot> robots_;
  std::vector<bool> silent_, stuck_;
  std::vector<double> energy_;
  std::vector<bool> done_;
  std::vector<int> completedBy_;
  std::vector<InFlight> inFlight_;
  std::vector<std::vector<Delivery>> inbox_;
  std::vector<TraceSample> trace_;
  std::vector<double> firstHeld_;
  struct Recovery {
    int task = -1;
    double at = 0;
    double recoveredAt = -1;
    int robot = 0;
    double expected = 0;
  };
  std::vector<Recovery> recoveries_;
  std::size_t nextFailure_ = 0;
  double now_ = 0;
  double nextTrace_ = 0;
  Random rng_;
  std::uint64_t order_ = 0;
  std::size_t messages_ = 0;
  std::size_t steps_ = 0, conflictSteps_ = 0;
};

}  // namespace splkit::alloc
