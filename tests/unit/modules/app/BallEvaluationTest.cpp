#include "modules/app/tools/BallEvaluation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <string>

#include "modules/app/tools/BallEvaluationReport.h"

namespace splkit {
namespace {

namespace fs = std::filesystem;

// Three 64x48 pictures told apart by their grey level (what the fake detector reads):
// a.png: a 20 px ball at (20, 20) and a 10 px ball at (45, 25); b.png: a difficult box; c.png: a 10 px
// ball at (55, 35). The fake detector finds both balls of a.png (off by (1, 2) and (-1, 0)) plus a
// duplicate in the first box, two detections in b.png's difficult box, and one false ball in c.png.
constexpr const char* kTinyCoco = R"({
  "images": [{"id": 1, "file_name": "a.png", "width": 64, "height": 48},
             {"id": 2, "file_name": "sub/b.png", "width": 64, "height": 48},
             {"id": 3, "file_name": "c.png", "width": 64, "height": 48}],
  "annotations": [{"id": 1, "image_id": 1, "category_id": 1, "bbox": [10, 10, 20, 20]},
                  {"id": 2, "image_id": 1, "category_id": 1, "bbox": [40, 20, 10, 10]},
                  {"id": 3, "image_id": 2, "category_id": 1, "bbox": [0, 0, 30, 30], "difficult": true},
                  {"id": 4, "image_id": 3, "category_id": 1, "bbox": [50, 30, 10, 10]}],
  "categories": [{"id": 1, "name": "ball"}]
})";

class TinyBallSet : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(::testing::TempDir()) /
           ("splkit_balls_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "sub");
    const std::map<std::string, int> grey = {{"a.png", 40}, {"sub/b.png", 80}, {"c.png", 120}};
    for (const auto& [name, level] : grey)
      ASSERT_TRUE(cv::imwrite((dir_ / name).string(), cv::Mat(48, 64, CV_8UC3, cv::Scalar::all(level))));
    set_ = parseCocoBalls(kTinyCoco, "tiny.json");
  }
  void TearDown() override { fs::remove_all(dir_); }

  static std::vector<BallDetection> fakeDetector(const cv::Mat& bgr) {
    switch (bgr.at<cv::Vec3b>(0, 0)[0]) {
      case 40:
        return {{21, 20, 9, 0.5}, {21, 22, 10, 0.9}, {44, 25, 5, 0.8}};
      case 80:
        return {{5, 5, 4, 0.7}, {6, 6, 4, 0.6}};
      default:
        return {{30, 30, 5, 0.4}};
    }
  }

  fs::path dir_;
  CocoSet set_;
};

TEST_F(TinyBallSet, FiguresFollowTheMatchingRules) {
  const BallEvaluation e = evaluateBalls(set_, dir_.string(), fakeDetector);
  ASSERT_EQ(e.images.size(), 3u);
  EXPECT_EQ(e.balls, 3);  // the difficult box does not count
  EXPECT_EQ(e.ignoredBalls, 1);
  EXPECT_EQ(e.found, 2);
  EXPECT_EQ(e.falsePositives, 2);  // the duplicate in a.png's first box, c.png's false ball
  EXPECT_EQ(e.ignoredDetections, 2);
  EXPECT_DOUBLE_EQ(e.recall, 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(e.precision, 0.5);
  EXPECT_DOUBLE_EQ(e.falsePositivesPerImage, 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(e.meanCentreErrorPx, (std::sqrt(5.0) + 1.0) / 2);
  EXPECT_DOUBLE_EQ(e.maxCentreErrorPx, std::sqrt(5.0));
  EXPECT_GE(e.msPerImage, 0.0);
  EXPECT_GE(e.maxMs, e.msPerImage);
  EXPECT_EQ(e.sizes[0].balls, 2);  // 10 px balls
  EXPECT_EQ(e.sizes[0].found, 1);
  EXPECT_DOUBLE_EQ(e.sizes[0].recall, 0.5);
  EXPECT_EQ(e.sizes[1].balls, 1);  // the 20 px ball
  EXPECT_EQ(e.sizes[1].found, 1);
  EXPECT_EQ(e.sizes[2].balls, 0);
  EXPECT_DOUBLE_EQ(e.sizes[2].recall, 1.0);
}

TEST_F(TinyBallSet, TheMostConfidentDetectionTakesTheBox) {
  const BallEvaluation e = evaluateBalls(set_, dir_.string(), fakeDetector);
  const ImageEvaluation& a = e.images[0];
  // Listed first but less confident: the duplicate.
  EXPECT_EQ(a.verdicts[0], DetectionVerdict::FalsePositive);
  EXPECT_EQ(a.boxOfDetection[0], -1);
  EXPECT_EQ(a.verdicts[1], DetectionVerdict::Found);
  EXPECT_EQ(a.boxOfDetection[1], 0);
  EXPECT_EQ(a.detectionOfBox, (std::vector<int>{1, 2}));
  const ImageEvaluation& b = e.images[1];
  EXPECT_EQ(b.verdicts,
            (std::vector<DetectionVerdict>{DetectionVerdict::Ignored, DetectionVerdict::Ignored}));
  EXPECT_FALSE(b.missed(0));
  const ImageEvaluation& c = e.images[2];
  EXPECT_TRUE(c.missed(0));
}

TEST(BallMatching, NearestCentreWinsAmongBoxesHoldingTheDetection) {
  CocoImage img;
  img.width = 64;
  img.height = 48;
  img.balls = {CocoBox{1, 0, 0, 20, 20}, CocoBox{2, 10, 0, 20, 20}};
  // (18, 10) is in both; nearer the second's centre (20, 10). Then (12, 10) takes the first.
  const ImageEvaluation e = matchBalls(img, {{12, 10, 5, 0.5}, {18, 10, 5, 0.9}});
  EXPECT_EQ(e.boxOfDetection, (std::vector<int>{0, 1}));
  // A counted box is preferred over a difficult one holding the same centre.
  img.balls[1].difficult = true;
  const ImageEvaluation d = matchBalls(img, {{18, 10, 5, 0.9}});
  EXPECT_EQ(d.boxOfDetection, (std::vector<int>{0}));
  EXPECT_EQ(d.verdicts[0], DetectionVerdict::Found);
}

TEST(BallMatching, EmptyFiguresAreOneNotNan) {
  const BallEvaluation e = summarise({});
  EXPECT_EQ(e.recall, 1.0);
  EXPECT_EQ(e.precision, 1.0);
  EXPECT_EQ(e.falsePositivesPerImage, 0.0);
  EXPECT_EQ(e.meanCentreErrorPx, 0.0);
}

TEST_F(TinyBallSet, OnlyAndExceptSelectImagesByName) {
  BallEvaluationOptions only;
  only.only = {"c.png"};
  const BallEvaluation c = evaluateBalls(set_, dir_.string(), fakeDetector, only);
  ASSERT_EQ(c.images.size(), 1u);
  EXPECT_EQ(c.balls, 1);
  EXPECT_EQ(c.found, 0);
  EXPECT_DOUBLE_EQ(c.precision, 0.0);
  BallEvaluationOptions except;
  except.except = {"c.png"};
  const BallEvaluation ab = evaluateBalls(set_, dir_.string(), fakeDetector, except);
  ASSERT_EQ(ab.images.size(), 2u);
  EXPECT_DOUBLE_EQ(ab.recall, 1.0);
  EXPECT_EQ(ab.falsePositives, 1);
  BallEvaluationOptions unknown;
  unknown.only = {"d.png"};
  EXPECT_THROW(evaluateBalls(set_, dir_.string(), fakeDetector, unknown), CocoError);
}

std::string evaluationError(const CocoSet& set, const fs::path& dir, const BallFinder& finder) {
  try {
    evaluateBalls(set, dir.string(), finder);
  } catch (const std::exception& e) {
    return e.what();
  }
  return "(accepted)";
}

TEST_F(TinyBallSet, MissingWrongOrUndetectableImagesNameTheFile) {
  const std::string c = (dir_ / "c.png").string();
  EXPECT_EQ(evaluationError(set_, dir_,
                            [](const cv::Mat&) -> std::vector<BallDetection> {
                              throw std::runtime_error("no such camera");
                            }),
            (dir_ / "a.png").string() + ": no such camera");
  EXPECT_EQ(
      evaluationError(set_, dir_,
                      [](const cv::Mat&) {
                        return std::vector<BallDetection>{{NAN, 1, 1, 1}};
                      }),
      (dir_ / "a.png").string() + ": the ball detector returned a ball with a number that is not finite");
  ASSERT_TRUE(cv::imwrite(c, cv::Mat(24, 32, CV_8UC3, cv::Scalar::all(120))));
  EXPECT_EQ(evaluationError(set_, dir_, fakeDetector), c + ": 32x24, but tiny.json says 64x48");
  fs::remove(c);
  int calls = 0;
  // Checked before the first image is read: the detector never runs.
  EXPECT_EQ(evaluationError(set_, dir_,
                            [&](const cv::Mat& m) {
                              ++calls;
                              return fakeDetector(m);
                            }),
            c + ": no such file (listed in tiny.json)");
  EXPECT_EQ(calls, 0);
}

TEST_F(TinyBallSet, ReportListsMissesAndFalsePositives) {
  const BallEvaluation e = evaluateBalls(set_, dir_.string(), fakeDetector);
  std::ostringstream out;
  printBallEvaluation(out, e, "3 images");
  const std::string text = out.str();
  EXPECT_NE(text.find("3 images: 3 balls (and 1 difficult or crowd, ignored)"), std::string::npos) << text;
  EXPECT_NE(text.find("recall                 0.667  (2 of 3 balls)"), std::string::npos) << text;
  EXPECT_NE(text.find("precision              0.500  (2 of 4 detections)"), std::string::npos) << text;
  EXPECT_NE(text.find("false positives/image  0.667  (2 in 3 images)"), std::string::npos) << text;
  EXPECT_NE(text.find("centre error (px)      1.6 mean, 2.2 max"), std::string::npos) << text;
  EXPECT_NE(text.find("found by size          under 20 px 1/2, 20-40 px 1/1, over 40 px 0/0"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("missed: c.png ball at (55, 35), 10x10 px\n"), std::string::npos) << text;
  EXPECT_NE(text.find("false positive: a.png at (21, 20), r 9.0 px, confidence 0.50\n"), std::string::npos)
      << text;
  EXPECT_NE(text.find("false positive: c.png at (30, 30)"), std::string::npos) << text;

  const nlohmann::json j = ballEvaluationJson(e);
  EXPECT_DOUBLE_EQ(j["recall"].get<double>(), 2.0 / 3.0);
  EXPECT_EQ(j["false_positives"], 2);
  EXPECT_EQ(j["per_image"][2]["missed"][0], nlohmann::json::array({50.0, 30.0, 10.0, 10.0}));
  EXPECT_EQ(j["per_image"][0]["detections"][0]["verdict"], "false_positive");
  EXPECT_EQ(j["sizes"][1]["found"], 1);
}

TEST_F(TinyBallSet, AnnotatedPicturesUseTheColoursOfTheirVerdicts) {
  const BallEvaluation e = evaluateBalls(set_, dir_.string(), fakeDetector);
  const cv::Mat a = annotateBallEvaluation(cv::Mat(48, 64, CV_8UC3, cv::Scalar::all(40)), e.images[0]);
  EXPECT_EQ(a.at<cv::Vec3b>(10, 10), cv::Vec3b(0, 255, 0));  // the found ball's box corner: green
  const cv::Mat c = annotateBallEvaluation(cv::Mat(48, 64, CV_8UC3, cv::Scalar::all(120)), e.images[2]);
  EXPECT_EQ(c.at<cv::Vec3b>(30, 50), cv::Vec3b(0, 255, 255));  // the missed ball's box: yellow
  EXPECT_EQ(c.at<cv::Vec3b>(30, 30), cv::Vec3b(0, 0, 255));    // the false ball's centre mark: red
  EXPECT_EQ(annotatedName("images/x.jpg", false), "x.png");
  EXPECT_EQ(annotatedName("a/b/x.png", true), "a_b_x.png");
}

}  // namespace
}  // namespace splkit
