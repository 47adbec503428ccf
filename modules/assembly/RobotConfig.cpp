#include "modules/assembly/RobotConfig.h"

#include "modules/field/FieldConfig.h"

namespace splkit {

RobotConfig loadRobotConfig(const RobotConfigSources& sources) {
  const std::filesystem::path& dir = sources.configDir;
  const Config fieldConfig = Config::loadFile((dir / "fields" / (sources.field + ".yaml")).string());
  RobotConfig out;
  // The models' files, found in the configuration folder; a layer above may name others.
  const Config models = Config::fromString(
      "vision_models: {ball: \"" + (dir / "vision" / "ball_classifier.txt").generic_string() + "\"}",
      "config folder");
  out.config =
      models.overlay(fieldConfig)
          .overlay(Config::loadFile((dir / "modules.yaml").string()))
          .overlay(Config::loadFile((dir / "robots" / (sources.robot + ".yaml")).string()))
          .overlay(sources.run)
          .overlay(sources.overrides.empty() ? Config() : Config::fromString(sources.overrides, "overrides"));
  out.robot = RobotDescription::fromConfig(out.config.root()["robot"]);
  out.field = fieldFromConfig(fieldConfig.root()["field"]);
  return out;
}

}  // namespace splkit
