#pragma once

// Which robot this is in its team: the run's configuration says (identity: {team_number, player_number};
// a robot's own file on the NAO, one overlay per robot in simulated runs). Read once per robot
// (modules/assembly's RobotModels) and lent to the modules as a const service.

#include <cstdint>
#include <string>

#include "framework/Config.h"
#include "framework/Services.h"

namespace splkit {

struct RobotIdentity {
  std::uint8_t teamNumber = 0;
  std::uint8_t playerNumber = 0;
};

// From an `identity` section; throws ConfigError (with file and line) when it is malformed or out of range.
RobotIdentity identityFromConfig(const ConfigNode& section);

// The identity service a module needs; throws runtime_error naming the module (`who`) when the run lends
// none (its configuration has no identity section).
RobotIdentity requireIdentity(const Services* services, const std::string& who);

}  // namespace splkit
