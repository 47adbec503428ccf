#pragma once

// The models a robot's modules share, read once from the robot's configuration and lent to the modules
// as const services (framework/Services.h), so that no module parses the configuration root for them:
// the robot model (`robot` section, RobotDescription), the field model (`field` section,
// FieldDescription), the identity (`identity` section, RobotIdentity), the body's traits (BodyTraits)
// and the ball classifier (`vision_models.ball`, vision::BallClassifier).
// A module that needs one finds it with
// `environment().services->find<const RobotDescription>()`. RobotController does this for every robot;
// tests and tools that build a Controller themselves call provideModels.

#include <optional>

#include "field/FieldDescription.h"
#include "framework/Body.h"
#include "framework/Config.h"
#include "framework/Services.h"
#include "modules/body/BodyTraits.h"
#include "modules/robot/RobotDescription.h"
#include "modules/teamcomm/Identity.h"
#include "perception/vision/BallClassifier.h"

namespace splkit {

struct RobotModels {
  std::optional<RobotDescription> robot;  // when the configuration has a `robot` section
  std::optional<FieldDescription> field;  // when it has a `field` section
  std::optional<RobotIdentity> identity;  // when it has an `identity` section (team and player number)
  BodyTraits body;                        // of the robot's body (all false without one)
  // The ball classifier (`vision_models.ball`, a file): absent when the key is missing or names no file,
  // and vision then finds balls by colour alone.
  std::optional<vision::BallClassifier> ballClassifier;
};

// Reads the models `config` holds into `models` and provides each as a const service; a section the
// configuration lacks is not provided. `models` must outlive every module that uses the services, and
// must not move. Throws ConfigError (file:line) when a model is malformed or out of range.
void provideModels(const Config& config, const Body* body, Services& services, RobotModels& models);

// Reads a ball classifier file (bounded); throws vision::ModelError "path:line: what" or InputFileError.
vision::BallClassifier loadBallClassifier(const std::string& path);

}  // namespace splkit
