#include "modules/sim/TruthOcclusion.h"

#include <algorithm>
#include <cmath>

namespace splkit {

TruthOccluders::TruthOccluders(std::vector<Eigen::Vector2d> robots, const Eigen::Vector3d& camera)
    : robots_(std::move(robots)), camera_(camera) {}

// The ray c + t (p - c), t in [0, 1], runs inside the cylinder's circle for t in [t0, t1] (the roots of
// a quadratic); its height is linear in t, so it meets the cylinder when the heights at t0 and t1
// straddle or touch [0, kHeight].
bool TruthOccluders::hiddenBy(const Eigen::Vector2d& robot, const Eigen::Vector3d& point) const {
  const Eigen::Vector2d p = point.head<2>(), c = camera_.head<2>();
  if ((p - robot).squaredNorm() <= kRadius * kRadius) return false;
  const Eigen::Vector2d d = p - c, m = c - robot;
  const double qa = d.squaredNorm(), qb = 2 * m.dot(d), qc = m.squaredNorm() - kRadius * kRadius;
  if (qa < 1e-12) return false;  // the point lies straight below the camera
  const double disc = qb * qb - 4 * qa * qc;
  if (disc <= 0) return false;
  const double s = std::sqrt(disc);
  const double t0 = std::max(0.0, (-qb - s) / (2 * qa)), t1 = std::min(1.0, (-qb + s) / (2 * qa));
  if (t0 >= t1) return false;
  const double z0 = camera_.z() + t0 * (point.z() - camera_.z());
  const double z1 = camera_.z() + t1 * (point.z() - camera_.z());
  return std::max(z0, z1) >= 0.0 && std::min(z0, z1) <= kHeight;
}

bool TruthOccluders::hides(const Eigen::Vector3d& point, int ignore) const {
  for (std::size_t i = 0; i < robots_.size(); ++i)
    if (static_cast<int>(i) != ignore && hiddenBy(robots_[i], point)) return true;
  return false;
}

bool TruthOccluders::groundHidden(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double t) const {
  const Eigen::Vector2d p = a + t * (b - a);
  return hides(Eigen::Vector3d(p.x(), p.y(), 0.0));
}

std::vector<std::pair<double, double>> TruthOccluders::visibleParts(const Eigen::Vector2d& a,
                                                                    const Eigen::Vector2d& b,
                                                                    double step) const {
  if (robots_.empty()) return {{0.0, 1.0}};
  const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / std::max(step, 1e-3))));
  // The parameter in (lo, hi) where hidden-ness changes, to 1/4096 of a step.
  auto edge = [&](double lo, double hi) {
    const bool loHidden = groundHidden(a, b, lo);
    for (int k = 0; k < 12; ++k) {
      const double mid = 0.5 * (lo + hi);
      (groundHidden(a, b, mid) == loHidden ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
  };
  std::vector<std::pair<double, double>> parts;
  bool previousHidden = groundHidden(a, b, 0.0);
  double start = 0.0;
  for (int i = 1; i <= n; ++i) {
    const double t = static_cast<double>(i) / n, tPrevious = static_cast<double>(i - 1) / n;
    const bool hidden = groundHidden(a, b, t);
    if (hidden == previousHidden) continue;
    const double at = edge(tPrevious, t);
    if (hidden)
      parts.emplace_back(start, at);
    else
      start = at;
    previousHidden = hidden;
  }
  if (!previousHidden) parts.emplace_back(start, 1.0);
  return parts;
}

}  // namespace splkit
