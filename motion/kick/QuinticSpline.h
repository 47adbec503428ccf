#pragma once

// Piecewise quintic polynomials through knots with position, velocity and acceleration set at each one
// (SPEC 4.6): position, velocity and acceleration are continuous at every knot, so the joint motors get
// smooth profiles and the kicking foot passes the contact knot at exactly the velocity planned for it.

#include <array>
#include <vector>

namespace splkit::motion {

struct SplineKnot {
  double t = 0.0;  // s; strictly increasing along a spline
  double q = 0.0;
  double v = 0.0;
  double a = 0.0;
};

// One segment: q(t) for t in [t0, t0 + T], meeting both knots' q, v, a.
class Quintic {
 public:
  Quintic() = default;
  Quintic(const SplineKnot& from, const SplineKnot& to);
  double position(double t) const;
  double velocity(double t) const;
  double acceleration(double t) const;
  double start() const { return t0_; }
  double end() const { return t0_ + duration_; }

 private:
  double t0_ = 0.0, duration_ = 0.0;
  std::array<double, 6> c_{};  // coefficients in s = t - t0
};

// Knots in time order; outside them the spline holds the first or last knot's position, at rest.
class QuinticSpline {
 public:
  QuinticSpline() = default;
  // Throws std::invalid_argument if fewer than two knots or the times do not increase.
  explicit QuinticSpline(const std::vector<SplineKnot>& knots);
  double position(double t) const;
  double velocity(double t) const;
  double acceleration(double t) const;
  double start() const;
  double end() const;
  bool empty() const { return segments_.empty(); }

 private:
  const Quintic* segment(double t) const;  // nullptr outside the knots
  std::vector<Quintic> segments_;
};

}  // namespace splkit::motion
