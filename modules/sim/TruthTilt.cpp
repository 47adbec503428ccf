#include "modules/sim/TruthTilt.h"

#include <Eigen/Geometry>

namespace splkit {

std::optional<Eigen::Vector2d> TruthTilt::apply(const Eigen::Vector3d& camera,
                                                const Eigen::Vector3d& point) const {
  const Eigen::Matrix3d turn =
      (Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) * Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
          .toRotationMatrix();
  const Eigen::Vector3d ray = turn * (point - camera);
  const double drop = point.z() - camera.z();
  // The plane must lie below the camera and the turned ray must go down toward it.
  if (!(drop < 0 && ray.z() < 0)) return std::nullopt;
  const double t = drop / ray.z();
  return Eigen::Vector2d(camera.x() + t * ray.x(), camera.y() + t * ray.y());
}

Eigen::Matrix2d TruthTilt::covariance(const Eigen::Vector3d& camera, const Eigen::Vector3d& point,
                                      double sigma) {
  Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
  const double a = 1e-5;  // rad: small against any sigma of interest, large against rounding
  for (int axis = 0; axis < 2; ++axis) {
    const TruthTilt up = axis == 0 ? TruthTilt{a, 0} : TruthTilt{0, a};
    const TruthTilt down = axis == 0 ? TruthTilt{-a, 0} : TruthTilt{0, -a};
    const auto p = up.apply(camera, point), m = down.apply(camera, point);
    if (!p || !m) return Eigen::Matrix2d::Zero();
    const Eigen::Vector2d d = (*p - *m) / (2 * a);
    cov += sigma * sigma * d * d.transpose();
  }
  return cov;
}

}  // namespace splkit
