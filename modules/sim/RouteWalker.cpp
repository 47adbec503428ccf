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
  waypoint_ = draw();
}

Eigen::Vector2d RouteWalk::draw() {
  // Rejection sampling; the box is at least 2 m by 1 m, so a point a leg away from any other exists and
  // is drawn within a few tries. The bound keeps it finite whatever the seed.
  Eigen::Vector2d p = Eigen::Vector2d::Zero();
  for (int attempt = 0; attempt < 64; ++attempt) {
    p = {random_.uniform(-half_.x(), half_.x()), random_.uniform(-half_.y(), half_.y())};
    if (reached_ == 0 && attempt == 0) break;
    if ((p - waypoint_).norm() >= kMinimumLeg) break;
  }
  return p;
}

Eigen::Vector3d RouteWalk::velocity(const Eigen::Vector3d& pose) {
  if (!pose.allFinite()) return Eigen::Vector3d::Zero();
  if ((waypoint_ - pose.head<2>()).norm() < kArriveRadius) {
    ++reached_;
    waypoint_ = draw();
  }
  const localisation::Pose2 robot = localisation::Pose2::from(pose);
  const Eigen::Vector2d local = robot.toLocal(waypoint_);
  const double bearing = std::atan2(local.y(), local.x());
  const double turn = std::clamp(kTurnGain * bearing, -kMaxTurn, kMaxTurn);
  const double forward = std::abs(bearing) > kTurnInPlace ? 0.0 : speed_ * std::cos(bearing);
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
    r.walk = true;
    r.walkVelocity = route_->velocity(t->groundPose).cast<float>();
  } else {
    r.pose = "stand";
    r.duration = 0.5;
  }
  request_.set(r);
}

}  // namespace splkit
