// The own body's parts from the NAO model (config/robots/nao_v6.yaml) and their mask in the bottom
// camera of a standing robot, against a hand calculation.

#include "modules/perception/BodyMaskParts.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "framework/Config.h"
#include "modules/perception/TorsoPose.h"
#include "modules/robot/KinematicModel.h"
#include "perception/vision/CameraMounts.h"

namespace splkit {
namespace {

const RobotDescription& nao() {
  static const RobotDescription r = RobotDescription::fromConfig(
      Config::loadFile(std::string(SPLKIT_CONFIG_DIR) + "/robots/nao_v6.yaml").root()["robot"]);
  return r;
}

SensorFrame standing() {
  SensorFrame s;
  s.position = nao().pose("stand");
  return s;
}

motion::JointAngles angles(const SensorFrame& s) {
  motion::JointAngles q{};
  for (std::size_t j = 0; j < q.size(); ++j)
    q[j] = s.position[j];
  return q;
}

// The standing NAO's bottom camera, head pitched 0.5 rad down, and its body mask (margin `margin`).
struct StandingMask {
  explicit StandingMask(double margin) : parts(nao(), kinematicModel(nao()), margin) {
    const SensorFrame s = standing();
    const TorsoPose torso(kinematicModel(nao()), 0.32);
    torsoToRobot = torso.torsoToRobot(&s);
    camera = vision::CameraModel(vision::cameraIntrinsics(640, 480),
                                 torsoToRobot * vision::cameraToTorso(vision::Camera::Bottom, 0.0, 0.5));
    parts.build(angles(s), torsoToRobot, boxes);
    EXPECT_TRUE(mask.compute(camera, boxes));
  }
  BodyMaskParts parts;
  Eigen::Isometry3d torsoToRobot;
  vision::CameraModel camera;
  std::vector<vision::BodyBox> boxes;
  vision::BodyMask mask;
};

TEST(BodyMaskParts, FeetLegsAndArmsFromTheDescription) {
  const BodyMaskParts parts(nao(), kinematicModel(nao()), 0.0);
  ASSERT_EQ(parts.shapes().size(), std::size(BodyMaskParts::kLinks));
  // The foot: the sole plate (half 80 x 44.4 mm, FACTS 1) raised to the ankle joint, 45.19 mm above the sole.
  const BodyMaskParts::Shape& foot = parts.shapes()[0];
  EXPECT_EQ(foot.link, nao().linkIndex("LAnkleRoll"));
  EXPECT_NEAR(foot.halfSize.x(), 0.08, 1e-12);
  EXPECT_NEAR(foot.halfSize.y(), 0.0444, 1e-12);
  EXPECT_NEAR(foot.centre.z() - foot.halfSize.z(), -0.04519, 1e-12);
  EXPECT_NEAR(foot.centre.z() + foot.halfSize.z(), 0.0, 1e-12);
  // A margin grows every part on every side.
  const BodyMaskParts grown(nao(), kinematicModel(nao()), 0.02);
  for (std::size_t i = 0; i < parts.shapes().size(); ++i)
    EXPECT_LT(
        (grown.shapes()[i].halfSize - parts.shapes()[i].halfSize - Eigen::Vector3d::Constant(0.02)).norm(),
        1e-12);
}

TEST(BodyMaskParts, TheStandingFeetLieOnTheGroundOfTheRobotFrame) {
  const StandingMask s(0.0);
  // Each foot box's lowest corner is on the ground (the torso pose puts the lower sole's centre there;
  // the stand's leg angles add up to a 1 mrad toe-down pitch: 0.1 mm at the toe).
  for (std::size_t i = 0; i < 2; ++i) {
    double lowest = 1e9;
    for (const Eigen::Vector3d& c : s.boxes[i].corners())
      lowest = std::min(lowest, c.z());
    EXPECT_NEAR(lowest, 0.0, 2e-4) << i;
  }
  // Left foot on the left.
  EXPECT_GT(s.boxes[0].pose.translation().y(), 0.04);
  EXPECT_LT(s.boxes[1].pose.translation().y(), -0.04);
}

TEST(BodyMaskParts, StandingFeetAppearAtTheBottomOfTheBottomCameraWhereTheHandCalculationPutsThem) {
  // Hand calculation (FACTS 1 lengths, the `stand` pose: hips -0.436, knees 0.873, ankles -0.436 rad):
  // the torso stands 0.085 + 0.1 cos 0.436 + 0.1029 cos 0.437 + 0.04519 = 0.314 m up; the ankle is 1.3 mm
  // behind the torso, so the toe is at x = 0.0987 and the foot's top (ankle height, 0.045 m) front
  // edge at (0.0987, y, 0.045). The bottom camera (head pitch 0.5, mount pitch 0.6929: 1.1929 rad down)
  // sits at (0.0530, 0, 0.4319). Relative (0.0457, y, -0.3869): depth 0.3764 m, 0.1006 m below the
  // axis, so row 240 + 544.1 * 0.1006 / 0.3764 = 385.4. The left foot spans y 0.0056..0.0944, so at that
  // depth columns 320 - 544.3 * y / 0.3764 = 183.5..311.9; the right foot mirrors (328.1..456.5).
  const StandingMask s(0.0);
  EXPECT_NEAR(s.camera.position().z(), 0.4319, 0.001);
  EXPECT_NEAR(s.torsoToRobot.translation().z(), 0.314, 0.001);
  for (int u : {200, 250, 300, 340, 390, 440}) {
    EXPECT_NEAR(s.mask.firstMaskedRow(u), 385.4, 3.0) << u;
    EXPECT_TRUE(s.mask.masked(u, 479)) << u;
    EXPECT_TRUE(s.mask.masked(u, 390)) << u;
    EXPECT_FALSE(s.mask.masked(u, 380)) << u;
  }
  // Between the feet (1.1 cm apart) and beside them, at the toes' row, the ground shows.
  for (int u : {318, 170, 470})
    EXPECT_FALSE(s.mask.masked(u, 390)) << u;
  // Nothing of the body in the upper half.
  for (int u = 0; u < 640; ++u)
    ASSERT_GE(s.mask.firstMaskedRow(u), 240) << u;
  // With a safety margin the feet grow into the gap between them.
  const StandingMask m(0.01);
  EXPECT_TRUE(m.mask.masked(320, 390));
  EXPECT_LT(m.mask.firstMaskedRow(250), s.mask.firstMaskedRow(250));
}

TEST(BodyMaskParts, ALeaningTorsoMovesBodyAndCameraTogether) {
  // The parts and the camera are placed by the same torso pose, so turning and lifting the torso (with
  // the camera on it) leaves the body's image as it was.
  const SensorFrame s = standing();
  BodyMaskParts parts(nao(), kinematicModel(nao()), 0.0);
  std::vector<vision::BodyBox> upright, leaning;
  const Eigen::Isometry3d a = vision::torsoToRobot(0.314), b = vision::torsoToRobot(0.30, 0.1, 0.2);
  parts.build(angles(s), a, upright);
  parts.build(angles(s), b, leaning);
  const Eigen::Isometry3d cam = vision::cameraToTorso(vision::Camera::Bottom, 0.0, 0.5);
  const vision::CameraModel ca(vision::cameraIntrinsics(640, 480), a * cam),
      cb(vision::cameraIntrinsics(640, 480), b * cam);
  vision::BodyMask ma, mb;
  ASSERT_TRUE(ma.compute(ca, upright));
  ASSERT_TRUE(mb.compute(cb, leaning));
  for (int u = 0; u < 640; u += 7)
    EXPECT_EQ(ma.firstMaskedRow(u), mb.firstMaskedRow(u)) << u;
}

TEST(BodyMaskParts, BadDescriptionsAndMarginsAreErrors) {
  EXPECT_THROW(BodyMaskParts(nao(), kinematicModel(nao()), -0.01), std::invalid_argument);
  EXPECT_THROW(BodyMaskParts(nao(), kinematicModel(nao()), 0.5), std::invalid_argument);
  RobotDescription noShin = nao();
  noShin.links[static_cast<std::size_t>(noShin.linkIndex("RKneePitch"))].shape = {};
  try {
    BodyMaskParts parts(noShin, kinematicModel(noShin), 0.01);
    FAIL() << "a link without a shape was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("RKneePitch"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace splkit
