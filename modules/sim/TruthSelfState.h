#pragma once

// What a simulated robot tells its team when perception runs on the truth: its pose and the ball from
// the simulator's ground truth (confidence 1, the ball always seen), and whether it lies fallen. A
// world model takes over teamcomm.self when localisation and vision arrive.

#include "framework/Module.h"
#include "modules/sim/SimBody.h"
#include "modules/sim/SimKeys.h"
#include "modules/teamcomm/TeamCommKeys.h"
#include "teamcomm/TeamMessage.h"

namespace splkit {

class TruthSelfState final : public Module {
 public:
  static constexpr const char* kName = "TruthSelfState";
  static constexpr const char* kDescription =
      "The robot's pose and the ball from the simulator's ground truth (teamcomm.self)";

  TruthSelfState();
  void cycle() override;

 private:
  Input<SimTruth> truth_{this, keys::simTruth};
  Output<RobotStateMessage> self_{this, keys::teamSelf};
};

}  // namespace splkit
