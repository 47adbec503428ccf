#pragma once

// What modules may know of the body they run on without reaching into it: lent as a const service
// (framework/Services.h) by whoever assembles the robot (modules/assembly/RobotModels), so that a module
// asks the services once at init rather than the body every cycle.

#include "framework/Body.h"

namespace splkit {

struct BodyTraits {
  // The body moves by a walk velocity rather than leg joints (the simulator's kinematic mode).
  bool walksByVelocity = false;

  // False for every trait when there is no body.
  static BodyTraits of(const Body* body) { return {body != nullptr && body->walksByVelocity()}; }
};

}  // namespace splkit
