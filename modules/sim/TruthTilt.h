#pragma once

// The error of a camera's believed orientation for one frame in truth perception: the pitch and roll
// (rad) by which the robot's idea of its camera is off, about the robot frame's y and x axes through the
// camera (the error of the torso's IMU angles and the joint chain, as vision::CameraModel::groundCovariance
// models it). Every ground percept of that frame is seen where the true pixel's ray, turned by the same
// error, meets the ground: a point at ground distance d from a camera at height h moves by about
// (d^2 + h^2) / h * pitch toward or away from the robot; roll swings the ray about the forward axis,
// so a point straight ahead moves sideways by about h * roll, one off to the side mostly nearer or farther.

#include <Eigen/Core>
#include <optional>

namespace splkit {

struct TruthTilt {
  double pitch = 0;  // about the robot frame's y axis (positive: the ray turns down, points come nearer)
  double roll = 0;   // about its x axis

  // Where the ray from `camera` to `point` (robot frame), turned by this error, meets the plane
  // z = point.z(); nothing when the turned ray no longer comes down to that plane.
  std::optional<Eigen::Vector2d> apply(const Eigen::Vector3d& camera, const Eigen::Vector3d& point) const;

  // The covariance (m^2) of that point for independent errors of `sigma` (rad) on each axis, to first
  // order (numeric derivatives); zero where the ray does not come down.
  static Eigen::Matrix2d covariance(const Eigen::Vector3d& camera, const Eigen::Vector3d& point,
                                    double sigma);
};

}  // namespace splkit
