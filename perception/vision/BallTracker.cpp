// BallTracker (BallDetector.h): follows a found ball between full detections by comparing the
// histograms of image patches.

#include <algorithm>
#include <array>
#include <cmath>

#include "perception/vision/BallDetector.h"
#include "perception/vision/BallVerification.h"

namespace splkit::vision {

namespace {

constexpr int kYBins = 16, kCBins = 8;
// The patch is the square inside the ball's outline: its histogram (white, black, no green) then differs
// clearly from the carpet's, so that a ball that is gone is noticed at once.
constexpr double kPatch = 0.7;
using Histogram = std::array<float, kYBins + 2 * kCBins>;

// Y, U and V histograms (concatenated, normalised) of the square patch of half-size `half` around `c`.
Histogram patchHistogram(const YuyvView& im, const Eigen::Vector2d& c, double half) {
  Histogram h{};
  const int step = std::max(1, static_cast<int>(half / 4.0));
  const int u0 = std::max(0, static_cast<int>(std::floor(c.x() - half)));
  const int u1 = std::min(im.width - 1, static_cast<int>(std::floor(c.x() + half)));
  const int v0 = std::max(0, static_cast<int>(std::floor(c.y() - half)));
  const int v1 = std::min(im.height - 1, static_cast<int>(std::floor(c.y() + half)));
  int n = 0;
  for (int v = v0; v <= v1; v += step) {
    for (int u = u0; u <= u1; u += step) {
      const YuyvPixel p = im.pixel(u, v);
      h[p.y * kYBins / 256] += 1.f;
      h[kYBins + p.u * kCBins / 256] += 1.f;
      h[kYBins + kCBins + p.v * kCBins / 256] += 1.f;
      ++n;
    }
  }
  if (n > 0) {
    for (float& x : h)
      x /= static_cast<float>(n);
  }
  return h;
}

// Correlation of two histograms (as OpenCV's HISTCMP_CORREL): 1 for equal shapes.
double correlation(const Histogram& a, const Histogram& b) {
  double ma = 0, mb = 0;
  for (std::size_t i = 0; i < a.size(); ++i)
    ma += a[i], mb += b[i];
  ma /= a.size(), mb /= b.size();
  double sab = 0, saa = 0, sbb = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const double da = a[i] - ma, db = b[i] - mb;
    sab += da * db, saa += da * da, sbb += db * db;
  }
  return saa > 0 && sbb > 0 ? sab / std::sqrt(saa * sbb) : 0.0;
}

}  // namespace

struct BallTracker::State {
  bool active = false;
  BallPercept last;
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();  // pixels per frame
  Histogram reference{};
  int framesSinceDetection = 0;
};

BallTracker::BallTracker(const BallParameters& params) : params_(params), state_(std::make_shared<State>()) {}

void BallTracker::reset() {
  *state_ = State{};
}

bool BallTracker::tracking() const {
  return state_->active;
}

std::vector<BallPercept> BallTracker::update(const YuyvView& image, const CameraModel& camera,
                                             const FieldColour& colour, const FieldBoundaryPercept& boundary,
                                             const BallDetector& detector, const BodyMask* bodyMask) {
  checkImageMatchesCamera(image, camera, "ball tracker");
  State& s = *state_;
  const auto fullDetection = [&]() {
    std::vector<BallPercept> balls = detector.detect(image, camera, colour, boundary, bodyMask);
    if (balls.empty()) {
      s = State{};
      return balls;
    }
    const BallPercept& b = balls.front();
    s.velocity = s.active ? Eigen::Vector2d(b.pixel - s.last.pixel) : Eigen::Vector2d::Zero();
    if (s.velocity.norm() > 2.0 * b.radiusPx) s.velocity.setZero();  // another ball, not this one moved
    s.active = true;
    s.last = b;
    s.reference = patchHistogram(image, b.pixel, kPatch * b.radiusPx);
    s.framesSinceDetection = 0;
    return balls;
  };
  if (!s.active || s.framesSinceDetection + 1 >= params_.redetectInterval || !colour.valid) {
    if (!colour.valid) {
      s = State{};
      return {};
    }
    return fullDetection();
  }
  ++s.framesSinceDetection;
  // Search around the prediction: a window growing with the ball's size and speed.
  const double R = s.last.radiusPx;
  const Eigen::Vector2d predicted = s.last.pixel + s.velocity;
  const double window = 1.0 * R + 2.0 * s.velocity.norm() + 3.0;
  const double half = kPatch * R;
  double best = -2.0;
  Eigen::Vector2d bestPos = predicted;
  const auto search = [&](const Eigen::Vector2d& centre, double extent, double step) {
    for (double dv = -extent; dv <= extent + 1e-9; dv += step) {
      for (double du = -extent; du <= extent + 1e-9; du += step) {
        const Eigen::Vector2d p = centre + Eigen::Vector2d(du, dv);
        if (!camera.inImage(p)) continue;
        const double sim = correlation(s.reference, patchHistogram(image, p, half));
        if (sim > best) best = sim, bestPos = p;
      }
    }
  };
  const double coarse = std::max(1.0, R / 3.0);
  search(predicted, std::ceil(window / coarse) * coarse, coarse);
  if (coarse > 1.0) search(bestPos, coarse, std::max(1.0, coarse / 3.0));
  if (best < params_.minSimilarity) return fullDetection();
  // The histogram places the ball to a fraction of its radius; the outline fit, when it succeeds, gives
  // the precise centre.
  BallPercept b = s.last;
  const auto refined = detail::verifyBall(image, camera, colour, params_, bestPos, R);
  if (refined && (refined->pixel - bestPos).norm() < R) {
    b = *refined;
  } else {
    b.pixel = bestPos;
    const auto g = camera.pixelToGround(bestPos, params_.radius);
    if (!g) return fullDetection();
    b.position = *g;
    b.covariance =
        camera.groundCovariance(bestPos, params_.pixelSigma + 0.3 * R, params_.tiltSigma, params_.radius);
  }
  b.tracked = true;
  b.confidence = std::clamp(best, 0.0, 1.0) * (refined ? 1.0 : 0.8);
  s.velocity = b.pixel - s.last.pixel;
  s.last = b;
  return {b};
}

}  // namespace splkit::vision
