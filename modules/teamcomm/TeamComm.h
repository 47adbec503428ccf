#pragma once

// Team communication in the planning thread: each cycle receives teammates' packets (into
// teamcomm.inbox and teamcomm.teammates) and, when the budget governor allows, broadcasts this
// robot's state with the allocator's queued messages on UDP 10000 + team number. The transport is
// the run's DatagramNetwork (UDP on the robot, the simulated network in lockstep runs); the logic is
// teamcomm::TeamChannel.

#include <memory>
#include <optional>

#include "framework/Module.h"
#include "modules/teamcomm/Identity.h"
#include "modules/teamcomm/TeamCommKeys.h"
#include "modules/teamcomm/TeamCommTypes.h"
#include "teamcomm/GameControlData.h"
#include "teamcomm/TeamChannel.h"

namespace splkit {

class TeamComm final : public Module {
 public:
  static constexpr const char* kName = "TeamComm";
  static constexpr const char* kDescription =
      "Team messages within the budget on UDP 10000 + team number, over the run's network";

  TeamComm();
  ~TeamComm() override;
  void init() override;
  void cycle() override;

 private:
  nlohmann::json statusJson() const;

  Input<RobotStateMessage> self_{this, keys::teamSelf, Need::Optional};
  // Previous: the allocator runs after TeamComm (it reads this cycle's inbox); its messages go next cycle.
  Input<TeamOutbox> outbox_{this, keys::teamOutbox, Need::Previous};
  Input<GameControlData> game_{this, keys::gameControllerData, Need::Optional};
  Output<TeamInbox> inbox_{this, keys::teamInbox};
  Output<Teammates> teammates_{this, keys::teammates};
  Output<TeamCommStatus> status_{this, keys::teamCommStatus};

  Parameter<int> gameBudget_{this, "game_budget", 1200, "Packets per team per game without a GameController",
                             0,    65535};
  Parameter<int> floor_{this, "floor", 14, "Packets of the team's budget never spent (margin)", 0, 1000};
  // The GameController says how much of this half is left, not how long a half is.
  Parameter<double> halfSeconds_{this, "half_seconds", 600.0, "Length of a half (s)", 1.0, 7200.0};
  Parameter<double> stoppage_{this,  "stoppage_seconds",
                              120.0, "Counted seconds outside PLAYING expected per half (READY, SET)",
                              0.0,   3600.0};
  Parameter<double> creditCap_{this, "credit_cap", 3.0, "Packets a robot may save up", 1.0, 100.0};
  Parameter<double> routineReserve_{
      this, "routine_reserve", 1.0, "Credit routine state leaves for allocation traffic", 0.0, 99.0};
  Parameter<double> borrow_{this, "allocation_borrow", 2.0, "Credit allocation traffic may borrow", 0.0,
                            100.0};
  Parameter<double> minRoutine_{
      this, "min_routine_interval", 0.5, "Shortest gap between routine packets (s)", 0.0, 60.0};
  Parameter<double> minAllocation_{
      this, "min_allocation_interval", 0.1, "Shortest gap between any packets (s)", 0.0, 60.0};
  Parameter<double> uncounted_{
      this, "uncounted_interval", 1.0, "Routine pace in INITIAL and FINISHED (s)", 0.05, 60.0};
  Parameter<int> maxPending_{this, "max_pending", 32, "Queued allocation messages kept", 1, 1024};
  Parameter<int> firstSequence_{
      this,
      "first_sequence",
      -1,
      "First packet sequence number; -1: drawn from the clock at start (lockstep runs "
      "set one per robot)",
      -1,
      65535};

  RobotIdentity identity_;
  std::unique_ptr<DatagramSocket> socket_;
  std::unique_ptr<TeamChannel> channel_;
  std::uint64_t lastGameSequence_ = 0;
  std::uint64_t lastOutboxSequence_ = 0;
  TeamCommStatus lastStatus_;  // for calls by name (they hold the module's lock, as cycle() does)
};

}  // namespace splkit
