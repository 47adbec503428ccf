#include "modules/motion/PoseMotion.h"

#include "modules/motion/JointVectors.h"

namespace splkit {

void PoseMotion::start(const JointArray<float>& from, const Eigen::VectorXf& target, double duration,
                       Time now) {
  move_.plan(joints::toVector(from), target, duration, maxSpeed_);
  start_ = now;
}

}  // namespace splkit
