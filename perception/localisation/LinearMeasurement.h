#pragma once

// One measurement linearised about a pose, as the Kalman filter takes it: the residual (measured minus
// predicted), its Jacobian with respect to (x, y, theta), and its noise covariance. Made by the
// measurement model, so the filter knows nothing of lines or posts.

#include <Eigen/Core>

namespace splkit::localisation {

struct LinearMeasurement {
  Eigen::VectorXd residual;
  Eigen::MatrixXd jacobian;  // rows x 3
  Eigen::MatrixXd noise;     // rows x rows, symmetric positive definite
};

}  // namespace splkit::localisation
