#pragma once

// One robot's program: its memory, broker, configuration and services, and the controller that runs its
// modules on the threads of a thread layout (config/threads*.yaml). The on-robot program assembles its
// one robot this way and the simulator each of its robots, so a module sees the same surroundings in
// both. The robot and field models are read from the configuration once, here, and lent to the modules
// as const services (RobotModels).

#include <memory>

#include "framework/Body.h"
#include "framework/Broker.h"
#include "framework/Config.h"
#include "framework/Controller.h"
#include "framework/ControllerSpec.h"
#include "framework/Memory.h"
#include "framework/ModuleFactory.h"
#include "framework/Services.h"
#include "modules/assembly/RobotModels.h"

namespace splkit {

class RobotController {
 public:
  // body may be null (a robot without a body, as in tools and tests). `config` is the robot's whole
  // configuration (RobotConfig::config with the robot's identity laid over it); its robot and field
  // models are read here (provideModels), so a malformed one throws ConfigError now.
  RobotController(const ModuleFactory& factory, Body* body, Config config);
  RobotController(const RobotController&) = delete;
  RobotController& operator=(const RobotController&) = delete;

  // What the run lends the modules (the network, ...; the models are already there): provide before
  // configure().
  Services& services() { return services_; }
  // Instantiates and orders the modules of `threads` with their parameters from the configuration's
  // `modules` section. Throws ControllerError or ConfigError naming the module and file:line.
  void configure(const ControllerSpec& threads);

  Memory& memory() { return memory_; }
  const Config& config() const { return config_; }
  Controller& controller() { return *controller_; }
  const Controller& controller() const { return *controller_; }
  const RobotModels& models() const { return models_; }

 private:
  // Declaration order is destruction order in reverse: the controller goes before what it uses.
  Memory memory_;
  Broker broker_;
  Config config_;
  RobotModels models_;
  Services services_;
  const ModuleFactory& factory_;
  Body* body_;
  std::unique_ptr<Controller> controller_;
};

// The identity layer of a robot's configuration (identity.team_number, identity.player_number).
Config identityConfig(int teamNumber, int playerNumber, const std::string& name);

}  // namespace splkit
