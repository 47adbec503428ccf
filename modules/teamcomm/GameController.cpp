#include "modules/teamcomm/GameController.h"

#include <cmath>

#include "framework/Logging.h"

namespace splkit {

GameController::GameController() : Module(kName, kDescription) {
  bindMethod("status", "Counters as JSON", {}, &GameController::statusJson);
}

GameController::~GameController() = default;

void GameController::init() {
  identity_ = requireIdentity(environment().services, "GameController");
  try {
    protocol_ = GameControllerProtocol::make(league_(), version_(), returnVersion_());
  } catch (const UnsupportedProtocol& e) {
    throw std::runtime_error(std::string("GameController: ") + e.what());
  }
  DatagramNetwork* network =
      environment().services ? environment().services->find<DatagramNetwork>() : nullptr;
  if (network == nullptr)
    throw std::runtime_error(
        "GameController needs a network (the run provides UDP on the robot, the simulated "
        "network in lockstep runs)");
  receiver_ = std::make_unique<GameControllerReceiver>(identity_.teamNumber, protocol_);
  socket_ = network->open(kGameControllerPort);
}

void GameController::cycle() {
  const double t = toSeconds(now());
  bool fresh = false;
  while (auto d = socket_->receive()) {
    const std::uint64_t before = receiver_->rejectedTotal();
    if (receiver_->accept(d->bytes)) {
      fresh = true;
      controllerAddress_ = d->from.address;
      lastStatus_.lastPacketTime = t;
    } else if (receiver_->rejectedTotal() != before) {
      // The first says why; after that the counters do (a foreign field's controller would flood).
      if (receiver_->rejectedTotal() == 1) {
        log().warn(
            "GameController packet rejected: {} (further rejections are counted in "
            "gamecontroller.status)",
            receiver_->lastRejection());
      } else {
        log().debug("GameController packet rejected: {}", receiver_->lastRejection());
      }
    }
  }
  // Only the newest valid packet of the cycle matters.
  if (fresh) data_.set(*receiver_->last());
  lastStatus_.accepted = receiver_->accepted();
  lastStatus_.rejected = receiver_->rejectedTotal();
  lastStatus_.lastRejection = receiver_->lastRejection();

  if (sendReturn_() && controllerAddress_ && t - lastReturn_ >= returnInterval_()) {
    lastReturn_ = t;
    GameControlReturnData r;
    r.playerNum = identity_.playerNumber;
    r.teamNum = identity_.teamNumber;
    // Only what the return packet can carry honestly: a state with a non-finite pose is left out.
    if (const RobotStateMessage* s = self_().get(); s && isValid(*s)) {
      r.fallen = s->fallen;
      r.pose = {static_cast<float>(s->x * 1000.0), static_cast<float>(s->y * 1000.0),
                static_cast<float>(s->theta)};
      if (s->ballKnown) {
        // The return packet wants the ball in the robot's frame.
        const double dx = s->ballX - s->x, dy = s->ballY - s->y;
        const double c = std::cos(s->theta), sn = std::sin(s->theta);
        r.ball = {static_cast<float>((c * dx + sn * dy) * 1000.0),
                  static_cast<float>((-sn * dx + c * dy) * 1000.0)};
        r.ballAge = std::isfinite(s->ballAge) ? static_cast<float>(s->ballAge) : -1.0f;
      }
    }
    const auto bytes = encodeReturnData(r, protocol_);
    if (socket_->send(bytes, Endpoint{*controllerAddress_, kGameControllerReturnPort})) {
      ++lastStatus_.returnsSent;
    } else {
      ++lastStatus_.returnFailures;
    }
  }
  status_.set(lastStatus_);
}

nlohmann::json GameController::statusJson() const {
  return valueToJson(lastStatus_);
}

}  // namespace splkit
