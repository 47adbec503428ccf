#pragma once

#include "framework/ModuleFactory.h"

namespace splkit {

// Every module a robot runs, on the real NAO and in the simulator alike, by the name config/threads.yaml
// uses. The simulator adds its own (registerSimModules, modules/sim/SimModules.h).
void registerRobotModules(ModuleFactory& factory);

}  // namespace splkit
