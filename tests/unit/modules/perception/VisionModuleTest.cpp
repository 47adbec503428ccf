#include "modules/perception/VisionModule.h"

#include <gtest/gtest.h>

#include <memory>

#include "framework/ControllerSpec.h"
#include "modules/assembly/RobotController.h"
#include "modules/assembly/RobotModules.h"
#include "perception/vision/CameraMounts.h"

namespace splkit {
namespace {

// The robot and field models without modules.yaml (which names the simulator's modules too).
Config robotAndFieldModels() {
  const std::string dir = SPLKIT_CONFIG_DIR;
  return Config::loadFile(dir + "/fields/spl2025.yaml")
      .overlay(Config::loadFile(dir + "/robots/nao_v6.yaml"));
}

// VisionModule alone in the perception thread; its camera frames come from the test (external keys).
ControllerSpec visionThread(bool cameraKeys, bool sensorKey = false) {
  std::string yaml = "threads:\n  - {name: perception, rate_hz: 30, modules: [VisionModule]}\n";
  if (cameraKeys && sensorKey) {
    yaml += "external_keys: [body.camera_top, body.camera_bottom, body.sensors]\n";
  } else if (cameraKeys) {
    yaml += "external_keys: [body.camera_top, body.camera_bottom]\n";
  }
  return parseControllerSpec(Config::fromString(yaml, "threads.yaml").root());
}

CameraFrame greyFrame(std::uint64_t sequence) {
  CameraFrame f;
  f.camera = CameraId::Top;
  f.sequence = sequence;
  f.width = 640;
  f.height = 480;
  f.pixels = std::make_shared<const std::vector<std::uint8_t>>(640 * 480 * 2, 128);
  return f;
}

struct VisionRobot {
  explicit VisionRobot(Config config) : robot(factory(), nullptr, std::move(config)) {}
  static const ModuleFactory& factory() {
    static const ModuleFactory f = [] {
      ModuleFactory m;
      registerRobotModules(m);
      return m;
    }();
    return f;
  }
  RobotController robot;
};

TEST(VisionModule, WithoutABodyOrModelsItRunsAndWritesNothing) {
  VisionRobot r(Config::fromString("modules: {}\n", "empty.yaml"));
  r.robot.configure(visionThread(false));
  r.robot.controller().start();
  for (int i = 0; i < 3; ++i)
    r.robot.controller().stepTo(fromSeconds(i / 30.0));
  EXPECT_FALSE(r.robot.memory().getData(keys::visionTop).written());
  EXPECT_EQ(r.robot.controller().stats().front().errors, 0u);
  r.robot.controller().stop();
}

TEST(VisionModule, EachNewCameraFrameIsProcessedOnce) {
  VisionRobot r(robotAndFieldModels());
  r.robot.configure(visionThread(true));
  Memory& memory = r.robot.memory();
  r.robot.controller().start();
  memory.insertData(memory.key(keys::cameraTop), greyFrame(1));
  r.robot.controller().stepTo(0);
  const auto first = memory.getData(keys::visionTop);
  ASSERT_TRUE(first.written());
  EXPECT_EQ(first->sequence, 1u);
  r.robot.controller().stepTo(fromSeconds(1.0 / 30));  // the same frame: not processed again
  EXPECT_EQ(memory.getData(keys::visionTop).sequence(), first.sequence());
  memory.insertData(memory.key(keys::cameraTop), greyFrame(2));
  r.robot.controller().stepTo(fromSeconds(2.0 / 30));
  EXPECT_EQ(memory.getData(keys::visionTop)->sequence, 2u);
  EXPECT_FALSE(memory.getData(keys::visionBottom).written());
  EXPECT_EQ(r.robot.controller().stats().front().errors, 0u);
  r.robot.controller().stop();
}

TEST(VisionModule, BottomFramesWithJointAnglesGetTheBodyMask) {
  // The standing robot's joint angles and a bottom frame looking down at its feet: the mask is built
  // (BodyMaskParts) and the frame processed without errors; with a bad margin the module refuses to start.
  Config config = robotAndFieldModels();
  VisionRobot r(config);
  r.robot.configure(visionThread(true, true));
  Memory& memory = r.robot.memory();
  r.robot.controller().start();
  SensorFrame sensors;
  sensors.position = r.robot.models().robot->pose("stand");
  memory.insertData(memory.key(keys::bodySensors), sensors);
  CameraFrame f = greyFrame(1);
  f.camera = CameraId::Bottom;
  f.width = 320;
  f.height = 240;
  f.pixels = std::make_shared<const std::vector<std::uint8_t>>(320 * 240 * 2, 128);
  f.cameraToTorso = vision::cameraToTorso(vision::Camera::Bottom, 0.0, 0.5);
  memory.insertData(memory.key(keys::cameraBottom), f);
  r.robot.controller().stepTo(0);
  ASSERT_TRUE(memory.getData(keys::visionBottom).written());
  EXPECT_EQ(memory.getData(keys::visionBottom)->sequence, 1u);
  EXPECT_EQ(r.robot.controller().stats().front().errors, 0u);
  r.robot.controller().stop();

  VisionRobot bad(robotAndFieldModels().overlay(
      Config::fromString("modules: {VisionModule: {body_mask_margin: 0.5}}\n", "bad.yaml")));
  EXPECT_ANY_THROW(bad.robot.configure(visionThread(true, true)));
}

}  // namespace
}  // namespace splkit
