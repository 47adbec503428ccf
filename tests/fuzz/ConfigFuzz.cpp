// Any bytes as a configuration file (threads, robot, scenario, field): the loaders must answer with a
// ConfigError (or accept), never crash, hang or throw anything else.

#include <cstddef>
#include <cstdint>
#include <string>

#include "field/FieldDescription.h"
#include "framework/Config.h"
#include "framework/ControllerSpec.h"
#include "modules/app/Scenario.h"
#include "modules/field/FieldConfig.h"
#include "modules/robot/RobotDescription.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const splkit::Config config = splkit::Config::fromString(text, "fuzz.yaml");
    const splkit::ConfigNode root = config.root();
    try {
      splkit::parseControllerSpec(root);
    } catch (const splkit::ConfigError&) {
    }
    try {
      splkit::RobotDescription::fromConfig(root["robot"]);
    } catch (const splkit::ConfigError&) {
    }
    try {
      splkit::parseScenario(config, "fuzz.yaml");
    } catch (const splkit::ConfigError&) {
    }
    try {
      splkit::fieldFromConfig(root["field"]);
    } catch (const splkit::ConfigError&) {
    }
    // Layering the input over itself exercises the merge on arbitrary trees.
    const splkit::Config layered = config.overlay(config);
    (void)layered.root().size();
  } catch (const splkit::ConfigError&) {
  }
  return 0;
}
