#pragma once

// The configuration one robot runs with, in layers, each over the one before it: the field (for the
// modules that know the markings), the module defaults (modules.yaml), the robot model
// (robots/<robot>.yaml), the run's own layer (a scenario in the simulator, the robot's own file on the
// NAO), and last any overrides given as YAML text. The simulator and the on-robot program both read a
// robot's configuration through this, so both run the same robot.

#include <filesystem>
#include <string>

#include "field/FieldDescription.h"
#include "framework/Config.h"
#include "modules/robot/RobotDescription.h"

namespace splkit {

struct RobotConfigSources {
  std::filesystem::path configDir;  // the folder that holds modules.yaml, fields/ and robots/
  std::string robot = "nao_v6";     // robots/<robot>.yaml
  std::string field = "spl2025";    // fields/<field>.yaml
  Config run;                       // the run's own layer (empty: none)
  std::string overrides;            // YAML laid over everything (empty: none)
};

struct RobotConfig {
  Config config;  // every layer combined
  RobotDescription robot;
  FieldDescription field;
};

// Throws ConfigError (file:line) when a file is missing or malformed, or the robot or field model is
// out of range.
RobotConfig loadRobotConfig(const RobotConfigSources& sources);

}  // namespace splkit
