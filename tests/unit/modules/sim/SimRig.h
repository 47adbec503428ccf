#pragma once

// The SPL 2025 field and the NAO V6 model from config/, for the simulator's unit tests.

#include <string>

#include "field/FieldDescription.h"
#include "framework/Body.h"
#include "framework/Config.h"
#include "modules/field/FieldConfig.h"
#include "modules/robot/RobotDescription.h"

namespace splkit::test {

// The SPL 2025 field as config/fields/spl2025.yaml describes it.
inline FieldDescription spl2025Field() {
  return fieldFromConfig(
      Config::loadFile(std::string(SPLKIT_CONFIG_DIR) + "/fields/spl2025.yaml").root()["field"]);
}

struct SimRig {
  FieldDescription field;
  RobotDescription robot;
  SimRig() {
    field = spl2025Field();
    robot = RobotDescription::fromConfig(
        Config::loadFile(std::string(SPLKIT_CONFIG_DIR) + "/robots/nao_v6.yaml").root()["robot"]);
  }
  // Every joint at the named pose with one stiffness.
  ActuatorFrame hold(const std::string& pose, float stiffness) const {
    ActuatorFrame a;
    a.position = robot.pose(pose);
    a.stiffness.fill(stiffness);
    return a;
  }
};

}  // namespace splkit::test
