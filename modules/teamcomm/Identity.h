#pragma once

// Which robot this is in its team: the run's configuration says (identity: {team_number, player_number};
// a robot's own file on the NAO, one overlay per robot in simulated runs).

#include <cstdint>
#include <string>

#include "framework/Config.h"

namespace splkit {

struct RobotIdentity {
  std::uint8_t teamNumber = 0;
  std::uint8_t playerNumber = 0;
};

// Throws ConfigError (with file and line) when the section is missing or out of range; `who` names
// the module that needs it.
RobotIdentity readIdentity(const Config* config, const std::string& who);

}  // namespace splkit
