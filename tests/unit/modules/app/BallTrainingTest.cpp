// The training's hard-negative mining (BallTraining.h) on a rendered frame with one ball, judged by the
// shipped classifier: what it mines is never the ball it was told about.

#include "modules/app/tools/BallTraining.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "modules/assembly/RobotModels.h"
#include "tests/unit/perception/vision/VisionFixture.h"

namespace splkit {
namespace {

struct MiningFrame {
  visiontest::Frame frame;
  cv::Rect2d ballBox;
};

MiningFrame frameWithABall() {
  static const CameraRenderer renderer(visiontest::standardField());
  visiontest::View view;
  view.robot = Eigen::Vector3d(-2.0, 0.0, 0.0);
  const Eigen::Vector2d ball(-0.5, 0.3);  // 1.5 m ahead
  MiningFrame m;
  m.frame = visiontest::render(renderer, visiontest::sceneWithBall(ball), view, {});
  const Eigen::Vector2d g = visiontest::toRobot(view.robot, ball);
  const Eigen::Vector2d px = *m.frame.robotCamera.pointToPixel({g.x(), g.y(), 0.05});
  const double r = m.frame.robotCamera.sphereRadiusPixels(g, 0.05);
  m.ballBox = cv::Rect2d(px.x() - r, px.y() - r, 2 * r, 2 * r);
  return m;
}

vision::BallClassifier shippedModel() {
  return loadBallClassifier(
      (std::filesystem::path(SPLKIT_CONFIG_DIR) / "vision" / "ball_classifier.txt").string());
}

TEST(BallTraining, MinedWindowsAreNegativesAndNeverTheKnownBall) {
  const MiningFrame m = frameWithABall();
  const vision::BallClassifier model = shippedModel();
  BallTrainingOptions o;
  o.miningGate = 0.0;  // every candidate's best window, whatever it scores
  LabelledImage told;
  told.balls.push_back(m.ballBox);
  Random rng(1);
  PatchSet withBall;
  const int mined = addImageHardNegatives(m.frame.view(), told, model, o, rng, withBall);
  EXPECT_GT(mined, 0);
  EXPECT_TRUE(std::all_of(withBall.y.begin(), withBall.y.end(), [](std::uint8_t y) { return y == 0; }));
  EXPECT_EQ(withBall.minedNegatives, static_cast<int>(withBall.size()));
  EXPECT_EQ(withBall.renderedNegatives, withBall.minedNegatives);  // not added as real
  // Not told about the ball, the windows on it are mined too.
  PatchSet blind;
  Random rng2(1);
  EXPECT_GT(addImageHardNegatives(m.frame.view(), LabelledImage{}, model, o, rng2, blind), mined);
  // A gate above every probability mines nothing.
  o.miningGate = 1.5;
  PatchSet none;
  EXPECT_EQ(addImageHardNegatives(m.frame.view(), told, model, o, rng, none), 0);
  EXPECT_EQ(none.size(), 0u);
}

TEST(BallTraining, ACandidateIsTheBallWhenItsCentreIsInTheBoxAndItsSizeClose) {
  const cv::Rect2d box(100, 100, 20, 20);  // radius 10
  EXPECT_TRUE(candidateIsBall(box, 110, 110, 10));
  EXPECT_TRUE(candidateIsBall(box, 101, 119, 15));
  EXPECT_FALSE(candidateIsBall(box, 99, 110, 10));   // centre outside
  EXPECT_FALSE(candidateIsBall(box, 110, 110, 17));  // more than 1.6 times the box's radius
  EXPECT_FALSE(candidateIsBall(box, 110, 110, 6));   // less than 1/1.6 of it
}

}  // namespace
}  // namespace splkit
