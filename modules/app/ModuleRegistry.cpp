#include "modules/app/ModuleRegistry.h"

#include "modules/assembly/RobotModules.h"
#include "modules/sim/SimModules.h"

namespace splkit {

void registerModules(ModuleFactory& factory) {
  registerRobotModules(factory);
  registerSimModules(factory);
}

}  // namespace splkit
