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
#include "modules/behaviour/BehaviourKeys.h"
#include "modules/motion/MotionKeys.h"
#include "modules/teamcomm/Identity.h"
#include "modules/teamcomm/TeamCommKeys.h"
#include "modules/teamcomm/TeamCommTypes.h"
#include "motion/MotionRequest.h"
#include "teamcomm/GameControllerCodec.h"

namespace splkit {

class TeamAllocator final : public Module {
 public:
  static constexpr const char* kName = "TeamAllocator";
  static constexpr const char* kDescription =
      "Hybrid task allocation over TeamComm: AHP auctions, capability filter, behaviour layer (SPEC.md 7)";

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

  Input<TeamInbox> inbox_{this, keys::teamInbox, Need::Optional};
  Input<RobotStateMessage> self_{this, keys::teamSelf, Need::Optional};
  Input<GameControlData> game_{this, keys::gameControllerData, Need::Optional};
  Output<TeamOutbox> outbox_{this, keys::teamOutbox};
  Output<motion::MotionRequest> request_{this, keys::motionRequest};
  Output<AllocationStatus> status_{this, keys::allocationStatus};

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
