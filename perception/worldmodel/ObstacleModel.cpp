#include "perception/worldmodel/ObstacleModel.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace splkit::worldmodel {
namespace {

bool obstacleCovarianceOk(const Eigen::Matrix2d& c) {
  return c.allFinite() && c(0, 0) > 0 && c(1, 1) > 0 && c.determinant() > 0;
}

Eigen::Matrix2d grownObstacleCovariance(const Eigen::Matrix2d& c, double dt, double speed) {
  return c + (speed * speed * std::max(0.0, dt)) * Eigen::Matrix2d::Identity();
}

}  // namespace

ObstacleModel::ObstacleModel(const ObstacleParameters& parameters) : parameters_(parameters) {
  const std::string problem = outOfRange(parameters_);
  if (!problem.empty()) throw std::invalid_argument("ObstacleModel: " + problem);
}

bool ObstacleModel::seen(const vision::RobotPercept& percept, const localisation::Pose2& robotOnField,
                         const std::array<vision::JerseyColour, 2>& ownColours, double now) {
  const Eigen::Matrix2d c = 0.5 * (percept.covariance + percept.covariance.transpose());
  const bool ok = std::isfinite(now) && robotOnField.finite() && percept.position.allFinite() &&
                  obstacleCovarianceOk(c) && percept.position.norm() <= parameters_.maxDistance &&
                  std::isfinite(percept.confidence) && percept.confidence >= parameters_.minConfidence;
  if (!ok) {
    ++rejected_;
    return false;
  }
  Obstacle o;
  o.positionOnField = robotOnField.apply(percept.position);
  const double cs = std::cos(robotOnField.theta), sn = std::sin(robotOnField.theta);
  Eigen::Matrix2d r;
  r << cs, -sn, sn, cs;
  o.covariance = r * c * r.transpose();
  const bool coloursKnown =
      ownColours[0] != vision::JerseyColour::Unknown || ownColours[1] != vision::JerseyColour::Unknown;
  if (percept.jersey != vision::JerseyColour::Unknown && coloursKnown)
    o.team = percept.jersey == ownColours[0] || percept.jersey == ownColours[1] ? 0 : 1;
  integrate(o, now, false);
  return true;
}

bool ObstacleModel::add(const Obstacle& obstacle, double time) {
  if (!std::isfinite(time) || !obstacle.positionOnField.allFinite() ||
      !obstacleCovarianceOk(obstacle.covariance)) {
    ++rejected_;
    return false;
  }
  integrate(obstacle, time, false);
  return true;
}

bool ObstacleModel::reported(int player, const Eigen::Vector2d& onField, double time) {
  if (player <= 0 || !std::isfinite(time) || !onField.allFinite()) {
    ++rejected_;
    return false;
  }
  Obstacle o;
  o.positionOnField = onField;
  o.covariance = parameters_.reportSigma * parameters_.reportSigma * Eigen::Matrix2d::Identity();
  o.team = 0;
  o.player = player;
  integrate(o, time, true);
  return true;
}

bool ObstacleModel::alive(const Track& t, double now) const {
  return now - t.lastSeen <= parameters_.seenMaxAge || now - t.lastReported <= parameters_.reportedMaxAge;
}

// The track this observation is of: the same player's, else the nearest within mergeDistance whose team
// and player do not contradict it.
ObstacleModel::Track* ObstacleModel::match(const Obstacle& o) {
  if (o.player > 0)
    for (Track& t : tracks_)
      if (t.obstacle.player == o.player && t.obstacle.team == o.team) return &t;
  Track* best = nullptr;
  double bestDistance = parameters_.mergeDistance;
  for (Track& t : tracks_) {
    const Obstacle& k = t.obstacle;
    if (k.team >= 0 && o.team >= 0 && k.team != o.team) continue;
    if (k.player > 0 && o.player > 0 && k.player != o.player) continue;
    const double d = (k.positionOnField - o.positionOnField).norm();
    if (d <= bestDistance) {
      bestDistance = d;
      best = &t;
    }
  }
  return best;
}

void ObstacleModel::integrate(const Obstacle& o, double time, bool report) {
  std::erase_if(tracks_, [&](const Track& t) { return !alive(t, time); });
  Track* t = match(o);
  if (t == nullptr) {
    if (static_cast<int>(tracks_.size()) >= parameters_.maxTracks) {
      const auto oldest = std::min_element(tracks_.begin(), tracks_.end(),
                                           [](const Track& a, const Track& b) { return a.time < b.time; });
      tracks_.erase(oldest);
    }
    tracks_.push_back({o, time});
    t = &tracks_.back();
  } else {
    // Both carried to the newer time, then fused by their covariances.
    const double newest = std::max(t->time, time);
    const Eigen::Matrix2d a =
        grownObstacleCovariance(t->obstacle.covariance, newest - t->time, parameters_.walkSpeed);
    const Eigen::Matrix2d b = grownObstacleCovariance(o.covariance, newest - time, parameters_.walkSpeed);
    const Eigen::Matrix2d gain = a * (a + b).inverse();
    t->obstacle.positionOnField += gain * (o.positionOnField - t->obstacle.positionOnField);
    t->obstacle.covariance = (Eigen::Matrix2d::Identity() - gain) * a;
    t->obstacle.covariance = 0.5 * (t->obstacle.covariance + t->obstacle.covariance.transpose());
    if (t->obstacle.team < 0) t->obstacle.team = o.team;
    if (t->obstacle.player <= 0) t->obstacle.player = o.player;
    t->time = newest;
  }
  if (report)
    t->lastReported = std::max(t->lastReported, time);
  else
    t->lastSeen = std::max(t->lastSeen, time);
}

ObstacleList ObstacleModel::list(double now) const {
  ObstacleList out;
  for (const Track& t : tracks_) {
    if (!alive(t, now)) continue;
    Obstacle o = t.obstacle;
    o.age = std::max(0.0, now - t.time);
    o.covariance = grownObstacleCovariance(o.covariance, o.age, parameters_.walkSpeed);
    out.obstacles.push_back(o);
  }
  return out;
}

}  // namespace splkit::worldmodel
