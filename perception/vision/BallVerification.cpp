#include "perception/vision/BallVerification.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace splkit::vision::detail {

namespace {

constexpr double kPi = 3.14159265358979323846;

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

}  // namespace splkit::vision::detail
