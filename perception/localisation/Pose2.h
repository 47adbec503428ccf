#pragma once

// A pose on the ground: position (m) and heading (rad). Localisation's own type, because the layers keep
// perception from motion's Pose2D; the two agree on the convention (x forward, y left, theta anticlockwise).
// `a * b` is b expressed in a's frame carried into the frame a is given in.

#include <Eigen/Core>
#include <cmath>

namespace splkit::localisation {

// The angle wrapped into (-pi, pi].
inline double wrapAngle(double a) {
  if (!std::isfinite(a)) return a;
  constexpr double kPi = 3.14159265358979323846;
  a = std::fmod(a + kPi, 2 * kPi);
  if (a <= 0) a += 2 * kPi;
  return a - kPi;
}

struct Pose2 {
  double x = 0, y = 0, theta = 0;

  Pose2 operator*(const Pose2& b) const {
    const double c = std::cos(theta), s = std::sin(theta);
    return {x + c * b.x - s * b.y, y + s * b.x + c * b.y, wrapAngle(theta + b.theta)};
  }
  Pose2 inverse() const {
    const double c = std::cos(theta), s = std::sin(theta);
    return {-(c * x + s * y), s * x - c * y, wrapAngle(-theta)};
  }
  // A point given in this pose's frame, in the frame the pose is given in.
  Eigen::Vector2d apply(const Eigen::Vector2d& p) const {
    const double c = std::cos(theta), s = std::sin(theta);
    return {x + c * p.x() - s * p.y(), y + s * p.x() + c * p.y()};
  }
  // A point of the outer frame, in this pose's frame.
  Eigen::Vector2d toLocal(const Eigen::Vector2d& p) const {
    const double c = std::cos(theta), s = std::sin(theta), dx = p.x() - x, dy = p.y() - y;
    return {c * dx + s * dy, -s * dx + c * dy};
  }
  Eigen::Vector3d vector() const { return {x, y, theta}; }
  static Pose2 from(const Eigen::Vector3d& v) { return {v.x(), v.y(), wrapAngle(v.z())}; }
  bool finite() const { return std::isfinite(x) && std::isfinite(y) && std::isfinite(theta); }
};

// The pose under the field's point symmetry: every landmark of an SPL field maps onto one of its own kind
// under (x, y, theta) -> (-x, -y, theta + pi), which is why a pose and its mirror explain the same view.
inline Pose2 mirrored(const Pose2& p) {
  return {-p.x, -p.y, wrapAngle(p.theta + 3.14159265358979323846)};
}

// A box of positions with a heading (and how far it may be off): where a robot may start, or re-enter.
struct PoseRegion {
  Eigen::Vector2d min = Eigen::Vector2d::Zero(), max = Eigen::Vector2d::Zero();
  double theta = 0;
  double thetaSpread = 3.14159265358979323846;  // half-width of the heading's range
};

struct Particle {
  Pose2 pose;
  double weight = 1;
};

}  // namespace splkit::localisation
