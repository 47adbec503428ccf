#include "perception/vision/BallPatch.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <numbers>

namespace splkit::vision {

namespace {

constexpr int kSub = 2;  // samples per grid cell and axis: a cell of a large ball spans many pixels
constexpr int kN = kPatchSide;

struct Grid {
  std::array<float, kN * kN> y{};
  std::array<float, kChromaSide * kChromaSide> sat{};
};

Grid sample(const YuyvView& im, const Eigen::Vector2d& centre, double radius, const PatchSampling& s) {
  Grid g;
  const double half = kPatchSpan * radius;
  const double step = 2.0 * half / (kN * kSub);
  const double c = std::cos(s.angle), sn = std::sin(s.angle);
  constexpr int kChromaCell = kN * kSub / kChromaSide;
  for (int j = 0; j < kN * kSub; ++j) {
    for (int i = 0; i < kN * kSub; ++i) {
      double dx = -half + (i + 0.5) * step;
      const double dy = -half + (j + 0.5) * step;
      if (s.mirror) dx = -dx;
      const double u = centre.x() + c * dx - sn * dy, v = centre.y() + sn * dx + c * dy;
      const int pu = std::clamp(static_cast<int>(u), 0, im.width - 1);
      const int pv = std::clamp(static_cast<int>(v), 0, im.height - 1);
      const YuyvPixel p = im.pixel(pu, pv);
      g.y[(j / kSub) * kN + i / kSub] += static_cast<float>(p.y * s.gain + s.offset);
      g.sat[(j / kChromaCell) * kChromaSide + i / kChromaCell] +=
          static_cast<float>(std::abs(p.u - 128) + std::abs(p.v - 128));
    }
  }
  for (float& v : g.y)
    v /= kSub * kSub;
  for (float& v : g.sat)
    v /= kChromaCell * kChromaCell * 64.0f;
  return g;
}

// Orientation histograms of the grid's central-difference gradients, magnitude-weighted, the whole
// descriptor L2-normalised and clipped at 0.2 (then normalised again), as HOG does against single
// strong edges dominating.
void hog(const std::array<float, kN * kN>& y, float* out) {
  constexpr int kCell = kN / kHogCells;
  std::array<float, kHogCells * kHogCells * kHogBins> h{};
  for (int j = 0; j < kN; ++j) {
    for (int i = 0; i < kN; ++i) {
      const float gx = y[j * kN + std::min(kN - 1, i + 1)] - y[j * kN + std::max(0, i - 1)];
      const float gy = y[std::min(kN - 1, j + 1) * kN + i] - y[std::max(0, j - 1) * kN + i];
      const float mag = std::sqrt(gx * gx + gy * gy);
      double a = std::atan2(gy, gx);
      if (a < 0) a += std::numbers::pi;
      const int bin = std::min(kHogBins - 1, static_cast<int>(a / std::numbers::pi * kHogBins));
      h[((j / kCell) * kHogCells + i / kCell) * kHogBins + bin] += mag;
    }
  }
  for (int pass = 0; pass < 2; ++pass) {
    double norm = 1e-6;
    for (float v : h)
      norm += static_cast<double>(v) * v;
    const float inv = static_cast<float>(1.0 / std::sqrt(norm));
    for (float& v : h)
      v = pass == 0 ? std::min(0.2f, v * inv) : v * inv;
  }
  std::copy(h.begin(), h.end(), out);
}

}  // namespace

bool ballPatchFeatures(const YuyvView& im, const Eigen::Vector2d& centre, double radius, PatchFeatures& out,
                       const PatchSampling& s) {
  if (im.empty() || !(radius > 0) || !std::isfinite(centre.x()) || !std::isfinite(centre.y())) return false;
  const Grid g = sample(im, centre, radius, s);
  double sum = 0, sum2 = 0;
  for (float v : g.y)
    sum += v, sum2 += static_cast<double>(v) * v;
  const double n = static_cast<double>(g.y.size());
  const double mean = sum / n, sd = std::sqrt(std::max(0.0, sum2 / n - mean * mean));
  const double scale = 1.0 / (sd + 8.0);  // +8: a flat patch is not blown up into noise
  int k = 0;
  for (int j = 0; j < kCoarseSide; ++j) {
    for (int i = 0; i < kCoarseSide; ++i) {
      const int a = 2 * j * kN + 2 * i;
      const double v = 0.25 * (g.y[a] + g.y[a + 1] + g.y[a + kN] + g.y[a + kN + 1]);
      out[k++] = static_cast<float>((v - mean) * scale);
    }
  }
  hog(g.y, out.data() + k);
  k += kHogCells * kHogCells * kHogBins;
  for (float v : g.sat)
    out[k++] = v;
  out[k++] = static_cast<float>(std::clamp(mean, 0.0, 255.0) / 255.0);
  out[k++] = static_cast<float>(sd / 64.0);
  return true;
}

}  // namespace splkit::vision
