#include "perception/localisation/OdometryMotionModel.h"

#include <cmath>

namespace splkit::localisation {

std::optional<Pose2> OdometryMotionModel::step(const Eigen::Vector3d& before,
                                               const Eigen::Vector3d& after) const {
  if (!before.allFinite() || !after.allFinite()) return std::nullopt;
  const Pose2 from = Pose2::from(before), to = Pose2::from(after);
  const Pose2 delta = from.inverse() * to;
  if (!delta.finite()) return std::nullopt;
  if (std::hypot(delta.x, delta.y) > params_.maxStepXy || std::abs(delta.theta) > params_.maxStepTheta)
    return std::nullopt;
  return delta;
}

Eigen::Vector3d OdometryMotionModel::sigmas(const Pose2& step, BodyState state) const {
  const double d = std::hypot(step.x, step.y);
  double xy = params_.minXy + params_.perMetre * d;
  double theta = params_.minTheta + params_.perRadian * std::abs(step.theta) + params_.rotationPerMetre * d;
  if (state != BodyState::Upright) {
    xy = std::hypot(xy, params_.fallXy);
    theta = std::hypot(theta, params_.fallTheta);
  }
  return {xy, xy, theta};
}

Pose2 OdometryMotionModel::sample(const Pose2& pose, const Pose2& step, BodyState state,
                                  Random& random) const {
  const Eigen::Vector3d s = sigmas(step, state);
  const Pose2 noisy{step.x + s.x() * random.normal(), step.y + s.y() * random.normal(),
                    step.theta + s.z() * random.normal()};
  return pose * noisy;
}

Eigen::Matrix3d OdometryMotionModel::covariance(const Pose2& step, BodyState state) const {
  const Eigen::Vector3d s = sigmas(step, state);
  return s.cwiseAbs2().asDiagonal();
}

}  // namespace splkit::localisation
