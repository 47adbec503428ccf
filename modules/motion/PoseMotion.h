#pragma once

// The pose engine: moves every joint from where it was last commanded to a target (a key pose of the robot
// description, the walk's stand) within the joints' speed limits, for at least a given time.

#include <Eigen/Core>

#include "framework/Body.h"
#include "framework/Time.h"
#include "motion/PoseInterpolator.h"

namespace splkit {

class PoseMotion {
 public:
  // maxSpeed: rad/s per joint (> 0).
  void setSpeedLimits(Eigen::VectorXf maxSpeed) { maxSpeed_ = std::move(maxSpeed); }
  void start(const JointArray<float>& from, const Eigen::VectorXf& target, double duration, Time now);
  bool planned() const { return move_.planned(); }
  double progress(Time now) const { return move_.progress(toSeconds(now - start_)); }
  bool done(Time now) const { return progress(now) >= 1.0; }
  Eigen::VectorXf at(Time now) const { return move_.at(toSeconds(now - start_)); }

 private:
  Eigen::VectorXf maxSpeed_;
  motion::PoseInterpolator move_;
  Time start_ = 0;
};

}  // namespace splkit
