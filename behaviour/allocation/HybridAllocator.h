#pragma once
// The hybrid team task allocator of one robot (SPEC.md 7.2-7.4): every robot is both auctioneer (of the
// tasks in its task list) and bidder; winners are chosen by AHP over the bidders' marginal cost vectors;
// the capability matrix keeps robots that cannot do a task from bidding (the caller passes which task
// kinds this robot may bid for); acknowledgements and progress are monitored, and a behaviour layer
// recovers from failures that the auctioneer alone would notice late or never:
//
//  * auctioneer: announce, collect bids for biddingSeconds, award by AHP, monitor; no acknowledgement
//    within ackTimeout -> re-auction (the next round); completion -> drop.
//  * bidder: marginal cost of inserting the task into the local plan; on an award insert it; while
//    holding, acknowledge every ackPeriod with its progress; on reaching the target, completion.
//  * take-over (behaviour layer, on every robot that heard the auction): when nothing is heard about a
//    task for gamma, or its holder reports no progress for stallSeconds, the robots ranked next by the
//    auction's AHP fitness take it over one after another (rank k waits gamma * (k + 1)), announcing the
//    next round with themselves as winner. This covers an auctioneer that died holding its own task.
//  * the holder's own subsumption S (BehaviourLayer): it yields a task that another robot also performs
//    (after alpha, fast impatience) and gives up one it has held for longer than beta (it re-announces it).
//
// Conflicts (a task held twice, e.g. after a lost award) resolve by round: a robot that hears a later
// round of its task go to someone else drops it; within one round the lower player number keeps it.
//
// Pure and deterministic: time comes in as an argument; messages are teamcomm's TeamMessage values.

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "behaviour/allocation/Ahp.h"
#include "behaviour/allocation/BehaviourLayer.h"
#include "behaviour/allocation/Problem.h"
#include "teamcomm/TeamMessage.h"

namespace splkit::alloc {

// The nature of one kind of task: its criteria weights (from a validated ahp::Nature).
struct TaskKind {
  std::string name;
  Eigen::VectorXd criteriaWeights = Eigen::Vector3d(0.7482, 0.1804, 0.0714);
};

struct HybridParams {
  ahp::Settings ahp;
  bool useAhp = true;             // false: the lowest weighted sum of mean-normalised costs wins (ablation)
  bool useBehaviourLayer = true;  // false: only the auctioneer's acknowledgement monitoring recovers
  bool reauctionQueued = true;    // a robot re-announces a won task it cannot start yet (plan repair)
  // When several auctions are open at once, an auctioneer awards its task as the assignment of bidders to
  // all open tasks that maximises the total AHP fitness would (every robot hears every bid, so they all
  // solve the same problem). Without it each task goes to its own best bidder, and one robot that is
  // best for several tasks wins them all.
  bool jointAward = true;
  double biddingSeconds = 0.5;
  double ackPeriod = 0.5;     // the holder acknowledges this often
  double ackTimeout = 3.0;    // the auctioneer re-auctions when no acknowledgement came for this long
  double awardRepeat = 0.8;   // the auctioneer repeats an award not yet acknowledged after this long
  double gamma = 2.2;         // silence about a task after which teammates take it over
  double stallSeconds = 3.0;  // no progress for this long: teammates take the task over
  double stallProgress = 0.02;
  double hysteresis = 0.15;  // a holder bids its own task at (1 - hysteresis) of its costs
  double queuedReauctionDelay = 1.0;
  int completionRepeats = 2;
  // The holder's subsumption (SPEC.md 7.4) for its active task: alpha (yield to a teammate doing the
  // same task), beta (give up), rates and threshold. Its gamma is the gamma above.
  BehaviourParams behaviour{
      .alpha = 2.0, .beta = 90.0, .gamma = 2.2, .fastRate = 2.0, .slowRate = 0.005, .threshold = 1.0};
};

struct SelfState {
  std::uint8_t player = 0;       // 1..20
  Robot robot;                   // where it is now, its speed, energy factor and battery
  std::uint32_t bidKinds = ~0u;  // bit k: the capability matrix lets this robot bid for kind k
  bool moving = true;            // false: it cannot make progress (it does not know why)
};

struct Heard {
  std::uint8_t from = 0;
  TeamMessage message;
};

struct Outgoing {
  TeamMessage message;
  double expiresIn = 1.0;  // s: a message still unsent after this is dropped
};

enum class AllocationEventKind {
  Announce,
  Bid,
  Award,
  Take,  // this robot starts a task (won, took over, or awarded itself)
  Ack,
  Failure,  // this robot noticed a holder went silent, stalled, or never acknowledged
  Reaward,  // a later round of a task that had a holder
  Yield,
  GiveUp,
  Completion
};
const char* eventName(AllocationEventKind k);

struct AllocationEvent {
  double time = 0;
  AllocationEventKind kind = AllocationEventKind::Announce;
  TaskId task;
  int round = 0;
  int robot = 0;  // the robot the event is about (winner, failed holder, bidder)
  std::string detail;
};

struct PlanEntry {
  TaskId task;
  int kind = 0;
  Task site;
  int round = 0;
  double since = 0;          // when this robot got it
  double startDistance = 0;  // distance to the target when it became active (progress 0)
  bool started = false;
  bool reauctioned = false;  // a queued task is re-announced once
};

class HybridAllocator {
 public:
  HybridAllocator(std::uint8_t player, HybridParams params, std::vector<TaskKind> kinds);
  std::uint8_t player() const { return self_; }

  // Puts a task into this robot's task list: it will announce it at its next step.
  TaskId addTask(int kind, const Task& site);

  void step(double now, const SelfState& self, std::span<const Heard> inbox, std::vector<Outgoing>& out);

  // The task being executed (front of the plan), if any.
  const PlanEntry* active() const { return plan_.empty() ? nullptr : &plan_.front(); }
  const std::vector<PlanEntry>& plan() const { return plan_; }
  double activeProgress(const SelfState& self) const;

  // Everything this robot did or noticed, in order (the scenario's event log).
  const std::vector<AllocationEvent>& events() const { return events_; }
  // The AHP fitness of the last auction this robot closed, by player (for plots).
  struct Decision {
    TaskId task;
    int round = 0;
    std::vector<int> bidders;
    std::vector<double> fitness;
    int winner = 0;
  };
  const std::vector<Decision>& decisions() const { return decisions_; }
  // Messages this robot has sent, by kind name (allocation traffic only).
  std::size_t messagesSent() const { return sent_; }
  // The holder's subsumption value for its active task (0 when idle).
  double subsumption() const;

 private:
  struct Auction {  // a task this robot auctions or monitors
    TaskId task;
    int kind = 0;
    Task site;
    int round = 0;
    bool open = false;  // collecting bids
    double closesAt = 0;
    std::vector<std::pair<int, Costs>> bids;
    int winner = 0;
    double awardedAt = 0, lastAck = 0;
    bool acknowledged = false, awardRepeated = false;
    bool done = false;
  };
  struct Known {  // every task this robot heard of
    TaskId task;
    int kind = 0;
    Task site;
    int round = 0;
    int holder = 0;
    int auctioneer = 0;
    double lastHeard = 0;  // about this task from its holder
    double progress = 0, progressAt = 0;
    std::vector<std::pair<int, Costs>> bids;        // heard in this round
    std::vector<int> ranking;                       // players by fitness, best first
    std::vector<std::pair<int, Costs>> rankedBids;  // the bids the ranking is to come from
    bool rankingStale = false;
    std::vector<int> failed;  // players this robot saw fail at this task: not awarded again
    bool auctionOpen = false;
    double openSince = 0;
    bool active = false;  // the holder reports it as its active task (heartbeats)
    bool completionEchoed = false;
    bool done = false;
  };

  Known& known(const TaskId& id);
  Known* findKnown(const TaskId& id);
  Auction* findAuction(const TaskId& id);
  int planIndex(const TaskId& id) const;

  void hear(double now, const SelfState& self, const Heard& h, std::vector<Outgoing>& out);
  void hearAnnouncement(double now, const SelfState& self, int from, const TaskAnnouncement& a,
                        std::vector<Outgoing>& out);
  void hearBid(double now, int from, const Bid& b);
  void hearAward(double now, const SelfState& self, int from, const Award& w, std::vector<Outgoing>& out);
  void hearCompletion(double now, int from, const Completion& c);
  void hearProgress(double now, int from, const TaskId& task, int round, double progress, bool active,
                    std::vector<Outgoing>& out);
  void echoCompletion(Known& k, const TaskId& task, std::vector<Outgoing>& out);
  void announce(double now, const SelfState& self, Auction& a, std::vector<Outgoing>& out);
  void closeAuction(double now, const SelfState& self, Auction& a, std::vector<Outgoing>& out);
  void take(double now, const SelfState& self, const TaskId& id, int kind, const Task& site, int round,
            const std::string& why);
  void drop(const TaskId& id);
  std::optional<Costs> bidCosts(const SelfState& self, const TaskId& id, const Task& site) const;
  std::vector<int> rank(const Known& k) const;
  int jointWinner(const Auction& a, const std::vector<double>& fitness) const;
  void monitor(double now, const SelfState& self, std::vector<Outgoing>& out);
  void executeActive(double now, const SelfState& self, std::vector<Outgoing>& out);
  void beginActive(double now, const SelfState& self, PlanEntry& e);
  void completeActive(double now, const PlanEntry& e, std::vector<Outgoing>& out);
  void acknowledgePlan(double now, const SelfState& self, double distanceToGo, std::vector<Outgoing>& out);
  Auction& auctionFor(const TaskId& id, int kind, const Task& site);  // found, or added for it
  void reauctionQueued(double now, const SelfState& self, std::vector<Outgoing>& out);
  void applySubsumption(double now, const SelfState& self, const PlanEntry& e, std::vector<Outgoing>& out);
  void send(std::vector<Outgoing>& out, TeamMessage m, double expires);
  void log(double now, AllocationEventKind kind, const TaskId& task, int round, int robot,
           std::string detail = {});

  HybridParams params_;
  std::vector<TaskKind> kinds_;
  std::uint8_t self_ = 0;
  std::uint8_t nextSerial_ = 1;
  std::vector<Auction> auctions_;
  std::vector<Known> known_;
  std::vector<PlanEntry> plan_;
  std::vector<AllocationEvent> events_;
  std::vector<Decision> decisions_;
  std::vector<std::pair<double, Completion>> completions_;  // repeats still to send, and when
  std::vector<TaskId> gaveUp_;  // tasks this robot gave up: it does not bid for them again
  std::vector<double> lastFrom_ = std::vector<double>(256, -1e9);  // last message from each player
  // Per player: when its last heartbeat came, and the share of its heartbeats that do not arrive (a
  // moving estimate from the gaps). Silence is judged against it: on a radio that loses 30 % of the
  // packets, four missing heartbeats in a row happen every few minutes and are no failure.
  std::vector<double> lastHeartbeat_ = std::vector<double>(256, -1e9);
  std::vector<double> lossEstimate_ = std::vector<double>(256, 0.0);
  double silenceAllowed(int player) const;
  double lastAck_ = -1e9;
  std::size_t sent_ = 0;
  // Subsumption of the active task (one task: index 0, configured whenever a task becomes active), and
  // when another robot last said it performs the same task.
  BehaviourLayer layer_;
  TaskId layerTask_;
  double otherHolderHeard_ = -1e9;
};

}  // namespace splkit::alloc
