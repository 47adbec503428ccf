#include "modules/sim/ImagingEffects.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "framework/Random.h"

namespace splkit::render {

namespace {

void require(bool ok, const char* what) {
  if (!ok) throw std::invalid_argument(std::string("CameraRenderer::render: ") + what);
}

bool within(double x, double lo, double hi) {
  return x >= lo && x <= hi;  // false for NaN
}

// The image as three planes (Y at full width, U and V at half), which the blurs filter one by one.
struct Planes {
  int w = 0, h = 0, cw = 0;
  std::vector<std::uint8_t> y, u, v;
};

Planes split(const std::uint8_t* p, int W, int H) {
  Planes s{W, H, W / 2, {}, {}, {}};
  const std::size_t pairs = static_cast<std::size_t>(W / 2) * H;
  s.y.resize(2 * pairs), s.u.resize(pairs), s.v.resize(pairs);
  for (std::size_t i = 0; i < pairs; ++i) {
    s.y[2 * i] = p[4 * i], s.u[i] = p[4 * i + 1], s.y[2 * i + 1] = p[4 * i + 2], s.v[i] = p[4 * i + 3];
  }
  return s;
}

void merge(const Planes& s, std::uint8_t* p) {
  const std::size_t pairs = s.u.size();
  for (std::size_t i = 0; i < pairs; ++i) {
    p[4 * i] = s.y[2 * i], p[4 * i + 1] = s.u[i], p[4 * i + 2] = s.y[2 * i + 1], p[4 * i + 3] = s.v[i];
  }
}

// Gaussian weights of radius ceil(3 sigma) in 1/2^14, summing to exactly 2^14.
std::vector<int> gaussianKernel(double sigma) {
  const int r = std::max(1, static_cast<int>(std::ceil(3 * sigma)));
  std::vector<double> w(static_cast<std::size_t>(2 * r + 1));
  double sum = 0;
  for (int i = -r; i <= r; ++i)
    sum += w[static_cast<std::size_t>(i + r)] = std::exp(-0.5 * i * i / (sigma * sigma));
  std::vector<int> k(w.size());
  int total = 0;
  for (std::size_t i = 0; i < w.size(); ++i)
    total += k[i] = static_cast<int>(std::lround(w[i] / sum * 16384));
  k[static_cast<std::size_t>(r)] += 16384 - total;
  return k;
}

// One plane filtered along rows (step 1) or columns (step w) with edge clamping.
void convolve(std::vector<std::uint8_t>& plane, int w, int h, const std::vector<int>& k, bool alongRows) {
  const int r = static_cast<int>(k.size() / 2);
  const int n = alongRows ? w : h, lines = alongRows ? h : w;
  const std::size_t step = alongRows ? 1 : static_cast<std::size_t>(w),
                    lineStep = alongRows ? static_cast<std::size_t>(w) : 1;
  std::vector<std::uint8_t> line(static_cast<std::size_t>(n + 2 * r));
  for (int l = 0; l < lines; ++l) {
    std::uint8_t* base = plane.data() + l * lineStep;
    for (int i = -r; i < n + r; ++i)
      line[static_cast<std::size_t>(i + r)] = base[std::clamp(i, 0, n - 1) * step];
    for (int i = 0; i < n; ++i) {
      int acc = 8192;
      for (int j = 0; j <= 2 * r; ++j)
        acc += k[static_cast<std::size_t>(j)] * line[static_cast<std::size_t>(i + j)];
      base[i * step] = static_cast<std::uint8_t>(std::min(acc >> 14, 255));
    }
  }
}

// Adds the plane shifted by (dx, dy) (edge pixels repeated) into acc.
void addShifted(const std::vector<std::uint8_t>& plane, int w, int h, int dx, int dy,
                std::vector<std::uint16_t>& acc) {
  const int lo = std::clamp(-dx, 0, w), hi = std::clamp(w - dx, lo, w);
  for (int v = 0; v < h; ++v) {
    const std::uint8_t* src = plane.data() + static_cast<std::size_t>(std::clamp(v + dy, 0, h - 1)) * w;
    std::uint16_t* __restrict d = acc.data() + static_cast<std::size_t>(v) * w;
    for (int u = 0; u < lo; ++u)
      d[u] = static_cast<std::uint16_t>(d[u] + src[0]);
    for (int u = lo; u < hi; ++u)
      d[u] = static_cast<std::uint16_t>(d[u] + src[u + dx]);
    for (int u = hi; u < w; ++u)
      d[u] = static_cast<std::uint16_t>(d[u] + src[w - 1]);
  }
}

void meanInto(const std::vector<std::uint16_t>& acc, int n, std::vector<std::uint8_t>& plane) {
  const float inv = 1.0f / static_cast<float>(n);
  for (std::size_t i = 0; i < plane.size(); ++i)
    plane[i] = static_cast<std::uint8_t>(std::min(static_cast<float>(acc[i]) * inv + 0.5f, 255.0f));
}

// A shadow band: the pixels whose distance along `normal` from the image centre lies in [lo, hi).
struct Band {
  float nx, ny, lo, hi;
};

std::vector<Band> shadowBands(const ImagingSettings& im, int W, int H) {
  // Placed from the look seed so that a scene's shadows stay put while the noise changes.
  Random rng(streamSeed(im.lookSeed, 0x5AD0u));
  const float diag = std::hypot(static_cast<float>(W), static_cast<float>(H));
  std::vector<Band> bands;
  for (int i = 0; i < im.shadowBands; ++i) {
    const double a = rng.uniform(0, M_PI);
    const float centre = static_cast<float>(rng.uniform(-0.4, 0.4)) * diag,
                width = static_cast<float>(rng.uniform(0.04, 0.2)) * diag;
    bands.push_back({static_cast<float>(std::cos(a)), static_cast<float>(std::sin(a)), centre - width / 2,
                     centre + width / 2});
  }
  return bands;
}

}  // namespace

void validateImaging(const ImagingSettings& im) {
  require(within(im.carpetHueShift, -M_PI, M_PI), "carpet hue shift must be in [-pi, pi] rad");
  require(within(im.carpetSaturation, 0, 3), "carpet saturation must be in [0, 3]");
  require(within(im.carpetBrightness, 0.1, 3), "carpet brightness must be in [0.1, 3]");
  require(within(im.illuminationGradient, -1, 1), "illumination gradient must be in [-1, 1]");
  require(within(im.illuminationAngle, -4 * M_PI, 4 * M_PI), "illumination angle must be in [-4 pi, 4 pi]");
  require(within(im.vignetting, 0, 1), "vignetting must be in [0, 1]");
  require(im.shadowBands >= 0 && im.shadowBands <= 8, "shadow bands must be 0 .. 8");
  require(within(im.shadowDepth, 0, 1), "shadow depth must be in [0, 1]");
  require(within(im.whiteBalanceRed, 0.25, 4), "white balance red gain must be in [0.25, 4]");
  require(within(im.whiteBalanceBlue, 0.25, 4), "white balance blue gain must be in [0.25, 4]");
  require(within(im.blurSigma, 0, 8), "blur sigma must be in [0, 8] px");
  require(within(im.motionBlurLength, 0, 100), "motion blur length must be in [0, 100] px");
  require(within(im.motionBlurAngle, -4 * M_PI, 4 * M_PI), "motion blur angle must be in [-4 pi, 4 pi]");
  require(static_cast<int>(im.background) <= static_cast<int>(RenderBackground::Cluttered),
          "unknown background");
}

bool hasUnevenLight(const ImagingSettings& im) {
  return im.illuminationGradient != 0 || im.vignetting != 0 || (im.shadowBands > 0 && im.shadowDepth > 0);
}

void applyUnevenLight(std::uint8_t* p, int W, int H, const ImagingSettings& im) {
  const std::vector<Band> bands = im.shadowDepth > 0 ? shadowBands(im, W, H) : std::vector<Band>{};
  const float cx = 0.5f * static_cast<float>(W), cy = 0.5f * static_cast<float>(H);
  const float halfDiag2 = cx * cx + cy * cy, halfDiag = std::sqrt(halfDiag2);
  // The gradient reaches 1 +- g at the corners along its direction.
  const float gx = static_cast<float>(im.illuminationGradient * std::cos(im.illuminationAngle)) / halfDiag,
              gy = static_cast<float>(im.illuminationGradient * std::sin(im.illuminationAngle)) / halfDiag;
  const float vig = static_cast<float>(im.vignetting) / halfDiag2,
              shade = 1.0f - static_cast<float>(im.shadowDepth);
  auto byte = [](float x) { return static_cast<std::uint8_t>(std::min(std::max(x + 0.5f, 0.0f), 255.0f)); };
  for (int v = 0; v < H; ++v) {
    const float y = static_cast<float>(v) + 0.5f - cy;
    std::uint8_t* row = p + static_cast<std::size_t>(v) * W * 2;
    for (int i = 0; i < W / 2; ++i) {
      const float x = static_cast<float>(2 * i + 1) - cx;
      float gain = std::max(0.0f, 1.0f + gx * x + gy * y) * (1.0f - vig * (x * x + y * y));
      for (const Band& b : bands) {
        const float d = b.nx * x + b.ny * y;
        if (d >= b.lo && d < b.hi) gain *= shade;
      }
      std::uint8_t* q = row + 4 * i;
      q[0] = byte(q[0] * gain), q[2] = byte(q[2] * gain);
      q[1] = byte(128.0f + (static_cast<float>(q[1]) - 128.0f) * gain);
      q[3] = byte(128.0f + (static_cast<float>(q[3]) - 128.0f) * gain);
    }
  }
}

void gaussianBlur(std::uint8_t* p, int W, int H, double sigma) {
  if (!(sigma > 0)) return;
  Planes s = split(p, W, H);
  const std::vector<int> k = gaussianKernel(sigma), half = gaussianKernel(std::max(0.25, sigma / 2));
  convolve(s.y, s.w, s.h, k, true);
  convolve(s.y, s.w, s.h, k, false);
  for (auto* c : {&s.u, &s.v}) {
    convolve(*c, s.cw, s.h, half, true);
    convolve(*c, s.cw, s.h, k, false);
  }
  merge(s, p);
}

void motionBlur(std::uint8_t* p, int W, int H, double length, double angle) {
  if (!(length >= 1)) return;
  Planes s = split(p, W, H);
  // Samples one pixel apart along the segment, rounded to whole pixels (chroma: whole pairs).
  const int n = std::max(2, static_cast<int>(std::lround(length)));
  const double c = std::cos(angle), sn = std::sin(angle);
  std::vector<std::uint16_t> ay(s.y.size(), 0), au(s.u.size(), 0), av(s.v.size(), 0);
  for (int k = 0; k < n; ++k) {
    const double t = -0.5 * length + length * (k + 0.5) / n;
    const int dx = static_cast<int>(std::lround(t * c)), dy = static_cast<int>(std::lround(t * sn));
    const int dxc = static_cast<int>(std::lround(t * c / 2));
    addShifted(s.y, s.w, s.h, dx, dy, ay);
    addShifted(s.u, s.cw, s.h, dxc, dy, au);
    addShifted(s.v, s.cw, s.h, dxc, dy, av);
  }
  meanInto(ay, n, s.y);
  meanInto(au, n, s.u);
  meanInto(av, n, s.v);
  merge(s, p);
}

}  // namespace splkit::render
