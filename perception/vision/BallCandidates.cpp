#include "perception/vision/BallCandidates.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>

namespace splkit::vision {

namespace {

// Integral images (one row and column of zeros in front) of a half-resolution copy: brightness, its
// square, and chroma saturation |U-128| + |V-128|. Half resolution because the smallest ball worth
// finding is ~10 px across, and it quarters the work.
struct HalfIntegrals {
  int w = 0, h = 0;
  std::vector<std::int64_t> y, y2, s;

  std::int64_t box(const std::vector<std::int64_t>& t, int x0, int y0, int x1, int y1) const {
    // [x0, x1) x [y0, y1), clamped by the caller
    const int W = w + 1;
    return t[y1 * W + x1] - t[y0 * W + x1] - t[y1 * W + x0] + t[y0 * W + x0];
  }
};

HalfIntegrals integrals(const YuyvView& im) {
  HalfIntegrals t;
  t.w = im.width / 2, t.h = im.height / 2;
  const int W = t.w + 1;
  t.y.assign(static_cast<std::size_t>(W) * (t.h + 1), 0);
  t.y2 = t.y, t.s = t.y;
  for (int v = 0; v < t.h; ++v) {
    const std::uint8_t* r0 = im.row(2 * v);
    const std::uint8_t* r1 = im.row(2 * v + 1);
    std::int64_t ry = 0, ry2 = 0, rs = 0;
    for (int u = 0; u < t.w; ++u) {
      // Pixel pair u covers full-resolution columns 2u, 2u+1: Y0 U Y1 V in both rows.
      const int y = (r0[4 * u] + r0[4 * u + 2] + r1[4 * u] + r1[4 * u + 2] + 2) >> 2;
      const int s =
          (std::abs(r0[4 * u + 1] + r1[4 * u + 1] - 256) + std::abs(r0[4 * u + 3] + r1[4 * u + 3] - 256)) >>
          1;
      ry += y, ry2 += y * y, rs += s;
      const std::size_t i = static_cast<std::size_t>(v + 1) * W + u + 1, above = i - W;
      t.y[i] = t.y[above] + ry, t.y2[i] = t.y2[above] + ry2, t.s[i] = t.s[above] + rs;
    }
  }
  return t;
}

struct Stats {
  double mean = 0, sd = 0, sat = 0;
};

// Mean, standard deviation of brightness and mean saturation over a clamped square; n = 0 if empty.
Stats squareStats(const HalfIntegrals& t, double cx, double cy, double half, double* area) {
  const int x0 = std::max(0, static_cast<int>(std::lround(cx - half)));
  const int y0 = std::max(0, static_cast<int>(std::lround(cy - half)));
  const int x1 = std::min(t.w, static_cast<int>(std::lround(cx + half)) + 1);
  const int y1 = std::min(t.h, static_cast<int>(std::lround(cy + half)) + 1);
  Stats st;
  *area = 0;
  if (x1 <= x0 || y1 <= y0) return st;
  const double n = static_cast<double>(x1 - x0) * (y1 - y0);
  const double sy = static_cast<double>(t.box(t.y, x0, y0, x1, y1));
  const double sy2 = static_cast<double>(t.box(t.y2, x0, y0, x1, y1));
  st.mean = sy / n;
  st.sd = std::sqrt(std::max(0.0, sy2 / n - st.mean * st.mean));
  st.sat = static_cast<double>(t.box(t.s, x0, y0, x1, y1)) / n;
  *area = n;
  return st;
}

// A window's score: the print's contrast inside, times how much less colourful the inside is than the
// ring around it, times how much brighter. Each factor is bounded so that none alone decides.
double windowScore(const HalfIntegrals& t, double cx, double cy, double r) {
  double nIn = 0, nBall = 0, nOuter = 0;
  const Stats in = squareStats(t, cx, cy, 0.7 * r, &nIn);
  const Stats ball = squareStats(t, cx, cy, r, &nBall);
  const Stats outer = squareStats(t, cx, cy, 1.7 * r, &nOuter);
  const double nRing = nOuter - nBall;
  if (nIn < 4 || nRing < 4) return 0;
  const double ringY = (outer.mean * nOuter - ball.mean * nBall) / nRing;
  const double ringS = (outer.sat * nOuter - ball.sat * nBall) / nRing;
  const double contrast = std::min(1.0, in.sd / (in.mean + 20.0));
  const double neutral = std::clamp(1.0 - in.sat / (ringS + 6.0), 0.0, 1.0);
  const double bright = std::clamp(0.6 + (in.mean - ringY) / (ringY + 30.0), 0.0, 1.6);
  return contrast * (0.25 + neutral) * bright;
}

// The radii (half resolution) tried in one image.
std::vector<double> radii(const BallCandidateParameters& p) {
  std::vector<double> out;
  for (double r = p.minRadius; r <= p.maxRadius * 1.0001; r *= p.scaleStep)
    out.push_back(r / 2.0);
  return out;
}

struct Window {
  float score;
  float cx, cy, r;  // half resolution
};

// Local maxima of one scale's score grid.
void scaleMaxima(const HalfIntegrals& t, double r, const BallCandidateParameters& p,
                 const CandidateContext& ctx, const std::vector<double>& rowRadius,
                 std::vector<Window>& out) {
  const double step = std::max(2.0, std::round(r / 2.0));  // <= half a radius; 2 px at least
  const int gw = static_cast<int>(t.w / step), gh = static_cast<int>(t.h / step);
  if (gw < 3 || gh < 3) return;
  std::vector<float> grid(static_cast<std::size_t>(gw) * gh, 0.0f);
  for (int j = 0; j < gh; ++j) {
    const double cy = (j + 0.5) * step;
    const int vFull = static_cast<int>(2 * cy);
    if (!rowRadius.empty()) {
      const double e = rowRadius[std::min<std::size_t>(rowRadius.size() - 1, static_cast<std::size_t>(cy))];
      if (!(e > 0) || std::abs(2 * r - e) > p.sizeTolerance * e) continue;
    }
    for (int i = 0; i < gw; ++i) {
      const double cx = (i + 0.5) * step;
      if (ctx.upperLimit && 2 * cy < ctx.upperLimit(2 * cx) - 2 * r) continue;
      if (ctx.masked && ctx.masked(static_cast<int>(2 * cx), vFull)) continue;
      grid[static_cast<std::size_t>(j) * gw + i] = static_cast<float>(windowScore(t, cx, cy, r));
    }
  }
  for (int j = 0; j < gh; ++j) {
    for (int i = 0; i < gw; ++i) {
      const float s = grid[static_cast<std::size_t>(j) * gw + i];
      if (s < p.minScore) continue;
      bool peak = true;
      for (int dj = -1; dj <= 1 && peak; ++dj) {
        for (int di = -1; di <= 1; ++di) {
          const int a = i + di, b = j + dj;
          if ((di || dj) && a >= 0 && b >= 0 && a < gw && b < gh &&
              grid[static_cast<std::size_t>(b) * gw + a] > s) {
            peak = false;
            break;
          }
        }
      }
      if (peak)
        out.push_back({s, static_cast<float>((i + 0.5) * step), static_cast<float>((j + 0.5) * step),
                       static_cast<float>(r)});
    }
  }
}

}  // namespace

std::vector<BallCandidate> findBallCandidates(const YuyvView& image, const BallCandidateParameters& p,
                                              const CandidateContext& ctx) {
  std::vector<BallCandidate> out;
  if (image.empty() || image.width < 8 || image.height < 8) return out;
  const HalfIntegrals t = integrals(image);
  std::vector<double> rowRadius;
  if (ctx.expectedRadius) {
    rowRadius.resize(t.h);
    for (int v = 0; v < t.h; ++v)
      rowRadius[v] = ctx.expectedRadius(image.width / 2.0, 2.0 * v + 1.0);
  }
  std::vector<Window> windows;
  for (double r : radii(p))
    scaleMaxima(t, r, p, ctx, rowRadius, windows);
  std::sort(windows.begin(), windows.end(), [](const Window& a, const Window& b) {
    if (a.score != b.score) return a.score > b.score;
    return a.cy != b.cy ? a.cy < b.cy : a.cx < b.cx;  // a total order: the same image, the same list
  });
  for (const Window& w : windows) {
    if (static_cast<int>(out.size()) >= p.maxCandidates) break;
    const Eigen::Vector2d c(2.0 * w.cx, 2.0 * w.cy);
    const double r = 2.0 * w.r;
    const bool suppressed = std::any_of(out.begin(), out.end(), [&](const BallCandidate& k) {
      return (k.centre - c).norm() < 0.8 * std::max(k.radius, r) &&
             std::max(k.radius, r) < 2.2 * std::min(k.radius, r);
    });
    if (!suppressed) out.push_back({c, r, w.score});
  }
  return out;
}

}  // namespace splkit::vision
