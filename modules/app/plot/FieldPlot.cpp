#include "modules/app/plot/FieldPlot.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

namespace splkit::plot {

namespace {

// Sub-pixel bits for anti-aliased lines (as Plot.cpp): without them slopes snap to whole pixels.
constexpr int kFieldShift = 4;
constexpr double kFieldSub = 1 << kFieldShift;

const cv::Scalar kCarpet(96, 160, 72);  // BGR: a muted green, so coloured paths stay readable
const cv::Scalar kPaint(255, 255, 255);
const cv::Scalar kLegendBack(250, 250, 250);
const cv::Scalar kLegendText(40, 40, 40);

cv::Scalar fieldBgr(const Rgb& c) {
  return {double(c[2]), double(c[1]), double(c[0])};
}

// Field metres to image pixels: +x to the right, +y up, the field's centre in the middle of the carpet.
struct FieldCanvas {
  double scale = 60, cx = 0, cy = 0;
  cv::Point fixed(const Eigen::Vector2d& p) const {
    const double x = std::clamp(cx + p.x() * scale, -1e6, 1e6), y = std::clamp(cy - p.y() * scale, -1e6, 1e6);
    return {int(std::lround(x * kFieldSub)), int(std::lround(y * kFieldSub))};
  }
  int pixels(double metres) const { return std::max(1, int(std::lround(metres * scale))); }
};

void drawFieldMarkings(cv::Mat& img, const FieldCanvas& c, const FieldDescription& f) {
  const int paint = c.pixels(f.lineWidth);
  for (const FieldLine& l : f.lines())
    cv::line(img, c.fixed(l.from), c.fixed(l.to), kPaint, paint, cv::LINE_AA, kFieldShift);
  cv::circle(img, c.fixed(f.centreCircleCentre()),
             int(std::lround(f.centreCircleRadius() * c.scale * kFieldSub)), kPaint, paint, cv::LINE_AA,
             kFieldShift);
  // The goals: the posts' centres (FieldDescription::goalPosts) joined behind the goal line, as a frame.
  const std::vector<Eigen::Vector2d> posts = f.goalPosts();
  for (std::size_t g = 0; g + 1 < posts.size(); g += 2) {
    const Eigen::Vector2d a = posts[g], b = posts[g + 1];
    const double back = a.x() < 0 ? -f.goal.depth : f.goal.depth;
    const Eigen::Vector2d a2(a.x() + back, a.y()), b2(b.x() + back, b.y());
    const cv::Scalar grey(200, 200, 200);
    cv::line(img, c.fixed(a), c.fixed(a2), grey, paint, cv::LINE_AA, kFieldShift);
    cv::line(img, c.fixed(a2), c.fixed(b2), grey, paint, cv::LINE_AA, kFieldShift);
    cv::line(img, c.fixed(b2), c.fixed(b), grey, paint, cv::LINE_AA, kFieldShift);
    for (const Eigen::Vector2d& p : {a, b})
      cv::circle(img, c.fixed(p), int(std::lround(f.goal.postDiameter / 2 * c.scale * kFieldSub)), grey, -1,
                 cv::LINE_AA, kFieldShift);
  }
}

void drawFieldPath(cv::Mat& img, const FieldCanvas& c, const FieldPath& p) {
  const cv::Scalar colour = fieldBgr(p.rgb);
  const Eigen::Vector2d* last = nullptr;
  for (const Eigen::Vector2d& q : p.points) {
    if (!q.allFinite()) {
      last = nullptr;
      continue;
    }
    if (last != nullptr)
      cv::line(img, c.fixed(*last), c.fixed(q), colour, p.thickness, cv::LINE_AA, kFieldShift);
    if (p.dots)
      cv::circle(img, c.fixed(q), int((p.thickness + 1) * kFieldSub), colour, -1, cv::LINE_AA, kFieldShift);
    last = &q;
  }
  for (const Eigen::Vector2d& q : p.points) {
    if (!q.allFinite()) continue;
    if (p.startMarker)
      cv::circle(img, c.fixed(q), int((3 * p.thickness + 4) * kFieldSub), colour,
                 std::max(1, p.thickness / 2 + 1), cv::LINE_AA, kFieldShift);
    break;
  }
}

void drawFieldLegend(cv::Mat& img, const std::vector<FieldPath>& paths) {
  int rows = 0, width = 0;
  for (const FieldPath& p : paths) {
    if (p.label.empty()) continue;
    int baseline = 0;
    width = std::max(width, cv::getTextSize(p.label, cv::FONT_HERSHEY_SIMPLEX, 0.45, 1, &baseline).width);
    ++rows;
  }
  if (rows == 0) return;
  const int row = 18, x0 = 8, y0 = 8;
  cv::rectangle(img, cv::Rect(x0, y0, width + 44, rows * row + 8), kLegendBack, -1);
  int y = y0 + 4 + row / 2;
  for (const FieldPath& p : paths) {
    if (p.label.empty()) continue;
    cv::line(img, {x0 + 6, y}, {x0 + 30, y}, fieldBgr(p.rgb), std::min(p.thickness, 4), cv::LINE_AA);
    cv::putText(img, p.label, {x0 + 36, y + 5}, cv::FONT_HERSHEY_SIMPLEX, 0.45, kLegendText, 1, cv::LINE_AA);
    y += row;
  }
}

}  // namespace

cv::Mat renderFieldPaths(const FieldDescription& field, const std::vector<FieldPath>& paths,
                         int pixelsPerMetre) {
  if (pixelsPerMetre < 10 || pixelsPerMetre > 400)
    throw std::invalid_argument("renderFieldPaths: pixelsPerMetre is 10 to 400, not " +
                                std::to_string(pixelsPerMetre));
  for (const FieldPath& p : paths)
    if (p.thickness < 1 || p.thickness > 20)
      throw std::invalid_argument("renderFieldPaths: path '" + p.label + "' has thickness " +
                                  std::to_string(p.thickness) + " (1 to 20)");
  const double length = field.carpetLength(), width = field.carpetWidth();
  if (!(length >= 1 && width >= 1 && length <= 100 && width <= 100))
    throw std::invalid_argument("renderFieldPaths: the carpet must be 1 to 100 m each way");
  FieldCanvas c;
  c.scale = pixelsPerMetre;
  const int w = int(std::lround(length * c.scale)), h = int(std::lround(width * c.scale));
  c.cx = w / 2.0;
  c.cy = h / 2.0;
  cv::Mat img(h, w, CV_8UC3, kCarpet);
  drawFieldMarkings(img, c, field);
  for (const FieldPath& p : paths)
    drawFieldPath(img, c, p);
  drawFieldLegend(img, paths);
  return img;
}

}  // namespace splkit::plot
