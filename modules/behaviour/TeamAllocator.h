#pragma once
// The hybrid team task allocator on a robot (behaviour/allocation/HybridAllocator.h): it reads the
// team's messages from teamcomm.inbox and this robot's state from teamcomm.self, filters what it may bid
// for through the capability matrix, runs auctions, bids, acknowledgements, take-overs and the behaviour
// layer, posts its messages to teamcomm.outbox, and walks to the target of the task it performs
// (motion.request: velocity, for bodies that walk by velocity until the walk engine lands).
//
//   TeamAllocator:
//     natures:                      # task natures: criteria matrices over time, energy, distance
//       reach: {criteria: [time, energy, distance], matrix: [[1, 5, 9], ["1/5", 1, 3], ["1/9", "1/3", 1]]}
//     tasks:                        # put into the auctioneer's task list at `at` seconds of PLAYING
//       - {nature: reach, target: [3.5, 0.0], radius: 0.3, auctioneer: 1, at: 1.0}
//     robots:                       # per player: what the cost model knows of the body
//       1: {speed: 0.15, energy_per_metre: 1.0, battery: 1.0}
//     ratio_mode: lookup | exact, weights: column-mean | eigenvector, and the protocol's timings
//
// behaviour.allocation (AllocationStatus) says what it does, for the scenario's plots and event log.

#include <string>
#include <vector>

#include "behaviour/allocation/Capability.h"
#include "behaviour/allocation/HybridAllocator.h"
#include "framework/Module.h"
#include "modules/teamcomm/Identity.h"
#include "modules/teamcomm/TeamCommTypes.h"
#include "motion/MotionRequest.h"
#include "teamcomm/GameControllerCodec.h"

namespace splkit {

struct AllocationEventRecord {
  double time = 0;
  std::string kind;
  int origin = 0, serial = 0, round = 0, robot = 0;
  std::string detail;
  template <class V>
  void visit(V&& v) const {
    v("time", time), v("kind", kind), v("origin", origin), v("serial", serial), v("round", round);
    v("robot", robot), v("detail", detail);
  }
};

struct AllocationDecisionRecord {
  double time = 0;
  int origin = 0, serial = 0, round = 0, winner = 0;
  std::vector<int> bidders;
  std::vector<double> fitness;
  template <class V>
  void visit(V&& v) const {
    v("time", time), v("origin", origin), v("serial", serial), v("round", round), v("winner", winner);
    v("bidders", bidders), v("fitness", fitness);
  }
};

struct AllocationStatus {
  int player = 0;
  bool active = false;
  int origin = 0, serial = 0;  // the active task
  double targetX = 0, targetY = 0;
  double distanceToGo = 0;  // m, to the active task's target (0 when idle)
  double timeLeft = 0;      // s, distanceToGo / speed
  double energySpent = 0;   // energy-loss factor x metres walked / battery
  double subsumption = 0;   // the behaviour layer's S of the active task
  bool canBid = true;       // the capability matrix's verdict for the first nature
  std::string cannotBidBecause;
  std::uint64_t messagesSent = 0;
  std::vector<AllocationEventRecord> events;        // everything so far (bounded)
  std::vector<AllocationDecisionRecord> decisions;  // auctions this robot closed
  template <class V>
  void visit(V&& v) const {
    v("player", player), v("active", active), v("origin", origin), v("serial", serial), v("targetX", targetX);
    v("targetY", targetY), v("distanceToGo", distanceToGo), v("timeLeft", timeLeft),
        v("energySpent", energySpent);
    v("subsumption", subsumption), v("canBid", canBid), v("cannotBidBecause", cannotBidBecause);
    v("messagesSent", messagesSent), v("events", events), v("decisions", decisions);
  }
};

class TeamAllocator final : public Module {
 public:
  TeamAllocator();
  void init() override;
  void cycle() override;

 private:
  struct TaskSpec {
    int nature = 0;
    alloc::Task site;
    int auctioneer = 1;
    double at = 0;
    bool added = false;
  };
  struct RobotSpec {
    double speed = 0.2, energyPerMetre = 1.0, battery = 1.0;
  };
  std::vector<std::string> extraConfigKeys() const override { return {"natures", "tasks", "robots"}; }
  void configureExtra(const ConfigNode& section) override;
  // configureExtra's sections: the task natures (with each one's capability needs), the scripted
  // tasks, and the robots' bodies.
  void readNatures(const ConfigNode& natures);
  static alloc::Needs readNeeds(const ConfigNode& nature);
  void readTasks(const ConfigNode& tasks);
  void readRobots(const ConfigNode& robots);
  // cycle's stages: this robot's state for the allocator (and whether it can bid), the walk to the
  // active task, and the allocator's events and decisions into the status.
  alloc::SelfState selfState(const RobotStateMessage& self, const Eigen::Vector2d& position);
  void walkToActiveTask(const RobotStateMessage& self, const Eigen::Vector2d& position, bool playing,
                        motion::MotionRequest& request);
  void recordAllocator(double t);

  Input<TeamInbox> inbox_{this, "teamcomm.inbox", Need::Optional};
  Input<RobotStateMessage> self_{this, "teamcomm.self", Need::Optional};
  Input<GameControlData> game_{this, "gamecontroller.data", Need::Optional};
  Output<TeamOutbox> outbox_{this, "teamcomm.outbox"};
  Output<motion::MotionRequest> request_{this, "motion.request"};
  Output<AllocationStatus> status_{this, "behaviour.allocation"};

  Parameter<std::string> ratioMode_{this, "ratio_mode", "lookup", "AHP option matrices: lookup | exact"};
  Parameter<std::string> weights_{this, "weights", "column-mean",
                                  "AHP priorities: column-mean | eigenvector"};
  Parameter<double> bidding_{this, "bidding_seconds", 0.6, "Bidding time of an auction", 0.05, 5.0};
  Parameter<double> ackPeriod_{this, "ack_period", 2.5, "Seconds between a holder's acknowledgements",
                               0.1,  60.0};
  Parameter<double> ackTimeout_{this, "ack_timeout", 10.0, "Re-auction after this long without one",
                                0.5,  600.0};
  Parameter<double> gamma_{this, "gamma", 8.0, "Silence about a task before teammates take it over",
                           0.5,  600.0};
  Parameter<double> stall_{this, "stall_seconds", 8.0, "No progress for this long: take-over", 0.5, 600.0};
  Parameter<double> alpha_{this, "alpha", 4.0, "Seconds before yielding a task a teammate also does",
                           0.0,  600.0};
  Parameter<double> beta_{this, "beta", 120.0, "Seconds before giving a task up", 1.0, 3600.0};
  Parameter<double> hysteresis_{this, "hysteresis", 0.15, "Holder's discount on its own task's costs",
                                0.0,  0.9};
  Parameter<bool> behaviourLayer_{this, "behaviour_layer", true,
                                  "Take-overs and subsumption on (ablation: off)"};
  Parameter<double> walkGain_{this, "turn_gain", 1.5, "Turn rate per radian of heading error", 0.1, 10.0};

  RobotIdentity identity_;
  std::vector<std::string> natureNames_;
  std::vector<alloc::TaskKind> kinds_;
  std::vector<alloc::Needs> needs_;
  std::vector<TaskSpec> tasks_;
  std::vector<std::pair<int, RobotSpec>> robots_;
  RobotSpec body_;
  std::unique_ptr<alloc::HybridAllocator> allocator_;
  std::vector<alloc::Heard> heard_;
  std::vector<alloc::Outgoing> out_;
  AllocationStatus status_value_;
  double playingSince_ = -1;
  bool havePosition_ = false;
  Eigen::Vector2d lastPosition_ = Eigen::Vector2d::Zero();
};

}  // namespace splkit
