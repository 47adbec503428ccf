#pragma once

// The memory keys of team communication and the GameController, with their types.

#include "framework/KeyName.h"
#include "modules/teamcomm/TeamCommTypes.h"
#include "teamcomm/GameControlData.h"
#include "teamcomm/TeamMessage.h"

namespace splkit::keys {

inline constexpr KeyName<RobotStateMessage> teamSelf{"teamcomm.self"};  // what this robot tells its team
inline constexpr KeyName<TeamInbox> teamInbox{"teamcomm.inbox"};
inline constexpr KeyName<TeamOutbox> teamOutbox{"teamcomm.outbox"};
inline constexpr KeyName<Teammates> teammates{"teamcomm.teammates"};
inline constexpr KeyName<TeamCommStatus> teamCommStatus{"teamcomm.status"};
inline constexpr KeyName<GameControlData> gameControllerData{"gamecontroller.data"};
inline constexpr KeyName<GameControllerStatus> gameControllerStatus{"gamecontroller.status"};

}  // namespace splkit::keys
