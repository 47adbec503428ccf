#include "modules/app/plot/Plot.h"

#include "modules/app/OutputFile.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <tuple>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace splkit::plot {

namespace {

constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;
// Sub-pixel bits for lines and dots: without them every vertex snaps to a pixel and slopes look jagged.
constexpr int kShift = 4;
constexpr double kSub = 1 << kShift;
// Pixel coordinates are clamped to this before drawing: far enough outside that the visible slope is
// unchanged, near enough that fixed-point coordinates cannot overflow.
constexpr double kFar = 1e7;

const cv::Scalar kWhite(255, 255, 255);
const cv::Scalar kGrid(235, 235, 235);
const cv::Scalar kBox(200, 200, 200);
const cv::Scalar kAxis(100, 100, 100);
const cv::Scalar kTitle(25, 25, 25);
const cv::Scalar kText(60, 60, 60);
const cv::Scalar kFaint(150, 150, 150);
const cv::Scalar kMarker(105, 105, 105);

constexpr std::array<Rgb, 8> kPalette{{{0, 114, 178},
                                       {230, 159, 0},
                                       {0, 158, 115},
                                       {213, 94, 0},
                                       {204, 121, 167},
                                       {86, 180, 233},
                                       {0, 0, 0},
                                       {136, 34, 85}}};

cv::Scalar bgr(const Rgb& c) {
  return {double(c[2]), double(c[1]), double(c[0])};
}

// Font sizes and spacing grow with the image so a large export is not a small chart with a wide margin.
struct Style {
  double s, title, label, tick, legend, marker;
  int titleThick, pad, gap, tickLen;
};

Style styleFor(cv::Size size) {
  const double s = std::clamp(std::sqrt(double(size.width) * size.height / (960.0 * 540.0)), 0.85, 3.0);
  const auto px = [s](double v) { return std::max(1, int(std::lround(v * s))); };
  return {s, 0.7 * s, 0.5 * s, 0.42 * s, 0.44 * s, 0.4 * s, s < 1.6 ? 1 : 2, px(14), px(5), px(5)};
}

int px(const Style& st, double v) {
  return std::max(1, int(std::lround(v * st.s)));
}

struct TextBox {
  cv::Size size;  // up to the baseline
  int baseline;   // descender below it
};

TextBox measure(const std::string& text, double scale, int thickness = 1) {
  int baseline = 0;
  const cv::Size size = cv::getTextSize(text, kFont, scale, thickness, &baseline);
  return {size, baseline};
}

enum class HAlign { Left, Centre, Right };
enum class VAlign { Top, Middle, Baseline };

// Anchors text by its cap box so labels line up with ticks whatever their descenders.
void put(cv::Mat& img, const std::string& text, cv::Point anchor, HAlign h, VAlign v, double scale,
         const cv::Scalar& colour, int thickness = 1) {
  const TextBox b = measure(text, scale, thickness);
  const int x = anchor.x - (h == HAlign::Centre ? b.size.width / 2 : h == HAlign::Right ? b.size.width : 0);
  const int baseline = v == VAlign::Top      ? anchor.y + b.size.height
                       : v == VAlign::Middle ? anchor.y + b.size.height / 2
                                             : anchor.y;
  cv::putText(img, text, {x, baseline}, kFont, scale, colour, thickness, cv::LINE_AA);
}

// Shortens text with "..." until it fits; Hershey fonts only have ASCII, so bytes are characters.
std::string fitText(const std::string& text, double scale, int maxWidth, int thickness = 1) {
  if (measure(text, scale, thickness).size.width <= maxWidth) return text;
  for (std::size_t n = text.size(); n-- > 0;) {
    const std::string cut = text.substr(0, n) + "...";
    if (measure(cut, scale, thickness).size.width <= maxWidth) return cut;
  }
  return "";
}

// The y label reads bottom to top: putText cannot rotate, so the text is drawn on a tile and turned.
void putVertical(cv::Mat& img, const std::string& text, int left, int centreY, double scale,
                 const cv::Scalar& colour) {
  if (text.empty()) return;
  const TextBox b = measure(text, scale);
  cv::Mat tile(b.size.height + b.baseline + 2, b.size.width + 2, CV_8UC3, kWhite);
  cv::putText(tile, text, {1, b.size.height + 1}, kFont, scale, colour, 1, cv::LINE_AA);
  cv::Mat turned;
  cv::rotate(tile, turned, cv::ROTATE_90_COUNTERCLOCKWISE);
  const cv::Rect dst = cv::Rect(left, centreY - turned.rows / 2, turned.cols, turned.rows) &
                       cv::Rect(0, 0, img.cols, img.rows);
  if (dst.empty()) return;
  const cv::Rect src(dst.x - left, dst.y - (centreY - turned.rows / 2), dst.width, dst.height);
  cv::Mat roi = img(dst);
  cv::min(roi, turned(src), roi);  // darker wins: the tile's white never covers anything
}

// Lightens what is under a label so it stays readable over grid lines and data.
void veil(cv::Mat& img, cv::Rect r) {
  r &= cv::Rect(0, 0, img.cols, img.rows);
  if (r.empty()) return;
  cv::Mat roi = img(r);
  cv::addWeighted(roi, 0.2, cv::Mat(roi.size(), roi.type(), kWhite), 0.8, 0.0, roi);
}

double pow10(int k) {
  double p = 1;
  for (int i = 0; i < std::abs(k); ++i)
    p *= 10;
  return p;
}

std::string formatTick(double v, double step, double maxAbs) {
  if (std::fabs(v) < step * 1e-6) v = 0;  // never "-0.0"
  char buf[64];
  if (maxAbs >= 1e6 || step < 1e-4) {
    const int digits =
        std::clamp(int(std::floor(std::log10(maxAbs))) - int(std::floor(std::log10(step))), 0, 6);
    std::snprintf(buf, sizeof buf, "%.*e", digits, v);
  } else {
    const int decimals = std::max(0, -int(std::floor(std::log10(step) + 1e-9)));
    std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  }
  return buf;
}

std::vector<std::string> tickLabels(const std::vector<double>& ticks) {
  std::vector<std::string> out;
  if (ticks.empty()) return out;
  const double step = ticks.size() > 1 ? ticks[1] - ticks[0] : std::max(std::fabs(ticks[0]), 1.0);
  const double maxAbs = std::max({std::fabs(ticks.front()), std::fabs(ticks.back()), step});
  for (double t : ticks)
    out.push_back(formatTick(t, step, maxAbs));
  return out;
}

std::string formatValue(double v) {
  char buf[64];
  const double a = std::fabs(v);
  if (v == 0) return "0";
  if (a >= 1e6 || a < 1e-3) {
    std::snprintf(buf, sizeof buf, "%.3g", v);
  } else {
    std::snprintf(buf, sizeof buf, "%.*f", std::clamp(2 - int(std::floor(std::log10(a))), 0, 3), v);
    // Three significant digits at most, without the padding zeros: 0.5, not 0.500.
    std::string out = buf;
    if (out.find('.') != std::string::npos) {
      out.erase(out.find_last_not_of('0') + 1);
      if (out.back() == '.') out.pop_back();
    }
    return out;
  }
  return buf;
}

struct Extent {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  void add(double v) {
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  bool empty() const { return lo > hi; }
};

// A single value gets room around it instead of a zero-width axis.
std::pair<double, double> widen(double lo, double hi) {
  if (hi > lo) return {lo, hi};
  const double d = lo == 0 ? 1.0 : std::fabs(lo) * 0.1;
  return {lo - d, hi + d};
}

void checkSpan(double lo, double hi, const std::string& what) {
  if (!std::isfinite(hi - lo))
    throw std::invalid_argument("plot: " + what + ": values span more than a double can hold");
}

std::string chartName(const Chart& c) {
  return c.title.empty() ? "chart" : "chart '" + c.title + "'";
}

void validate(const Chart& c) {
  for (const Series& s : c.series) {
    if (s.x.size() != s.y.size())
      throw std::invalid_argument("plot: series '" + s.label + "' in " + chartName(c) + " has " +
                                  std::to_string(s.x.size()) + " x values and " + std::to_string(s.y.size()) +
                                  " y values");
    if (s.thickness < 1 || s.thickness > 50)
      throw std::invalid_argument("plot: series '" + s.label + "' in " + chartName(c) + " has thickness " +
                                  std::to_string(s.thickness) + " (1 to 50)");
  }
  if (c.yRange) {
    const auto [lo, hi] = *c.yRange;
    if (!std::isfinite(lo) || !std::isfinite(hi) || lo > hi)
      throw std::invalid_argument("plot: " + chartName(c) + ": yRange must be finite with low <= high");
  }
}

void checkSize(cv::Size size, const std::string& what) {
  if (size.width < 160 || size.height < 120)
    throw std::invalid_argument("plot: " + what + ": image " + std::to_string(size.width) + "x" +
                                std::to_string(size.height) + " is smaller than 160x120");
}

struct Legend {
  cv::Rect box;  // placed right of the area
  int rows = 0, rowHeight = 0, columnWidth = 0, columnGap = 0, inner = 0, swatch = 0;
  std::vector<std::string> labels;
};

// Entries flow into further columns rather than being dropped, so every series stays identifiable.
Legend legendFor(const Chart& c, const Style& st, int availableHeight, int imageWidth) {
  Legend l;
  const int n = int(c.series.size());
  if (n == 0) return l;
  const TextBox t = measure("Ag", st.legend);
  l.rowHeight = t.size.height + t.baseline + px(st, 7);
  l.inner = px(st, 8);
  l.swatch = px(st, 24);
  l.columnGap = px(st, 12);
  const int fitRows = std::max(1, (availableHeight - 2 * l.inner + px(st, 7)) / l.rowHeight);
  const int columns = (n + fitRows - 1) / fitRows;
  l.rows = (n + columns - 1) / columns;
  const int maxLabel = std::max(40, int(imageWidth * 0.24) / columns);
  int widest = 0;
  for (int i = 0; i < n; ++i) {
    const std::string& name = c.series[i].label;
    l.labels.push_back(fitText(name.empty() ? "series " + std::to_string(i + 1) : name, st.legend, maxLabel));
    widest = std::max(widest, measure(l.labels.back(), st.legend).size.width);
  }
  l.columnWidth = l.swatch + st.gap * 2 + widest;
  l.box.width = 2 * l.inner + columns * l.columnWidth + (columns - 1) * l.columnGap;
  l.box.height = 2 * l.inner + l.rows * l.rowHeight - px(st, 7);
  return l;
}

struct Layout {
  Style st;
  Frame frame;
  Legend legend;
  std::vector<std::string> xLabels, yLabels;
  int xLabelTop = 0;  // where tick labels start under the area
};

// The margins are fitted to the text they hold: tick labels, axis labels, the title and the legend.
// The categories, when given, replace numeric x ticks (bar charts).
Layout layoutAxes(cv::Size size, const std::string& title, const std::string& xLabel,
                  const std::string& yLabel, double x0, double x1, double y0, double y1,
                  const Chart* legendOf, const std::vector<std::string>* categories,
                  const std::string& what) {
  checkSize(size, what);
  Layout L;
  L.st = styleFor(size);
  const Style& st = L.st;
  Frame& f = L.frame;
  f.x0 = x0;
  f.x1 = x1;
  f.y0 = y0;
  f.y1 = y1;

  const int tickH = measure("0", st.tick).size.height;
  const TextBox label = measure("Ag", st.label);
  const TextBox head = measure("Ag", st.title, st.titleThick);
  const int top = st.pad + (title.empty() ? tickH : head.size.height + head.baseline + st.pad);
  const int bottom = st.pad + (xLabel.empty() ? 0 : label.size.height + label.baseline + st.gap * 2) + tickH +
                     st.tickLen + st.gap * 2;
  const int areaH = size.height - top - bottom;
  if (areaH < 40) throw std::invalid_argument("plot: " + what + ": image too short for its text");

  f.yTicks = niceTicks(y0, y1, std::max(2, areaH / px(st, 48)));
  L.yLabels = tickLabels(f.yTicks);
  int yTickW = 0;
  for (const auto& s : L.yLabels)
    yTickW = std::max(yTickW, measure(s, st.tick).size.width);
  const int left = st.pad + (yLabel.empty() ? 0 : label.size.height + label.baseline + st.gap * 2) + yTickW +
                   st.gap + st.tickLen;

  if (legendOf != nullptr) L.legend = legendFor(*legendOf, st, areaH, size.width);
  const int legendW = L.legend.box.width > 0 ? L.legend.box.width + st.pad : 0;

  // Numeric x labels are centred on their ticks; the last may overhang the area by half its width.
  const auto xTicksFor = [&](int width, std::vector<double>& ticks, std::vector<std::string>& labels) {
    for (int target = std::max(2, width / px(st, 60));; --target) {
      ticks = niceTicks(x0, x1, target);
      labels = tickLabels(ticks);
      int widest = 0;
      for (const auto& s : labels)
        widest = std::max(widest, measure(s, st.tick).size.width);
      if (target <= 2 || int(ticks.size()) * (widest + px(st, 28)) <= width) return;
    }
  };
  int right = st.pad + legendW;
  if (categories == nullptr) {
    std::vector<double> ticks;
    std::vector<std::string> labels;
    xTicksFor(size.width - left - right, ticks, labels);
    if (!labels.empty() && legendW == 0)
      right = std::max(right, measure(labels.back(), st.tick).size.width / 2 + st.gap);
  }
  f.area = cv::Rect(left, top, size.width - left - right, areaH);
  if (f.area.width < 40)
    throw std::invalid_argument("plot: " + what + ": image too narrow for its text and legend");
  if (categories == nullptr) {
    xTicksFor(f.area.width, f.xTicks, L.xLabels);
  } else {
    const double slot = f.area.width / std::max(1.0, x1 - x0);
    for (std::size_t i = 0; i < categories->size(); ++i) {
      f.xTicks.push_back(double(i));
      L.xLabels.push_back(fitText((*categories)[i], st.tick, int(slot) - st.gap));
    }
  }
  L.xLabelTop = f.area.y + f.area.height + st.tickLen + st.gap;
  if (L.legend.box.width > 0) {
    L.legend.box.x = f.area.x + f.area.width + st.pad;
    L.legend.box.y = f.area.y;
  }
  return L;
}

Layout layoutChart(const Chart& c, cv::Size size) {
  validate(c);
  Extent xs, ys;
  for (const Series& s : c.series) {
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) continue;
      xs.add(s.x[i]);
      ys.add(s.y[i]);
    }
  }
  // Events are part of the story even before the first or after the last sample.
  for (const Marker& m : c.markers)
    if (std::isfinite(m.x)) xs.add(m.x);
  const auto [x0, x1] = xs.empty() ? std::pair{0.0, 1.0} : widen(xs.lo, xs.hi);
  double y0 = 0, y1 = 1;
  // Lines on the top or bottom edge would hide under the frame, so there is a margin even around a
  // fixed range (a 0/1 state sits on its limits); its ticks stay those of the range.
  if (c.yRange) {
    std::tie(y0, y1) = widen(c.yRange->first, c.yRange->second);
    const double margin = (y1 - y0) * 0.03;
    y0 -= margin;
    y1 += margin;
  } else if (!ys.empty()) {
    std::tie(y0, y1) = widen(ys.lo, ys.hi);
    if (ys.hi > ys.lo) {
      const double margin = (ys.hi - ys.lo) * 0.05;
      y0 -= margin;
      y1 += margin;
    }
  }
  checkSpan(x0, x1, chartName(c));
  checkSpan(y0, y1, chartName(c));
  return layoutAxes(size, c.title, c.xLabel, c.yLabel, x0, x1, y0, y1, &c, nullptr, chartName(c));
}

std::pair<double, double> barRange(const std::vector<Bar>& bars) {
  Extent e;
  for (const Bar& b : bars)
    if (std::isfinite(b.value)) e.add(b.value);
  if (e.empty()) return {0.0, 1.0};
  // Bars grow from zero, so zero is always on the axis; headroom is for the value labels.
  double lo = std::min(0.0, e.lo), hi = std::max(0.0, e.hi);
  if (lo == hi) return {0.0, 1.0};
  const double span = hi - lo;
  if (hi > 0) hi += span * 0.1;
  if (lo < 0) lo -= span * 0.1;
  return {lo, hi};
}

Layout layoutBars(const std::string& title, const std::string& yLabel, const std::vector<Bar>& bars,
                  cv::Size size) {
  const auto [y0, y1] = barRange(bars);
  const std::string what = title.empty() ? "bar chart" : "bar chart '" + title + "'";
  checkSpan(y0, y1, what);
  std::vector<std::string> names;
  for (const Bar& b : bars)
    names.push_back(b.label);
  const double x1 = bars.empty() ? 0.5 : double(bars.size()) - 0.5;
  return layoutAxes(size, title, "", yLabel, -0.5, x1, y0, y1, nullptr, &names, what);
}

// The area's outermost pixel centres: a point on the axis range is drawn, anything beyond is cut.
struct Clip {
  double x0, y0, x1, y1;
};

Clip clipOf(const Frame& f) {
  return {double(f.area.x), double(f.area.y), double(f.area.x + f.area.width - 1),
          double(f.area.y + f.area.height - 1)};
}

// Liang-Barsky: keeps the part of a-b inside the clip box, false when nothing is left.
bool clipSegment(cv::Point2d& a, cv::Point2d& b, const Clip& c) {
  const cv::Point2d d = b - a;
  const double p[4] = {-d.x, d.x, -d.y, d.y};
  const double q[4] = {a.x - c.x0, c.x1 - a.x, a.y - c.y0, c.y1 - a.y};
  double t0 = 0, t1 = 1;
  for (int k = 0; k < 4; ++k) {
    if (p[k] == 0) {
      if (q[k] < 0) return false;
      continue;
    }
    const double t = q[k] / p[k];
    if (p[k] < 0)
      t0 = std::max(t0, t);
    else
      t1 = std::min(t1, t);
    if (t0 > t1) return false;
  }
  const cv::Point2d start = a;
  a = start + d * t0;
  b = start + d * t1;
  return true;
}

cv::Point fixedPoint(cv::Point2d p) {
  return {int(std::lround(p.x * kSub)), int(std::lround(p.y * kSub))};
}

// Draws clipped segments, solid or dashed. Solid segments are gathered into one polyline per
// unbroken stretch: anti-aliased edges blend again wherever two strokes overlap, so drawing each
// sample's segment on its own leaves darker beads at every vertex of a straight line. The dash
// pattern runs on across vertices for the same reason of looks.
class Pen {
 public:
  Pen(cv::Mat& img, const Clip& clip, cv::Scalar colour, int thickness, double dash, double gap, int lineType)
      : img_(img),
        clip_(clip),
        colour_(colour),
        thickness_(thickness),
        dash_(dash),
        gap_(gap),
        type_(lineType) {}

  void segment(cv::Point2d a, cv::Point2d b) {
    const cv::Point2d from = a;
    const double period = dash_ + gap_, start = phase_;
    // The phase follows the unclipped segment, so clipping does not shift the pattern.
    if (dash_ > 0) phase_ = std::fmod(start + cv::norm(b - a), period);
    if (!clipSegment(a, b, clip_)) return;
    if (dash_ <= 0) {
      if (path_.empty() || cv::norm(a - (tail_ ? *tail_ : path_.back())) > 1e-9) {
        flush();
        path_.push_back(a);
      }
      extend(b);
      return;
    }
    const double len = cv::norm(b - a);
    if (len == 0) return;
    const cv::Point2d dir = (b - a) / len;
    double phase = std::fmod(start + cv::norm(a - from), period);
    for (double pos = 0; pos < len;) {
      const bool on = phase < dash_;
      const double run = std::min((on ? dash_ : period) - phase, len - pos);
      if (on) stroke(a + dir * pos, a + dir * (pos + run));
      pos += run;
      phase += run;
      if (phase >= period) phase -= period;
    }
  }

  // Ends the stretch: draws what is gathered and starts the next dash pattern afresh.
  void lift() {
    flush();
    phase_ = 0;
  }

 private:
  // Points closer than half a pixel to the last vertex, and vertices on a straight run, add nothing
  // visible but overlap; the last such point is kept aside so the stretch still ends where it should.
  void extend(cv::Point2d b) {
    if (cv::norm(b - path_.back()) < 0.5) {
      tail_ = b;
      return;
    }
    tail_.reset();
    // Measured against the direction the straight run started with, so slow curves cannot creep.
    if (path_.size() >= 2) {
      const cv::Point2d anchor = path_[path_.size() - 2];
      const double off = std::fabs(direction_.cross(b - anchor)) / cv::norm(direction_);
      if (direction_.dot(b - path_.back()) > 0 && off < 0.02) {
        path_.back() = b;
        return;
      }
    }
    direction_ = b - path_.back();
    path_.push_back(b);
  }

  void flush() {
    if (tail_) path_.push_back(*tail_);
    tail_.reset();
    if (path_.size() == 1) path_.push_back(path_.front());  // a zero-length stretch still shows as a dot
    if (path_.size() >= 2) {
      if (type_ == cv::LINE_AA) {
        std::vector<cv::Point> fixed;
        fixed.reserve(path_.size());
        for (const cv::Point2d& p : path_)
          fixed.push_back(fixedPoint(p));
        cv::polylines(img_, fixed, false, colour_, thickness_, cv::LINE_AA, kShift);
      } else {
        for (std::size_t i = 1; i < path_.size(); ++i)
          stroke(path_[i - 1], path_[i]);
      }
    }
    path_.clear();
  }

  void stroke(cv::Point2d a, cv::Point2d b) {
    if (type_ == cv::LINE_AA)
      cv::line(img_, fixedPoint(a), fixedPoint(b), colour_, thickness_, cv::LINE_AA, kShift);
    else
      cv::line(img_, cv::Point(int(std::lround(a.x)), int(std::lround(a.y))),
               cv::Point(int(std::lround(b.x)), int(std::lround(b.y))), colour_, thickness_, type_);
  }

  cv::Mat& img_;
  Clip clip_;
  cv::Scalar colour_;
  int thickness_;
  double dash_, gap_;
  int type_;
  double phase_ = 0;
  std::vector<cv::Point2d> path_;
  std::optional<cv::Point2d> tail_;
  cv::Point2d direction_;  // of the path's last straight run
};

bool dashedByDefault(const Chart& c, std::size_t i) {
  return !c.series[i].rgb && (i / kPalette.size()) % 2 == 1;
}

void drawSeries(cv::Mat& img, const Frame& f, const Series& s, const cv::Scalar& colour, bool dashed) {
  const Clip clip = clipOf(f);
  Pen pen(img, clip, colour, s.thickness, dashed ? 4.0 * s.thickness + 6 : 0,
          dashed ? 2.0 * s.thickness + 4 : 0, cv::LINE_AA);
  std::optional<cv::Point2d> previous;
  cv::Point2d first;
  int runLength = 0;
  // A sample alone between breaks has no line to show it, so it gets a dot.
  const auto endRun = [&] {
    if (runLength == 1 && first.x >= clip.x0 && first.x <= clip.x1 && first.y >= clip.y0 &&
        first.y <= clip.y1)
      cv::circle(img, fixedPoint(first), int(std::lround((s.thickness / 2.0 + 2) * kSub)), colour, cv::FILLED,
                 cv::LINE_AA, kShift);
    runLength = 0;
    previous.reset();
    pen.lift();
  };
  for (std::size_t i = 0; i < s.x.size(); ++i) {
    cv::Point2d p = f.toPixelF(s.x[i], s.y[i]);
    if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i]) || !std::isfinite(p.x) || !std::isfinite(p.y)) {
      endRun();
      continue;
    }
    p = {std::clamp(p.x, -kFar, kFar), std::clamp(p.y, -kFar, kFar)};
    if (previous) {
      if (s.steps) {
        const cv::Point2d corner(p.x, previous->y);
        pen.segment(*previous, corner);
        pen.segment(corner, p);
      } else {
        pen.segment(*previous, p);
      }
    } else {
      first = p;
    }
    previous = p;
    ++runLength;
  }
  endRun();
}

int column(const Frame& f, double x) {
  return int(std::lround(f.toPixelF(x, f.y0).x));
}
int row(const Frame& f, double y) {
  return int(std::lround(f.toPixelF(f.x0, y).y));
}

void drawGrid(cv::Mat& img, const Frame& f, bool vertical) {
  const cv::Rect& a = f.area;
  for (double t : f.yTicks)
    cv::line(img, {a.x, row(f, t)}, {a.x + a.width - 1, row(f, t)}, kGrid, 1, cv::LINE_8);
  if (!vertical) return;
  for (double t : f.xTicks)
    cv::line(img, {column(f, t), a.y}, {column(f, t), a.y + a.height - 1}, kGrid, 1, cv::LINE_8);
}

void drawAxes(cv::Mat& img, const Layout& L) {
  const Frame& f = L.frame;
  const Style& st = L.st;
  const cv::Rect& a = f.area;
  const int bottom = a.y + a.height - 1, right = a.x + a.width - 1;
  cv::rectangle(img, a, kBox, 1, cv::LINE_8);
  cv::line(img, {a.x, a.y}, {a.x, bottom}, kAxis, 1, cv::LINE_8);
  cv::line(img, {a.x, bottom}, {right, bottom}, kAxis, 1, cv::LINE_8);
  for (std::size_t i = 0; i < f.yTicks.size(); ++i) {
    const int y = row(f, f.yTicks[i]);
    cv::line(img, {a.x - st.tickLen, y}, {a.x - 1, y}, kAxis, 1, cv::LINE_8);
    put(img, L.yLabels[i], {a.x - st.tickLen - st.gap, y}, HAlign::Right, VAlign::Middle, st.tick, kText);
  }
  for (std::size_t i = 0; i < f.xTicks.size(); ++i) {
    const int x = column(f, f.xTicks[i]);
    cv::line(img, {x, bottom + 1}, {x, bottom + st.tickLen}, kAxis, 1, cv::LINE_8);
    put(img, L.xLabels[i], {x, L.xLabelTop}, HAlign::Centre, VAlign::Top, st.tick, kText);
  }
}

void drawTitleAndLabels(cv::Mat& img, const Layout& L, const std::string& title, const std::string& xLabel,
                        const std::string& yLabel) {
  const Style& st = L.st;
  const cv::Rect& a = L.frame.area;
  if (!title.empty()) {
    const std::string t = fitText(title, st.title, img.cols - 2 * st.pad, st.titleThick);
    const int w = measure(t, st.title, st.titleThick).size.width;
    // Centred over the plot, pushed inwards when that would cut it at the image edge.
    const int x = std::clamp(a.x + a.width / 2 - w / 2, st.pad, std::max(st.pad, img.cols - st.pad - w));
    put(img, t, {x, st.pad}, HAlign::Left, VAlign::Top, st.title, kTitle, st.titleThick);
  }
  if (!xLabel.empty()) {
    const TextBox b = measure("Ag", st.label);
    put(img, fitText(xLabel, st.label, img.cols - 2 * st.pad),
        {a.x + a.width / 2, img.rows - st.pad - b.baseline}, HAlign::Centre, VAlign::Baseline, st.label,
        kText);
  }
  putVertical(img, fitText(yLabel, st.label, img.rows - 2 * st.pad), st.pad, a.y + a.height / 2, st.label,
              kText);
}

void drawMarkerLines(cv::Mat& img, const Frame& f, const std::vector<Marker>& markers) {
  const Clip clip = clipOf(f);
  for (const Marker& m : markers) {
    if (!std::isfinite(m.x)) continue;
    const double x = std::round(f.toPixelF(m.x, f.y0).x);
    Pen pen(img, clip, kMarker, 1, 5, 4, cv::LINE_8);
    pen.segment({x, clip.y0}, {x, clip.y1});
    pen.lift();
  }
}

// Labels go right of their line, or left near the right edge; one that would overlap an earlier label
// drops to the next free row.
void drawMarkerLabels(cv::Mat& img, const Layout& L, const std::vector<Marker>& markers) {
  const Frame& f = L.frame;
  const Style& st = L.st;
  std::vector<std::size_t> order;
  for (std::size_t i = 0; i < markers.size(); ++i)
    if (std::isfinite(markers[i].x) && !markers[i].label.empty()) order.push_back(i);
  std::stable_sort(order.begin(), order.end(), [&](auto a, auto b) { return markers[a].x < markers[b].x; });
  const TextBox b = measure("Ag", st.marker);
  const int rowH = b.size.height + b.baseline + px(st, 6);
  const int maxRows = std::max(1, f.area.height / (2 * rowH));
  std::vector<std::vector<cv::Rect>> taken(maxRows);
  for (std::size_t n = 0; n < order.size(); ++n) {
    const Marker& m = markers[order[n]];
    const int x = column(f, m.x);
    const std::string text = fitText(m.label, st.marker, f.area.width / 2);
    const cv::Size size = measure(text, st.marker).size;
    const int w = size.width + 2 * st.gap;
    const int left = x + st.gap + w <= f.area.x + f.area.width ? x + st.gap : x - st.gap - w;
    int r = 0;
    for (; r < maxRows; ++r) {
      const cv::Rect want(left - st.gap, f.area.y + st.gap + r * rowH, w + 2 * st.gap, rowH);
      if (std::none_of(taken[r].begin(), taken[r].end(),
                       [&](const cv::Rect& t) { return !(t & want).empty(); }))
        break;
    }
    if (r == maxRows) r = int(n % maxRows);
    const cv::Rect box(left, f.area.y + st.gap + r * rowH, w, rowH - px(st, 2));
    taken[r].push_back(box);
    veil(img, box & f.area);
    put(img, text, {left + st.gap, box.y + box.height / 2}, HAlign::Left, VAlign::Middle, st.marker, kText);
  }
}

void drawLegend(cv::Mat& img, const Layout& L, const Chart& c) {
  const Legend& l = L.legend;
  if (l.labels.empty()) return;
  cv::rectangle(img, l.box, kBox, 1, cv::LINE_8);
  for (std::size_t i = 0; i < l.labels.size(); ++i) {
    const int col = int(i) / l.rows, r = int(i) % l.rows;
    const int x = l.box.x + l.inner + col * (l.columnWidth + l.columnGap);
    const int yMid = l.box.y + l.inner + r * l.rowHeight + (l.rowHeight - px(L.st, 7)) / 2;
    const Series& s = c.series[i];
    const cv::Scalar colour = bgr(colorOf(c, i));
    const Clip everywhere{0, 0, double(img.cols - 1), double(img.rows - 1)};
    const bool dashed = dashedByDefault(c, i);
    Pen pen(img, everywhere, colour, std::min(s.thickness, px(L.st, 6)), dashed ? 6 : 0, dashed ? 4 : 0,
            cv::LINE_AA);
    pen.segment({double(x), double(yMid)}, {double(x + l.swatch), double(yMid)});
    pen.lift();
    put(img, l.labels[i], {x + l.swatch + L.st.gap * 2, yMid}, HAlign::Left, VAlign::Middle, L.st.legend,
        kText);
  }
}

void putCentred(cv::Mat& img, const Layout& L, const std::string& text) {
  const cv::Rect& a = L.frame.area;
  put(img, text, {a.x + a.width / 2, a.y + a.height / 2}, HAlign::Centre, VAlign::Middle, L.st.label, kFaint);
}

}  // namespace

cv::Point2d Frame::toPixelF(double x, double y) const {
  return {area.x + (x - x0) / (x1 - x0) * (area.width - 1),
          area.y + (area.height - 1) - (y - y0) / (y1 - y0) * (area.height - 1)};
}

cv::Point Frame::toPixel(double x, double y) const {
  const cv::Point2d p = toPixelF(x, y);
  const auto snap = [](double v) { return std::isnan(v) ? 0 : int(std::lround(std::clamp(v, -1e9, 1e9))); };
  return {snap(p.x), snap(p.y)};
}

Rgb paletteColor(std::size_t index) {
  return kPalette[index % kPalette.size()];
}

Rgb colorOf(const Chart& c, std::size_t index) {
  if (index < c.series.size() && c.series[index].rgb) return *c.series[index].rgb;
  return paletteColor(index);
}

std::vector<double> niceTicks(double lo, double hi, int maxTicks) {
  std::vector<double> ticks;
  if (!std::isfinite(lo) || !std::isfinite(hi) || !(hi > lo) || !std::isfinite(hi - lo)) return ticks;
  maxTicks = std::max(maxTicks, 2);
  const int start = int(std::floor(std::log10((hi - lo) / maxTicks)));
  // Ticks are i * m * 10^k computed as a product or a quotient of exact integers, so 0.3 prints as
  // 0.3 and tests can compare ticks exactly.
  for (int k = start; k <= start + 2; ++k) {
    const double p = pow10(k);
    for (double m : {1.0, 2.0, 5.0}) {
      const double step = k >= 0 ? m * p : m / p;
      if (!(step > 0) || !std::isfinite(step)) continue;  // ranges near the limits of a double
      const double first = std::ceil(lo / step - 1e-9), last = std::floor(hi / step + 1e-9);
      if (!(last - first + 1 <= maxTicks)) continue;
      for (double i = first; i <= last; ++i) {
        const double v = k >= 0 ? i * m * p : i * m / p;
        ticks.push_back(v == 0 ? 0.0 : v);
      }
      return ticks;
    }
  }
  return ticks;
}

Frame frameFor(const Chart& c, cv::Size size) {
  return layoutChart(c, size).frame;
}

Frame frameForBars(const std::string& title, const std::string& yLabel, const std::vector<Bar>& bars,
                   cv::Size size) {
  return layoutBars(title, yLabel, bars, size).frame;
}

cv::Mat renderChart(const Chart& c, cv::Size size) {
  const Layout L = layoutChart(c, size);
  const Frame& f = L.frame;
  cv::Mat img(size, CV_8UC3, kWhite);
  drawGrid(img, f, true);
  drawMarkerLines(img, f, c.markers);
  bool anyPoint = false;
  for (std::size_t i = 0; i < c.series.size(); ++i) {
    const Series& s = c.series[i];
    for (std::size_t k = 0; k < s.x.size() && !anyPoint; ++k)
      anyPoint = std::isfinite(s.x[k]) && std::isfinite(s.y[k]);
    drawSeries(img, f, s, bgr(colorOf(c, i)), dashedByDefault(c, i));
  }
  drawAxes(img, L);
  if (!anyPoint) putCentred(img, L, "no data");
  drawMarkerLabels(img, L, c.markers);
  drawTitleAndLabels(img, L, c.title, c.xLabel, c.yLabel);
  drawLegend(img, L, c);
  return img;
}

cv::Mat renderCharts(const std::vector<Chart>& charts, int columns, cv::Size panel) {
  if (columns < 1) throw std::invalid_argument("plot: " + std::to_string(columns) + " columns (at least 1)");
  checkSize(panel, "panel");
  if (charts.empty()) {
    cv::Mat img(panel, CV_8UC3, kWhite);
    put(img, "no charts", {panel.width / 2, panel.height / 2}, HAlign::Centre, VAlign::Middle,
        styleFor(panel).label, kFaint);
    return img;
  }
  const int n = int(charts.size());
  const int cols = std::min(columns, n), rows = (n + cols - 1) / cols;
  cv::Mat img(rows * panel.height, cols * panel.width, CV_8UC3, kWhite);
  for (int i = 0; i < n; ++i)
    renderChart(charts[i], panel)
        .copyTo(
            img(cv::Rect((i % cols) * panel.width, (i / cols) * panel.height, panel.width, panel.height)));
  return img;
}

cv::Mat renderBars(const std::string& title, const std::string& yLabel, const std::vector<Bar>& bars,
                   cv::Size size) {
  const Layout L = layoutBars(title, yLabel, bars, size);
  const Frame& f = L.frame;
  const Style& st = L.st;
  cv::Mat img(size, CV_8UC3, kWhite);
  drawGrid(img, f, false);
  if (f.y0 < 0 && f.y1 > 0)
    cv::line(img, {f.area.x, row(f, 0)}, {f.area.x + f.area.width - 1, row(f, 0)}, kAxis);
  const double slot = f.area.width / std::max(1.0, f.x1 - f.x0);
  // Bars stay bar-shaped when there are only one or two of them.
  const double half = std::min(0.35, px(st, 60) / slot);
  int widestValue = 0;
  for (const Bar& b : bars)
    widestValue = std::max(
        widestValue, measure(std::isfinite(b.value) ? formatValue(b.value) : "n/a", st.tick).size.width);
  const bool valueLabels = widestValue + st.gap <= int(slot);
  for (std::size_t i = 0; i < bars.size(); ++i) {
    const double v = bars[i].value;
    const int zero = row(f, 0);
    if (!std::isfinite(v)) {
      if (valueLabels)
        put(img, "n/a", {column(f, double(i)), zero - st.gap}, HAlign::Centre, VAlign::Baseline, st.tick,
            kFaint);
      continue;
    }
    const cv::Point a = f.toPixel(double(i) - half, 0), b = f.toPixel(double(i) + half, v);
    cv::rectangle(img,
                  cv::Rect(cv::Point(std::min(a.x, b.x), std::min(a.y, b.y)),
                           cv::Point(std::max(a.x, b.x) + 1, std::max(a.y, b.y) + 1)),
                  bgr(paletteColor(i)), cv::FILLED, cv::LINE_8);
    if (!valueLabels) continue;
    const int top = row(f, v);
    if (v >= 0)
      put(img, formatValue(v), {column(f, double(i)), top - st.gap}, HAlign::Centre, VAlign::Baseline,
          st.tick, kText);
    else
      put(img, formatValue(v), {column(f, double(i)), top + st.gap}, HAlign::Centre, VAlign::Top, st.tick,
          kText);
  }
  drawAxes(img, L);
  if (bars.empty()) putCentred(img, L, "no data");
  drawTitleAndLabels(img, L, title, "", yLabel);
  return img;
}

void writePng(const std::filesystem::path& path, const cv::Mat& image) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char ch) { return char(std::tolower(ch)); });
  if (ext != ".png") throw std::invalid_argument(path.string() + ": a PNG file must end in .png");
  // Fixed settings: the bytes must not depend on OpenCV's defaults if a later version changes them.
  const std::vector<int> params{cv::IMWRITE_PNG_COMPRESSION, 6, cv::IMWRITE_PNG_STRATEGY,
                                cv::IMWRITE_PNG_STRATEGY_DEFAULT};
  writeImageFile(path.string(), image, params);
}

void writeChart(const std::filesystem::path& path, const Chart& chart, int width, int height) {
  writePng(path, renderChart(chart, {width, height}));
}

void writeCharts(const std::filesystem::path& path, const std::vector<Chart>& charts, int columns,
                 int panelWidth, int panelHeight) {
  writePng(path, renderCharts(charts, columns, {panelWidth, panelHeight}));
}

void writeBars(const std::filesystem::path& path, const std::string& title, const std::string& yLabel,
               const std::vector<Bar>& bars, int width, int height) {
  writePng(path, renderBars(title, yLabel, bars, {width, height}));
}

}  // namespace splkit::plot
