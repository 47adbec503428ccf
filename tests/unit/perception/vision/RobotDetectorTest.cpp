#include "perception/vision/RobotDetector.h"

#include <gtest/gtest.h>

#include "perception/vision/FieldColour.h"
#include "tests/unit/perception/vision/VisionFixture.h"

namespace splkit::vision {
namespace {

using visiontest::standingRobot;

struct Seen {
  visiontest::Frame frame;
  std::vector<RobotPercept> robots;
};

Seen look(const RenderScene& scene, const visiontest::View& view) {
  CameraRenderer renderer(visiontest::standardField());
  Seen s;
  s.frame = visiontest::render(renderer, scene, view);
  const FieldColour colour =
      estimateFieldColour(s.frame.view(), s.frame.robotCamera, FieldColourParameters{});
  s.robots = RobotDetector().detect(s.frame.view(), s.frame.robotCamera, colour, {});
  return s;
}

TEST(RobotDetectorRendered, FindsTwoRobotsWithTheirJerseys) {
  visiontest::View view;
  view.robot = Eigen::Vector3d(-2.0, 0.0, 0.0);
  RenderScene scene;
  scene.field = &visiontest::standardField();
  const Eigen::Vector2d blue(0.5, 0.8), red(1.0, -1.0);
  scene.robots.push_back(standingRobot(blue, 3.1, JerseyColour::Blue));
  scene.robots.push_back(standingRobot(red, 2.5, JerseyColour::Red));
  for (int w : {640, 320}) {
    view.width = w, view.height = w * 3 / 4;
    const Seen s = look(scene, view);
    ASSERT_EQ(s.robots.size(), 2u) << w;
    // Nearest first.
    const RobotPercept& a = s.robots[0];
    const RobotPercept& b = s.robots[1];
    const Eigen::Vector2d ta = visiontest::toRobot(view.robot, blue),
                          tb = visiontest::toRobot(view.robot, red);
    EXPECT_LT((a.position - ta).norm(), 0.06 * ta.norm()) << w << " " << a.position.transpose();
    EXPECT_LT((b.position - tb).norm(), 0.06 * tb.norm()) << w << " " << b.position.transpose();
    EXPECT_EQ(a.jersey, JerseyColour::Blue) << w;
    EXPECT_EQ(b.jersey, JerseyColour::Red) << w;
    // The box holds the foot point and is about as tall as a NAO there.
    EXPECT_GE(a.pixelFoot.x(), a.box[0]);
    EXPECT_LE(a.pixelFoot.x(), a.box[0] + a.box[2]);
    EXPECT_NEAR(a.box[1] + a.box[3], a.pixelFoot.y(), 1.0);
    EXPECT_GT(a.confidence, 0.5);
    EXPECT_GT(a.covariance.determinant(), 0.0);
  }
}

TEST(RobotDetectorRendered, FindsABlackJerseyRobotFromTheSide) {
  visiontest::View view;
  view.robot = Eigen::Vector3d(-2.0, 1.0, 0.0);
  RenderScene scene;
  scene.field = &visiontest::standardField();
  const Eigen::Vector2d at(0.5, 1.2);
  scene.robots.push_back(standingRobot(at, 1.57, JerseyColour::Black));
  const Seen s = look(scene, view);
  ASSERT_EQ(s.robots.size(), 1u);
  const Eigen::Vector2d truth = visiontest::toRobot(view.robot, at);
  EXPECT_LT((s.robots[0].position - truth).norm(), 0.06 * truth.norm());
}

TEST(RobotDetectorRendered, NoRobotsOnAnEmptyField) {
  RenderScene scene;
  scene.field = &visiontest::standardField();
  for (const Eigen::Vector3d& pose : {Eigen::Vector3d(-2.0, 0.0, 1.57), Eigen::Vector3d(0.0, -1.0, 0.8),
                                      Eigen::Vector3d(-1.0, 1.0, -1.57)}) {
    visiontest::View view;
    view.robot = pose;
    const Seen s = look(scene, view);
    EXPECT_TRUE(s.robots.empty())
        << pose.transpose() << ": " << s.robots.size() << " robots, first at "
        << (s.robots.empty() ? Eigen::Vector2d::Zero() : s.robots[0].position).transpose();
  }
}

TEST(RobotDetectorRendered, BadInputIsAnError) {
  const RobotDetector d;
  FieldColour colour;
  colour.valid = true;
  const CameraModel camera = standingCamera(Camera::Top, 640, 480);
  EXPECT_THROW(d.detect(YuyvView(), camera, colour, {}), ImageError);
  std::vector<std::uint8_t> small(320 * 240 * 2, 128);
  EXPECT_THROW(d.detect(YuyvView(small.data(), 320, 240), camera, colour, {}), ImageError);
  EXPECT_THROW(RobotDetector(RobotParameters{0.0}), std::invalid_argument);
}

}  // namespace
}  // namespace splkit::vision
