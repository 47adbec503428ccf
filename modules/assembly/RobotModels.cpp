#include "modules/assembly/RobotModels.h"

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
  models.body = BodyTraits::of(body);
  services.provide<const BodyTraits>(&models.body);
}

}  // namespace splkit
