#include "behaviour/head/HeadPolicy.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace splkit::behaviour {

namespace {

constexpr double kLongAgo = -1e300;

HeadCommand lookAtCommand(HeadActivity activity, const Eigen::Vector2d& at, double height) {
  return {activity, true, Eigen::Vector3d(at.x(), at.y(), height)};
}

// The landmarks worth a glance, nearest first (ties by position, so the order is fixed).
std::vector<Eigen::Vector2d> glanceCandidates(const HeadPolicyInput& in, const HeadPolicyParameters& p) {
  std::vector<Eigen::Vector2d> out;
  for (const Eigen::Vector2d& l : in.landmarksInRobot)
    if (l.allFinite() && l.norm() <= p.landmarkRange &&
        std::abs(std::atan2(l.y(), l.x())) <= p.maxLandmarkBearing)
      out.push_back(l);
  std::sort(out.begin(), out.end(), [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    const double da = a.squaredNorm(), db = b.squaredNorm();
    if (da != db) return da < db;
    return a.x() != b.x() ? a.x() < b.x() : a.y() < b.y();
  });
  return out;
}

}  // namespace

const char* headActivityName(HeadActivity a) {
  switch (a) {
    case HeadActivity::TrackBall:
      return "track_ball";
    case HeadActivity::SearchTeamBall:
      return "search_team_ball";
    case HeadActivity::Scan:
      return "scan";
    case HeadActivity::Glance:
      return "glance";
  }
  return "?";
}

HeadPolicy::HeadPolicy(const HeadPolicyParameters& parameters) : parameters_(parameters) {
  if (const std::string error = outOfRange(parameters_); !error.empty())
    throw std::invalid_argument("HeadPolicy: " + error);
}

HeadCommand HeadPolicy::ballOrSearch(const HeadPolicyInput& in) {
  const bool seen = in.ballKnown && in.ballInRobot.allFinite() && std::isfinite(in.ballAge) &&
                    in.ballAge < parameters_.lostAfter;
  if (seen) {
    tracking_ = true;
    return lookAtCommand(HeadActivity::TrackBall, in.ballInRobot, parameters_.ballRadius);
  }
  if (tracking_) {
    tracking_ = false;
    lostAt_ = in.time;
  }
  if (in.teamBallKnown && in.teamBallInRobot.allFinite() && in.time - lostAt_ < parameters_.searchTeamBall)
    return lookAtCommand(HeadActivity::SearchTeamBall, in.teamBallInRobot, parameters_.ballRadius);
  return {};
}

bool HeadPolicy::glance(const HeadPolicyInput& in, HeadCommand& out) {
  const std::vector<Eigen::Vector2d> candidates = glanceCandidates(in, parameters_);
  if (in.time < glanceUntil_ && !candidates.empty()) {
    // The running glance stays on its landmark as the robot moves: the candidate nearest where it was.
    const Eigen::Vector2d was = glanceTarget_.head<2>();
    const auto it = std::min_element(candidates.begin(), candidates.end(), [&](const auto& a, const auto& b) {
      return (a - was).norm() < (b - was).norm();
    });
    glanceTarget_ = {it->x(), it->y(), 0.0};
    out = {HeadActivity::Glance, true, glanceTarget_};
    return true;
  }
  if (glanceUntil_ > glanceEnded_) glanceEnded_ = std::min(glanceUntil_, in.time);
  // NaN spreads are unknown ones: uncertain.
  const bool certain =
      in.poseSigma <= parameters_.uncertainSigma && in.headingSigma <= parameters_.uncertainHeading;
  if (certain || candidates.empty() || out.activity == HeadActivity::Scan ||
      in.time - glanceEnded_ < parameters_.glanceInterval)
    return false;
  const std::size_t n = std::min(candidates.size(), static_cast<std::size_t>(parameters_.glanceLandmarks));
  const Eigen::Vector2d& l = candidates[glanceTurn_++ % n];
  glanceTarget_ = {l.x(), l.y(), 0.0};
  glanceUntil_ = in.time + parameters_.glanceDuration;
  out = {HeadActivity::Glance, true, glanceTarget_};
  return true;
}

HeadCommand HeadPolicy::decide(const HeadPolicyInput& in) {
  if (!std::isfinite(in.time)) return last_;
  if (!started_) started_ = true, lostAt_ = in.time;
  if (!in.upright) {
    tracking_ = false;
    lostAt_ = in.time;
    glanceUntil_ = kLongAgo;
    return last_ = HeadCommand{};
  }
  HeadCommand out = ballOrSearch(in);
  // Glances interrupt tracking and the team-ball search; the scan sees the landmarks anyway.
  HeadCommand glanced = out;
  if (glance(in, glanced)) out = glanced;
  return last_ = out;
}

}  // namespace splkit::behaviour
