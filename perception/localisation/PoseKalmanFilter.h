#pragma once

// The tracking filter once the particle cloud is unimodal: an extended Kalman filter over the pose and two
// odometry errors (SPEC 3: "extra states estimating slippage and odometry errors"):
//   x, y, theta  the pose on the field
//   k            the odometry's scale: the robot moves k times the translation odometry reports
//   s            sideways slip: metres of drift to the left per metre walked forwards
// predict() moves the pose by (k dx, k dy + s |dx|, dtheta) in the robot's frame. The slip is tied to the
// forward distance so that it is told apart from the scale: a sideways step scales with k alone, and
// walking forwards separates the two (k along the heading, s across it). Standing still teaches neither.
// Measurements come linearised (LinearMeasurement) with their Jacobian over the pose only.

#include <Eigen/Core>
#include <cstdint>
#include <optional>

#include "framework/Fields.h"
#include "perception/localisation/LinearMeasurement.h"
#include "perception/localisation/Pose2.h"

namespace splkit::localisation {

struct KalmanParameters {
  double scaleSigma0 = 0.1, slipSigma0 = 0.05;  // the odometry errors' sigma at reset
  double scaleDrift = 1e-4, slipDrift = 1e-4;   // their random walk: variance added per metre walked
  double gateChi2 = 11.3;  // the NIS gate at 3 degrees of freedom (chi^2 99 %: 11.34), scaled to each
  int nisWindow = 30;      // NisMonitor's window (measurements)
  double nisBound = 3.0;   // NisMonitor: the windowed mean NIS per degree of freedom at most

  template <class V>
  void visit(V&& v) const {
    v("scale_sigma0", scaleSigma0, within(0.0, 1.0, "sigma of the odometry scale at reset"));
    v("slip_sigma0", slipSigma0, within(0.0, 1.0, "m/m, sigma of the sideways slip at reset"));
    v("scale_drift", scaleDrift, within(0.0, 0.1, "variance added to the scale per metre walked"));
    v("slip_drift", slipDrift, within(0.0, 0.1, "variance added to the slip per metre walked"));
    v("gate_chi2", gateChi2, within(0.1, 100.0, "NIS gate at 3 dof, scaled to each measurement's dof"));
    v("nis_window", nisWindow, within(1, 1000, "measurements in the NIS monitor's window"));
    v("nis_bound", nisBound, within(0.5, 100.0, "windowed mean NIS per dof above this: inconsistent"));
  }
};

// The chi-square gate for `dof` degrees of freedom at the quantile whose 3-dof value is `gateAt3`, by the
// Wilson-Hilferty approximation (chi^2_k / k is close to normal once cube-rooted): z from gateAt3 at
// k = 3, then k (1 - 2/(9k) + z sqrt(2/(9k)))^3. At 99 % it gives 6.56, 9.19, 11.34 for 1, 2, 3 dof
// against the tables' 6.63, 9.21, 11.34. dof below 1 is taken as 1.
double chiSquareGate(double gateAt3, int dof);

class PoseKalmanFilter {
 public:
  using State = Eigen::Matrix<double, 5, 1>;
  using Covariance = Eigen::Matrix<double, 5, 5>;

  explicit PoseKalmanFilter(const KalmanParameters& params);

  // Pose and its covariance (field frame); the scale back to 1 and the slip to 0 with their initial
  // sigmas. false, and nothing changes, if a value is not finite.
  bool reset(const Pose2& pose, const Eigen::Matrix3d& covariance);
  // Moves by an odometry step (robot frame at the step's start) with its noise in the same frame
  // (OdometryMotionModel::covariance). false, and nothing changes, if a value is not finite.
  bool predict(const Pose2& step, const Eigen::Matrix3d& noise);
  // Joseph-form update; the NIS (residual' S^-1 residual), or nullopt when the measurement is malformed
  // (sizes, non-finite values, S not positive definite; counted in rejectedCount()) or the NIS exceeds
  // chiSquareGate(gateChi2, rows) (counted in gatedCount()); nothing changes then.
  std::optional<double> update(const LinearMeasurement& measurement);

  Pose2 pose() const { return {x_(0), x_(1), x_(2)}; }
  Eigen::Matrix3d poseCovariance() const { return p_.topLeftCorner<3, 3>(); }
  double scale() const { return x_(3); }
  double slip() const { return x_(4); }
  const State& state() const { return x_; }
  const Covariance& covariance() const { return p_; }
  std::uint64_t gatedCount() const { return gated_; }
  std::uint64_t rejectedCount() const { return rejected_; }

 private:
  KalmanParameters params_;
  State x_ = State::Zero();
  Covariance p_ = Covariance::Identity();
  std::uint64_t gated_ = 0, rejected_ = 0;
};

}  // namespace splkit::localisation
