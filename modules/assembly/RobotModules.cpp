#include "modules/assembly/RobotModules.h"

#include "modules/behaviour/AuctionTraffic.h"
#include "modules/behaviour/MotionScript.h"
#include "modules/behaviour/TeamAllocator.h"
#include "modules/body/BodyModules.h"
#include "modules/motion/MotionEngine.h"
#include "modules/perception/VisionModule.h"
#include "modules/teamcomm/GameController.h"
#include "modules/teamcomm/TeamComm.h"

namespace splkit {

void registerRobotModules(ModuleFactory& factory) {
  factory.add<BodySensors>("BodySensors", "Publishes the body's sensor frame (action thread)");
  factory.add<BodyActuators>("BodyActuators", "Sends motion's command to the body (action thread)");
  factory.add<MotionEngine>("MotionEngine",
                            "Key poses, the walk, fall protection and get-ups; safe stance on watchdog");
  factory.add<MotionScript>("MotionScript", "Scripted pose requests (scenarios and tests)");
  factory.add<GameController>("GameController",
                              "GameController packets in (3838), return packets out (3939)");
  factory.add<TeamComm>("TeamComm", "Budgeted team messages on UDP 10000 + team number");
  factory.add<AuctionTraffic>("AuctionTraffic", "Scripted auction traffic over TeamComm (benchmarks)");
  factory.add<TeamAllocator>("TeamAllocator",
                             "Hybrid task allocation (AHP auctions, behaviour layer) over TeamComm");
  factory.add<VisionModule>("VisionModule", "Camera frames to percepts (vision.top, vision.bottom)");
}

}  // namespace splkit
