#pragma once

// What a simulated robot tells its team when perception runs on the truth: its pose and the ball from
// the simulator's ground truth (confidence 1, the ball always seen), and whether it lies fallen, in the own
// team's field frame (+x toward the goal it attacks: the simulator's world frame turned half a turn for
// the second team of the first half and for the first team of the second, read from the GameController's
// packet). Ground truth reaches the team only from the threads files that list it (the allocation
// experiments); the soccer program's teamcomm.self comes from TeamModel and localisation.

#include "framework/Module.h"
#include "modules/sim/SimBody.h"
#include "modules/sim/SimKeys.h"
#include "modules/teamcomm/Identity.h"
#include "modules/teamcomm/TeamCommKeys.h"
#include "teamcomm/TeamMessage.h"

namespace splkit {

class TruthSelfState final : public Module {
 public:
  static constexpr const char* kName = "TruthSelfState";
  static constexpr const char* kDescription =
      "The robot's pose and the ball from the simulator's ground truth (teamcomm.self)";

  TruthSelfState();
  void init() override;
  void cycle() override;

 private:
  Input<SimTruth> truth_{this, keys::simTruth};
  // Previous: GameController reads teamcomm.self for its return packets, so it cannot also order first.
  Input<GameControlData> game_{this, keys::gameControllerData, Need::Previous};
  Output<RobotStateMessage> self_{this, keys::teamSelf};
  RobotIdentity identity_;
};

}  // namespace splkit
