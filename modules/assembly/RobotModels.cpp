#include "modules/assembly/RobotModels.h"

#include <filesystem>

#include "framework/BoundedFile.h"
#include "framework/InputLimits.h"
#include "modules/field/FieldConfig.h"

namespace splkit {

void provideModels(const Config& config, const Body* body, Services& services, RobotModels& models) {
  const ConfigNode root = config.root();
  if (root.has("robot")) {
    models.robot = RobotDescription::fromConfig(root["robot"]);
    services.provide<const RobotDescription>(&*models.robot);
  }
  if (root.has("field")) {
    models.field = fieldFromConfig(root["field"]);
    services.provide<const FieldDescription>(&*models.field);
  }
  if (root.has("identity")) {
    models.identity = identityFromConfig(root["identity"]);
    services.provide<const RobotIdentity>(&*models.identity);
  }
  if (root.has("vision_models") && root["vision_models"].has("ball")) {
    const ConfigNode node = root["vision_models"]["ball"];
    const std::string path = node.as<std::string>();
    std::error_code ec;
    if (!path.empty() && std::filesystem::exists(path, ec)) {
      try {
        models.ballClassifier = loadBallClassifier(path);
      } catch (const std::exception& e) {
        node.fail(std::string("the ball classifier: ") + e.what());
      }
      services.provide<const vision::BallClassifier>(&*models.ballClassifier);
    }
  }
  models.body = BodyTraits::of(body);
  services.provide<const BodyTraits>(&models.body);
}

vision::BallClassifier loadBallClassifier(const std::string& path) {
  return vision::BallClassifier::parse(readBoundedFile(path, limits::kModelFileBytes, "a model file"), path);
}

}  // namespace splkit
