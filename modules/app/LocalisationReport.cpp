#include "modules/app/LocalisationReport.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "modules/app/bench/Benchmarks.h"
#include "perception/localisation/Pose2.h"

namespace splkit {

namespace {

constexpr double kDegPerRad = 180.0 / M_PI;

// A sample's interval counts toward mirrored_s up to this long: a gap (the robot off the field, the
// perception thread paused) is not time spent mirrored.
constexpr double kLongestInterval = 0.5;

double rms(double sumSquares, std::size_t n) {
  return n == 0 ? std::numeric_limits<double>::quiet_NaN() : std::sqrt(sumSquares / static_cast<double>(n));
}

double mean(const std::vector<double>& v) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  double s = 0;
  for (double x : v)
    s += x;
  return s / static_cast<double>(v.size());
}

nlohmann::json errorFigures(const std::vector<double>& errors, std::size_t samples) {
  return {
      {"samples", samples},
      {"known_share", samples == 0 ? 0.0 : static_cast<double>(errors.size()) / static_cast<double>(samples)},
      {"error_mean_m", mean(errors)},
      {"error_median_m", percentile(errors, 0.5)},
      {"error_p90_m", percentile(errors, 0.9)}};
}

}  // namespace

double LocalisationReport::poseDistance(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return (a.head<2>() - b.head<2>()).norm() +
         kMetresPerRadian * std::abs(localisation::wrapAngle(a.z() - b.z()));
}

void LocalisationReport::sample(int robot, double t, const Eigen::Vector3d& truth,
                                const localisation::PoseEstimate& e) {
  PoseSample s;
  s.t = t;
  s.truth = truth;
  s.valid = e.valid && e.pose.allFinite() && truth.allFinite();
  s.mode = e.mode;
  if (s.valid) {
    s.estimate = e.pose;
    s.positionError = (e.pose.head<2>() - truth.head<2>()).norm();
    s.headingError = std::abs(localisation::wrapAngle(e.pose.z() - truth.z()));
    const localisation::Pose2 m = localisation::mirrored(localisation::Pose2::from(truth));
    s.mirrored = poseDistance(e.pose, m.vector()) < poseDistance(e.pose, truth);
  } else {
    s.estimate.setConstant(std::numeric_limits<double>::quiet_NaN());
  }
  robots_[robot].poses.push_back(s);
  robots_[robot].last = e;
}

void LocalisationReport::ball(int robot, double t, const Eigen::Vector2d& truthInRobot,
                              const Eigen::Vector2d&, const worldmodel::BallEstimate& b) {
  Trace& tr = robots_[robot];
  ++tr.ballSamples;
  if (!b.known || !b.positionInRobot.allFinite()) return;
  tr.balls.push_back({t, (b.positionInRobot - truthInRobot).norm(), truthInRobot.norm()});
}

void LocalisationReport::teamBall(int robot, double t, const Eigen::Vector2d& truthOnField,
                                  const worldmodel::TeamBallEstimate& b) {
  Trace& tr = robots_[robot];
  ++tr.teamBallSamples;
  if (!b.known || !b.position.allFinite()) return;
  tr.teamBalls.push_back({t, (b.position - truthOnField).norm(), 0.0});
}

void LocalisationReport::ball(int robot, double t, const Eigen::Vector2d& truthInRobot,
                              const Eigen::Vector2d& truthOnField, const worldmodel::BallEstimate& own,
                              const worldmodel::TeamBallEstimate& team) {
  ball(robot, t, truthInRobot, truthOnField, own);
  teamBall(robot, t, truthOnField, team);
}

bool LocalisationReport::seen(int robot) const {
  const auto it = robots_.find(robot);
  return it != robots_.end() &&
         (!it->second.poses.empty() || it->second.ballSamples > 0 || it->second.teamBallSamples > 0);
}

void LocalisationReport::kidnapped(int robot, double t) {
  robots_[robot].events.push_back({t, true});
}

void LocalisationReport::returned(int robot, double t) {
  robots_[robot].events.push_back({t, false});
}

void LocalisationReport::checkpoint(int robot, double t, const std::string& label) {
  robots_[robot].checkpoints.push_back({t, label});
}

std::optional<double> LocalisationReport::recoveryAfter(const Trace& tr, std::size_t event) const {
  const double from = tr.events[event].t;
  const double until =
      event + 1 < tr.events.size() ? tr.events[event + 1].t : std::numeric_limits<double>::infinity();
  const double maxHeading = kRecoveryDegrees / kDegPerRad;
  std::optional<double> start;  // where the current stretch within the limits began
  for (const PoseSample& s : tr.poses) {
    if (s.t < from) continue;
    if (s.t >= until) break;
    const bool ok = s.valid && s.positionError < kRecoveryMetres && s.headingError < maxHeading;
    if (!ok) {
      start.reset();
      continue;
    }
    if (!start) start = s.t;
    if (s.t - *start >= kRecoveryHoldS) return *start - from;
  }
  return std::nullopt;
}

nlohmann::json LocalisationReport::recoveries(const Trace& tr, bool kidnaps) const {
  std::vector<double> times;
  nlohmann::json list = nlohmann::json::array();
  int unrecovered = 0;
  for (std::size_t i = 0; i < tr.events.size(); ++i) {
    if (tr.events[i].kidnap != kidnaps) continue;
    const std::optional<double> r = recoveryAfter(tr, i);
    list.push_back({{"at", tr.events[i].t}, {"recovery_s", r ? nlohmann::json(*r) : nlohmann::json()}});
    if (r)
      times.push_back(*r);
    else
      ++unrecovered;
  }
  return {{"count", list.size()},
          {"recovered", times.size()},
          {"unrecovered", unrecovered},
          {"recovery_median_s", percentile(times, 0.5)},
          {"recovery_p90_s", percentile(times, 0.9)},
          {"events", list}};
}

nlohmann::json LocalisationReport::checkpoints(const Trace& tr) const {
  nlohmann::json list = nlohmann::json::array();
  for (const Checkpoint& c : tr.checkpoints) {
    const auto it =
        std::find_if(tr.poses.begin(), tr.poses.end(), [&](const PoseSample& s) { return s.t >= c.t; });
    nlohmann::json j = {{"label", c.label}, {"at", c.t}};
    if (it == tr.poses.end()) {
      j["judged"] = false;
    } else {
      j["judged"] = true;
      j["valid"] = it->valid;
      j["mirrored"] = it->mirrored;
      j["position_error_m"] = it->valid ? nlohmann::json(it->positionError) : nlohmann::json();
      j["heading_error_deg"] = it->valid ? nlohmann::json(it->headingError * kDegPerRad) : nlohmann::json();
    }
    list.push_back(j);
  }
  return list;
}

nlohmann::json LocalisationReport::summary(int robot) const {
  const auto found = robots_.find(robot);
  if (found == robots_.end()) return nullptr;
  const Trace& tr = found->second;
  double position2 = 0, heading2 = 0, mirrored = 0;
  std::size_t valid = 0, particles = 0, kalman = 0, mirroredSamples = 0;
  for (std::size_t i = 0; i < tr.poses.size(); ++i) {
    const PoseSample& s = tr.poses[i];
    if (!s.valid) continue;
    ++valid;
    position2 += s.positionError * s.positionError;
    heading2 += s.headingError * s.headingError;
    (s.mode == localisation::FilterMode::Kalman ? kalman : particles)++;
    if (!s.mirrored) continue;
    ++mirroredSamples;
    if (i + 1 < tr.poses.size()) mirrored += std::min(tr.poses[i + 1].t - s.t, kLongestInterval);
  }
  const double n = static_cast<double>(std::max<std::size_t>(tr.poses.size(), 1));
  nlohmann::json j = {{"samples", tr.poses.size()},
                      {"valid_samples", valid},
                      {"pose_rmse_m", rms(position2, valid)},
                      {"heading_rmse_deg", rms(heading2, valid) * kDegPerRad},
                      {"share_particles", static_cast<double>(particles) / n},
                      {"share_kalman", static_cast<double>(kalman) / n},
                      {"share_invalid", static_cast<double>(tr.poses.size() - valid) / n},
                      {"mirrored_s", mirrored},
                      {"mirrored_samples", mirroredSamples},
                      {"kidnaps", recoveries(tr, true)},
                      {"returns", recoveries(tr, false)},
                      {"checkpoints", checkpoints(tr)},
                      {"filter",
                       {{"percepts_used", tr.last.perceptsUsed},
                        {"percepts_rejected", tr.last.perceptsRejected},
                        {"odometry_rejected", tr.last.odometryRejected},
                        {"injections", tr.last.injections},
                        {"to_kalman", tr.last.toKalman},
                        {"to_particles", tr.last.toParticles},
                        {"symmetry_flips", tr.last.symmetryFlips}}}};
  std::vector<double> own, near, team;
  for (const BallSample& b : tr.balls) {
    own.push_back(b.error);
    if (b.trueDistance >= 1.0 && b.trueDistance <= 4.0) near.push_back(b.error);
  }
  for (const BallSample& b : tr.teamBalls)
    team.push_back(b.error);
  if (tr.ballSamples > 0) {
    j["ball"] = errorFigures(own, tr.ballSamples);
    j["ball"]["error_1_4m_mean_m"] = mean(near);
    j["ball"]["samples_1_4m"] = near.size();
  }
  if (tr.teamBallSamples > 0) j["team_ball"] = errorFigures(team, tr.teamBallSamples);
  return j;
}

}  // namespace splkit
