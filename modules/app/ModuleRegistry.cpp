#include "modules/app/ModuleRegistry.h"

#include "modules/behaviour/MotionScript.h"
#include "modules/body/BodyModules.h"
#include "modules/motion/PoseMotion.h"

namespace splkit {

void registerModules(ModuleFactory& factory) {
  factory.add<BodySensors>("BodySensors", "Publishes the body's sensor frame (action thread)");
  factory.add<BodyActuators>("BodyActuators", "Sends motion's command to the body (action thread)");
  factory.add<PoseMotion>("PoseMotion", "Key poses within speed limits; safe stance on watchdog");
  factory.add<MotionScript>("MotionScript", "Scripted pose requests (scenarios and tests)");
}

}  // namespace splkit
