#include "modules/app/plot/Plot.h"

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wdeprecated-enum-enum-conversion"
#include <opencv2/imgcodecs.hpp>
#pragma GCC diagnostic pop

using namespace splkit::plot;
namespace fs = std::filesystem;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// Charts go through the PNG file and back, so the tests see what a reader of the file sees.
class PlotTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::string name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    dir_ = fs::temp_directory_path() / ("splkit-plot-test-" + std::to_string(::getpid()) + "-" + name);
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  cv::Mat writeAndRead(const Chart& c, int width = 960, int height = 540) {
    const fs::path p = dir_ / "chart.png";
    writeChart(p, c, width, height);
    cv::Mat img = cv::imread(p.string(), cv::IMREAD_COLOR);
    EXPECT_FALSE(img.empty()) << p;
    return img;
  }

  fs::path dir_;
};

bool near(const cv::Vec3b& bgr, const Rgb& c, int tolerance) {
  return std::abs(bgr[2] - c[0]) <= tolerance && std::abs(bgr[1] - c[1]) <= tolerance &&
         std::abs(bgr[0] - c[2]) <= tolerance;
}

// Anti-aliased edges blend into the background, so a line "is there" when a pixel within a small
// neighbourhood has its colour.
bool hasColour(const cv::Mat& img, cv::Point p, const Rgb& c, int radius = 1, int tolerance = 10) {
  for (int dy = -radius; dy <= radius; ++dy)
    for (int dx = -radius; dx <= radius; ++dx) {
      const cv::Point q(p.x + dx, p.y + dy);
      if (q.x >= 0 && q.y >= 0 && q.x < img.cols && q.y < img.rows &&
          near(img.at<cv::Vec3b>(q), c, tolerance))
        return true;
    }
  return false;
}

int countColour(const cv::Mat& img, cv::Rect r, const Rgb& c, int tolerance = 10) {
  r &= cv::Rect(0, 0, img.cols, img.rows);
  int n = 0;
  for (int y = r.y; y < r.y + r.height; ++y)
    for (int x = r.x; x < r.x + r.width; ++x)
      if (near(img.at<cv::Vec3b>(y, x), c, tolerance)) ++n;
  return n;
}

std::string readBytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

Series line(std::string label, std::vector<double> x, std::vector<double> y, int thickness = 6) {
  Series s;
  s.label = std::move(label);
  s.x = std::move(x);
  s.y = std::move(y);
  s.thickness = thickness;
  return s;
}

}  // namespace

TEST(PlotTicks, AreMultiplesOfOneTwoOrFive) {
  EXPECT_EQ(niceTicks(0, 60, 7), (std::vector<double>{0, 10, 20, 30, 40, 50, 60}));
  EXPECT_EQ(niceTicks(-3.7, 12.2, 8), (std::vector<double>{-2, 0, 2, 4, 6, 8, 10, 12}));
  EXPECT_EQ(niceTicks(0, 1, 5), (std::vector<double>{0, 0.5, 1}));
  EXPECT_EQ(niceTicks(0, 1, 6), (std::vector<double>{0, 0.2, 0.4, 0.6, 0.8, 1}));
  EXPECT_EQ(niceTicks(0.1, 0.35, 4), (std::vector<double>{0.1, 0.2, 0.3}));
  for (const auto& [lo, hi] : {std::pair{-0.0031, 0.0172}, {1e5, 1.7e6}, {37.2, 37.9}}) {
    const std::vector<double> t = niceTicks(lo, hi, 6);
    ASSERT_GE(t.size(), 2u) << lo << ".." << hi;
    EXPECT_LE(t.size(), 6u);
    const double step = t[1] - t[0];
    const double mantissa = step / std::pow(10.0, std::floor(std::log10(step)));
    EXPECT_TRUE(std::fabs(mantissa - 1) < 1e-9 || std::fabs(mantissa - 2) < 1e-9 ||
                std::fabs(mantissa - 5) < 1e-9)
        << step;
    EXPECT_GE(t.front(), lo);
    EXPECT_LE(t.back(), hi);
  }
  EXPECT_TRUE(niceTicks(1, 1, 5).empty());
  EXPECT_TRUE(niceTicks(2, 1, 5).empty());
  EXPECT_TRUE(niceTicks(kNaN, 1, 5).empty());
  EXPECT_LE(niceTicks(0, 1e-310, 5).size(), 5u) << "denormal spans end";
  EXPECT_LE(niceTicks(-1e308, 1e308, 5).size(), 5u);
}

TEST_F(PlotTest, SeriesLandWhereTheFrameMapsThem) {
  Chart c;
  c.title = "mapping";
  c.series = {line("rising", {0, 10}, {0, 20}), line("falling", {0, 10}, {20, 0})};
  const cv::Mat img = writeAndRead(c);
  ASSERT_EQ(img.size(), cv::Size(960, 540));
  const Frame f = frameFor(c, img.size());
  EXPECT_LE(f.x0, 0);
  EXPECT_GE(f.x1, 10);
  EXPECT_LT(f.y0, 0);
  EXPECT_GT(f.y1, 20);
  EXPECT_TRUE((cv::Rect(0, 0, img.cols, img.rows) & f.area) == f.area);
  // y grows upwards, x to the right, and the range spans the whole area.
  EXPECT_EQ(f.toPixel(f.x0, f.y0), cv::Point(f.area.x, f.area.y + f.area.height - 1));
  EXPECT_EQ(f.toPixel(f.x1, f.y1), cv::Point(f.area.x + f.area.width - 1, f.area.y));
  // Points between the samples: the line is interpolated, not just its vertices.
  for (double x : {1.5, 3.0, 7.5}) {
    EXPECT_TRUE(hasColour(img, f.toPixel(x, 2 * x), paletteColor(0))) << "rising at " << x;
    EXPECT_TRUE(hasColour(img, f.toPixel(x, 20 - 2 * x), paletteColor(1))) << "falling at " << x;
    EXPECT_FALSE(hasColour(img, f.toPixel(x, 2 * x + 3), paletteColor(0), 1, 40)) << "off the line at " << x;
  }
  EXPECT_NE(paletteColor(0), paletteColor(1));
}

// Thousands of samples per pixel column are thinned before drawing; the curve must keep its shape.
TEST_F(PlotTest, DenseSeriesKeepsItsShape) {
  Series s = line("dense", {}, {}, 3);
  for (int i = 0; i <= 20000; ++i) {
    s.x.push_back(i * 1e-4 * 6.283185307179586);
    s.y.push_back(std::sin(s.x.back()));
  }
  Chart c;
  c.series = {s};
  const cv::Mat img = writeAndRead(c);
  const Frame f = frameFor(c, img.size());
  int missed = 0;
  for (double x = 0; x <= 6.28; x += 0.01)
    missed += !hasColour(img, f.toPixel(x, std::sin(x)), paletteColor(0));
  EXPECT_EQ(missed, 0);
  EXPECT_FALSE(hasColour(img, f.toPixel(1.5707963, 0.9), paletteColor(0), 1, 40));
}

TEST_F(PlotTest, GivenColourIsUsed) {
  Chart c;
  c.series = {line("mine", {0, 1}, {0, 1})};
  c.series[0].rgb = Rgb{200, 30, 40};
  const cv::Mat img = writeAndRead(c);
  const Frame f = frameFor(c, img.size());
  EXPECT_EQ(colorOf(c, 0), (Rgb{200, 30, 40}));
  EXPECT_TRUE(hasColour(img, f.toPixel(0.5, 0.5), Rgb{200, 30, 40}));
  EXPECT_FALSE(hasColour(img, f.toPixel(0.5, 0.5), paletteColor(0), 1, 40));
}

TEST_F(PlotTest, StepsHoldTheValueUntilTheNextSample) {
  Chart c;
  c.series = {line("state", {0, 1, 2}, {0, 10, 0})};
  c.series[0].steps = true;
  cv::Mat img = writeAndRead(c);
  Frame f = frameFor(c, img.size());
  EXPECT_TRUE(hasColour(img, f.toPixel(0.5, 0), paletteColor(0)));
  EXPECT_TRUE(hasColour(img, f.toPixel(1.5, 10), paletteColor(0)));
  EXPECT_TRUE(hasColour(img, f.toPixel(1, 5), paletteColor(0)));  // the jump
  EXPECT_FALSE(hasColour(img, f.toPixel(0.5, 5), paletteColor(0), 1, 40));

  c.series[0].steps = false;
  img = writeAndRead(c);
  f = frameFor(c, img.size());
  EXPECT_TRUE(hasColour(img, f.toPixel(0.5, 5), paletteColor(0)));
  EXPECT_FALSE(hasColour(img, f.toPixel(1.5, 10), paletteColor(0), 1, 40));
}

TEST_F(PlotTest, NonFinitePointsBreakTheLine) {
  for (const double bad : {kNaN, kInf, -kInf}) {
    Chart c;
    c.series = {line("gappy", {0, 1, 2, 3, 4}, {1, 1, bad, 1, 1}), line("x gap", {0, kNaN, 4}, {3, 3, 3})};
    const cv::Mat img = writeAndRead(c);
    const Frame f = frameFor(c, img.size());
    EXPECT_LT(f.y1, 10) << "the bad point must not stretch the axis";
    EXPECT_TRUE(hasColour(img, f.toPixel(0.5, 1), paletteColor(0))) << bad;
    EXPECT_TRUE(hasColour(img, f.toPixel(3.5, 1), paletteColor(0))) << bad;
    EXPECT_FALSE(hasColour(img, f.toPixel(2, 1), paletteColor(0), 2, 40)) << bad;
    // Both remaining samples of the second series are alone between breaks: dots, no line.
    EXPECT_TRUE(hasColour(img, f.toPixel(0, 3), paletteColor(1), 2)) << bad;
    EXPECT_FALSE(hasColour(img, f.toPixel(2, 3), paletteColor(1), 2, 40)) << bad;
  }
  Chart allBad;
  allBad.series = {line("nothing", {kNaN, 1}, {2, kInf})};
  EXPECT_EQ(writeAndRead(allBad).size(), cv::Size(960, 540));
}

TEST_F(PlotTest, SinglePointAndConstantSeriesGetARange) {
  Chart one;
  one.series = {line("alone", {5}, {3})};
  cv::Mat img = writeAndRead(one);
  Frame f = frameFor(one, img.size());
  EXPECT_LT(f.x0, 5);
  EXPECT_GT(f.x1, 5);
  EXPECT_LT(f.y0, 3);
  EXPECT_GT(f.y1, 3);
  EXPECT_TRUE(hasColour(img, f.toPixel(5, 3), paletteColor(0)));

  Chart flat;
  flat.series = {line("flat", {0, 10}, {0, 0})};
  img = writeAndRead(flat);
  f = frameFor(flat, img.size());
  EXPECT_LT(f.y0, 0);
  EXPECT_GT(f.y1, 0);
  EXPECT_GE(f.yTicks.size(), 2u);
  EXPECT_TRUE(hasColour(img, f.toPixel(5, 0), paletteColor(0)));
  EXPECT_NEAR(f.toPixel(5, 0).y, f.area.y + f.area.height / 2, 2);
}

TEST_F(PlotTest, EmptyChartIsStillAChart) {
  Chart c;
  c.title = "nothing yet";
  c.xLabel = "time (s)";
  c.yLabel = "value";
  const cv::Mat img = writeAndRead(c, 640, 400);
  EXPECT_EQ(img.size(), cv::Size(640, 400));
  const Frame f = frameFor(c, img.size());
  EXPECT_EQ(f.x0, 0);
  EXPECT_EQ(f.x1, 1);
  EXPECT_FALSE(f.xTicks.empty());
  EXPECT_FALSE(f.yTicks.empty());
  // Mostly white, with dark text somewhere (title, labels).
  EXPECT_GT(countColour(img, f.area, Rgb{255, 255, 255}, 0), f.area.area() / 2);
  EXPECT_GT(countColour(img, cv::Rect(0, 0, img.cols, f.area.y), Rgb{30, 30, 30}, 40), 20);
}

TEST_F(PlotTest, MismatchedSeriesThrowsNamingIt) {
  Chart c;
  c.title = "energy";
  c.series = {line("robot 1", {0, 1}, {0, 1}), line("robot 3", {0, 1, 2}, {0, 1})};
  try {
    frameFor(c, {960, 540});
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("robot 3"), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).find("robot 1"), std::string::npos) << e.what();
  }
  const fs::path p = dir_ / "bad.png";
  EXPECT_THROW(writeChart(p, c), std::invalid_argument);
  EXPECT_FALSE(fs::exists(p));
}

TEST_F(PlotTest, BadArgumentsAreRejected) {
  Chart c;
  c.series = {line("a", {0, 1}, {0, 1})};
  c.yRange = std::pair{1.0, 0.0};
  EXPECT_THROW(frameFor(c, {960, 540}), std::invalid_argument);
  c.yRange = std::pair{0.0, kInf};
  EXPECT_THROW(frameFor(c, {960, 540}), std::invalid_argument);
  c.yRange.reset();
  EXPECT_THROW(frameFor(c, {100, 80}), std::invalid_argument);
  c.series[0].thickness = 0;
  EXPECT_THROW(frameFor(c, {960, 540}), std::invalid_argument);
  c.series[0].thickness = 2;
  EXPECT_THROW(writeCharts(dir_ / "g.png", {c}, 0), std::invalid_argument);
  Chart huge;
  huge.series = {line("huge", {0, 1}, {-1e308, 1e308})};
  EXPECT_THROW(frameFor(huge, {960, 540}), std::invalid_argument);
  EXPECT_NO_THROW(frameFor(c, {960, 540}));
}

TEST_F(PlotTest, UnwritablePathThrowsNamingIt) {
  Chart c;
  c.series = {line("a", {0, 1}, {0, 1})};
  const fs::path p = dir_ / "no-such-folder" / "chart.png";
  try {
    writeChart(p, c);
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(p.string()), std::string::npos) << e.what();
  }
  try {
    writeBars(p, "bars", "v", {{"a", 1}});
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(p.string()), std::string::npos) << e.what();
  }
  EXPECT_THROW(writeChart(dir_ / "chart.jpg", c), std::invalid_argument);
  EXPECT_NO_THROW(writeChart(dir_ / "CHART.PNG", c));
}

TEST_F(PlotTest, SameInputGivesTheSameBytes) {
  Chart c;
  c.title = "time left";
  c.xLabel = "time (s)";
  c.yLabel = "s";
  c.markers = {{2.5, "failure"}, {2.6, "re-award"}};
  for (int r = 0; r < 4; ++r) {
    Series s = line("robot " + std::to_string(r), {}, {}, 2);
    for (int i = 0; i < 50; ++i) {
      s.x.push_back(i * 0.1);
      s.y.push_back(std::sin(i * 0.2 + r) * (r + 1));
    }
    c.series.push_back(s);
  }
  writeChart(dir_ / "a.png", c);
  writeChart(dir_ / "b.png", c);
  const std::string a = readBytes(dir_ / "a.png");
  ASSERT_GT(a.size(), 8u);
  EXPECT_EQ(a.substr(1, 3), "PNG");
  EXPECT_EQ(a, readBytes(dir_ / "b.png"));
  c.series[2].y[20] += 1;
  writeChart(dir_ / "c.png", c);
  EXPECT_NE(a, readBytes(dir_ / "c.png"));
}

TEST_F(PlotTest, FixedRangeClipsAndKeepsItsTicks) {
  Chart c;
  c.yRange = std::pair{0.0, 1.0};
  c.series = {line("spike", {0, 1, 2}, {0.5, 50, 0.5})};
  const cv::Mat img = writeAndRead(c);
  const Frame f = frameFor(c, img.size());
  EXPECT_LE(f.y0, 0);
  EXPECT_GE(f.y1, 1);
  EXPECT_LT(f.y1 - f.y0, 1.2);
  EXPECT_DOUBLE_EQ(f.yTicks.front(), 0);
  EXPECT_DOUBLE_EQ(f.yTicks.back(), 1);
  EXPECT_TRUE(hasColour(img, f.toPixel(0.005, 0.5 + 0.005 * 49.5), paletteColor(0)));
  EXPECT_EQ(countColour(img, cv::Rect(0, 0, img.cols, f.area.y - 3), paletteColor(0), 40), 0);
}

TEST_F(PlotTest, LegendShowsEverySeriesColour) {
  Chart c;
  for (int i = 0; i < 5; ++i)
    c.series.push_back(line("robot " + std::to_string(i + 1), {0, 1}, {double(i), double(i)}, 3));
  const cv::Mat img = writeAndRead(c);
  const Frame f = frameFor(c, img.size());
  const cv::Rect legend(f.area.x + f.area.width + 2, 0, img.cols - f.area.x - f.area.width - 2, img.rows);
  ASSERT_GT(legend.width, 40);
  for (std::size_t i = 0; i < c.series.size(); ++i)
    EXPECT_GT(countColour(img, legend, paletteColor(i)), 20) << c.series[i].label;
  EXPECT_EQ(countColour(img, legend, paletteColor(6)), 0) << "a colour no series uses";
}

TEST_F(PlotTest, MarkersDrawDashedLines) {
  Chart c;
  c.series = {line("a", {0, 10}, {0, 0})};
  c.markers = {{4, "failure"}, {4.2, "re-award"}, {kNaN, "ignored"}};
  const cv::Mat img = writeAndRead(c);
  const Frame f = frameFor(c, img.size());
  const int x = f.toPixel(4, 0).x;
  int dark = 0, light = 0;
  for (int y = f.area.y + f.area.height / 2; y < f.area.y + f.area.height - 20; ++y) {
    const cv::Vec3b p = img.at<cv::Vec3b>(y, x);
    (p[0] < 160 ? dark : light) += 1;
  }
  EXPECT_GT(dark, 10);
  EXPECT_GT(light, 10) << "dashed, not solid";
  EXPECT_EQ(img.at<cv::Vec3b>(f.toPixel(7.3, -0.55)), cv::Vec3b(255, 255, 255)) << "away from lines";
}

TEST_F(PlotTest, GridPlacesPanelsInRows) {
  std::vector<Chart> charts(3);
  for (int i = 0; i < 3; ++i) {
    charts[i].title = "panel " + std::to_string(i);
    charts[i].series = {line("s", {0, 1}, {0, 1})};
    charts[i].series[0].rgb = paletteColor(i);
  }
  const fs::path p = dir_ / "grid.png";
  writeCharts(p, charts, 2, 500, 300);
  const cv::Mat img = cv::imread(p.string(), cv::IMREAD_COLOR);
  ASSERT_EQ(img.size(), cv::Size(1000, 600));
  const Frame f = frameFor(charts[2], {500, 300});
  const cv::Point inPanel2 = f.toPixel(0.5, 0.5) + cv::Point(0, 300);
  EXPECT_TRUE(hasColour(img, inPanel2, paletteColor(2)));
  EXPECT_FALSE(hasColour(img, inPanel2, paletteColor(0), 1, 40));
  EXPECT_TRUE(hasColour(img, f.toPixel(0.5, 0.5) + cv::Point(500, 0), paletteColor(1)));
  EXPECT_EQ(countColour(img, cv::Rect(500, 300, 500, 300), Rgb{255, 255, 255}, 0), 500 * 300)
      << "unused cell";

  writeCharts(dir_ / "none.png", {}, 3, 500, 300);
  EXPECT_EQ(cv::imread((dir_ / "none.png").string()).size(), cv::Size(500, 300));
  writeCharts(dir_ / "wide.png", charts, 10, 500, 300);
  EXPECT_EQ(cv::imread((dir_ / "wide.png").string()).size(), cv::Size(1500, 300));
}

TEST_F(PlotTest, BarsReachTheirValues) {
  const std::vector<Bar> bars{{"robot 1", 2}, {"robot 2", kNaN}, {"robot 3", -1}, {"robot 4", 0.5}};
  const fs::path p = dir_ / "bars.png";
  writeBars(p, "fitness", "fitness", bars);
  const cv::Mat img = cv::imread(p.string(), cv::IMREAD_COLOR);
  ASSERT_EQ(img.size(), cv::Size(720, 480));
  const Frame f = frameForBars("fitness", "fitness", bars, img.size());
  EXPECT_LE(f.y0, -1);
  EXPECT_GE(f.y1, 2);
  EXPECT_EQ(f.xTicks, (std::vector<double>{0, 1, 2, 3}));
  EXPECT_TRUE(hasColour(img, f.toPixel(0, 1), paletteColor(0), 0, 0));
  EXPECT_TRUE(hasColour(img, f.toPixel(0, 1.9), paletteColor(0), 0, 0));
  EXPECT_FALSE(hasColour(img, f.toPixel(0, 2.2), paletteColor(0), 1, 40));
  EXPECT_TRUE(hasColour(img, f.toPixel(2, -0.5), paletteColor(2), 0, 0));
  EXPECT_FALSE(hasColour(img, f.toPixel(1, 0.5), paletteColor(1), 2, 40)) << "no bar for NaN";
  EXPECT_TRUE(hasColour(img, f.toPixel(3, 0.25), paletteColor(3), 0, 0));
  EXPECT_FALSE(hasColour(img, f.toPixel(3, 0.7), paletteColor(3), 1, 40));

  writeBars(dir_ / "empty.png", "", "", {});
  EXPECT_EQ(cv::imread((dir_ / "empty.png").string()).size(), cv::Size(720, 480));
}

TEST_F(PlotTest, OutOfRangeValuesDoNotBreakDrawing) {
  Chart c;
  c.yRange = std::pair{0.0, 1.0};
  c.series = {line("wild", {0, 1, 2, 3}, {1e300, -1e300, 0.5, 0.5})};
  const cv::Mat img = writeAndRead(c, 320, 240);
  ASSERT_EQ(img.size(), cv::Size(320, 240));
  const Frame f = frameFor(c, img.size());
  EXPECT_TRUE(hasColour(img, f.toPixel(2.5, 0.5), paletteColor(0)));
  EXPECT_EQ(countColour(img, cv::Rect(0, 0, img.cols, f.area.y - 3), paletteColor(0), 40), 0);

  Chart far;
  far.series = {line("a", {0, 1}, {0, 1})};
  far.markers = {{-1e9, "long ago"}};
  EXPECT_EQ(frameFor(far, {320, 240}).x0, -1e9) << "markers are part of the x range";
  EXPECT_EQ(writeAndRead(far, 320, 240).size(), cv::Size(320, 240));
}
