// SimBody::capture with randomised imaging (scenario key cameras.randomise): each frame's imaging is a
// draw of randomImaging from the frame's seed, the same draw for both cameras, reproducible.
#include <gtest/gtest.h>

#include "modules/sim/ImagingRandomiser.h"
#include "modules/sim/KinematicRobot.h"
#include "modules/sim/SimBody.h"
#include "perception/vision/CameraMounts.h"
#include "tests/unit/modules/sim/SimRig.h"

namespace splkit {
namespace {

struct CaptureRig {
  test::SimRig rig;
  SimWorld world{rig.field};
  KinematicRobot robot{world, rig.robot, {{-2.0, 0.0}, 0.0, "stand"}};
  SimBody body{world, robot, rig.robot.cycleTime, SensorNoise{}, 1};
  CameraRenderer renderer{rig.field};

  std::vector<std::uint8_t> topFrame(const SimCameraSettings& settings, std::uint64_t seed) {
    RenderScene scene;
    scene.field = &rig.field;
    body.capture(renderer, scene, settings, body.cameraPoses(), seed, 0);
    return *body.camera(CameraId::Top)->pixels;
  }
};

TEST(SimBodyCameras, RandomisedImagingIsDrawnPerFrameSeed) {
  CaptureRig r;
  SimCameraSettings settings;
  settings.width = {160, 160};
  settings.height = {120, 120};
  const auto fixedA = r.topFrame(settings, 7), fixedB = r.topFrame(settings, 8);
  settings.randomise = true;
  const auto a = r.topFrame(settings, 7), again = r.topFrame(settings, 7), b = r.topFrame(settings, 8);
  EXPECT_EQ(a, again);
  EXPECT_NE(a, b);
  EXPECT_NE(a, fixedA);
  // Exactly randomImaging of the frame's seed mixed with randomise_seed, the noise as without it.
  ImagingSettings expected = randomImaging(mixSeeds(7, 0));
  expected.seed = 7 * 2;
  std::vector<std::uint8_t> direct;
  const vision::CameraModel model(vision::cameraIntrinsics(160, 120), r.body.cameraPoses().toField[0]);
  RenderScene scene;
  scene.field = &r.rig.field;
  r.renderer.render(scene, model, expected, direct);
  EXPECT_EQ(a, direct);
  // Another randomise_seed, other looks.
  settings.randomiseSeed = 3;
  EXPECT_NE(r.topFrame(settings, 7), a);
  // Without randomise the noise still changes with the frame seed and nothing else does.
  EXPECT_NE(fixedA, fixedB);
}

}  // namespace
}  // namespace splkit
