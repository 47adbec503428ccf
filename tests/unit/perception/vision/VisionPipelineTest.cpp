// The whole pipeline on rendered frames: percepts in the robot frame near the truth, bad images refused,
// nothing reported where no field is seen, and the ball track carried from frame to frame.

#include <gtest/gtest.h>

#include "perception/vision/VisionPipeline.h"
#include "tests/unit/perception/vision/VisionFixture.h"

namespace splkit::vision {
namespace {

using visiontest::render;
using visiontest::sceneWithBall;
using visiontest::toRobot;
using visiontest::View;

TEST(VisionPipelineTest, FindsTheBallAndTheFieldInARenderedFrame) {
  const CameraRenderer renderer(visiontest::standardField());
  View view;
  view.robot = Eigen::Vector3d(-2.0, 0.0, 0.0);
  const auto frame = render(renderer, sceneWithBall({-0.5, 0.2}), view);
  VisionPipeline pipeline;
  const CameraPercepts p = pipeline.process(frame.view(), frame.robotCamera);
  EXPECT_EQ(p.width, 640);
  EXPECT_EQ(p.height, 480);
  ASSERT_EQ(p.balls.size(), 1u);
  EXPECT_NEAR(p.balls[0].position.x(), 1.5, 0.075);
  EXPECT_NEAR(p.balls[0].position.y(), 0.2, 0.075);
  EXPECT_FALSE(p.fieldBoundary.points.empty());
  EXPECT_FALSE(p.lines.empty());
  // The halfway line is seen 2 m ahead, across the view.
  bool halfway = false;
  for (const auto& l : p.lines) {
    halfway |= std::abs(l.from.x() - 2.0) < 0.15 && std::abs(l.to.x() - 2.0) < 0.15;
  }
  EXPECT_TRUE(halfway);
}

TEST(VisionPipelineTest, TheTrackerCarriesTheBallBetweenDetections) {
  const CameraRenderer renderer(visiontest::standardField());
  View view;
  view.robot = Eigen::Vector3d(-2.0, 0.0, 0.0);
  VisionPipeline pipeline;
  int tracked = 0, found = 0;
  for (int k = 0; k < 12; ++k) {
    const Eigen::Vector2d ball(-0.8 + 0.02 * k, 0.1);
    const auto frame = render(renderer, sceneWithBall(ball), view);
    const CameraPercepts p = pipeline.process(frame.view(), frame.robotCamera);
    if (p.balls.empty()) continue;
    ++found;
    tracked += p.balls[0].tracked ? 1 : 0;
    EXPECT_NEAR((p.balls[0].position - toRobot(view.robot, ball)).norm(), 0.0, 0.1) << "frame " << k;
  }
  EXPECT_EQ(found, 12);
  EXPECT_GT(tracked, 0);   // some frames came from the tracker
  EXPECT_LT(tracked, 12);  // and some from full detections
}

TEST(VisionPipelineTest, BadImagesAreErrors) {
  VisionPipeline pipeline;
  const CameraModel cam = standingCamera(Camera::Top, 640, 480);
  EXPECT_THROW(pipeline.process(YuyvView(), cam), ImageError);
  std::vector<std::uint8_t> small(320 * 240 * 2, 128);
  EXPECT_THROW(pipeline.process(YuyvView(small.data(), 320, 240), cam), ImageError);
  std::vector<std::uint8_t> odd(321 * 240 * 2, 128);
  EXPECT_THROW(pipeline.process(YuyvView(odd.data(), 321, 240), standingCamera(Camera::Top, 320, 240)),
               ImageError);
}

TEST(VisionPipelineTest, NoFieldNoPercepts) {
  // A uniform grey frame: no green peak, so nothing on a field can be reported.
  VisionPipeline pipeline;
  std::vector<std::uint8_t> grey(640 * 480 * 2, 128);
  const CameraPercepts p =
      pipeline.process(YuyvView(grey.data(), 640, 480), standingCamera(Camera::Top, 640, 480));
  EXPECT_TRUE(p.balls.empty());
  EXPECT_TRUE(p.lines.empty());
  EXPECT_TRUE(p.goalPosts.empty());
  EXPECT_TRUE(p.robots.empty());
}

}  // namespace
}  // namespace splkit::vision
