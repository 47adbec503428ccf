#include "modules/app/plot/FieldPlot.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wdeprecated-enum-enum-conversion"
#include <opencv2/imgcodecs.hpp>
#pragma GCC diagnostic pop

namespace splkit {
namespace {

using plot::FieldPath;
using plot::renderFieldPaths;

std::vector<uchar> png(const cv::Mat& img) {
  std::vector<uchar> bytes;
  cv::imencode(".png", img, bytes);
  return bytes;
}

// The pixel under field point (x, y) at `ppm` pixels per metre, as BGR.
cv::Vec3b at(const cv::Mat& img, const FieldDescription& f, double x, double y, int ppm) {
  const int col = int(std::lround(f.carpetLength() * ppm / 2.0 + x * ppm));
  const int row = int(std::lround(f.carpetWidth() * ppm / 2.0 - y * ppm));
  return img.at<cv::Vec3b>(row, col);
}

FieldPath redPath() {
  FieldPath p;
  p.label = "estimate";
  p.rgb = {255, 0, 0};
  p.thickness = 3;
  p.points = {
      {-3.0, -1.0}, {-1.0, -1.0}, {std::numeric_limits<double>::quiet_NaN(), 0.0}, {1.0, -1.0}, {3.0, -1.0}};
  return p;
}

TEST(FieldPlot, SizeFollowsTheCarpetAndTheScale) {
  const FieldDescription f;
  const cv::Mat img = renderFieldPaths(f, {}, 50);
  EXPECT_EQ(img.cols, int(std::lround(f.carpetLength() * 50)));
  EXPECT_EQ(img.rows, int(std::lround(f.carpetWidth() * 50)));
  EXPECT_EQ(img.type(), CV_8UC3);
}

TEST(FieldPlot, TheSameInputGivesTheSameBytes) {
  const FieldDescription f;
  const std::vector<FieldPath> paths{redPath()};
  EXPECT_EQ(png(renderFieldPaths(f, paths)), png(renderFieldPaths(f, paths)));
  EXPECT_NE(png(renderFieldPaths(f, paths)), png(renderFieldPaths(f, {})));
}

TEST(FieldPlot, DrawsTheLinesAndThePathButNotAcrossABreak) {
  const FieldDescription f;
  const int ppm = 60;
  const cv::Mat img = renderFieldPaths(f, {redPath()}, ppm);
  // The halfway line is white paint; the carpet beside it is not.
  const cv::Vec3b halfway = at(img, f, 0.0, 2.0, ppm), carpet = at(img, f, 0.5, 2.0, ppm);
  EXPECT_GT(halfway[0], 230);
  EXPECT_GT(halfway[1], 230);
  EXPECT_LT(carpet[0], 200);
  // The path is red on its segments (BGR: red last)...
  const cv::Vec3b on = at(img, f, -2.0, -1.0, ppm);
  EXPECT_GT(on[2], 200);
  EXPECT_LT(on[1], 60);
  // ...and the NaN point breaks it: nothing is drawn between (-1, -1) and (1, -1) except the halfway line.
  const cv::Vec3b gap = at(img, f, 0.5, -1.0, ppm);
  EXPECT_LT(gap[2], 200);
}

TEST(FieldPlot, RejectsABadScaleOrThickness) {
  const FieldDescription f;
  EXPECT_THROW(renderFieldPaths(f, {}, 5), std::invalid_argument);
  EXPECT_THROW(renderFieldPaths(f, {}, 1000), std::invalid_argument);
  FieldPath p = redPath();
  p.thickness = 0;
  EXPECT_THROW(renderFieldPaths(f, {p}), std::invalid_argument);
  FieldDescription tiny;
  tiny.length = tiny.width = 0.1;
  tiny.border = 0.0;
  EXPECT_THROW(renderFieldPaths(tiny, {}), std::invalid_argument);
}

}  // namespace
}  // namespace splkit
