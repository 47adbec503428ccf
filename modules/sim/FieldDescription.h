#pragma once

// The field, goals and ball as data (config/fields/*.yaml), checked on load.

#include "framework/Config.h"

namespace splkit {

struct BallDescription {
  double radius = 0.05;
  double mass = 0.044;
  double rollingDeceleration = 0.33;  // m/s^2 while rolling on the carpet
  double friction = 0.8;
  double restitution = 0.5;
};

struct GoalDescription {
  double innerWidth = 1.5;
  double depth = 0.5;
  double height = 0.8;
  double postDiameter = 0.1;
};

struct FieldDescription {
  std::string name;
  double length = 9.0;
  double width = 6.0;
  double border = 0.7;
  double lineWidth = 0.05;
  double goalAreaLength = 0.6, goalAreaWidth = 2.2;
  double penaltyAreaLength = 1.65, penaltyAreaWidth = 4.0;
  double penaltyMarkDistance = 1.3, penaltyMarkSize = 0.1;
  double centreCircleDiameter = 1.5;
  GoalDescription goal;
  BallDescription ball;
  double carpetFriction = 1.0;

  static FieldDescription fromConfig(const ConfigNode& field);
  double carpetLength() const { return length + 2 * border; }
  double carpetWidth() const { return width + 2 * border; }
};

}  // namespace splkit
