#include "motion/kick/QuinticSpline.h"

#include <stdexcept>

namespace splkit::motion {

Quintic::Quintic(const SplineKnot& from, const SplineKnot& to) : t0_(from.t), duration_(to.t - from.t) {
  // q(s) = c0 + c1 s + c2 s^2 + c3 s^3 + c4 s^4 + c5 s^5; the first three from the start knot, the rest
  // from the end knot's three conditions (the closed form of the 3x3 system).
  const double T = duration_, T2 = T * T, T3 = T2 * T, T4 = T3 * T, T5 = T4 * T;
  const double h = to.q - from.q;
  c_[0] = from.q;
  c_[1] = from.v;
  c_[2] = 0.5 * from.a;
  c_[3] = (20 * h - (8 * to.v + 12 * from.v) * T - (3 * from.a - to.a) * T2) / (2 * T3);
  c_[4] = (-30 * h + (14 * to.v + 16 * from.v) * T + (3 * from.a - 2 * to.a) * T2) / (2 * T4);
  c_[5] = (12 * h - 6 * (to.v + from.v) * T + (to.a - from.a) * T2) / (2 * T5);
}

double Quintic::position(double t) const {
  const double s = t - t0_;
  return c_[0] + s * (c_[1] + s * (c_[2] + s * (c_[3] + s * (c_[4] + s * c_[5]))));
}

double Quintic::velocity(double t) const {
  const double s = t - t0_;
  return c_[1] + s * (2 * c_[2] + s * (3 * c_[3] + s * (4 * c_[4] + s * 5 * c_[5])));
}

double Quintic::acceleration(double t) const {
  const double s = t - t0_;
  return 2 * c_[2] + s * (6 * c_[3] + s * (12 * c_[4] + s * 20 * c_[5]));
}

QuinticSpline::QuinticSpline(const std::vector<SplineKnot>& knots) {
  if (knots.size() < 2) throw std::invalid_argument("QuinticSpline: needs at least two knots");
  for (std::size_t i = 1; i < knots.size(); ++i) {
    if (!(knots[i].t > knots[i - 1].t)) {
      throw std::invalid_argument("QuinticSpline: knot " + std::to_string(i) +
                                  " is not after the one before");
    }
    segments_.emplace_back(knots[i - 1], knots[i]);
  }
}

const Quintic* QuinticSpline::segment(double t) const {
  if (segments_.empty() || t < segments_.front().start() || t > segments_.back().end()) return nullptr;
  for (const Quintic& s : segments_) {
    if (t <= s.end()) return &s;
  }
  return &segments_.back();
}

double QuinticSpline::position(double t) const {
  if (const Quintic* s = segment(t)) return s->position(t);
  if (segments_.empty()) return 0.0;
  return t < start() ? segments_.front().position(start()) : segments_.back().position(end());
}

double QuinticSpline::velocity(double t) const {
  const Quintic* s = segment(t);
  return s != nullptr ? s->velocity(t) : 0.0;
}

double QuinticSpline::acceleration(double t) const {
  const Quintic* s = segment(t);
  return s != nullptr ? s->acceleration(t) : 0.0;
}

double QuinticSpline::start() const {
  return segments_.empty() ? 0.0 : segments_.front().start();
}

double QuinticSpline::end() const {
  return segments_.empty() ? 0.0 : segments_.back().end();
}

}  // namespace splkit::motion
