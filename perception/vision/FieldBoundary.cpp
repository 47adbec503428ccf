#include "perception/vision/FieldBoundary.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

namespace splkit::vision {

namespace {

// The highest row at which column u is scanned: a margin above the horizon, or the image top.
int scanTop(const CameraModel* camera, double u, int height, double margin) {
  if (!camera) return 0;
  const double h = camera->horizonV(u);
  if (std::isnan(h)) return 0;
  if (h >= height) return height;  // the camera sees no ground in this column
  return std::max(0, static_cast<int>(std::floor(h - margin * height)));
}

// Carpet for the boundary: a chroma of the field's hue, within about 25 degrees of the peak's direction
// from neutral, at least a quarter as far from neutral (and 4 levels) and at most 3 times as far,
// whatever the brightness. Shade shrinks the carpet's chroma towards neutral and sunlight stretches it,
// both beyond the colour classes' Y range and chroma radius (hulks_seg_00165: a sunlit stripe, 00276: a
// dim carpet whose chroma noise exceeds the radius), while white, black and grey stay near neutral and
// walls, boards and floors of other colours point elsewhere.
struct CarpetTest {
  int pu, pv;       // the peak's offset from neutral (128 - U, 128 - V)
  std::int64_t m2;  // and its squared length

  explicit CarpetTest(const FieldColour& c) : pu(128 - c.uPeak), pv(128 - c.vPeak), m2(pu * pu + pv * pv) {}
  bool operator()(int u, int v) const {
    const int su = 128 - u, sv = 128 - v;
    const std::int64_t dot = su * pu + sv * pv, s2 = su * su + sv * sv;
    // cos^2(25 deg) = 0.82; 0.25^2 = 1 / 16; 3^2 = 9. 64 bits: 100 dot^2 reaches 1e11 (found by fuzzing).
    return dot > 0 && 100 * dot * dot >= 82 * s2 * m2 && 16 * s2 >= m2 && s2 >= 16 && s2 <= 9 * m2;
  }
};

// The top of the carpet in one column, scanning up from the bottom: the upper end of the stretch of the
// column with the highest score, a field sample counting +1 and any other -`penalty` (the maximum-sum
// stretch, found in one pass). The carpet is the stretch where field samples are dense; lines, a ball or
// a robot in front of it lower the score only for their height, a non-field band beyond the carpet
// (a wall, a board, the hall) ends it, and green beyond that band (a banner) would have to outweigh the
// carpet to win. What lies below the carpet (the robot's own body) is left out like anything else.
// `height` when no stretch reaches `minScore`.
int columnTop(const YuyvView& im, const CarpetTest& carpet, int u, int vTop, int step, double penalty,
              double minScore) {
  const int H = im.height;
  double sum = 0, best = 0;
  int top = H;
  for (int v = H - 1 - (H - 1) % step; v >= vTop; v -= step) {
    const std::uint8_t* px = im.row(v) + 2 * (u & ~1);
    sum += carpet(px[1], px[3]) ? 1.0 : -penalty;
    if (sum < 0) sum = 0;  // a new stretch starts above here
    if (sum > best) best = sum, top = v;
  }
  return best >= minScore ? top : H;
}

struct ColumnTop {
  double u, v;
};

// Drops columns far above the median of the five around them: green seen beyond the carpet (a banner,
// a green logo on a board) in one or two columns, which the hull would otherwise follow up. Dents (below
// the neighbours) stay: the hull bridges them.
std::vector<ColumnTop> dropSpikes(const std::vector<ColumnTop>& tops, double tolerance) {
  std::vector<ColumnTop> kept;
  kept.reserve(tops.size());
  const int n = static_cast<int>(tops.size());
  for (int i = 0; i < n; ++i) {
    std::array<double, 5> near{};
    int m = 0;
    for (int j = std::max(0, i - 2); j <= std::min(n - 1, i + 2); ++j) {
      int k = m++;  // insertion sort: at most five values
      for (; k > 0 && near[k - 1] > tops[j].v; --k)
        near[k] = near[k - 1];
      near[k] = tops[j].v;
    }
    const double median = m % 2 ? near[m / 2] : 0.5 * (near[m / 2 - 1] + near[m / 2]);
    if (tops[i].v < median - tolerance) continue;
    kept.push_back(tops[i]);
  }
  return kept;
}

// The lower convex hull in v (the image's upper envelope bridged over dents) of points sorted by u.
std::vector<Eigen::Vector2d> lowerHull(const std::vector<ColumnTop>& pts) {
  std::vector<Eigen::Vector2d> hull;
  for (const ColumnTop& t : pts) {
    const Eigen::Vector2d p(t.u, t.v);
    while (hull.size() >= 2) {
      const Eigen::Vector2d a = hull[hull.size() - 2], b = hull.back();
      const double cross = (b.x() - a.x()) * (p.y() - a.y()) - (b.y() - a.y()) * (p.x() - a.x());
      if (cross > 0) break;
      hull.pop_back();
    }
    hull.push_back(p);
  }
  return hull;
}

bool usable(const FieldBoundaryParameters& p) {
  return p.columns >= 2 && p.rowStep >= 1 && p.minRun >= 1 && p.minFieldColumns >= 1 &&
         std::isfinite(p.nonFieldPenalty) && p.nonFieldPenalty > 0 && std::isfinite(p.horizonMargin) &&
         std::isfinite(p.outlierFraction);
}

}  // namespace

FieldBoundaryPercept estimateFieldBoundary(const YuyvView& image, const FieldColour& colour,
                                           const CameraModel* camera, const FieldBoundaryParameters& params) {
  if (image.empty()) throw ImageError("field boundary: empty image");
  checkYuyvSize(image.width, image.height, "field boundary");
  FieldBoundaryPercept out;
  const int W = image.width, H = image.height;
  if (!colour.valid || !usable(params) || W < 4 || H < 4 * params.rowStep) return out;
  const int n = std::min(params.columns, W / 2);
  const CarpetTest carpet(colour);
  std::vector<ColumnTop> tops;
  tops.reserve(n);
  int withField = 0;
  for (int k = 0; k < n; ++k) {
    const int u = std::min(W - 1, static_cast<int>((k + 0.5) * W / n));
    const int vTop = scanTop(camera, u + 0.5, H, params.horizonMargin);
    const int top =
        vTop >= H ? H
                  : columnTop(image, carpet, u, vTop, params.rowStep, params.nonFieldPenalty, params.minRun);
    // A column without carpet is left out rather than pulling the fit to the image bottom: it is mostly
    // a robot close to the camera covering the whole column, which at the image's sides the hull could
    // not bridge (the robot detector then finds no field below that robot).
    if (top >= H) continue;
    ++withField;
    // Within a step of the scan's upper end the carpet reaches on beyond it.
    tops.push_back({u + 0.5, top <= vTop + params.rowStep ? static_cast<double>(vTop) : top});
  }
  if (withField < params.minFieldColumns) return out;
  const std::vector<Eigen::Vector2d> hull = lowerHull(dropSpikes(tops, params.outlierFraction * H));
  out.points.reserve(hull.size() + 2);
  out.points.emplace_back(0.0, std::clamp(hull.front().y(), 0.0, H - 1.0));
  for (const Eigen::Vector2d& p : hull)
    out.points.emplace_back(p.x(), std::clamp(p.y(), 0.0, H - 1.0));
  out.points.emplace_back(static_cast<double>(W), std::clamp(hull.back().y(), 0.0, H - 1.0));
  return out;
}

FieldBoundaryPercept fieldBoundaryWithoutPose(const YuyvView& image) {
  const FieldColour colour = estimateFieldColour(image, nullptr, FieldColourParameters{});
  return estimateFieldBoundary(image, colour, nullptr);
}

}  // namespace splkit::vision
