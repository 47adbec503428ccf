#include <gtest/gtest.h>

#include "perception/vision/BallDetector.h"
#include "perception/vision/FieldColour.h"
#include "tests/unit/perception/vision/VisionFixture.h"

namespace splkit::vision {
namespace {

// A robot at (-2, 0) looking along +x at a ball that rolls sideways.
class BallTrackerRendered : public ::testing::Test {
 protected:
  BallTrackerRendered() : renderer_(visiontest::standardField()) {
    view_.robot = Eigen::Vector3d(-2.0, 0.0, 0.0);
  }

  // One frame with the ball at `field` (or none), run through the tracker.
  std::vector<BallPercept> step(BallTracker& tracker, const Eigen::Vector2d* field, int seed) {
    RenderScene scene;
    scene.field = &visiontest::standardField();
    if (field) scene = visiontest::sceneWithBall(*field);
    ImagingSettings imaging;
    imaging.seed = static_cast<std::uint64_t>(seed);
    frame_ = visiontest::render(renderer_, scene, view_, imaging);
    const FieldColour colour = estimateFieldColour(frame_.view(), frame_.robotCamera, FieldColourParameters{},
                                                   previous_.valid ? &previous_ : nullptr);
    previous_ = colour;
    return tracker.update(frame_.view(), frame_.robotCamera, colour, {}, detector_);
  }

  CameraRenderer renderer_;
  visiontest::View view_;
  visiontest::Frame frame_;
  FieldColour previous_;
  BallDetector detector_;
};

TEST_F(BallTrackerRendered, FollowsAMovingBallAndRedetectsEveryInterval) {
  BallParameters params;
  params.redetectInterval = 4;
  BallTracker tracker(params);
  EXPECT_FALSE(tracker.tracking());
  int trackedFrames = 0;
  for (int i = 0; i < 12; ++i) {
    // 1 cm per frame across the view 2.2 m ahead: about 2.5 pixels per frame.
    const Eigen::Vector2d field(0.2, -0.15 + 0.01 * i);
    const auto balls = step(tracker, &field, i + 1);
    ASSERT_EQ(balls.size(), 1u) << "frame " << i;
    const Eigen::Vector2d truth = visiontest::toRobot(view_.robot, field);
    EXPECT_LT((balls.front().position - truth).norm(), 0.05 * truth.norm()) << "frame " << i;
    // Full detections in frames 0, 4, 8; the tracker in between.
    EXPECT_EQ(balls.front().tracked, i % 4 != 0) << "frame " << i;
    trackedFrames += balls.front().tracked;
    EXPECT_TRUE(tracker.tracking());
  }
  EXPECT_EQ(trackedFrames, 9);
}

TEST_F(BallTrackerRendered, DropsTheTrackWhenTheBallDisappears) {
  BallTracker tracker;
  const Eigen::Vector2d field(0.0, 0.2);
  ASSERT_EQ(step(tracker, &field, 1).size(), 1u);
  ASSERT_TRUE(step(tracker, &field, 2).front().tracked);
  // Gone (picked up): the patch no longer looks like the ball, and the re-detection finds nothing.
  EXPECT_TRUE(step(tracker, nullptr, 3).empty());
  EXPECT_FALSE(tracker.tracking());
  // Back: found by a full detection.
  const auto again = step(tracker, &field, 4);
  ASSERT_EQ(again.size(), 1u);
  EXPECT_FALSE(again.front().tracked);
}

TEST_F(BallTrackerRendered, ResetForgetsTheTrack) {
  BallTracker tracker;
  const Eigen::Vector2d field(0.0, 0.2);
  ASSERT_EQ(step(tracker, &field, 1).size(), 1u);
  EXPECT_TRUE(tracker.tracking());
  tracker.reset();
  EXPECT_FALSE(tracker.tracking());
  const auto balls = step(tracker, &field, 2);
  ASSERT_EQ(balls.size(), 1u);
  EXPECT_FALSE(balls.front().tracked);
}

TEST_F(BallTrackerRendered, BadInputIsAnError) {
  BallTracker tracker;
  FieldColour colour;
  colour.valid = true;
  const CameraModel camera = standingCamera(Camera::Top, 640, 480);
  EXPECT_THROW(tracker.update(YuyvView(), camera, colour, {}, detector_), ImageError);
  std::vector<std::uint8_t> small(320 * 240 * 2, 128);
  EXPECT_THROW(tracker.update(YuyvView(small.data(), 320, 240), camera, colour, {}, detector_), ImageError);
}

}  // namespace
}  // namespace splkit::vision
