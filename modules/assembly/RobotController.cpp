#include "modules/assembly/RobotController.h"

#include <string>

namespace splkit {

RobotController::RobotController(const ModuleFactory& factory, Body* body, Config config)
    : config_(std::move(config)), factory_(factory), body_(body) {
  provideModels(config_, body_, services_, models_);
}

void RobotController::configure(const ControllerSpec& threads) {
  controller_ = std::make_unique<Controller>(
      memory_, broker_, factory_, ModuleEnvironment{nullptr, nullptr, body_, &config_, &services_});
  controller_->configure(threads, config_.root()["modules"]);
}

Config identityConfig(int teamNumber, int playerNumber, const std::string& name) {
  return Config::fromString("identity: {team_number: " + std::to_string(teamNumber) +
                                ", player_number: " + std::to_string(playerNumber) + "}\n",
                            name);
}

}  // namespace splkit
