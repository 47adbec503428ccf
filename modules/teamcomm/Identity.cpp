#include "modules/teamcomm/Identity.h"

#include <stdexcept>

#include "modules/teamcomm/TeamNumber.h"

namespace splkit {

RobotIdentity identityFromConfig(const ConfigNode& id) {
  id.checkKeys({"team_number", "player_number"});
  RobotIdentity r;
  r.teamNumber = teamNumberFrom(id["team_number"]);
  r.playerNumber = static_cast<std::uint8_t>(id["player_number"].asInRange<int>(1, 20));
  return r;
}

RobotIdentity requireIdentity(const Services* services, const std::string& who) {
  const RobotIdentity* id = services != nullptr ? services->find<const RobotIdentity>() : nullptr;
  if (id == nullptr)
    throw std::runtime_error(who + " needs identity: {team_number, player_number} in the configuration");
  return *id;
}

}  // namespace splkit
