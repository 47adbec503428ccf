#pragma once

#include <Eigen/Core>
#include <algorithm>

namespace splkit::motion {

// The gyro's constant offset, learnt from its readings while the robot stands still (the walk
// integrates the rate of turn, so an unlearnt offset of 0.002 rad/s turns a 30 s walk by 0.06 rad).
// For the first `start` seconds of still readings, an exponential window of that length (the first
// readings, taken as the robot settles, fade quickly); from there to `window` seconds a running mean
// (every reading counts the same); after that an exponential window of `window` seconds, which follows
// slow changes such as the sensor warming up. A fixed 2 s window learnt a tenth of the offset in the
// 0.2 s a robot stood before `bench walk` walked it, and two thirds in 2.2 s.
class GyroBias {
 public:
  // A start longer than the window is the window (std::clamp needs start <= window).
  explicit GyroBias(double startSeconds = 0.5, double windowSeconds = 2.0)
      : start_(std::min(startSeconds, windowSeconds)), window_(windowSeconds) {}

  // A reading taken while still, `dt` seconds after the one before it (0 at the first: not counted).
  void addStill(const Eigen::Vector3d& rate, double dt);
  const Eigen::Vector3d& bias() const { return bias_; }
  double stillSeconds() const { return seconds_; }

 private:
  double start_, window_;
  double seconds_ = 0.0;
  Eigen::Vector3d bias_ = Eigen::Vector3d::Zero();
};

}  // namespace splkit::motion
