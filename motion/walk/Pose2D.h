#pragma once

// A rigid motion in the ground plane (x, y, heading). Footsteps, the walk frame and odometry are all
// planar: the feet stay flat on the ground, so nothing else is needed to place them.

#include <Eigen/Core>
#include <cmath>

namespace splkit::motion {

inline double wrapAngle(double a) {
  return std::remainder(a, 2.0 * M_PI);
}

struct Pose2D {
  double x = 0.0;
  double y = 0.0;
  double theta = 0.0;

  Pose2D() = default;
  Pose2D(double px, double py, double ptheta) : x(px), y(py), theta(ptheta) {}

  // this ∘ other: `other` expressed in this pose's frame, taken to the outer frame.
  Pose2D operator*(const Pose2D& o) const {
    const double c = std::cos(theta), s = std::sin(theta);
    return {x + c * o.x - s * o.y, y + s * o.x + c * o.y, wrapAngle(theta + o.theta)};
  }
  Pose2D inverse() const {
    const double c = std::cos(theta), s = std::sin(theta);
    return {-c * x - s * y, s * x - c * y, wrapAngle(-theta)};
  }
  Eigen::Vector2d translation() const { return {x, y}; }
  // Interpolates position linearly and heading along the shorter way.
  static Pose2D lerp(const Pose2D& a, const Pose2D& b, double u) {
    return {a.x + (b.x - a.x) * u, a.y + (b.y - a.y) * u,
            wrapAngle(a.theta + wrapAngle(b.theta - a.theta) * u)};
  }
  // The frame halfway between two (the walk frame between the feet).
  static Pose2D midpoint(const Pose2D& a, const Pose2D& b) { return lerp(a, b, 0.5); }
};

}  // namespace splkit::motion
