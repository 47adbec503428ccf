#include "motion/kick/FootOutline.h"

#include <algorithm>
#include <cmath>

namespace splkit::motion {

Eigen::Vector2d Bezier3::point(double t) const {
  const double s = 1.0 - t;
  return s * s * s * p[0] + 3 * s * s * t * p[1] + 3 * s * t * t * p[2] + t * t * t * p[3];
}

Eigen::Vector2d Bezier3::tangent(double t) const {
  const double s = 1.0 - t;
  return 3 * s * s * (p[1] - p[0]) + 6 * s * t * (p[2] - p[1]) + 3 * t * t * (p[3] - p[2]);
}

Eigen::Vector2d Bezier3::normal(double t) const {
  const Eigen::Vector2d d = tangent(t);
  const double n = d.norm();
  return n > 0 ? Eigen::Vector2d(d.y() / n, -d.x() / n) : Eigen::Vector2d::Zero();
}

FootOutline::FootOutline(double front, double halfWidth, double rounding) {
  const double a = std::clamp(rounding, 1e-4, halfWidth);
  const Eigen::Vector2d innerCorner(front, -halfWidth), outerCorner(front, halfWidth);
  inner_.p = {Eigen::Vector2d(front - a, -halfWidth), innerCorner, innerCorner, Eigen::Vector2d(front, 0.0)};
  outer_.p = {Eigen::Vector2d(front, 0.0), outerCorner, outerCorner, Eigen::Vector2d(front - a, halfWidth)};
}

FootOutline FootOutline::fromModel(const BodyModel& model) {
  const double front = model.soleInFoot.x() + model.soleHalfSize.x();
  return FootOutline(front, model.soleHalfSize.y(), 0.5 * model.soleHalfSize.y());
}

namespace {

// Angle of a normal, measured from +x toward +y.
double normalAngle(const Eigen::Vector2d& v) {
  return std::atan2(v.y(), v.x());
}

// On a convex curve whose normal turns monotonically from angle(t=0) to angle(t=1), the t whose normal
// has the wanted angle (bisection: 50 halvings are far below a micrometre on a foot).
double solveNormal(const Bezier3& c, double wanted) {
  double lo = 0.0, hi = 1.0;
  const bool rising = normalAngle(c.normal(1.0)) > normalAngle(c.normal(0.0));
  for (int i = 0; i < 50; ++i) {
    const double mid = 0.5 * (lo + hi);
    const bool below = normalAngle(c.normal(mid)) < wanted;
    if (below == rising) {
      lo = mid;
    } else {
      hi = mid;
    }
  }
  return 0.5 * (lo + hi);
}

}  // namespace

FootContact FootOutline::contactFor(Side side, const Eigen::Vector2d& direction) const {
  FootContact c;
  Eigen::Vector2d d = direction;
  if (side == Side::Right) d.y() = -d.y();  // solve on the left foot
  if (!(d.norm() > 0) || d.x() < -1e-9 * d.norm()) return c;
  const double wanted = std::clamp(normalAngle(d), -M_PI / 2, M_PI / 2);
  c.valid = true;
  c.inner = wanted < 0;
  const Bezier3& curve = c.inner ? inner_ : outer_;
  c.t = solveNormal(curve, wanted);
  c.point = curve.point(c.t);
  c.normal = curve.normal(c.t);
  if (side == Side::Right) c.point.y() = -c.point.y(), c.normal.y() = -c.normal.y();
  return c;
}

}  // namespace splkit::motion
