#include "perception/vision/BallDetector.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "perception/vision/BallVerification.h"

namespace splkit::vision {

namespace {

// The highest row (smallest v) at which ball centres are searched in column u: the field boundary when
// there is one, else the horizon.
double upperLimit(const CameraModel& camera, const FieldBoundaryPercept& boundary, double u) {
  double limit = boundary.points.empty() ? camera.horizonV(u) : boundary.vAt(u);
  if (!std::isfinite(limit)) limit = limit > 0 ? camera.intrinsics().height : 0.0;
  return std::max(0.0, limit);
}

}  // namespace

FieldBoundaryPercept greenTopBoundary(const YuyvView& im, const CameraModel& camera,
                                      const FieldColour& colour, int columns) {
  FieldBoundaryPercept out;
  if (im.empty() || columns < 2 || !colour.valid) return out;
  const int W = im.width, H = im.height;
  const int step = std::max(1, H / 120);
  std::vector<double> top(columns, H);
  for (int c = 0; c < columns; ++c) {
    const int u = std::min(W - 1, static_cast<int>((c + 0.5) * W / columns));
    double h = camera.horizonV(u + 0.5);
    if (!std::isfinite(h)) h = h > 0 ? H : 0;
    int run = 0;
    for (int v = std::max(0, static_cast<int>(h)); v < H; v += step) {
      if (detail::greenAt(im, colour, u, v)) {
        if (++run == 3) {
          top[c] = v - 2 * step;
          break;
        }
      } else {
        run = 0;
      }
    }
  }
  // The carpet seen through a pinhole is a convex region, so its top edge is a convex function v(u);
  // robots and balls in front of the edge only push single columns down. The lower convex hull of the
  // column tops bridges them.
  std::vector<Eigen::Vector2d> hull;
  for (int c = 0; c < columns; ++c) {
    const Eigen::Vector2d p((c + 0.5) * W / columns, top[c]);
    while (hull.size() >= 2) {
      const Eigen::Vector2d a = hull[hull.size() - 2], b = hull.back();
      const double cross = (b.x() - a.x()) * (p.y() - a.y()) - (b.y() - a.y()) * (p.x() - a.x());
      if (cross > 0) break;
      hull.pop_back();
    }
    hull.push_back(p);
  }
  out.points = hull;
  return out;
}

BallDetector::BallDetector(const BallParameters& params, std::shared_ptr<const BallClassifier> classifier)
    : params_(params), classifier_(std::move(classifier)) {
  if (!(params.radius > 0) || !(params.maxDistance > 0) || params.redetectInterval < 1) {
    throw std::invalid_argument(
        "BallParameters: radius and maxDistance must be positive, redetectInterval >= 1");
  }
}

namespace {

// Expected radius per row, at the image's centre column: for a level camera it depends on the row only,
// and a rolled camera changes it little across the width. It sets the scan density.
std::vector<float> rowRadii(const YuyvView& image, const CameraModel& camera, const BallParameters& params) {
  const int W = image.width, H = image.height;
  std::vector<float> rowRadius(H);
  for (int v = 0; v < H; ++v) {
    rowRadius[v] = static_cast<float>(
        detail::expectedRadius(camera, {W / 2.0, v + 0.5}, params.radius, params.maxDistance));
  }
  return rowRadius;
}

constexpr int kStrips = 16;

// The upper limit of the search per column strip, interpolated between the strips' edges.
struct SearchLimits {
  std::array<double, kStrips + 1> limit{};
  int W = 1;

  double at(int u) const {
    const double f = static_cast<double>(u) * kStrips / W;
    const int i = std::min(kStrips - 1, static_cast<int>(f));
    return limit[i] + (limit[i + 1] - limit[i]) * (f - i);
  }
  double top(int H) const {
    double topLimit = H;
    for (double l : limit)
      topLimit = std::min(topLimit, l);
    return topLimit;
  }
};

// A given boundary can sit far too low (a line across a close view taken for the carpet's edge hides a
// ball above it), so the top of the green bounds it from above.
SearchLimits searchLimits(const YuyvView& image, const CameraModel& camera, const FieldColour& colour,
                          const FieldBoundaryPercept& boundary) {
  const int W = image.width;
  const FieldBoundaryPercept greenTop = greenTopBoundary(image, camera, colour);
  SearchLimits limits;
  limits.W = W;
  for (int i = 0; i <= kStrips; ++i) {
    const double u = static_cast<double>(W) * i / kStrips;
    limits.limit[i] = upperLimit(camera, greenTop, u);
    if (!boundary.points.empty())
      limits.limit[i] = std::min(limits.limit[i], upperLimit(camera, boundary, u));
  }
  return limits;
}

// Verifies seeds, at most a budget of them per frame, and none near a seed that failed or a ball found.
struct SeedVerifier {
  const YuyvView& image;
  const CameraModel& camera;
  const FieldColour& colour;
  const BallParameters& params;
  std::vector<BallPercept>& out;
  std::vector<Eigen::Vector2d> tried{};  // refined seeds that failed, and found balls
  int budget = 400;                      // verifications per frame: bounds the time on cluttered images

  bool near(const Eigen::Vector2d& p, double r) const {
    for (const auto& t : tried) {
      if ((t - p).squaredNorm() < r * r) return true;
    }
    for (const auto& b : out) {
      if ((b.pixel - p).squaredNorm() < b.radiusPx * b.radiusPx * 1.44) return true;
    }
    return false;
  }
  void trySeed(double su, double sv, double r) {
    const Eigen::Vector2d s(su, sv);
    if (budget <= 0 || near(s, 0.6 * r)) return;
    --budget;
    auto b = detail::verifyBall(image, camera, colour, params, s, r);
    if (b && b->confidence >= params.minConfidence) {
      out.push_back(*b);
    } else {
      tried.push_back(s);
    }
  }
};

// Runs of non-green samples along row v, where a ball's radius would be r: a run about as short as a
// ball is a seed at its middle, a longer one at its first dark sample (a ball touching a line or a
// robot: seed on its print).
void seedRow(const YuyvView& image, const FieldColour& colour, int v, double r, const SearchLimits& limits,
             SeedVerifier& seeds) {
  const int W = image.width;
  const int du = std::max(1, static_cast<int>(r * 0.5));
  int runStart = -1, runDark = -1;
  const auto closeRun = [&](int endU) {
    const double len = endU - runStart;
    const double mid = 0.5 * (runStart + endU);
    if (len <= 3.0 * r + du) {
      seeds.trySeed(mid, v + 0.5, r);
    } else if (runDark >= 0) {
      seeds.trySeed(runDark + 0.5, v + 0.5, r);
    }
  };
  for (int u = 0; u < W; u += du) {
    if (v + r < limits.at(u)) {
      if (runStart >= 0) closeRun(u);
      runStart = -1;
      continue;
    }
    const YuyvPixel p = image.pixel(u, v);
    if (!colour.isGreen(p.y, p.u, p.v)) {
      if (runStart < 0) runStart = u, runDark = -1;
      if (runDark < 0 && p.y <= std::max(colour.blackY, colour.yMean - 20)) runDark = u;
    } else if (runStart >= 0) {
      closeRun(u);
      runStart = -1;
    }
  }
  if (runStart >= 0) closeRun(W);
}

}  // namespace

std::vector<BallPercept> BallDetector::detect(const YuyvView& image, const CameraModel& camera,
                                              const FieldColour& colour, const FieldBoundaryPercept& boundary,
                                              const BodyMask* bodyMask) const {
  checkImageMatchesCamera(image, camera, "ball detector");
  std::vector<BallPercept> colourBalls = detectByColour(image, camera, colour, boundary);
  if (!classifier_ || !classifier_->loaded()) return colourBalls;
  return judge(image, camera, boundary, bodyMask, colourBalls);
}

std::vector<BallPercept> BallDetector::detectByColour(const YuyvView& image, const CameraModel& camera,
                                                      const FieldColour& colour,
                                                      const FieldBoundaryPercept& boundary) const {
  std::vector<BallPercept> out;
  if (!colour.valid) return out;
  const int H = image.height;
  const std::vector<float> rowRadius = rowRadii(image, camera, params_);
  const SearchLimits limits = searchLimits(image, camera, colour, boundary);
  SeedVerifier seeds{image, camera, colour, params_, out};
  const int vTop = std::max(0, static_cast<int>(std::floor(limits.top(H) - 2)));
  for (int v = H - 1; v >= vTop;) {
    const double r = rowRadius[v];
    if (r <= 0.5) break;  // rows above are farther still
    const int stepV = std::max(1, static_cast<int>(r * 0.7));
    seedRow(image, colour, v, r, limits, seeds);
    v -= stepV;
  }
  std::sort(out.begin(), out.end(),
            [](const BallPercept& a, const BallPercept& b) { return a.confidence > b.confidence; });
  return out;
}

}  // namespace splkit::vision
