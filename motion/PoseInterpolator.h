#pragma once

#include <Eigen/Core>

namespace splkit::motion {

// Moves a set of joints from one pose to another along a quintic smoothstep: zero velocity and
// acceleration at both ends, so starting and stopping a move never jerks the body. The move lasts at
// least the requested time, and longer where a joint would otherwise exceed its speed limit (the
// smoothstep's peak velocity is 15/8 of the mean).
class PoseInterpolator {
 public:
  PoseInterpolator() = default;
  // All vectors have one entry per joint; maxSpeed in rad/s (> 0).
  void plan(const Eigen::VectorXf& from, const Eigen::VectorXf& to, double minDuration,
            const Eigen::VectorXf& maxSpeed);
  // Joint positions `elapsed` seconds after the start (clamped to the move).
  Eigen::VectorXf at(double elapsed) const;
  double duration() const { return duration_; }
  double progress(double elapsed) const;  // 0..1
  const Eigen::VectorXf& target() const { return to_; }
  bool planned() const { return to_.size() > 0; }

 private:
  Eigen::VectorXf from_, to_;
  double duration_ = 0.0;
};

// Quintic smoothstep s(u) = 10u^3 - 15u^4 + 6u^5 on [0, 1].
double smoothstep5(double u);

}  // namespace splkit::motion
