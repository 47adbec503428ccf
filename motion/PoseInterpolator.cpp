#include "motion/PoseInterpolator.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace splkit::motion {

double smoothstep5(double u) {
  u = std::clamp(u, 0.0, 1.0);
  return u * u * u * (10.0 + u * (-15.0 + 6.0 * u));
}

void PoseInterpolator::plan(const Eigen::VectorXf& from, const Eigen::VectorXf& to, double minDuration,
                            const Eigen::VectorXf& maxSpeed) {
  if (from.size() != to.size() || from.size() != maxSpeed.size()) {
    throw std::invalid_argument("PoseInterpolator: from, to and maxSpeed differ in size");
  }
  if (!from.allFinite() || !to.allFinite())
    throw std::invalid_argument("PoseInterpolator: non-finite joint angle");
  if ((maxSpeed.array() <= 0.0f).any())
    throw std::invalid_argument("PoseInterpolator: speed limits must be > 0");
  double duration = std::max(0.0, minDuration);
  for (Eigen::Index i = 0; i < from.size(); ++i) {
    const double needed = 15.0 / 8.0 * std::fabs(static_cast<double>(to(i) - from(i))) / maxSpeed(i);
    duration = std::max(duration, needed);
  }
  from_ = from;
  to_ = to;
  duration_ = duration;
}

double PoseInterpolator::progress(double elapsed) const {
  if (duration_ <= 0.0) return 1.0;
  return std::clamp(elapsed / duration_, 0.0, 1.0);
}

Eigen::VectorXf PoseInterpolator::at(double elapsed) const {
  const auto s = static_cast<float>(smoothstep5(progress(elapsed)));
  return from_ + (to_ - from_) * s;
}

}  // namespace splkit::motion
