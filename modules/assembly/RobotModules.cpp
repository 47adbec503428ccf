#include "modules/assembly/RobotModules.h"

#include "modules/behaviour/AuctionTraffic.h"
#include "modules/behaviour/GameStateLeds.h"
#include "modules/behaviour/HeadControl.h"
#include "modules/behaviour/MotionScript.h"
#include "modules/behaviour/TeamAllocator.h"
#include "modules/behaviour/TeamModel.h"
#include "modules/body/BodyCameras.h"
#include "modules/body/BodyModules.h"
#include "modules/motion/MotionEngine.h"
#include "modules/perception/Localisation.h"
#include "modules/perception/OdometrySelfState.h"
#include "modules/perception/VisionModule.h"
#include "modules/perception/WorldModel.h"
#include "modules/teamcomm/GameController.h"
#include "modules/teamcomm/TeamComm.h"

namespace splkit {

void registerRobotModules(ModuleFactory& factory) {
  factory.add<BodySensors>();
  factory.add<BodyActuators>();
  factory.add<BodyCameras>();
  factory.add<MotionEngine>();
  factory.add<MotionScript>();
  factory.add<GameController>();
  factory.add<TeamComm>();
  factory.add<AuctionTraffic>();
  factory.add<TeamAllocator>();
  factory.add<VisionModule>();
  factory.add<OdometrySelfState>();
  factory.add<GameStateLeds>();
  factory.add<Localisation>();
  factory.add<WorldModel>();
  factory.add<TeamModel>();
  factory.add<HeadControl>();
}

}  // namespace splkit
