#include "modules/teamcomm/Identity.h"

#include <stdexcept>

namespace splkit {

RobotIdentity readIdentity(const Config* config, const std::string& who) {
  if (config == nullptr) throw std::runtime_error(who + " needs the run's configuration for identity");
  const ConfigNode id = config->root()["identity"];
  if (!id.isDefined())
    throw std::runtime_error(who + " needs identity: {team_number, player_number} in the configuration");
  id.checkKeys({"team_number", "player_number"});
  RobotIdentity r;
  r.teamNumber = static_cast<std::uint8_t>(id["team_number"].asInRange<int>(1, 254));
  r.playerNumber = static_cast<std::uint8_t>(id["player_number"].asInRange<int>(1, 20));
  return r;
}

}  // namespace splkit
