#pragma once

#include "framework/ModuleFactory.h"

namespace splkit {

// The modules that read the simulator's ground truth (they run only against a SimBody).
void registerSimModules(ModuleFactory& factory);

}  // namespace splkit
