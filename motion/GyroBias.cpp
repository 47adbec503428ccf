#include "motion/GyroBias.h"

#include <algorithm>

namespace splkit::motion {

void GyroBias::addStill(const Eigen::Vector3d& rate, double dt) {
  if (!(dt > 0.0) || !rate.allFinite()) return;
  seconds_ += dt;
  bias_ += (dt / std::clamp(seconds_, start_, window_)) * (rate - bias_);
}

}  // namespace splkit::motion
