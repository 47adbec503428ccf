#include "modules/sim/SimModules.h"

#include "modules/sim/RouteWalker.h"
#include "modules/sim/TruthPerception.h"
#include "modules/sim/TruthSelfState.h"

namespace splkit {

void registerSimModules(ModuleFactory& factory) {
  factory.add<RouteWalker>();
  factory.add<TruthPerception>();
  factory.add<TruthSelfState>();
}

}  // namespace splkit
