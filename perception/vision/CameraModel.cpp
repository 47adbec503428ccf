#include "perception/vision/CameraModel.h"

#include <cmath>
#include <limits>

namespace splkit::vision {

CameraIntrinsics CameraIntrinsics::fromFieldOfView(int width, int height, double horizontalFov,
                                                   double verticalFov) {
  CameraIntrinsics k;
  k.width = width;
  k.height = height;
  k.fx = width / 2.0 / std::tan(horizontalFov / 2.0);
  k.fy = height / 2.0 / std::tan(verticalFov / 2.0);
  k.cx = width / 2.0;
  k.cy = height / 2.0;
  return k;
}

CameraIntrinsics CameraIntrinsics::scaled(int newWidth, int newHeight) const {
  CameraIntrinsics k = *this;
  const double sx = static_cast<double>(newWidth) / width, sy = static_cast<double>(newHeight) / height;
  k.width = newWidth;
  k.height = newHeight;
  k.fx *= sx;
  k.cx *= sx;
  k.fy *= sy;
  k.cy *= sy;
  return k;
}

bool CameraIntrinsics::valid() const {
  return width > 0 && height > 0 && std::isfinite(fx) && std::isfinite(fy) && fx > 0 && fy > 0 &&
         std::isfinite(cx) && std::isfinite(cy);
}

CameraModel::CameraModel(const CameraIntrinsics& intrinsics, const Eigen::Isometry3d& cameraToGround)
    : k_(intrinsics), pose_(cameraToGround), groundToCamera_(cameraToGround.inverse()) {}

Eigen::Vector3d CameraModel::cameraRay(const Eigen::Vector2d& pixel) const {
  return {1.0, -(pixel.x() - k_.cx) / k_.fx, -(pixel.y() - k_.cy) / k_.fy};
}

Eigen::Vector3d CameraModel::groundRay(const Eigen::Vector2d& pixel) const {
  return (pose_.linear() * cameraRay(pixel)).normalized();
}

std::optional<Eigen::Vector2d> CameraModel::pixelToGround(const Eigen::Vector2d& pixel, double height,
                                                          double maxDistance) const {
  const Eigen::Vector3d d = pose_.linear() * cameraRay(pixel);
  const Eigen::Vector3d o = pose_.translation();
  const double dz = height - o.z();
  // The ray must travel towards the plane (dz and d.z() of the same sign, and not parallel).
  if (std::abs(d.z()) < 1e-12 || dz * d.z() <= 0.0) return std::nullopt;
  const double t = dz / d.z();
  const Eigen::Vector2d p = o.head<2>() + t * d.head<2>();
  if ((p - o.head<2>()).norm() > maxDistance) return std::nullopt;
  return p;
}

std::optional<Eigen::Vector2d> CameraModel::pointToPixel(const Eigen::Vector3d& point) const {
  const Eigen::Vector3d c = groundToCamera_ * point;
  if (c.x() < 1e-3) return std::nullopt;
  return Eigen::Vector2d(k_.cx - k_.fx * c.y() / c.x(), k_.cy - k_.fy * c.z() / c.x());
}

bool CameraModel::inImage(const Eigen::Vector2d& pixel, double margin) const {
  return pixel.x() >= margin && pixel.y() >= margin && pixel.x() < k_.width - margin &&
         pixel.y() < k_.height - margin;
}

Eigen::Matrix3d CameraModel::groundToImage() const {
  // Pixel (homogeneous) = K * P * R^T (X - o) with P the permutation from camera axes (x forward, y
  // left, z up) to the pinhole's (right, down, forward).
  Eigen::Matrix3d K;
  K << k_.fx, 0, k_.cx, 0, k_.fy, k_.cy, 0, 0, 1;
  Eigen::Matrix3d P;
  P << 0, -1, 0, 0, 0, -1, 1, 0, 0;
  const Eigen::Matrix3d Rt = groundToCamera_.linear();
  const Eigen::Vector3d t = groundToCamera_.translation();
  Eigen::Matrix3d M;  // columns: X, Y, 1 of a ground point (Z = 0)
  M.col(0) = Rt.col(0);
  M.col(1) = Rt.col(1);
  M.col(2) = t;
  return K * P * M;
}

double CameraModel::horizonV(double u) const {
  // The horizon is where the camera-frame ray is horizontal in the ground frame: (R d).z = 0.
  const Eigen::Vector3d r = pose_.linear().row(2).transpose();  // ground z of each camera axis
  // d = (1, -(u-cx)/fx, -(v-cy)/fy): r.x - r.y (u-cx)/fx - r.z (v-cy)/fy = 0.
  if (std::abs(r.z()) < 1e-12) {
    return (r.x() - r.y() * (u - k_.cx) / k_.fx) > 0 ? std::numeric_limits<double>::infinity()
                                                     : -std::numeric_limits<double>::infinity();
  }
  return k_.cy + k_.fy * (r.x() - r.y() * (u - k_.cx) / k_.fx) / r.z();
}

double CameraModel::sphereRadiusPixels(const Eigen::Vector2d& groundPoint, double radius) const {
  const Eigen::Vector3d centre(groundPoint.x(), groundPoint.y(), radius);
  const Eigen::Vector3d c = groundToCamera_ * centre;
  const double distance = c.norm();
  if (c.x() < 1e-3 || distance <= radius) return 0.0;
  // The sphere's outline subtends asin(r / d); its image radius is about f * tan of that, scaled by how
  // far off axis the centre is (the outline stretches away from the centre towards the border).
  const double angle = std::asin(radius / distance);
  return 0.5 * (k_.fx + k_.fy) * std::tan(angle) * distance / c.x();
}

Eigen::Matrix2d CameraModel::groundCovariance(const Eigen::Vector2d& pixel, double pixelSigma,
                                              double tiltSigma, double height) const {
  Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
  const auto base = pixelToGround(pixel, height);
  if (!base) return Eigen::Matrix2d::Identity() * 1e6;
  // Pixel noise: numeric Jacobian of the ground point by the pixel.
  const double h = 0.5;
  Eigen::Matrix2d J;
  for (int i = 0; i < 2; ++i) {
    Eigen::Vector2d p = pixel;
    p[i] += h;
    const auto q = pixelToGround(p, height);
    if (!q) return Eigen::Matrix2d::Identity() * 1e6;
    J.col(i) = (*q - *base) / h;
  }
  cov += pixelSigma * pixelSigma * J * J.transpose();
  // Tilt noise: rotate the ray about the ground x and y axes through the camera.
  const double a = 1e-4;
  for (int axis = 0; axis < 2; ++axis) {
    const Eigen::Vector3d ax = axis == 0 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
    Eigen::Isometry3d tilted = pose_;
    tilted.linear() = Eigen::AngleAxisd(a, ax).toRotationMatrix() * pose_.linear();
    const auto q = CameraModel(k_, tilted).pixelToGround(pixel, height);
    if (!q) return Eigen::Matrix2d::Identity() * 1e6;
    const Eigen::Vector2d d = (*q - *base) / a;
    cov += tiltSigma * tiltSigma * d * d.transpose();
  }
  return cov;
}

}  // namespace splkit::vision
