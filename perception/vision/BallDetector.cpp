#include "perception/vision/BallDetector.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

namespace splkit::vision {

namespace {

constexpr double kPi = 3.14159265358979323846;

inline bool greenAt(const YuyvView& im, const FieldColour& c, int u, int v) {
  const YuyvPixel p = im.pixel(u, v);
  return c.isGreen(p.y, p.u, p.v);
}

// The expected image radius of a ball whose centre is seen at `pixel`; 0 when no ball on the ground can be
// seen there (above the horizon of the ball-centre plane, or too far).
double expectedRadius(const CameraModel& camera, const Eigen::Vector2d& pixel, double radius,
                      double maxDistance) {
  const auto g = camera.pixelToGround(pixel, radius, maxDistance);
  if (!g) return 0.0;
  return camera.sphereRadiusPixels(*g, radius);
}

// The highest row (smallest v) at which ball centres are searched in column u: the field boundary when
// there is one, else the horizon.
double upperLimit(const CameraModel& camera, const FieldBoundaryPercept& boundary, double u) {
  double limit = boundary.points.empty() ? camera.horizonV(u) : boundary.vAt(u);
  if (!std::isfinite(limit)) limit = limit > 0 ? camera.intrinsics().height : 0.0;
  return std::max(0.0, limit);
}

struct CircleFit {
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  double radius = 0, rms = 0;
  int inliers = 0;
  bool ok = false;
};

// Least-squares circle through points (algebraic fit: x^2 + y^2 + D x + E y + F = 0), with the points
// flagged in `use`.
CircleFit fitCircle(const std::vector<Eigen::Vector2d>& pts, const std::vector<char>& use,
                    const Eigen::Vector2d& ref) {
  Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  int n = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if (!use[i]) continue;
    // Relative to a reference point for numerical conditioning.
    const Eigen::Vector2d p = pts[i] - ref;
    const Eigen::Vector3d row(p.x(), p.y(), 1.0);
    A += row * row.transpose();
    b -= row * p.squaredNorm();
    ++n;
  }
  CircleFit fit;
  if (n < 3) return fit;
  const Eigen::Vector3d s = A.ldlt().solve(b);
  if (!s.allFinite()) return fit;
  const Eigen::Vector2d c(-s.x() / 2.0, -s.y() / 2.0);
  const double r2 = c.squaredNorm() - s.z();
  if (r2 <= 0.0) return fit;
  fit.centre = c + ref;
  fit.radius = std::sqrt(r2);
  double sum = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if (!use[i]) continue;
    const double e = (pts[i] - fit.centre).norm() - fit.radius;
    sum += e * e;
  }
  fit.rms = std::sqrt(sum / n);
  fit.inliers = n;
  fit.ok = true;
  return fit;
}

// Walks from `from` along `dir` (unit) until two green pixels in a row; returns the distance of the
// edge, -1 when the image border is reached first, -2 when maxLength is reached without green.
double scanToGreen(const YuyvView& im, const FieldColour& colour, const Eigen::Vector2d& from,
                   const Eigen::Vector2d& dir, double start, double maxLength, double step) {
  int greenRun = 0;
  double firstGreen = 0;
  for (double t = start; t <= maxLength; t += step) {
    const int u = static_cast<int>(std::floor(from.x() + t * dir.x()));
    const int v = static_cast<int>(std::floor(from.y() + t * dir.y()));
    if (u < 0 || v < 0 || u >= im.width || v >= im.height) return greenRun > 0 ? firstGreen - step / 2 : -1.0;
    if (greenAt(im, colour, u, v)) {
      if (greenRun++ == 0) firstGreen = t;
      if (greenRun >= 2) return std::max(0.0, firstGreen - step / 2);
    } else {
      greenRun = 0;
    }
  }
  return -2.0;
}

// Run of non-green pixels through (u, v) along a row (dv = 0) or a column (du = 0): the two ends (first
// green pixel each side, or the border), and whether each end is green.
struct Span {
  double lo, hi;
  bool loGreen, hiGreen;
};
Span spanAt(const YuyvView& im, const FieldColour& colour, int u, int v, bool horizontal, int maxLen) {
  Span s{};
  const int n = horizontal ? im.width : im.height;
  const int c = horizontal ? u : v;
  int lo = c, hi = c;
  s.loGreen = s.hiGreen = false;
  for (int k = 1; k <= maxLen; ++k) {
    const int i = c - k;
    if (i < 0) break;
    if (horizontal ? greenAt(im, colour, i, v) : greenAt(im, colour, u, i)) {
      s.loGreen = true;
      break;
    }
    lo = i;
  }
  for (int k = 1; k <= maxLen; ++k) {
    const int i = c + k;
    if (i >= n) break;
    if (horizontal ? greenAt(im, colour, i, v) : greenAt(im, colour, u, i)) {
      s.hiGreen = true;
      break;
    }
    hi = i;
  }
  s.lo = lo;
  s.hi = hi + 1.0;
  return s;
}

// Centre by the non-green extent, row then column then row again; a side that ends at the border or
// runs on (a line, a robot) is replaced by the expected radius from the other side.
Eigen::Vector2d centreByExtent(const YuyvView& im, const FieldColour& colour, const Eigen::Vector2d& seed,
                               double rExp) {
  Eigen::Vector2d c = seed;
  const int maxLen = static_cast<int>(std::ceil(2.2 * rExp)) + 2;
  for (int pass = 0; pass < 3; ++pass) {
    const bool horizontal = pass != 1;
    const int u = std::clamp(static_cast<int>(c.x()), 0, im.width - 1);
    const int v = std::clamp(static_cast<int>(c.y()), 0, im.height - 1);
    const Span s = spanAt(im, colour, u, v, horizontal, maxLen);
    const double len = s.hi - s.lo;
    double mid;
    if (s.loGreen && s.hiGreen && len <= 2.6 * rExp) {
      mid = 0.5 * (s.lo + s.hi);
    } else if (s.loGreen && (!s.hiGreen || len > 2.6 * rExp)) {
      mid = s.lo + rExp;
    } else if (s.hiGreen) {
      mid = s.hi - rExp;
    } else {
      continue;
    }
    (horizontal ? c.x() : c.y()) = mid;
  }
  return c;
}

// What a ball check reads.
struct BallInputs {
  const YuyvView& im;
  const CameraModel& camera;
  const FieldColour& colour;
  const BallParameters& params;
};

// A candidate's outline and how well it matches a ball there. It is kept over a second measurement
// from another centre: a measurement that fails early leaves the fit of the one before.
struct Outline {
  int rays = 0, borderRays = 0;
  CircleFit fit;
  double radiusError = 0, radiusTol = 0, rmsTol = 0;
};

// Outline points by radial scans from `c` to the green; counts the rays that reached the border.
std::vector<Eigen::Vector2d> outlinePoints(const BallInputs& in, const Eigen::Vector2d& c, double rExp,
                                           Outline& o) {
  const int rays = rExp < 6 ? 16 : 24;
  o.rays = rays;
  const double step = std::clamp(rExp / 12.0, 0.34, 1.0);
  std::vector<Eigen::Vector2d> pts;
  pts.reserve(rays);
  int borderRays = 0;
  for (int i = 0; i < rays; ++i) {
    const double a = 2.0 * kPi * (i + 0.5) / rays;
    const Eigen::Vector2d d(std::cos(a), std::sin(a));
    const double t = scanToGreen(in.im, in.colour, c, d, 0.25 * rExp, 1.8 * rExp + 1.5, step);
    if (t == -1.0) ++borderRays;
    if (t < 0) continue;
    pts.push_back(c + t * d);
  }
  o.borderRays = borderRays;
  return pts;
}

// Backward elimination: drop the worst point and refit while any lies off the circle (rays that ran
// along a line or into a robot, edges of the print at the outline).
CircleFit fitWithoutOutliers(const std::vector<Eigen::Vector2d>& pts, std::vector<char>& use,
                             const Eigen::Vector2d& c, int minPoints) {
  CircleFit fit = fitCircle(pts, use, c);
  while (fit.ok && fit.inliers >= minPoints) {
    const double tol = std::max(0.9, 0.12 * fit.radius);
    double worst = tol;
    int worstIndex = -1;
    for (std::size_t i = 0; i < pts.size(); ++i) {
      if (!use[i]) continue;
      const double e = std::abs((pts[i] - fit.centre).norm() - fit.radius);
      if (e > worst) worst = e, worstIndex = static_cast<int>(i);
    }
    if (worstIndex < 0) break;
    use[worstIndex] = 0;
    fit = fitCircle(pts, use, c);
  }
  return fit;
}

// The inliers must surround the centre, not sit on one side of a straight edge.
bool onOneSide(const std::vector<Eigen::Vector2d>& pts, const std::vector<char>& use, const CircleFit& fit) {
  double sx = 0, sy = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if (!use[i]) continue;
    const Eigen::Vector2d d = (pts[i] - fit.centre).normalized();
    sx += d.x(), sy += d.y();
  }
  return std::hypot(sx, sy) / fit.inliers > 0.75;
}

// How many outline points lie within tol of the circle of radius r around q.
int pointsOnCircle(const std::vector<Eigen::Vector2d>& pts, const Eigen::Vector2d& q, double r, double tol) {
  int k = 0;
  for (const auto& p : pts)
    k += std::abs((p - q).norm() - r) <= tol;
  return k;
}

// Where to start re-centring a fit whose radius is off by `excess`: the fit's centre, or moved by the
// excess along an axis (one side of the outline off), or the centre of a circle of the expected radius
// through a pair of outline points; the one most points agree with.
Eigen::Vector2d recentreStart(const std::vector<Eigen::Vector2d>& pts, const CircleFit& fit, double rAtFit,
                              double excess, double tol) {
  Eigen::Vector2d cc = fit.centre;
  int bestSupport = pointsOnCircle(pts, cc, rAtFit, tol);
  for (const Eigen::Vector2d& dir :
       {Eigen::Vector2d(0, -1), Eigen::Vector2d(0, 1), Eigen::Vector2d(-1, 0), Eigen::Vector2d(1, 0)}) {
    const Eigen::Vector2d q = fit.centre + excess * dir;
    const int k = pointsOnCircle(pts, q, rAtFit, tol);
    if (k > bestSupport) bestSupport = k, cc = q;
  }
  // A line crossing under the ball at a slant skews the fit in no axis direction: every pair of outline
  // points fixes the two centres a circle of the expected radius through them can have; the one most
  // points agree with wins. Small outlines have too few points to tell a ball from clutter this way.
  for (std::size_t i = 0; rAtFit >= 10.0 && i < pts.size(); ++i) {
    for (std::size_t j = i + 1; j < pts.size(); ++j) {
      const Eigen::Vector2d mid = 0.5 * (pts[i] + pts[j]), half = 0.5 * (pts[j] - pts[i]);
      const double h2 = rAtFit * rAtFit - half.squaredNorm();
      if (half.squaredNorm() < 0.25 * rAtFit * rAtFit || h2 <= 0) continue;
      const Eigen::Vector2d off = Eigen::Vector2d(-half.y(), half.x()).normalized() * std::sqrt(h2);
      for (const Eigen::Vector2d& q : {Eigen::Vector2d(mid + off), Eigen::Vector2d(mid - off)}) {
        if ((q - fit.centre).norm() > fit.radius) continue;
        const int k = pointsOnCircle(pts, q, rAtFit, tol);
        if (k > bestSupport) bestSupport = k, cc = q;
      }
    }
  }
  return cc;
}

// Moves `cc` to the mean of the points near the circle of radius rAtFit around it, a few times; returns
// how many points were near it the last time.
int meanShiftCentre(const std::vector<Eigen::Vector2d>& pts, Eigen::Vector2d& cc, double rAtFit, double tol) {
  int inl = 0;
  for (int iter = 0; iter < 6; ++iter) {
    Eigen::Vector2d shift = Eigen::Vector2d::Zero();
    inl = 0;
    for (std::size_t i = 0; i < pts.size(); ++i) {
      const Eigen::Vector2d d = pts[i] - cc;
      const double dist = d.norm();
      if (dist < 1e-9 || std::abs(dist - rAtFit) > tol) continue;
      shift += (dist - rAtFit) * d / dist;
      ++inl;
    }
    if (inl < 3) break;
    cc += shift / inl;
  }
  return inl;
}

// A line right under or behind the ball extends the outline where rays run on through it. Refit the
// centre with the radius a ball there must have: such points then fall out, and if most points agree
// with that circle its centre is the better one.
void refitAtExpectedRadius(const std::vector<Eigen::Vector2d>& pts, std::vector<char>& use, double rAtFit,
                           int minPoints, CircleFit& fit) {
  // Start where the excess radius would put the centre if one side of the outline is off.
  const double excess = fit.radius - rAtFit;
  const double tol = std::max(0.9, 0.1 * rAtFit);
  Eigen::Vector2d cc = recentreStart(pts, fit, rAtFit, excess, tol);
  const int inl = meanShiftCentre(pts, cc, rAtFit, tol);
  if (inl >= minPoints && inl >= 0.8 * fit.inliers) {
    std::fill(use.begin(), use.end(), 0);
    for (std::size_t i = 0; i < pts.size(); ++i) {
      use[i] = std::abs((pts[i] - cc).norm() - rAtFit) <= tol;
    }
    const CircleFit refit = fitCircle(pts, use, cc);
    if (refit.ok && (refit.centre - cc).norm() < 0.5 * rAtFit) fit = refit;
  }
}

// Outline by radial scans from `c`, a circle fitted to it, and its radius and roundness checked against
// a ball's there.
bool measureOutline(const BallInputs& in, const Eigen::Vector2d& c, double rExp, Outline& o) {
  const std::vector<Eigen::Vector2d> pts = outlinePoints(in, c, rExp, o);
  const int minPoints = std::max(6, o.rays * 3 / 8);
  if (static_cast<int>(pts.size()) < minPoints) return false;
  std::vector<char> use(pts.size(), 1);
  o.fit = fitWithoutOutliers(pts, use, c, minPoints);
  CircleFit& fit = o.fit;
  // Occlusion may hide part of the outline, but most rays that stay in the image must end on it.
  if (!fit.ok || fit.inliers < std::max<double>(minPoints, 0.55 * (o.rays - o.borderRays))) return false;
  if (onOneSide(pts, use, fit)) return false;
  const double rAtFit = expectedRadius(in.camera, fit.centre, in.params.radius, in.params.maxDistance);
  if (rAtFit <= 0.5) return false;
  if (std::abs(fit.radius - rAtFit) > 0.06 * rAtFit + 0.3)
    refitAtExpectedRadius(pts, use, rAtFit, minPoints, fit);
  o.radiusError = std::abs(fit.radius - rAtFit);
  o.radiusTol = 0.25 * rAtFit + 0.8;
  if (o.radiusError > o.radiusTol) return false;
  o.rmsTol = 0.12 * fit.radius + 0.45;
  if (fit.rms > o.rmsTol) return false;
  return true;
}

// Surroundings: green on most of a ring outside the outline (robots and lines may cover some of it).
// Returns the ring's green share, none when it is too little for a ball.
std::optional<double> greenAround(const YuyvView& im, const FieldColour& colour, const CircleFit& fit) {
  const double R = fit.radius;
  int ringIn = 0, ringGreen = 0, lowIn = 0, lowGreen = 0;
  const double ringR = R + std::max(2.0, 0.2 * R);
  for (int i = 0; i < 32; ++i) {
    const double a = 2.0 * kPi * (i + 0.25) / 32;
    const int u = static_cast<int>(std::floor(fit.centre.x() + ringR * std::cos(a)));
    const int v = static_cast<int>(std::floor(fit.centre.y() + ringR * std::sin(a)));
    if (u < 0 || v < 0 || u >= im.width || v >= im.height) continue;
    const YuyvPixel p = im.pixel(u, v);
    const bool g = colour.isGreen(p.y, p.u, p.v);
    // A line under or beside the ball neither speaks for nor against it.
    if (!g && colour.isWhite(p.y, p.u, p.v)) continue;
    ++ringIn;
    ringGreen += g;
    if (std::sin(a) > 0.2) ++lowIn, lowGreen += g;
  }
  if (ringIn < 8) return std::nullopt;
  // A ball rests on the carpet, so below it there is green unless something covers it; above it there
  // may be the hall beyond the carpet or a robot.
  const double greenRing = static_cast<double>(ringGreen) / ringIn;
  const double greenBelow = lowIn > 0 ? static_cast<double>(lowGreen) / lowIn : greenRing;
  if (greenRing < 0.35 || greenBelow < 0.55) return std::nullopt;
  return greenRing;
}

// Samples inside the outline: Y of all, Y of those without colour, and how many were green.
struct InsideSamples {
  std::array<int, 256> hist{};      // Y of all samples
  std::array<int, 256> greyHist{};  // Y of the samples without colour
  int n = 0, greenIn = 0;
};

InsideSamples sampleInside(const YuyvView& im, const FieldColour& colour, const CircleFit& fit) {
  const double R = fit.radius;
  const double inner = std::max(0.75 * R, R - 1.2);
  const double gs = std::max(0.5, R / 7.0);
  InsideSamples s;
  for (double dv = -inner; dv <= inner; dv += gs) {
    for (double du = -inner; du <= inner; du += gs) {
      if (du * du + dv * dv > inner * inner) continue;
      const int u = static_cast<int>(std::floor(fit.centre.x() + du));
      const int v = static_cast<int>(std::floor(fit.centre.y() + dv));
      if (u < 0 || v < 0 || u >= im.width || v >= im.height) continue;
      const YuyvPixel p = im.pixel(u, v);
      ++s.n;
      ++s.hist[p.y];
      // Without colour means near the light's own white (a colour cast shifts every grey by it, scaled
      // with brightness), not near the neutral point.
      const double cast = colour.yWhite > 0 ? std::min(1.0, p.y / static_cast<double>(colour.yWhite)) : 1.0;
      const double cu = 128 + (colour.uWhite - 128) * cast, cv = 128 + (colour.vWhite - 128) * cast;
      if (std::abs(p.u - cu) + std::abs(p.v - cv) <= 36) ++s.greyHist[p.y];
      s.greenIn += colour.isGreen(p.y, p.u, p.v);
    }
  }
  return s;
}

// Inside: no green, bright and dark (the print). Dark is judged against the ball's own bright pixels,
// because in a small or blurred ball the print never reaches the field's black threshold. Returns the
// share of dark samples, none when the inside is not a ball's.
std::optional<double> printInside(const YuyvView& im, const FieldColour& colour, const CircleFit& fit) {
  const InsideSamples s = sampleInside(im, colour, fit);
  const int n = s.n;
  if (n < 5) return std::nullopt;
  const double greenInside = static_cast<double>(s.greenIn) / n;
  if (greenInside > 0.2) return std::nullopt;
  // Bright level: the 85th percentile of Y inside.
  int acc = 0, bright = 255;
  for (int y = 255; y >= 0; --y) {
    acc += s.hist[y];
    if (acc >= std::max(1, n * 15 / 100)) {
      bright = y;
      break;
    }
  }
  if (bright < colour.yMean + 15) return std::nullopt;  // a ball is brighter than the carpet
  const int darkY = std::max(colour.blackY, std::min(colour.yMean - 25, static_cast<int>(0.45 * bright)));
  const int whiteY = (bright + darkY) / 2;
  int dark = 0, white = 0;
  for (int y = 0; y <= darkY; ++y)
    dark += s.greyHist[y];
  for (int y = whiteY; y < 256; ++y)
    white += s.greyHist[y];
  const double darkFraction = static_cast<double>(dark) / n;
  const double whiteFraction = static_cast<double>(white) / n;
  if (darkFraction < 0.08 || darkFraction > 0.65) return std::nullopt;
  if (whiteFraction < 0.3) return std::nullopt;
  return darkFraction;
}

std::optional<BallPercept> ballPercept(const CameraModel& camera, const BallParameters& params,
                                       const Outline& o, double greenRing, double darkFraction) {
  const CircleFit& fit = o.fit;
  BallPercept b;
  b.pixel = fit.centre;
  b.radiusPx = fit.radius;
  const auto g = camera.pixelToGround(fit.centre, params.radius);
  if (!g) return std::nullopt;
  b.position = *g;
  b.covariance = camera.groundCovariance(fit.centre, params.pixelSigma, params.tiltSigma, params.radius);
  const double shape = 1.0 - 0.5 * o.radiusError / o.radiusTol - 0.5 * fit.rms / o.rmsTol;
  const double print = std::min(1.0, darkFraction / 0.1);
  const double visible = 1.0 - 0.5 * static_cast<double>(o.borderRays) / o.rays;
  b.confidence = std::clamp(shape * (0.5 + 0.5 * greenRing) * (0.6 + 0.4 * print) * visible, 0.0, 1.0);
  b.confidence = std::clamp(0.3 + 0.7 * b.confidence, 0.0, 1.0);
  return b;
}

}  // namespace

namespace detail {

// Checks whether a ball is seen around `seed` (a pixel believed to lie on it) and measures it: the
// candidate is centred by its non-green extent, its outline found by radial scans to the green and a
// circle fitted to it; the circle's radius must match the radius a ball on the ground would have there,
// the inside must hold bright and dark (the print) but no green, and most of the surroundings that are
// in the image must be green.
std::optional<BallPercept> verifyBall(const YuyvView& im, const CameraModel& camera,
                                      const FieldColour& colour, const BallParameters& params,
                                      const Eigen::Vector2d& seed, double seedRadius) {
  double rExp = seedRadius;
  if (rExp <= 0.5) return std::nullopt;
  Eigen::Vector2d c = centreByExtent(im, colour, seed, rExp);
  if (!camera.inImage(c, -rExp)) return std::nullopt;
  {
    const double r = expectedRadius(camera, c, params.radius, params.maxDistance);
    if (r <= 0.5) return std::nullopt;
    rExp = r;
  }

  // A seed off the centre (a ball touching a line or a robot) skews the radial scans, so a failed
  // outline is measured once more from the centre of its circle.
  const BallInputs in{im, camera, colour, params};
  Outline o;
  if (!measureOutline(in, c, rExp, o)) {
    if (!o.fit.ok || (o.fit.centre - c).norm() < 0.1 * rExp || !camera.inImage(o.fit.centre, -rExp))
      return std::nullopt;
    c = o.fit.centre;
    const double r = expectedRadius(camera, c, params.radius, params.maxDistance);
    if (r <= 0.5) return std::nullopt;
    rExp = r;
    if (!measureOutline(in, c, rExp, o)) return std::nullopt;
  }
  const std::optional<double> greenRing = greenAround(im, colour, o.fit);
  if (!greenRing) return std::nullopt;
  const std::optional<double> darkFraction = printInside(im, colour, o.fit);
  if (!darkFraction) return std::nullopt;
  return ballPercept(camera, params, o, *greenRing, *darkFraction);
}

}  // namespace detail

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
      if (greenAt(im, colour, u, v)) {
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

BallDetector::BallDetector(const BallParameters& params) : params_(params) {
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
    rowRadius[v] =
        static_cast<float>(expectedRadius(camera, {W / 2.0, v + 0.5}, params.radius, params.maxDistance));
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
                                              const FieldColour& colour,
                                              const FieldBoundaryPercept& boundary) const {
  checkImageMatchesCamera(image, camera, "ball detector");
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

// ---------------------------------------------------------------------------------------------------
// Tracking.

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
                                             const BallDetector& detector) {
  checkImageMatchesCamera(image, camera, "ball tracker");
  State& s = *state_;
  const auto fullDetection = [&]() {
    std::vector<BallPercept> balls = detector.detect(image, camera, colour, boundary);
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
