#pragma once

// Joint positions between the body's frames (float arrays), Eigen vectors (the pose interpolator) and
// motion's joint angles (double arrays), for the motion engines.

#include <Eigen/Core>
#include <cstddef>

#include "framework/Body.h"
#include "motion/kinematics/BodyModel.h"

namespace splkit::joints {

inline Eigen::VectorXf toVector(const JointArray<float>& a) {
  return Eigen::Map<const Eigen::VectorXf>(a.data(), static_cast<Eigen::Index>(a.size()));
}
inline Eigen::VectorXf toVector(const motion::JointAngles& a) {
  Eigen::VectorXf v(static_cast<Eigen::Index>(a.size()));
  for (std::size_t i = 0; i < a.size(); ++i)
    v(static_cast<Eigen::Index>(i)) = static_cast<float>(a[i]);
  return v;
}
inline motion::JointAngles toAngles(const JointArray<float>& a) {
  motion::JointAngles q{};
  for (std::size_t i = 0; i < a.size(); ++i)
    q[i] = a[i];
  return q;
}
inline bool isLegJoint(std::size_t j) {
  return j >= static_cast<std::size_t>(Joint::LHipYawPitch) &&
         j <= static_cast<std::size_t>(Joint::RAnkleRoll);
}

}  // namespace splkit::joints
