#pragma once

#include "framework/ModuleFactory.h"

namespace splkit {

// Every module the splkit program can run, by the name config/threads.yaml uses: the robot's and the
// simulator's.
void registerModules(ModuleFactory& factory);

}  // namespace splkit
