#include "modules/sim/SimModules.h"

#include "modules/sim/TruthPerception.h"
#include "modules/sim/TruthSelfState.h"

namespace splkit {

void registerSimModules(ModuleFactory& factory) {
  factory.add<TruthPerception>("TruthPerception",
                               "Camera percepts from the simulator's truth, with noise and dropout");
  factory.add<TruthSelfState>("TruthSelfState", "Pose and ball from the simulator's truth (teamcomm.self)");
}

}  // namespace splkit
