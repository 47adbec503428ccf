#include "perception/worldmodel/BallFilter.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "field/BallRoll.h"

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
  main_ = Track{};
  candidate_ = Track{};
}

// The ball's mean moves exactly as a ball decelerating at a constant rate does (so many small steps
// land where one long one does); the covariance follows the constant-velocity model.
void BallFilter::roll(Track& track, double dt) const {
  const RolledBall rolled =
      rollBall(track.state.head<2>(), track.state.tail<2>(), dt, parameters_.rollingDeceleration);
  track.state.head<2>() = rolled.position;
  track.state.tail<2>() = rolled.velocity;
  Matrix4 f = Matrix4::Identity();
  f.topRightCorner<2, 2>() = dt * Eigen::Matrix2d::Identity();
  track.covariance = f * track.covariance * f.transpose();
  const double qp = parameters_.positionNoise * parameters_.positionNoise * dt;
  const double qv = parameters_.velocityNoise * parameters_.velocityNoise * dt;
  track.covariance.diagonal() += Vector4(qp, qp, qv, qv);
}

// The robot moved by `step`: what was at p in the old frame is at step^-1 p in the new one, and the
// velocity turns by -theta.
void BallFilter::carry(Track& track, const localisation::Pose2& step) const {
  const Eigen::Matrix2d r = ballPlaneRotation(-step.theta);
  track.state.head<2>() = step.toLocal(track.state.head<2>());
  track.anchor = step.toLocal(track.anchor);
  track.state.tail<2>() = r * track.state.tail<2>();
  Matrix4 rr = Matrix4::Zero();
  rr.topLeftCorner<2, 2>() = r;
  rr.bottomRightCorner<2, 2>() = r;
  track.covariance = rr * track.covariance * rr.transpose();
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
  for (Track* track : {&main_, &candidate_}) {
    if (!track->live) continue;
    if (dt > 0) roll(*track, dt);
    if (stepOk) carry(*track, step);
  }
  return ok;
}

void BallFilter::start(Track& track, const vision::BallPercept& percept, double time) const {
  track.live = true;
  track.state << percept.position.x(), percept.position.y(), 0.0, 0.0;
  track.covariance.setZero();
  track.covariance.topLeftCorner<2, 2>() = 0.5 * (percept.covariance + percept.covariance.transpose());
  const double s2 = parameters_.initialSpeedSigma * parameters_.initialSpeedSigma;
  track.covariance(2, 2) = track.covariance(3, 3) = s2;
  track.lastSeen = time;
  track.restSince = time;
  track.anchor = percept.position;
  track.hits = 1;
  track.misses = 0;
  track.dismissed = false;
}

bool BallFilter::correct(Track& track, const vision::BallPercept& percept, const Eigen::Matrix2d& r,
                         double time) const {
  const Eigen::Matrix2d s = track.covariance.topLeftCorner<2, 2>() + r;
  const Eigen::Vector2d innovation = percept.position - track.state.head<2>();
  const Eigen::Matrix2d sInverse = s.inverse();
  const double d2 = innovation.dot(sInverse * innovation);
  if (!(d2 <= parameters_.gateChi2)) return false;
  const Eigen::Matrix<double, 4, 2> gain = track.covariance.leftCols<2>() * sInverse;
  track.state += gain * innovation;
  Eigen::Matrix<double, 2, 4> h = Eigen::Matrix<double, 2, 4>::Zero();
  h.leftCols<2>().setIdentity();
  const Matrix4 ikh = Matrix4::Identity() - gain * h;
  track.covariance = ikh * track.covariance * ikh.transpose() + gain * r * gain.transpose();  // Joseph form
  const double speed = track.state.tail<2>().norm();
  if (speed > parameters_.maxSpeed) track.state.tail<2>() *= parameters_.maxSpeed / speed;
  ++track.hits;
  track.misses = 0;
  track.lastSeen = std::max(track.lastSeen, time);
  if ((track.state.head<2>() - track.anchor).norm() > parameters_.restRadius) {
    track.anchor = track.state.head<2>();
    track.restSince = track.lastSeen;
  }
  return true;
}

// A percept the ball's confirmed track cannot explain: it extends the candidate (or starts a new one), and
// a candidate confirmed becomes the ball. True when it did.
bool BallFilter::feedCandidate(const vision::BallPercept& percept, const Eigen::Matrix2d& r, double time) {
  const bool fresh = candidate_.live && time - candidate_.lastSeen <= parameters_.candidateWindow;
  if (!fresh || !correct(candidate_, percept, r, time)) start(candidate_, percept, time);
  if (candidate_.hits < parameters_.confirmAfter) return false;
  main_ = candidate_;  // the ball was moved: its old track is of no use
  candidate_ = Track{};
  return true;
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
  // A track lost, or one never confirmed and not seen for the candidate window, is no hypothesis any more:
  // the percept starts a new one.
  const double unseen = time - main_.lastSeen;
  const bool confirmed = main_.hits >= parameters_.confirmAfter;
  if (!main_.live || main_.dismissed || unseen > parameters_.lostAfter ||
      (!confirmed && unseen > parameters_.candidateWindow)) {
    start(main_, percept, time);
    candidate_ = Track{};
    return true;
  }
  if (correct(main_, percept, r, time)) return true;
  if (!confirmed) {  // an unconfirmed track is no better than the percept: the newest wins
    start(main_, percept, time);
    return true;
  }
  if (feedCandidate(percept, r, time)) return true;
  ++gated_;
  ++rejected_;
  return false;
}

void BallFilter::missed(double time) {
  if (!confirmed() || main_.dismissed || !std::isfinite(time) ||
      time - main_.lastSeen > parameters_.lostAfter)
    return;
  if (++main_.misses >= parameters_.missesToLose) {
    main_.dismissed = true;
    ++dismissals_;
  }
}

BallEstimate BallFilter::estimate(const localisation::Pose2& robotOnField, double now) const {
  BallEstimate e;
  e.rejected = rejected_;
  e.time = std::isfinite(now) ? static_cast<std::int64_t>(std::llround(now * 1e9)) : 0;
  // Until a track is confirmed the ball is as unknown as one never seen (its age says since when).
  if (!main_.live || main_.hits < parameters_.confirmAfter) {
    e.age = kBallNeverSeenAge;
    return e;
  }
  const double age = std::isfinite(now) ? std::max(0.0, now - main_.lastSeen) : kBallNeverSeenAge;
  const localisation::Pose2 pose = robotOnField.finite() ? robotOnField : localisation::Pose2{};
  e.known = age <= parameters_.lostAfter && !main_.dismissed;
  e.age = age;
  e.positionInRobot = main_.state.head<2>();
  e.velocityInRobot = main_.state.tail<2>();
  e.positionCovariance = main_.covariance.topLeftCorner<2, 2>();
  e.positionOnField = pose.apply(e.positionInRobot);
  e.velocityOnField = ballPlaneRotation(pose.theta) * e.velocityInRobot;
  e.moving = e.velocityInRobot.norm() > parameters_.movingSpeed;
  const bool away = (main_.state.head<2>() - main_.anchor).norm() > parameters_.restRadius;  // rolled since
  e.restingFor = away || !std::isfinite(now) ? 0.0 : std::max(0.0, now - main_.restSince);
  return e;
}

}  // namespace splkit::worldmodel
