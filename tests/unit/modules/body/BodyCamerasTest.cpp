#include "modules/body/BodyCameras.h"

#include <gtest/gtest.h>

#include <memory>
#include <stdexcept>
#include <string>

#include "framework/Broker.h"
#include "framework/Config.h"
#include "framework/Controller.h"
#include "framework/Memory.h"
#include "framework/ModuleFactory.h"

namespace splkit {
namespace {

// A body with two cameras whose newest frames the test sets.
class CameraBody final : public Body {
 public:
  std::string description() const override { return "test body: cameras only"; }
  Time cycleTime() const override { return fromMilliseconds(12); }
  SensorFrame sensors() override { return {}; }
  void actuate(const ActuatorFrame& /*command*/) override {}
  std::optional<CameraFrame> camera(CameraId id) override { return frames[static_cast<std::size_t>(id)]; }

  void take(CameraId id, std::uint64_t sequence, std::uint8_t fill) {
    CameraFrame f;
    f.camera = id;
    f.sequence = sequence;
    f.width = 4;
    f.height = 2;
    f.pixels = std::make_shared<const std::vector<std::uint8_t>>(16, fill);
    frames[static_cast<std::size_t>(id)] = f;
  }

  std::array<std::optional<CameraFrame>, 2> frames;
};

const char* kCameraThreads =
    "threads:\n"
    "  - {name: perception, rate_hz: 30, modules: [BodyCameras]}\n";

struct CamerasRig {
  explicit CamerasRig(Body* body)
      : controller(memory, broker, factory(), ModuleEnvironment{nullptr, nullptr, body}) {
    controller.configure(Config::fromString(kCameraThreads, "threads.yaml").root());
  }
  static const ModuleFactory& factory() {
    static const ModuleFactory f = [] {
      ModuleFactory m;
      m.add<BodyCameras>();
      return m;
    }();
    return f;
  }
  Memory memory;
  Broker broker;
  Controller controller;
};

TEST(BodyCameras, ANewFrameIsWrittenOnceAndTheSameSequenceIsNotRewritten) {
  CameraBody body;
  CamerasRig rig(&body);
  rig.controller.start();
  rig.controller.stepTo(0);  // no frame taken yet: nothing written
  EXPECT_FALSE(rig.memory.getData(keys::cameraTop).written());
  EXPECT_FALSE(rig.memory.getData(keys::cameraBottom).written());

  body.take(CameraId::Top, 1, 10);
  rig.controller.stepTo(fromSeconds(1.0 / 30));
  const auto first = rig.memory.getData(keys::cameraTop);
  ASSERT_TRUE(first.written());
  EXPECT_EQ(first->sequence, 1u);
  EXPECT_EQ(first->pixels, body.frames[0]->pixels);  // shared, not copied
  EXPECT_FALSE(rig.memory.getData(keys::cameraBottom).written());

  rig.controller.stepTo(fromSeconds(2.0 / 30));  // the same frame again: not rewritten
  EXPECT_EQ(rig.memory.getData(keys::cameraTop).sequence(), first.sequence());

  body.take(CameraId::Top, 2, 20);
  body.take(CameraId::Bottom, 1, 30);
  rig.controller.stepTo(fromSeconds(3.0 / 30));
  const auto second = rig.memory.getData(keys::cameraTop);
  EXPECT_GT(second.sequence(), first.sequence());
  EXPECT_EQ(second->sequence, 2u);
  EXPECT_EQ((*second->pixels)[0], 20);
  ASSERT_TRUE(rig.memory.getData(keys::cameraBottom).written());
  EXPECT_EQ(rig.memory.getData(keys::cameraBottom)->camera, CameraId::Bottom);
  rig.controller.stop();
}

TEST(BodyCameras, WithoutABodyInitSaysSo) {
  try {
    CamerasRig rig(nullptr);
    FAIL() << "configured without a body";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("BodyCameras' needs a body"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace splkit
