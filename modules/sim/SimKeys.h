#pragma once

// The memory keys the simulated run writes into each robot's memory, with their types: the ground truth
// the truth modules read.

#include "framework/KeyName.h"
#include "modules/sim/SimBody.h"

namespace splkit::keys {

inline constexpr KeyName<SimTruth> simTruth{"sim.truth"};          // this robot's
inline constexpr KeyName<SimRobotsTruth> simRobots{"sim.robots"};  // the other robots'

}  // namespace splkit::keys
