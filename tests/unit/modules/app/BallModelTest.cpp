// The shipped ball classifier (config/vision/ball_classifier.txt): it loads, it scores the held-back
// real images as its training record says, and with it the detector finds balls in real images. That the
// training command reproduces its bytes is the CTest vision.ball_model_reproducible.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "framework/Config.h"
#include "modules/app/tools/BallEvaluation.h"
#include "modules/app/tools/CocoAnnotations.h"
#include "modules/app/tools/ImageInput.h"
#include "modules/app/tools/VisionTool.h"
#include "modules/assembly/RobotModels.h"
#include "perception/vision/BallPatch.h"
#include "perception/vision/BallRefinement.h"
#include "tests/support/RealNao.h"
#include "tests/unit/perception/vision/VisionFixture.h"

namespace splkit {
namespace {

const std::filesystem::path kVision = std::filesystem::path(SPLKIT_CONFIG_DIR) / "vision";

TEST(BallModel, TheShippedModelLoads) {
  const vision::BallClassifier c = loadBallClassifier((kVision / "ball_classifier.txt").string());
  EXPECT_TRUE(c.loaded());
  for (const vision::Mlp& m : c.members())
    EXPECT_EQ(m.inputs, vision::kPatchFeatures);
}

TEST(BallModel, ScoresTheHeldBackImagesAsRecorded) {
  SPLKIT_REQUIRE_REAL_NAO(dir);
  const ConfigNode held =
      Config::loadFile((kVision / "ball_classifier_record.yaml").string()).root()["held_back"];
  BallEvaluationOptions only;
  only.only = readHeldBackList((kVision / "real_nao_split.yaml").string());
  const BallEvaluation e =
      evaluateBalls(readCocoBalls((dir / "annotations.json").string()), dir.string(),
                    poseFreeBallFinder((kVision / "ball_classifier.txt").string()), only);
  EXPECT_EQ(static_cast<int>(e.images.size()), held["images"].as<int>());
  EXPECT_EQ(e.balls, held["balls"].as<int>());
  EXPECT_EQ(e.found, held["found"].as<int>());
  EXPECT_EQ(e.falsePositives, held["false_positives"].as<int>());
}

// The detector without a pose on real pictures it was trained on: a close ball in the bottom camera
// beside the robot's own feet (rUNSWift) and a ball in a dim 2015 hall (HTWK) are found; line fragments
// and an empty carpet (HULKs 00330, 00104) give nothing.
TEST(BallModel, FindsBallsInRealImagesAndNothingOnLines) {
  SPLKIT_REQUIRE_REAL_NAO(dir);
  const BallFinder finder = poseFreeBallFinder((kVision / "ball_classifier.txt").string());
  const struct {
    const char* file;
    double u, v;
  } balls[] = {{"images/runswift2019_Image1.jpg", 351, 231},
               {"images/htwk_ChinaTest2015GAB03B_AnyBallTest3_00051659_U.png", 281.5, 249.5}};
  for (const auto& b : balls) {
    const auto found = finder(loadVisionImage((dir / b.file).string(), "").bgr);
    ASSERT_FALSE(found.empty()) << b.file;
    EXPECT_LT(std::hypot(found[0].u - b.u, found[0].v - b.v), 15.0) << b.file;
  }
  for (const char* file : {"images/hulks_seg_00330.png", "images/hulks_seg_00104.png"})
    EXPECT_TRUE(finder(loadVisionImage((dir / file).string(), "").bgr).empty()) << file;
}

// A candidate a fifth of a radius beside a rendered ball and a size step too large, as the coarse
// candidate grid gives them: refined by the shipped model it moves onto the ball and scores higher; with
// the gate above 1 it is left where it was.
TEST(BallModel, RefiningACandidateMovesItOntoTheBall) {
  const vision::BallClassifier model = loadBallClassifier((kVision / "ball_classifier.txt").string());
  const CameraRenderer renderer(visiontest::standardField());
  visiontest::View view;
  view.robot = Eigen::Vector3d(-2.0, 0.0, 0.0);
  const Eigen::Vector2d ball(0.0, 0.2);  // 2 m ahead
  const visiontest::Frame frame = visiontest::render(renderer, visiontest::sceneWithBall(ball), view, {});
  const Eigen::Vector2d g = visiontest::toRobot(view.robot, ball);
  const Eigen::Vector2d pixel = *frame.robotCamera.pointToPixel({g.x(), g.y(), 0.05});
  const double radius = frame.robotCamera.sphereRadiusPixels(g, 0.05);
  const vision::BallCandidate off{pixel + Eigen::Vector2d(0.2 * radius, -0.2 * radius), 1.25 * radius, 1.0};
  const auto kept = vision::judgeCandidates(frame.view(), model, {off}, 2.0);
  ASSERT_EQ(kept.size(), 1u);
  EXPECT_EQ(kept[0].window.centre, off.centre);
  EXPECT_EQ(kept[0].window.radius, off.radius);
  const auto moved = vision::judgeCandidates(frame.view(), model, {off}, 0.0);
  ASSERT_EQ(moved.size(), 1u);
  EXPECT_GT(moved[0].probability, kept[0].probability);
  EXPECT_LT((moved[0].window.centre - pixel).norm(), (off.centre - pixel).norm());
  EXPECT_LT(std::abs(moved[0].window.radius - radius), std::abs(off.radius - radius));
}

}  // namespace
}  // namespace splkit
