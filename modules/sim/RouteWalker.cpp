#include "modules/sim/RouteWalker.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "framework/Services.h"
#include "modules/teamcomm/Identity.h"
#include "perception/localisation/Pose2.h"

namespace splkit {

RouteWalk::RouteWalk(const FieldDescription& field, std::uint64_t seed, double speed, double margin)
    : random_(seed), speed_(speed), half_(field.length / 2 - margin, field.width / 2 - margin) {
  if (!(speed > 0 && speed <= 1)) throw std::invalid_argument("RouteWalk: speed is (0, 1] m/s");
  if (!(margin >= 0)) throw std::invalid_argument("RouteWalk: margin is >= 0 m");
  // Both axes at least a leg long, so draw() always finds a waypoint far enough from the last.
  if (!(half_.x() >= kMinimumLeg && half_.y() >= kMinimumLeg / 2))
    throw std::invalid_argument("RouteWalk: the field is too small for a margin of " +
                                std::to_string(margin) + " m");
  waypoint_ = draw({});
}

Eigen::Vector2d RouteWalk::draw(const std::vector<Eigen::Vector2d>& others) {
  // Rejection sampling; the box is at least 2 m by 1 m, so a point a leg away from any other exists and
  // is drawn within a few tries (and seven robots cover little of it). The bound keeps it finite
  // whatever the seed and the others.
  Eigen::Vector2d p = Eigen::Vector2d::Zero();
  for (int attempt = 0; attempt < 64; ++attempt) {
    p = {random_.uniform(-half_.x(), half_.x()), random_.uniform(-half_.y(), half_.y())};
    const bool free = std::none_of(others.begin(), others.end(),
                                   [&](const Eigen::Vector2d& o) { return (o - p).norm() < kOccupied; });
    if (!free) continue;
    if (reached_ + givenUp_ == 0 && attempt == 0) break;
    if ((p - waypoint_).norm() >= kMinimumLeg) break;
  }
  return p;
}

void RouteWalk::next(const std::vector<Eigen::Vector2d>& others, double now) {
  waypoint_ = draw(others);
  closest_ = INFINITY;
  since_ = now;
}

// False when the waypoint is reached (counted), taken by another robot or not approached for kPatience
// (given up, counted).
bool RouteWalk::keepsWaypoint(const Eigen::Vector2d& position, const std::vector<Eigen::Vector2d>& others,
                              double now) {
  const double distance = (waypoint_ - position).norm();
  if (distance < kArriveRadius) {
    ++reached_;
    return false;
  }
  if (distance < closest_ - kProgress) {  // true the first time: closest_ starts infinite
    closest_ = distance;
    since_ = now;
  }
  const bool taken = std::any_of(others.begin(), others.end(), [&](const Eigen::Vector2d& o) {
    return (o - waypoint_).norm() < kOccupied;
  });
  if (taken || now - since_ > kPatience) {
    ++givenUp_;
    return false;
  }
  return true;
}

// The direction to walk (field frame, unit or zero): toward the waypoint, bent away from and to the
// right of each robot within kInfluence, the more the nearer.
Eigen::Vector2d RouteWalk::heading(const Eigen::Vector2d& position,
                                   const std::vector<Eigen::Vector2d>& others) const {
  const Eigen::Vector2d goal = (waypoint_ - position).normalized();
  Eigen::Vector2d d = goal;
  for (const Eigen::Vector2d& o : others) {
    const Eigen::Vector2d toOther = o - position;
    const double distance = toOther.norm();
    if (!(distance < kInfluence) || distance < 1e-6) continue;
    const Eigen::Vector2d u = toOther / distance;
    const double w = (kInfluence - distance) / (kInfluence - kContact);  // 0 at the edge, 1 at contact
    d -= 1.5 * w * u;
    if (u.dot(goal) > 0) d += w * Eigen::Vector2d(u.y(), -u.x());  // pass it on its right-hand side
  }
  return d.norm() > 1e-9 ? Eigen::Vector2d(d.normalized()) : Eigen::Vector2d::Zero();
}

Eigen::Vector3d RouteWalk::velocity(const Eigen::Vector3d& pose, const std::vector<Eigen::Vector2d>& all,
                                    double now) {
  if (!pose.allFinite()) return Eigen::Vector3d::Zero();
  std::vector<Eigen::Vector2d> others;
  for (const Eigen::Vector2d& o : all)
    if (o.allFinite()) others.push_back(o);
  if (!keepsWaypoint(pose.head<2>(), others, now)) next(others, now);
  const localisation::Pose2 robot = localisation::Pose2::from(pose);
  const Eigen::Vector2d direction = heading(pose.head<2>(), others);
  const Eigen::Vector2d local = robot.toLocal(pose.head<2>() + direction);
  const double bearing = direction.isZero() ? 0.0 : std::atan2(local.y(), local.x());
  const double turn = std::clamp(kTurnGain * bearing, -kMaxTurn, kMaxTurn);
  // Slower as a robot comes near in front, still at contact: the corridor is the body's width.
  double clearance = 1.0;
  for (const Eigen::Vector2d& o : others) {
    const Eigen::Vector2d l = robot.toLocal(o);
    if (l.x() > 0 && std::abs(l.y()) < kContact)
      clearance = std::min(clearance, std::clamp((l.norm() - kContact) / (kInfluence - kContact), 0.0, 1.0));
  }
  const double forward = std::abs(bearing) > kTurnInPlace ? 0.0 : speed_ * std::cos(bearing) * clearance;
  return {forward, 0.0, turn};
}

RouteWalker::RouteWalker() : Module(kName, kDescription) {}

void RouteWalker::init() {
  const Services* services = environment().services;
  const FieldDescription* field = services ? services->find<const FieldDescription>() : nullptr;
  if (field == nullptr)
    throw std::runtime_error("RouteWalker needs the field model (a FieldDescription service)");
  const RobotIdentity id = requireIdentity(services, kName);
  team_ = id.teamNumber;
  player_ = id.playerNumber;
  const std::vector<int>& players = players_();
  for (int p : players)
    if (p < 1 || p > static_cast<int>(kMaxPlayers))
      throw std::invalid_argument("RouteWalker: players lists player numbers 1 to 20, not " +
                                  std::to_string(p));
  walks_ = std::find(players.begin(), players.end(), int(player_)) != players.end();
  // Each robot its own route: the seed mixed with the team and player number.
  route_.emplace(*field, seed_() * 0x9E3779B97F4A7C15ULL + team_ * 1000003ULL + player_, speed_(), margin_());
}

// Walk in PLAYING, not penalised; with no GameController (a scenario without a referee), always.
bool RouteWalker::playing() const {
  const GameControlData* gc = game_().get();
  if (gc == nullptr) return true;
  if (gc->state != GameState::Playing) return false;
  for (const TeamInfo& t : gc->teams)
    if (t.teamNumber == team_ && player_ >= 1 && player_ <= kMaxPlayers)
      return t.players[player_ - 1u].penalty == Penalty::None;
  return true;
}

void RouteWalker::cycle() {
  const SimTruth* t = truth_().get();
  motion::MotionRequest r;
  if (t != nullptr && walks_ && !t->fallen && playing()) {
    std::vector<Eigen::Vector2d> others;
    if (const SimRobotsTruth* all = robots_().get())
      for (const SimRobotTruth& o : all->robots)
        others.push_back(o.torsoToField.block<2, 1>(0, 3));
    r.walk = true;
    r.walkVelocity = route_->velocity(t->groundPose, others, toSeconds(t->time)).cast<float>();
  } else {
    r.pose = "stand";
    r.duration = 0.5;
  }
  request_.set(r);
}

}  // namespace splkit
