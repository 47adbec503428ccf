#pragma once

// The GameController link in the planning thread: listens on UDP 3838, decodes with the configured
// league and protocol version, writes the last valid packet to gamecontroller.data (a rejected packet
// changes nothing and is counted with its reason), and sends the return packet (pose, ball, fallen)
// to the GameController's address on 3939 at most twice a second.

#include <memory>
#include <optional>

#include "framework/Module.h"
#include "modules/teamcomm/Identity.h"
#include "modules/teamcomm/TeamCommKeys.h"
#include "modules/teamcomm/TeamCommTypes.h"
#include "teamcomm/Datagram.h"
#include "teamcomm/GameControllerCodec.h"

namespace splkit {

class GameController final : public Module {
 public:
  static constexpr const char* kName = "GameController";
  static constexpr const char* kDescription =
      "GameController packets in (UDP 3838), return packets out (3939)";

  GameController();
  ~GameController() override;
  void init() override;
  void cycle() override;

 private:
  nlohmann::json statusJson() const;

  Input<RobotStateMessage> self_{this, keys::teamSelf, Need::Optional};
  Output<GameControlData> data_{this, keys::gameControllerData};
  Output<GameControllerStatus> status_{this, keys::gameControllerStatus};
  Parameter<std::string> league_{this, "league", "spl", "Which league's protocol the GameController speaks"};
  Parameter<int> version_{this, "version", 18, "RoboCupGameControlData version", 0, 255};
  Parameter<int> returnVersion_{this, "return_version", 4, "RoboCupGameControlReturnData version", 0, 255};
  Parameter<bool> sendReturn_{this, "send_return", true, "Send the return packet to the GameController"};
  Parameter<double> returnInterval_{
      this, "return_interval",
      0.5,  "Seconds between return packets (the rules allow at most 2 per second)",
      0.5,  60.0};

  RobotIdentity identity_;
  GameControllerProtocol protocol_;
  std::unique_ptr<GameControllerReceiver> receiver_;
  std::unique_ptr<DatagramSocket> socket_;
  std::optional<std::uint32_t> controllerAddress_;
  double lastReturn_ = -1e9;
  GameControllerStatus lastStatus_;
};

}  // namespace splkit
