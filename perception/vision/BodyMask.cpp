#include "perception/vision/BodyMask.h"

#include <algorithm>
#include <cmath>

namespace splkit::vision {

namespace bodymask {
namespace {

using Vec2 = Eigen::Vector2d;

// Points this close to the image plane or behind it are cut off (CameraModel::pointToPixel's limit).
constexpr double kNear = 1e-3;
// A part's points in front of the camera plus where the hull's segments cross the near plane.
constexpr std::size_t kMaxProjected =
    BodyMask::kMaxPartPoints + BodyMask::kMaxPartPoints * BodyMask::kMaxPartPoints / 4;
// The same hull cut to the image rectangle: each cut adds at most one vertex.
constexpr std::size_t kMaxPolygon = kMaxProjected + 4;

double cross(const Vec2& o, const Vec2& a, const Vec2& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

// The hull of a point set cut by the plane x = kNear (camera frame) is the hull of its points in front
// and of the points where the segments joining one in front to one behind cross the plane: every vertex
// of the cut hull is one of these, and all of them lie in it. Projected into `out`; returns the count.
int clipAndProject(const std::array<Eigen::Vector3d, BodyMask::kMaxPartPoints>& q, int n,
                   const CameraIntrinsics& k, std::array<Vec2, kMaxProjected>& out) {
  int m = 0;
  const auto project = [&](const Eigen::Vector3d& c) {
    out[static_cast<std::size_t>(m++)] = Vec2(k.cx - k.fx * c.y() / c.x(), k.cy - k.fy * c.z() / c.x());
  };
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d& a = q[static_cast<std::size_t>(i)];
    if (a.x() < kNear) continue;
    project(a);
    for (int j = 0; j < n; ++j) {
      const Eigen::Vector3d& b = q[static_cast<std::size_t>(j)];
      if (b.x() >= kNear) continue;
      const double t = (a.x() - kNear) / (a.x() - b.x());
      Eigen::Vector3d c = a + t * (b - a);
      c.x() = kNear;  // exactly on the plane, whatever the rounding
      project(c);
    }
  }
  return m;
}

// Andrew's monotone chain over points sorted by (x, y): the chain of least y (image top, since v grows
// downwards) and of greatest y (image bottom), both from the leftmost point to the rightmost.
void monotoneChains(std::span<const Vec2> sorted, std::array<Vec2, kMaxPolygon>& top, std::size_t& nTop,
                    std::array<Vec2, kMaxPolygon>& bottom, std::size_t& nBottom) {
  nTop = nBottom = 0;
  for (const Vec2& p : sorted) {
    while (nTop >= 2 && cross(top[nTop - 2], top[nTop - 1], p) <= 0)
      --nTop;
    top[nTop++] = p;
    while (nBottom >= 2 && cross(bottom[nBottom - 2], bottom[nBottom - 1], p) >= 0)
      --nBottom;
    bottom[nBottom++] = p;
  }
}

// A chain's y at n points x0, x0 + 0.5, x0 + 1, ... (column edges and centres), each clamped to the
// chain's x range, into `out`: one walk along the segments. Vertical segments (at the ends) give their
// first vertex; the callers take the vertices' own extremes separately.
void sampleChain(std::span<const Vec2> chain, double x0, std::size_t n, double* out) {
  const double xMin = chain.front().x(), xMax = chain.back().x();
  const std::size_t last = chain.size() - 1;
  std::size_t i = 0;
  const auto slopeOf = [&](std::size_t s) {
    const double dx = chain[s + 1].x() - chain[s].x();
    return dx > 0.0 ? (chain[s + 1].y() - chain[s].y()) / dx : 0.0;
  };
  double slope = last > 0 ? slopeOf(0) : 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    const double x = std::clamp(x0 + 0.5 * static_cast<double>(k), xMin, xMax);
    while (i + 1 < last && chain[i + 1].x() < x)
      slope = slopeOf(++i);
    out[k] = chain[i].y() + (x - chain[i].x()) * slope;
  }
}

// A row coordinate (possibly huge: a part near the camera plane) as an int within [lo, hi].
int clampRow(double v, int lo, int hi) {
  return static_cast<int>(std::clamp(v, static_cast<double>(lo), static_cast<double>(hi)));
}

}  // namespace
}  // namespace bodymask

using bodymask::Vec2;

std::array<Eigen::Vector3d, 8> BodyBox::corners() const {
  std::array<Eigen::Vector3d, 8> c;
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d s((i & 1) ? 1.0 : -1.0, (i & 2) ? 1.0 : -1.0, (i & 4) ? 1.0 : -1.0);
    c[static_cast<std::size_t>(i)] = pose * Eigen::Vector3d(s.cwiseProduct(halfSize));
  }
  return c;
}

bool BodyMask::reset(const CameraModel& camera) {
  parts_.clear();
  runs_.clear();
  outlines_.clear();
  k_ = camera.intrinsics();
  const bool ok = k_.valid() && k_.height <= 32767 && k_.width <= (1 << 20);
  width_ = ok ? k_.width : 0;
  height_ = ok ? k_.height : 0;
  groundToCamera_ = camera.cameraToGround().inverse();
  contour_.assign(static_cast<std::size_t>(width_), height_);
  return ok;
}

bool BodyMask::compute(const CameraModel& camera, std::span<const BodyBox> boxes) {
  bool ok = reset(camera);
  for (const BodyBox& b : boxes)
    ok = addBox(b) && ok;
  return ok;
}

bool BodyMask::addBox(const BodyBox& box) {
  const std::array<Eigen::Vector3d, 8> c = box.corners();
  return addPart(c);
}

bool BodyMask::addPart(std::span<const Eigen::Vector3d> points) {
  using namespace bodymask;
  if (width_ <= 0 || points.empty() || points.size() > static_cast<std::size_t>(kMaxPartPoints)) return false;
  std::array<Eigen::Vector3d, kMaxPartPoints> q;
  const int n = static_cast<int>(points.size());
  for (int i = 0; i < n; ++i) {
    if (!points[static_cast<std::size_t>(i)].allFinite()) return false;
    q[static_cast<std::size_t>(i)] = groundToCamera_ * points[static_cast<std::size_t>(i)];
  }
  std::array<Vec2, kMaxProjected> projected;
  const int m = clipAndProject(q, n, k_, projected);
  if (m == 0) return true;  // wholly behind the camera
  std::sort(projected.begin(), projected.begin() + m,
            [](const Vec2& a, const Vec2& b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
  std::array<Vec2, kMaxPolygon> top, bottom;
  std::size_t nTop = 0, nBottom = 0;
  monotoneChains(std::span<const Vec2>(projected.data(), static_cast<std::size_t>(m)), top, nTop, bottom,
                 nBottom);
  addProjected(std::span<const Vec2>(top.data(), nTop), std::span<const Vec2>(bottom.data(), nBottom));
  return true;
}

void BodyMask::addProjected(std::span<const Vec2> top, std::span<const Vec2> bottom) {
  using namespace bodymask;
  const double xMin = top.front().x(), xMax = top.back().x();
  double yMin = top.front().y(), yMax = bottom.front().y();
  for (const Vec2& p : top)
    yMin = std::min(yMin, p.y());
  for (const Vec2& p : bottom)
    yMax = std::max(yMax, p.y());
  if (xMax < 0.0 || xMin >= width_ || yMax <= 0.0 || yMin >= height_) return;  // outside the image
  const int u0 = static_cast<int>(std::floor(std::max(xMin, 0.0)));
  const int u1 = static_cast<int>(std::floor(std::min(xMax, width_ - 1.0))) + 1;
  const auto cols = static_cast<std::size_t>(u1 - u0);
  // The chains at every column's edges and centre (sample 2i: column u0 + i's left edge, 2i + 1 its
  // centre), then their extremes over each column's width [u, u+1] (the conservative contour) and at its
  // centre (the exact runs).
  const std::size_t samples = 2 * cols + 1;
  topSamples_.resize(samples);
  bottomSamples_.resize(samples);
  sampleChain(top, u0, samples, topSamples_.data());
  sampleChain(bottom, u0, samples, bottomSamples_.data());
  spanTop_.resize(cols);
  spanBottom_.resize(cols);
  const std::size_t firstRun = runs_.size();
  runs_.resize(firstRun + cols);
  for (std::size_t i = 0; i < cols; ++i) {
    const double c = u0 + static_cast<double>(i) + 0.5;
    Run& run = runs_[firstRun + i];
    run = Run{1, 0};
    if (c >= xMin && c <= xMax) {
      run.first = static_cast<std::int16_t>(clampRow(std::ceil(topSamples_[2 * i + 1] - 0.5), 0, height_));
      run.last =
          static_cast<std::int16_t>(clampRow(std::floor(bottomSamples_[2 * i + 1] - 0.5), -1, height_ - 1));
    }
    spanTop_[i] = std::min(topSamples_[2 * i], topSamples_[2 * i + 2]);
    spanBottom_[i] = std::max(bottomSamples_[2 * i], bottomSamples_[2 * i + 2]);
  }
  // A vertex lies in the column it falls in (and the one to its left, when on their shared edge).
  const auto vertexExtremes = [&](std::span<const Vec2> chain, std::vector<double>& span, bool least) {
    for (const Vec2& p : chain) {
      const double col = std::floor(p.x());
      for (double w : {col, p.x() == col ? col - 1 : col}) {
        if (w < u0 || w >= u1) continue;
        double& s = span[static_cast<std::size_t>(w - u0)];
        s = least ? std::min(s, p.y()) : std::max(s, p.y());
      }
    }
  };
  vertexExtremes(top, spanTop_, true);
  vertexExtremes(bottom, spanBottom_, false);
  bool touched = false;
  for (std::size_t i = 0; i < cols; ++i) {
    if (spanTop_[i] >= height_ || spanBottom_[i] <= 0.0) continue;
    int& row = contour_[static_cast<std::size_t>(u0) + i];
    row = std::min(row, clampRow(std::floor(spanTop_[i]), 0, height_ - 1));
    touched = true;
  }
  if (!touched) {
    runs_.resize(firstRun);
    return;
  }
  const std::size_t firstVertex = outlines_.size();
  outlines_.insert(outlines_.end(), top.begin(), top.end());
  for (std::size_t i = bottom.size() - 1; i-- > 1;)  // the bottom chain back, without its two ends
    outlines_.push_back(bottom[i]);
  parts_.push_back(Part{u0, u1, firstRun, firstVertex, outlines_.size() - firstVertex});
}

bool BodyMask::masked(int u, int v) const {
  if (u < 0 || v < 0 || u >= width_ || v >= height_) return false;
  if (v < contour_[static_cast<std::size_t>(u)]) return false;
  for (const Part& p : parts_) {
    if (u < p.u0 || u >= p.u1) continue;
    const Run& r = runs_[p.runs + static_cast<std::size_t>(u - p.u0)];
    if (v >= r.first && v <= r.last) return true;
  }
  return false;
}

std::span<const Eigen::Vector2d> BodyMask::outline(std::size_t part) const {
  if (part >= parts_.size()) return {};
  const Part& p = parts_[part];
  return std::span<const Eigen::Vector2d>(outlines_.data() + p.outline, p.vertices);
}

}  // namespace splkit::vision
