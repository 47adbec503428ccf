#include "perception/localisation/PoseKalmanFilter.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>

namespace splkit::localisation {

double chiSquareGate(double gateAt3, int dof) {
  const double k = std::max(1, dof);
  // Wilson and Hilferty (1931): (chi^2_k / k)^(1/3) is about normal, mean 1 - 2/(9k), variance 2/(9k).
  const double mean3 = 1.0 - 2.0 / 27.0, sigma3 = std::sqrt(2.0 / 27.0);
  const double z = (std::cbrt(gateAt3 / 3.0) - mean3) / sigma3;
  const double root = 1.0 - 2.0 / (9.0 * k) + z * std::sqrt(2.0 / (9.0 * k));
  return k * root * root * root;
}

PoseKalmanFilter::PoseKalmanFilter(const KalmanParameters& params) : params_(params) {
  reset(Pose2{}, Eigen::Matrix3d::Identity());
}

bool PoseKalmanFilter::reset(const Pose2& pose, const Eigen::Matrix3d& covariance) {
  if (!pose.finite() || !covariance.allFinite()) return false;
  x_ << pose.x, pose.y, wrapAngle(pose.theta), 1.0, 0.0;
  p_.setZero();
  p_.topLeftCorner<3, 3>() = 0.5 * (covariance + covariance.transpose());
  p_(3, 3) = params_.scaleSigma0 * params_.scaleSigma0;
  p_(4, 4) = params_.slipSigma0 * params_.slipSigma0;
  return true;
}

bool PoseKalmanFilter::predict(const Pose2& step, const Eigen::Matrix3d& noise) {
  if (!step.finite() || !noise.allFinite()) return false;
  const double c = std::cos(x_(2)), s = std::sin(x_(2)), k = x_(3), slip = x_(4);
  const double forward = std::abs(step.x);
  const double lx = k * step.x, ly = k * step.y + slip * forward;  // the step as the robot made it
  Covariance f = Covariance::Identity();
  f(0, 2) = -s * lx - c * ly, f(1, 2) = c * lx - s * ly;
  f(0, 3) = c * step.x - s * step.y, f(1, 3) = s * step.x + c * step.y;
  f(0, 4) = -s * forward, f(1, 4) = c * forward;
  // The step's noise is in the robot's frame: rotated onto the field for x and y.
  Eigen::Matrix3d rotation;
  rotation << c, -s, 0, s, c, 0, 0, 0, 1;
  Covariance q = Covariance::Zero();
  q.topLeftCorner<3, 3>() = rotation * (0.5 * (noise + noise.transpose())) * rotation.transpose();
  const double walked = std::hypot(step.x, step.y);
  q(3, 3) = params_.scaleDrift * walked;
  q(4, 4) = params_.slipDrift * walked;
  x_(0) += c * lx - s * ly;
  x_(1) += s * lx + c * ly;
  x_(2) = wrapAngle(x_(2) + step.theta);
  p_ = f * p_ * f.transpose() + q;
  p_ = 0.5 * (p_ + p_.transpose());
  return true;
}

std::optional<double> PoseKalmanFilter::update(const LinearMeasurement& m) {
  const Eigen::Index rows = m.residual.size();
  if (rows < 1 || m.jacobian.rows() != rows || m.jacobian.cols() != 3 || m.noise.rows() != rows ||
      m.noise.cols() != rows || !m.residual.allFinite() || !m.jacobian.allFinite() || !m.noise.allFinite()) {
    ++rejected_;
    return std::nullopt;
  }
  Eigen::MatrixXd h = Eigen::MatrixXd::Zero(rows, 5);  // no measurement sees k or s directly
  h.leftCols<3>() = m.jacobian;
  const Eigen::MatrixXd ph = p_ * h.transpose();
  const Eigen::MatrixXd innovation = h * ph + 0.5 * (m.noise + m.noise.transpose());
  const Eigen::LLT<Eigen::MatrixXd> llt(innovation);
  if (llt.info() != Eigen::Success) {
    ++rejected_;
    return std::nullopt;
  }
  const double nis = m.residual.dot(llt.solve(m.residual));
  if (!std::isfinite(nis)) {
    ++rejected_;
    return std::nullopt;
  }
  if (nis > chiSquareGate(params_.gateChi2, static_cast<int>(rows))) {
    ++gated_;
    return std::nullopt;
  }
  const Eigen::MatrixXd gain = llt.solve(ph.transpose()).transpose();  // P H' S^-1, 5 x rows
  x_ += gain * m.residual;
  x_(2) = wrapAngle(x_(2));
  // Joseph form: stays symmetric positive semi-definite under rounding, and for any gain.
  const Covariance ikh = Covariance::Identity() - gain * h;
  p_ = ikh * p_ * ikh.transpose() + gain * m.noise * gain.transpose();
  p_ = 0.5 * (p_ + p_.transpose());
  return nis;
}

}  // namespace splkit::localisation
