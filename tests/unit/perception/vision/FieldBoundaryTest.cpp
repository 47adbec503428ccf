#include "perception/vision/FieldBoundary.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>
#include <string>

#include "perception/vision/CameraMounts.h"
#include "tests/support/RealNao.h"

namespace splkit::vision {
namespace {

// A synthetic 640x480 frame: a hall wall above row `edge`, the carpet below it with a line, plus noise.
cv::Mat carpetFrame(int edge, cv::Vec3b carpet = {50, 140, 40}, cv::Vec3b wall = {150, 150, 150}) {
  cv::Mat bgr(480, 640, CV_8UC3, wall);
  cv::rectangle(bgr, cv::Rect(0, edge, 640, 480 - edge), carpet, cv::FILLED);
  cv::line(bgr, {0, edge + 120}, {640, edge + 100}, cv::Scalar(235, 235, 235), 6);
  cv::Mat noise(bgr.size(), CV_16SC3);
  cv::RNG rng(7);
  rng.fill(noise, cv::RNG::NORMAL, 0, 3);
  cv::Mat noisy;
  cv::add(bgr, noise, noisy, cv::noArray(), CV_8UC3);
  return noisy;
}

struct Estimate {
  FieldColour colour;
  FieldBoundaryPercept boundary;
};

Estimate estimate(const cv::Mat& bgr, const CameraModel* camera = nullptr) {
  const std::vector<std::uint8_t> yuyv = yuyvFromBgr(bgr);
  const YuyvView view(yuyv.data(), bgr.cols, bgr.rows);
  Estimate e;
  e.colour = estimateFieldColour(view, camera, {});
  e.boundary = estimateFieldBoundary(view, e.colour, camera);
  return e;
}

TEST(FieldBoundary, FollowsAStraightCarpetEdgeFromEdgeToEdge) {
  const Estimate e = estimate(carpetFrame(200));
  ASSERT_TRUE(e.colour.valid);
  ASSERT_GE(e.boundary.points.size(), 2u);
  EXPECT_EQ(e.boundary.points.front().x(), 0.0);
  EXPECT_EQ(e.boundary.points.back().x(), 640.0);
  for (double u = 0; u <= 640; u += 40)
    EXPECT_NEAR(e.boundary.vAt(u), 200, 3) << u;
}

TEST(FieldBoundary, RobotsInFrontOfTheEdgeDoNotDentIt) {
  cv::Mat bgr = carpetFrame(150);
  // Two robots (white and grey bodies, black feet) standing on the carpet, covering its edge.
  cv::rectangle(bgr, cv::Rect(100, 60, 60, 200), cv::Scalar(230, 230, 230), cv::FILLED);
  cv::rectangle(bgr, cv::Rect(100, 250, 60, 12), cv::Scalar(30, 30, 30), cv::FILLED);
  cv::rectangle(bgr, cv::Rect(400, 20, 90, 330), cv::Scalar(140, 140, 140), cv::FILLED);
  // A ball just below the edge.
  cv::circle(bgr, {300, 165}, 14, cv::Scalar(240, 240, 240), cv::FILLED);
  const Estimate e = estimate(bgr);
  ASSERT_FALSE(e.boundary.points.empty());
  for (double u = 0; u <= 640; u += 20)
    EXPECT_NEAR(e.boundary.vAt(u), 150, 4) << u;
}

TEST(FieldBoundary, IgnoresAGreenBannerBeyondTheWall) {
  cv::Mat bgr = carpetFrame(260);
  // A green banner on the wall over two of the columns, 100 px of grey wall above the carpet.
  cv::rectangle(bgr, cv::Rect(250, 100, 40, 60), cv::Scalar(50, 140, 40), cv::FILLED);
  const Estimate e = estimate(bgr);
  ASSERT_FALSE(e.boundary.points.empty());
  for (double u = 0; u <= 640; u += 20)
    EXPECT_NEAR(e.boundary.vAt(u), 260, 4) << u;
}

TEST(FieldBoundary, CarpetBeyondTheLinesCountsAsField) {
  // The carpet's outer strip beyond a touch line near its edge, and a slanted edge (a convex "^": the
  // field's corner seen from inside).
  cv::Mat bgr(480, 640, CV_8UC3, cv::Scalar(150, 150, 150));
  std::vector<cv::Point> carpet{{0, 240}, {320, 120}, {640, 240}, {640, 480}, {0, 480}};
  cv::fillConvexPoly(bgr, carpet, cv::Scalar(50, 140, 40));
  cv::line(bgr, {0, 270}, {320, 150}, cv::Scalar(235, 235, 235), 5);
  cv::line(bgr, {320, 150}, {640, 270}, cv::Scalar(235, 235, 235), 5);
  const Estimate e = estimate(bgr);
  ASSERT_FALSE(e.boundary.points.empty());
  for (double u = 0; u <= 640; u += 20) {
    const double expected = 120 + 120 * std::abs(u - 320) / 320;
    EXPECT_NEAR(e.boundary.vAt(u), expected, 6) << u;
  }
}

TEST(FieldBoundary, UsesTheCameraToSkipTheSkyButNeedsNone) {
  const CameraModel camera = standingCamera(Camera::Top, 640, 480, 0.0, 0.14);
  const int horizon = static_cast<int>(camera.horizonV(320));
  ASSERT_GT(horizon, 60);
  cv::Mat bgr = carpetFrame(horizon + 20);
  // Green high above the horizon (a banner in the hall): beyond the scan with a camera.
  cv::rectangle(bgr, cv::Rect(0, 0, 640, horizon - 60), cv::Scalar(50, 140, 40), cv::FILLED);
  const Estimate with = estimate(bgr, &camera);
  ASSERT_FALSE(with.boundary.points.empty());
  EXPECT_NEAR(with.boundary.vAt(320), horizon + 20, 3);
  const Estimate without = estimate(carpetFrame(horizon + 20));
  EXPECT_NEAR(without.boundary.vAt(320), horizon + 20, 3);
}

TEST(FieldBoundary, BadInputGivesNoBoundaryAndNoCrash) {
  const auto boundaryOf = [](const cv::Mat& bgr) {
    const Estimate e = estimate(bgr);
    EXPECT_FALSE(e.colour.valid) << bgr.cols << "x" << bgr.rows;
    EXPECT_TRUE(e.boundary.points.empty());
  };
  boundaryOf(cv::Mat(480, 640, CV_8UC3, cv::Scalar(0, 0, 0)));        // all black
  boundaryOf(cv::Mat(480, 640, CV_8UC3, cv::Scalar(255, 255, 255)));  // all white
  boundaryOf(cv::Mat(480, 640, CV_8UC3, cv::Scalar(110, 115, 120)));  // grey floor: no green at all
  boundaryOf(cv::Mat(480, 640, CV_8UC3, cv::Scalar(200, 60, 20)));    // a blue board
  boundaryOf(cv::Mat(2, 4, CV_8UC3, cv::Scalar(50, 140, 40)));        // tiny
  // A valid colour on an image without that colour, or a tiny one: no boundary.
  const Estimate field = estimate(carpetFrame(200));
  ASSERT_TRUE(field.colour.valid);
  std::vector<std::uint8_t> black(640 * 480 * 2, 0);
  for (std::size_t i = 1; i < black.size(); i += 2)
    black[i] = 128;
  EXPECT_TRUE(estimateFieldBoundary(YuyvView(black.data(), 640, 480), field.colour, nullptr).points.empty());
  std::vector<std::uint8_t> tiny(4 * 2 * 2, 100);
  EXPECT_TRUE(estimateFieldBoundary(YuyvView(tiny.data(), 4, 2), field.colour, nullptr).points.empty());
  // Unusable parameters: no boundary rather than a crash.
  FieldBoundaryParameters p;
  p.columns = 0;
  const std::vector<std::uint8_t> yuyv = yuyvFromBgr(carpetFrame(200));
  EXPECT_TRUE(
      estimateFieldBoundary(YuyvView(yuyv.data(), 640, 480), field.colour, nullptr, p).points.empty());
  // An empty view or an odd width is an ImageError, as everywhere in vision.
  EXPECT_THROW(estimateFieldBoundary(YuyvView(), field.colour, nullptr), ImageError);
  EXPECT_THROW(estimateFieldBoundary(YuyvView(tiny.data(), 3, 2), field.colour, nullptr), ImageError);
}

// tests/data/vision/real_boundaries.yaml: one flow-style entry per line (its own simple format, read
// here without a YAML library): the file and either "none" or [[u, v], ...].
struct BoundaryLabel {
  std::string file;
  std::vector<Eigen::Vector2d> points;  // empty: "none", the carpet reaches above the image
};

std::vector<BoundaryLabel> readLabels(const std::string& path) {
  std::ifstream in(path);
  std::vector<BoundaryLabel> labels;
  std::string line;
  while (std::getline(in, line)) {
    const auto f = line.find("file: "), b = line.find("boundary: ");
    if (line.rfind("#", 0) == 0 || f == std::string::npos || b == std::string::npos) continue;
    BoundaryLabel l;
    l.file = line.substr(f + 6, line.find(',', f) - f - 6);
    std::string rest = line.substr(b + 10);
    std::replace_if(
        rest.begin(), rest.end(), [](char c) { return c == '[' || c == ']' || c == ',' || c == '}'; }, ' ');
    std::istringstream nums(rest);
    double u, v;
    while (nums >> u >> v)
      l.points.emplace_back(u, v);
    labels.push_back(l);
  }
  return labels;
}

double labelAt(const std::vector<Eigen::Vector2d>& pts, double u) {
  FieldBoundaryPercept p;
  p.points = pts;
  return p.vAt(u);  // 0 for "none"
}

TEST(FieldBoundary, MatchesTheBoundariesLabelledOnRealImages) {
  SPLKIT_REQUIRE_REAL_NAO(dir);
  const std::vector<BoundaryLabel> labels = readLabels(SPLKIT_TEST_DATA_DIR "/vision/real_boundaries.yaml");
  ASSERT_GE(labels.size(), 12u);
  std::vector<double> errors;
  for (const BoundaryLabel& l : labels) {
    const cv::Mat bgr = cv::imread((dir / l.file).string(), cv::IMREAD_COLOR);
    ASSERT_FALSE(bgr.empty()) << l.file;
    const Estimate e = estimate(bgr);
    ASSERT_TRUE(e.colour.valid) << l.file;
    ASSERT_FALSE(e.boundary.points.empty()) << l.file;
    double sum = 0;
    int n = 0;
    for (double u = 8; u < bgr.cols; u += 16, ++n) {
      errors.push_back(std::abs(e.boundary.vAt(u) - labelAt(l.points, u)));
      sum += errors.back();
    }
    std::printf("  %-60s mean error %5.1f px\n", l.file.c_str(), sum / n);
  }
  double mean = 0;
  for (double x : errors)
    mean += x;
  mean /= errors.size();
  std::sort(errors.begin(), errors.end());
  const double p90 = errors[static_cast<std::size_t>(0.9 * (errors.size() - 1))];
  std::printf("  boundary error over %zu columns: mean %.1f px, 90th percentile %.1f px\n", errors.size(),
              mean, p90);
  // Measured when written (17 images, 40 columns each): mean 12.1 px, 90th percentile 22.2 px; the
  // stand-in it replaces (greenTopBoundary with a default standing pose and the old field colour) had
  // 155 and 374 px. The bounds leave a margin for the labels' own error.
  EXPECT_LT(mean, 16.0);
  EXPECT_LT(p90, 30.0);
}

TEST(FieldBoundary, ACeilingViewHasNoBoundaryAcrossTheImage) {
  SPLKIT_REQUIRE_REAL_NAO(dir);
  // hulks_seg_00170: a fallen robot looking at the hall's ceiling (wood, ducts, lamps): no carpet.
  const cv::Mat bgr = cv::imread((dir / "images/hulks_seg_00170.png").string(), cv::IMREAD_COLOR);
  ASSERT_FALSE(bgr.empty());
  const Estimate e = estimate(bgr);
  if (e.boundary.points.empty()) return;
  // Where a colour is found at all, it covers little: the boundary stays low in most columns.
  int low = 0, n = 0;
  for (double u = 8; u < 640; u += 16, ++n)
    low += e.boundary.vAt(u) > 400;
  EXPECT_GT(low, n / 2);
}

}  // namespace
}  // namespace splkit::vision
