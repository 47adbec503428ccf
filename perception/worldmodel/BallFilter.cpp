#include "perception/worldmodel/BallFilter.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace splkit::worldmodel {
namespace {

// The age reported for a ball never seen: finite (memory's JSON has no infinity), and beyond any lost age.
constexpr double kBallNeverSeenAge = 1e6;

// A rotation of the plane by `theta`.
Eigen::Matrix2d ballPlaneRotation(double theta) {
  const double c = std::cos(theta), s = std::sin(theta);
  Eigen::Matrix2d r;
  r << c, -s, s, c;
  return r;
}

}  // namespace

BallFilter::BallFilter(const BallFilterParameters& parameters) : parameters_(parameters) {
  const std::string problem = outOfRange(parameters_);
  if (!problem.empty()) throw std::invalid_argument("BallFilter: " + problem);
  if (!(parameters_.rollingDeceleration >= 0 && parameters_.rollingDeceleration <= 10))
    throw std::invalid_argument("BallFilter: rolling deceleration must lie in [0, 10] m/s^2");
}

void BallFilter::reset() {
  tracking_ = false;
  state_.setZero();
  covariance_.setIdentity();
  gatedInARow_ = 0;
}

// The ball's mean moves exactly as a ball decelerating at a constant rate does (so many small steps
// land where one long one does); the covariance follows the constant-velocity model.
void BallFilter::roll(double dt) {
  const Eigen::Vector2d v = state_.tail<2>();
  const double speed = v.norm(), a = parameters_.rollingDeceleration;
  if (speed > 0) {
    const double moving = a > 0 ? std::min(dt, speed / a) : dt;
    const Eigen::Vector2d direction = v / speed;
    state_.head<2>() += v * moving - 0.5 * a * moving * moving * direction;
    const double newSpeed = moving < dt || a * moving >= speed ? 0.0 : speed - a * moving;
    state_.tail<2>() = direction * newSpeed;
  }
  Matrix4 f = Matrix4::Identity();
  f.topRightCorner<2, 2>() = dt * Eigen::Matrix2d::Identity();
  covariance_ = f * covariance_ * f.transpose();
  const double qp = parameters_.positionNoise * parameters_.positionNoise * dt;
  const double qv = parameters_.velocityNoise * parameters_.velocityNoise * dt;
  covariance_.diagonal() += Vector4(qp, qp, qv, qv);
}

bool BallFilter::predict(double dt, const localisation::Pose2& step) {
  bool ok = true;
  if (!std::isfinite(dt) || dt < 0) {
    ok = false;
    dt = 0;
  }
  const bool stepOk = step.finite() && std::hypot(step.x, step.y) <= parameters_.maxOdometryStep &&
                      std::abs(step.theta) <= parameters_.maxOdometryTurn;
  ok = ok && stepOk;
  if (!ok) ++badPredictions_;
  if (!tracking_) return ok;
  if (dt > 0) roll(dt);
  if (stepOk) {
    // The robot moved by `step`: what was at p in the old frame is at step^-1 p in the new one, and
    // the velocity turns by -theta.
    const Eigen::Vector2d p = step.toLocal(state_.head<2>());
    const Eigen::Matrix2d r = ballPlaneRotation(-step.theta);
    state_.head<2>() = p;
    state_.tail<2>() = r * state_.tail<2>();
    Matrix4 rr = Matrix4::Zero();
    rr.topLeftCorner<2, 2>() = r;
    rr.bottomRightCorner<2, 2>() = r;
    covariance_ = rr * covariance_ * rr.transpose();
  }
  return ok;
}

void BallFilter::start(const vision::BallPercept& percept, double time) {
  tracking_ = true;
  state_ << percept.position.x(), percept.position.y(), 0.0, 0.0;
  covariance_.setZero();
  covariance_.topLeftCorner<2, 2>() = 0.5 * (percept.covariance + percept.covariance.transpose());
  const double s2 = parameters_.initialSpeedSigma * parameters_.initialSpeedSigma;
  covariance_(2, 2) = covariance_(3, 3) = s2;
  lastSeen_ = time;
  gatedInARow_ = 0;
}

bool BallFilter::update(const vision::BallPercept& percept, double time) {
  const Eigen::Matrix2d r = 0.5 * (percept.covariance + percept.covariance.transpose());
  const bool plausible = std::isfinite(time) && percept.position.allFinite() && r.allFinite() &&
                         percept.position.norm() <= parameters_.maxDistance && r(0, 0) > 0 &&
                         r.determinant() > 0;
  if (!plausible) {
    ++rejected_;
    return false;
  }
  if (!tracking_ || time - lastSeen_ > parameters_.lostAfter) {
    start(percept, time);
    return true;
  }
  const Eigen::Matrix2d s = covariance_.topLeftCorner<2, 2>() + r;
  const Eigen::Vector2d innovation = percept.position - state_.head<2>();
  const Eigen::Matrix2d sInverse = s.inverse();
  const double d2 = innovation.dot(sInverse * innovation);
  if (!(d2 <= parameters_.gateChi2)) {
    if (++gatedInARow_ >= parameters_.resetAfterGated) {
      start(percept, time);  // the ball was moved: its old track is of no use
      return true;
    }
    ++gated_;
    ++rejected_;
    return false;
  }
  const Eigen::Matrix<double, 4, 2> gain = covariance_.leftCols<2>() * sInverse;
  state_ += gain * innovation;
  Eigen::Matrix<double, 2, 4> h = Eigen::Matrix<double, 2, 4>::Zero();
  h.leftCols<2>().setIdentity();
  const Matrix4 ikh = Matrix4::Identity() - gain * h;
  covariance_ = ikh * covariance_ * ikh.transpose() + gain * r * gain.transpose();  // Joseph form
  const double speed = state_.tail<2>().norm();
  if (speed > parameters_.maxSpeed) state_.tail<2>() *= parameters_.maxSpeed / speed;
  gatedInARow_ = 0;
  lastSeen_ = std::max(lastSeen_, time);
  return true;
}

BallEstimate BallFilter::estimate(const localisation::Pose2& robotOnField, double now) const {
  BallEstimate e;
  e.rejected = rejected_;
  e.time = std::isfinite(now) ? static_cast<std::int64_t>(std::llround(now * 1e9)) : 0;
  if (!tracking_) {
    e.age = kBallNeverSeenAge;
    return e;
  }
  const double age = std::isfinite(now) ? std::max(0.0, now - lastSeen_) : kBallNeverSeenAge;
  const localisation::Pose2 pose = robotOnField.finite() ? robotOnField : localisation::Pose2{};
  e.known = age <= parameters_.lostAfter;
  e.age = age;
  e.positionInRobot = state_.head<2>();
  e.velocityInRobot = state_.tail<2>();
  e.positionCovariance = covariance_.topLeftCorner<2, 2>();
  e.positionOnField = pose.apply(e.positionInRobot);
  e.velocityOnField = ballPlaneRotation(pose.theta) * e.velocityInRobot;
  e.moving = e.velocityInRobot.norm() > parameters_.movingSpeed;
  return e;
}

}  // namespace splkit::worldmodel
