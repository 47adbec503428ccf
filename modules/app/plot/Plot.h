#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

// OpenCV 4.6's headers add values of different enums, which C++20 deprecates; keep that warning
// for our own code only.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wdeprecated-enum-enum-conversion"
#include <opencv2/core.hpp>
#pragma GCC diagnostic pop

// PNG charts for simulated scenarios (the allocator's time left, energy and distance per robot,
// fitness, subsumption). Drawn with OpenCV's core and imgproc (PNG through imgcodecs) so the program
// needs no plotting stack; rendering is a pure function of its input, so the same chart always gives
// the same bytes and a plot can be part of a bit-identical run digest.
namespace splkit::plot {

using Rgb = std::array<std::uint8_t, 3>;  // red, green, blue

struct Series {
  std::string label{};
  std::vector<double> x{}, y{};  // same length; a NaN or infinite point breaks the line there
  bool steps = false;            // holds each value until the next x: a state such as "assigned", not a trend
  std::optional<Rgb> rgb{};      // default: paletteColor(index), dashed for index 8-15, 24-31...
  int thickness = 2;             // pixels, 1 to 50
};

// An event (failure, re-award) drawn as a vertical dashed line with its label near the top; labels
// that would overlap are stacked in rows. The x axis always reaches far enough to show it.
struct Marker {
  double x = 0;
  std::string label{};
};

struct Chart {
  std::string title{}, xLabel{}, yLabel{};
  std::vector<Series> series{};
  std::vector<Marker> markers{};
  // A fixed y axis, widened by 3% so lines on its limits stay visible; points beyond are clipped.
  std::optional<std::pair<double, double>> yRange{};
};

struct Bar {
  std::string label{};
  double value = 0;  // NaN or infinite: no bar, "n/a"
};

// Where data lands: x0 is the area's left pixel column, x1 its right one, y0 its bottom row, y1 its top.
struct Frame {
  double x0 = 0, x1 = 1, y0 = 0, y1 = 1;
  cv::Rect area;                       // the plotting area, inside the axes
  std::vector<double> xTicks, yTicks;  // the labelled grid lines (bars: x ticks are the bar indices)
  cv::Point2d toPixelF(double x, double y) const;
  cv::Point toPixel(double x, double y) const;  // rounded, clamped to +-1e9
};

// Okabe and Ito's colour-blind-safe set (yellow, unreadable on white, replaced by a dark wine); cycles.
Rgb paletteColor(std::size_t index);
// The colour the chart's series `index` is drawn with.
Rgb colorOf(const Chart&, std::size_t index);

// At most maxTicks (at least 2) multiples of 1, 2 or 5 x 10^k inside [lo, hi], the finest such step.
// Empty when the range is empty or not finite.
std::vector<double> niceTicks(double lo, double hi, int maxTicks);

// The layout writeChart uses for an image of `size`. Throws std::invalid_argument for a series whose
// x and y differ in length (naming it), a bad yRange or thickness, or an image too small for the text.
Frame frameFor(const Chart&, cv::Size size);
// writeBars' layout: bar i is centred on x = i, its top at y = value.
Frame frameForBars(const std::string& title, const std::string& yLabel, const std::vector<Bar>&,
                   cv::Size size);

// The images behind the write functions (BGR, 8 bit), for callers that compose or test them.
cv::Mat renderChart(const Chart&, cv::Size size);
// Panel i sits at ((i % c) * panel.width, (i / c) * panel.height) with c = min(columns, charts.size()).
cv::Mat renderCharts(const std::vector<Chart>&, int columns, cv::Size panel);
cv::Mat renderBars(const std::string& title, const std::string& yLabel, const std::vector<Bar>&,
                   cv::Size size);

// Writes `image` as PNG. std::invalid_argument when the path does not end in .png, std::runtime_error
// naming the path when the file cannot be written (missing folder, no permission, full disk).
void writePng(const std::filesystem::path&, const cv::Mat& image);

void writeChart(const std::filesystem::path&, const Chart&, int width = 960, int height = 540);
void writeCharts(const std::filesystem::path&, const std::vector<Chart>&, int columns, int panelWidth = 640,
                 int panelHeight = 400);
void writeBars(const std::filesystem::path&, const std::string& title, const std::string& yLabel,
               const std::vector<Bar>&, int width = 720, int height = 480);

}  // namespace splkit::plot
