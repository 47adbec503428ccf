#include "perception/vision/FieldColour.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

namespace splkit::vision {

namespace {

constexpr int kBinShift = 2;  // 4 chroma levels per histogram bin
constexpr int kBins = 256 >> kBinShift;

struct Sample {
  std::uint8_t y, u, v;
};

int percentile(const std::array<int, 256>& hist, int total, double q) {
  const int target = static_cast<int>(q * total);
  int sum = 0;
  for (int i = 0; i < 256; ++i) {
    sum += hist[i];
    if (sum > target) return i;
  }
  return 255;
}

// White and black follow the field's brightness: lines are well brighter than the carpet, the ball's
// print well darker, whatever the exposure. The white margin scales with the field's Y (the exposure
// scales both), so that in a dark image the shaded side of a post still passes.
void deriveWhiteBlack(FieldColour& c, const FieldColourParameters& p) {
  const int margin = std::clamp(static_cast<int>(std::lround(p.whiteFraction * c.yMean)),
                                std::min(p.minWhiteMargin, p.whiteMargin), p.whiteMargin);
  c.whiteY = std::clamp(c.yMean + margin, 1, 250);
  c.whiteMaxChroma = p.whiteMaxChroma;
  c.blackY = std::max(c.yMean - p.blackMargin, c.yMean / 2);
  // Green must not overlap white (a field's Y spread is narrow; a wide one would swallow the lines).
  c.yMax = std::min(c.yMax, c.whiteY - 1);
  c.yMin = std::min(c.yMin, c.yMax);
}

int median(std::vector<int>& values) {
  const auto mid = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), mid, values.end());
  return *mid;
}

void checkParameters(const YuyvView& image, const FieldColourParameters& params) {
  if (image.empty()) throw ImageError("field colour: empty image");
  checkYuyvSize(image.width, image.height, "field colour");
  if (params.sampleStep < 1) {
    throw std::invalid_argument("field colour: sampleStep must be >= 1, is " +
                                std::to_string(params.sampleStep));
  }
  if (params.minChromaRadius < 1 || params.maxChromaRadius < params.minChromaRadius) {
    throw std::invalid_argument("field colour: need 1 <= minChromaRadius <= maxChromaRadius");
  }
}

using ChromaHistogram = std::array<int, kBins * kBins>;

// Samples every step-th pixel below the horizon (the whole image without a camera), and their chroma
// histogram. Without a pose, lower rows weigh more (up to 3 to 1): a camera that sees the field at all
// sees it at the bottom, while a hall, a wall or spectators fill the top.
std::vector<Sample> sampleBelowHorizon(const YuyvView& image, const CameraModel* camera, int step,
                                       ChromaHistogram& hist, long& weight) {
  // Start a couple of steps below the horizon: the hall beyond the carpet lies just above it.
  const double h0 = camera ? camera->horizonV(0.0) : -1.0, h1 = camera ? camera->horizonV(image.width) : -1.0;
  std::vector<Sample> samples;
  samples.reserve(static_cast<std::size_t>(image.width / step + 1) * (image.height / step + 1));
  weight = 0;
  for (int u = step / 2 & ~1; u < image.width; u += step) {
    const double hu = h0 + (h1 - h0) * u / image.width;
    int vStart = 0;
    if (std::isnan(hu) || hu >= image.height) continue;
    if (hu > 0) vStart = static_cast<int>(hu) + 2 * step;
    for (int v = vStart + step / 2; v < image.height; v += step) {
      const std::uint8_t* px = image.row(v) + 2 * (u & ~1);
      const Sample s{px[0], px[1], px[3]};
      samples.push_back(s);
      const int w = camera ? 1 : 1 + 2 * v / image.height;
      hist[(s.u >> kBinShift) * kBins + (s.v >> kBinShift)] += w;
      weight += w;
    }
  }
  return samples;
}

// Field-like: far enough from grey that a grey or dark picture does not pass as a field, and a hue from
// yellow-green to teal. On the yellow side U is below neutral and V not above neutral by more than U is
// below it (an orange or red floor is not a field; under warm light the camera sees the carpet yellower,
// so V need not be below neutral). On the blue side U may lie above neutral while V lies well below it,
// by more than twice as much: a dim hall's carpet is teal (the HTWK 2015 frames in ../shared/data/real-nao
// measure about U 130, V 100), while a blue board or jersey (U far above neutral) is not a field.
// du = 128 - U, dv = 128 - V.
bool fieldLike(double du, double dv, const FieldColourParameters& params) {
  if (std::abs(du) + std::abs(dv) < params.minGreenChroma) return false;
  return du > 0 ? -dv < du : dv > 2.0 * -du;
}

// The field-like peak of the histogram, box-smoothed so that noise does not split the peak: its bins
// (bestU, bestV); false when there is none, or it holds too small a share of the (weighted) samples.
bool histogramPeak(const ChromaHistogram& hist, const FieldColourParameters& params, long weight, int& bestU,
                   int& bestV) {
  int best = 0;
  bestU = -1, bestV = -1;
  for (int bu = 1; bu < kBins - 1; ++bu) {
    for (int bv = 1; bv < kBins - 1; ++bv) {
      const int du = 128 - (bu << kBinShift) - 2, dv = 128 - (bv << kBinShift) - 2;
      if (!fieldLike(du, dv, params)) continue;
      int s = 0;
      for (int a = -1; a <= 1; ++a)
        for (int b = -1; b <= 1; ++b)
          s += hist[(bu + a) * kBins + bv + b];
      if (s > best) best = s, bestU = bu, bestV = bv;
    }
  }
  return bestU >= 0 && !(best < params.minPeakFraction * weight);
}

// The green's chroma (pu, pv) and the radius around it that green accepts.
struct GreenChroma {
  double pu = 128, pv = 128;
  int radius = 0;
};

// Refine the peak by the mean of the samples near it, then the radius from their spread; none when the
// refined peak is not field-like.
std::optional<GreenChroma> refinePeak(const std::vector<Sample>& samples, int bestU, int bestV,
                                      const FieldColourParameters& params) {
  double su = 0, sv = 0;
  int n = 0;
  const int lo = (bestU - 1) << kBinShift, hiU = (bestU + 2) << kBinShift;
  const int loV = (bestV - 1) << kBinShift, hiV = (bestV + 2) << kBinShift;
  for (const Sample& s : samples) {
    if (s.u >= lo && s.u < hiU && s.v >= loV && s.v < hiV) su += s.u, sv += s.v, ++n;
  }
  double pu = su / n, pv = sv / n;
  const double maxR2 = static_cast<double>(params.maxChromaRadius) * params.maxChromaRadius;
  double sumD2 = 0;
  int m = 0;
  su = sv = 0;
  for (const Sample& s : samples) {
    const double du = s.u - pu, dv = s.v - pv, d2 = du * du + dv * dv;
    if (d2 <= maxR2 * 0.25) su += s.u, sv += s.v, sumD2 += d2, ++m;
  }
  if (m > 0) pu = su / m, pv = sv / m;
  // Checked again on the refined peak: the smoothed histogram lets a grey peak leak into a green bin.
  if (!fieldLike(128 - pu, 128 - pv, params)) return std::nullopt;
  // A 2-D Gaussian holds 99 % of its mass within about 2.15 times its RMS distance; a little extra
  // covers the chroma quantisation.
  const double rms = m > 0 ? std::sqrt(sumD2 / m) : 0.0;
  // In a dark image the green's chroma shrinks towards grey: the radius must stay well clear of neutral,
  // or a grey floor beside the carpet passes as field.
  // The share was 0.5; 0.8 lets a dim carpet's noisy chroma in (the HTWK 2015 frames: peak 9 levels
  // from neutral, 0.41 of the carpet green at radius 5, over 0.8 at radius 7) while grey stays out.
  constexpr double kNeutralShare = 0.8;
  const double neutralDistance = std::hypot(128.0 - pu, 128.0 - pv);
  const int radius = std::clamp(std::min(static_cast<int>(std::lround(2.5 * rms + 2.0)),
                                         static_cast<int>(kNeutralShare * neutralDistance)),
                                params.minChromaRadius, params.maxChromaRadius);
  return GreenChroma{pu, pv, radius};
}

// Y of the green samples: a robust range by percentiles, widened for the field's shading, into
// `result` (made valid); returns the upper percentile, none when too few samples are green.
std::optional<int> greenBrightness(const std::vector<Sample>& samples, const GreenChroma& g,
                                   const FieldColourParameters& params, FieldColour& result) {
  const double pu = g.pu, pv = g.pv;
  const int radius = g.radius;
  std::array<int, 256> yHist{};
  int greens = 0;
  long ySum = 0;
  for (const Sample& s : samples) {
    const double du = s.u - pu, dv = s.v - pv;
    if (du * du + dv * dv <= radius * radius) ++yHist[s.y], ++greens;
  }
  if (greens < params.minPeakFraction * samples.size()) return std::nullopt;
  const int yLo = percentile(yHist, greens, 0.01), yMed = percentile(yHist, greens, 0.5),
            yHi = percentile(yHist, greens, 0.97);
  // The mean over the central part only, so that lines inside the chroma radius do not lift it.
  int cnt = 0;
  for (int y = yLo; y <= yHi; ++y)
    ySum += static_cast<long>(y) * yHist[y], cnt += yHist[y];
  result.valid = true;
  result.uPeak = static_cast<int>(std::lround(pu));
  result.vPeak = static_cast<int>(std::lround(pv));
  result.chromaRadius = radius;
  result.yMean = cnt > 0 ? static_cast<int>(ySum / cnt) : yMed;
  const int spread = std::max(yHi - yLo, 8);
  result.yMin = std::max(0, yLo - spread / 2 - params.yMargin);
  result.yMax = std::min(255, yHi + spread / 4 + params.yMargin);
  return yHi;
}

// The white point, gray-world over the brightest samples that are clearly not carpet: brighter than
// the green and outside its chroma, with a chroma no further from neutral than a colour cast moves
// white. The brighter half of them decides, so that shaded white and pale colours weigh less.
void whitePoint(const std::vector<Sample>& samples, const GreenChroma& g, int yHi,
                const FieldColourParameters& params, const FieldColour* previous, FieldColour& result) {
  const double pu = g.pu, pv = g.pv;
  const int radius = g.radius;
  std::vector<int> ys, us, vs;
  const int yFloor = yHi + params.yMargin + 4;
  for (const Sample& s : samples) {
    const double du = s.u - pu, dv = s.v - pv;
    if (s.y <= yFloor || du * du + dv * dv <= radius * radius) continue;
    if (std::abs(s.u - 128) + std::abs(s.v - 128) > params.maxWhiteCast) continue;
    ys.push_back(s.y);
  }
  if (static_cast<int>(ys.size()) >= params.minWhiteSamples) {
    std::vector<int> sortedY = ys;
    const int yCut = median(sortedY);
    for (const Sample& s : samples) {
      const double du = s.u - pu, dv = s.v - pv;
      if (s.y < yCut || s.y <= yFloor || du * du + dv * dv <= radius * radius) continue;
      if (std::abs(s.u - 128) + std::abs(s.v - 128) > params.maxWhiteCast) continue;
      us.push_back(s.u), vs.push_back(s.v);
    }
    std::vector<int> top;
    for (int y : ys)
      if (y >= yCut) top.push_back(y);
    result.uWhite = median(us);
    result.vWhite = median(vs);
    result.yWhite = median(top);
  } else if (previous && previous->valid && previous->yWhite > 0) {
    result.uWhite = previous->uWhite, result.vWhite = previous->vWhite, result.yWhite = previous->yWhite;
  }
}

// Smooths this frame's estimate with the previous frame's.
void mixWithPrevious(const FieldColour& previous, const FieldColourParameters& params, FieldColour& result) {
  const double a = std::clamp(params.smoothing, 0.0, 1.0);
  const auto mix = [a](int now, int before) {
    return static_cast<int>(std::lround(a * now + (1.0 - a) * before));
  };
  result.uPeak = mix(result.uPeak, previous.uPeak);
  result.vPeak = mix(result.vPeak, previous.vPeak);
  result.chromaRadius = mix(result.chromaRadius, previous.chromaRadius);
  result.yMean = mix(result.yMean, previous.yMean);
  result.yMin = mix(result.yMin, previous.yMin);
  result.yMax = mix(result.yMax, previous.yMax);
  if (previous.yWhite > 0 && result.yWhite > 0) {
    result.uWhite = mix(result.uWhite, previous.uWhite);
    result.vWhite = mix(result.vWhite, previous.vWhite);
    result.yWhite = mix(result.yWhite, previous.yWhite);
  }
}

}  // namespace

FieldColour estimateFieldColour(const YuyvView& image, const CameraModel* camera,
                                const FieldColourParameters& params, const FieldColour* previous) {
  checkParameters(image, params);
  FieldColour result;
  ChromaHistogram hist{};
  long weight = 0;
  const std::vector<Sample> samples = sampleBelowHorizon(image, camera, params.sampleStep, hist, weight);
  if (samples.size() < 16) return result;
  int bestU = -1, bestV = -1;
  if (!histogramPeak(hist, params, weight, bestU, bestV)) return result;
  const std::optional<GreenChroma> green = refinePeak(samples, bestU, bestV, params);
  if (!green) return result;
  const std::optional<int> yHi = greenBrightness(samples, *green, params, result);
  if (!yHi) return result;
  whitePoint(samples, *green, *yHi, params, previous, result);
  if (previous && previous->valid) mixWithPrevious(*previous, params, result);
  deriveWhiteBlack(result, params);
  return result;
}

FieldColour estimateFieldColour(const YuyvView& image, const CameraModel& camera,
                                const FieldColourParameters& params, const FieldColour* previous) {
  return estimateFieldColour(image, &camera, params, previous);
}

}  // namespace splkit::vision
