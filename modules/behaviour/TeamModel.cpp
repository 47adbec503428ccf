#include "modules/behaviour/TeamModel.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <vector>

#include "field/BallRoll.h"
#include "field/FieldDescription.h"
#include "motion/fall/FallDetector.h"

namespace splkit {

TeamModel::TeamModel() : Module(kName, kDescription) {}

void TeamModel::init() {
  const Services* services = environment().services;
  if (const auto* id = services ? services->find<const RobotIdentity>() : nullptr) identity_ = *id;
  // Reports are rolled on as the field's ball rolls (config/fields/*.yaml), as the ball filter does.
  if (const auto* field = services ? services->find<const FieldDescription>() : nullptr)
    rollingDeceleration_ = field->ball.rollingDeceleration;
  model_.emplace(obstacleParameters_());
  // Checks the team ball's parameters now rather than on the first cycle.
  const std::string problem = outOfRange(teamBallParameters_());
  if (!problem.empty()) throw std::invalid_argument("TeamModel: team_ball." + problem);
}

bool TeamModel::poseUsable() const {
  const localisation::PoseEstimate* p = pose_().get();
  return p != nullptr && p->valid && p->pose.allFinite() && std::isfinite(p->confidence);
}

bool TeamModel::fallen() const {
  const motion::MotionStatus* s = status_().get();
  return s != nullptr && !s->fallState.empty() &&
         s->fallState != motion::fallStateName(motion::FallState::Upright);
}

// A penalised robot stands off the field: its ball and its pose say nothing about the game.
bool TeamModel::penalised(int player) const {
  const GameControlData* gc = game_().get();
  if (gc == nullptr || !identity_ || player < 1 || player > static_cast<int>(kMaxPlayers)) return false;
  for (const TeamInfo& t : gc->teams)
    if (t.teamNumber == identity_->teamNumber)
      return t.players[static_cast<std::size_t>(player - 1)].penalty != Penalty::None;
  return false;
}

std::optional<worldmodel::TeammateBall> TeamModel::ownBall(double now) const {
  const Ref<worldmodel::BallEstimate> ball = ball_();
  if (!poseUsable() || !ball.written() || !ball->known) return std::nullopt;
  worldmodel::TeammateBall b;
  b.player = identity_ ? identity_->playerNumber : 0;
  // Where it has rolled since world.ball was written; its age then, plus the time since.
  const double since = std::max(0.0, now - toSeconds(ball->time));
  const RolledBall rolled =
      rollBall(ball->positionOnField, ball->velocityOnField, since, rollingDeceleration_);
  b.onField = rolled.position;
  b.velocityOnField = rolled.velocity;
  b.age = ball->age + since;
  b.poseConfidence = std::clamp(pose_()->confidence, 0.0, 1.0);
  b.fallen = fallen();
  if (!b.onField.allFinite() || !std::isfinite(b.age)) return std::nullopt;
  return b;
}

// How long the own ball has lain still by now (s); 0 when it rolls or is not known.
double TeamModel::ownBallRestingFor(double now) const {
  const Ref<worldmodel::BallEstimate> ball = ball_();
  if (!ball.written() || !ball->known || !std::isfinite(ball->restingFor) || ball->restingFor <= 0)
    return 0.0;
  return ball->restingFor + std::max(0.0, now - toSeconds(ball->time));
}

std::vector<worldmodel::TeammateBall> TeamModel::teammateBalls(double now) const {
  std::vector<worldmodel::TeammateBall> balls;
  const Teammates* mates = teammates_().get();
  if (mates == nullptr) return balls;
  const int self = identity_ ? identity_->playerNumber : 0;
  for (const TeammateEntry& e : mates->robots) {
    if (!e.hasState || !e.state.ballKnown || e.player == self || penalised(e.player)) continue;
    worldmodel::TeammateBall b;
    b.player = e.player;
    // Where the ball has rolled since it was heard of; the age it had when sent, plus the time since.
    const double since = std::max(0.0, now - e.lastHeard);
    const RolledBall rolled = rollBall({e.state.ballX, e.state.ballY}, {e.state.ballVX, e.state.ballVY},
                                       since, rollingDeceleration_);
    b.onField = rolled.position;
    b.velocityOnField = rolled.velocity;
    b.age = e.state.ballAge + since;
    b.poseConfidence = e.state.poseConfidence;
    b.fallen = e.state.fallen;
    balls.push_back(b);
  }
  return balls;
}

worldmodel::ObstacleList TeamModel::obstacles(double now) {
  model_->clear();
  const Ref<worldmodel::ObstacleList> seen = robotsSeen_();
  if (seen.written()) {
    const double written = toSeconds(seen.writeTime());
    for (const worldmodel::Obstacle& o : seen->obstacles)
      model_->add(o, written - o.age);
  }
  if (const Teammates* mates = teammates_().get()) {
    const int self = identity_ ? identity_->playerNumber : 0;
    for (const TeammateEntry& e : mates->robots) {
      if (!e.hasState || e.player == self || penalised(e.player) || !(e.state.poseConfidence > 0)) continue;
      model_->reported(e.player, {e.state.x, e.state.y}, e.lastHeard);
    }
  }
  return model_->list(now);
}

RobotStateMessage TeamModel::selfMessage(double now) {
  RobotStateMessage m;
  if (poseUsable()) {
    const localisation::PoseEstimate& p = *pose_();
    lastGoodPose_ = p.pose;
    m.poseConfidence = std::clamp(p.confidence, 0.0, 1.0);
  } else {
    if (pose_().written()) ++posesWithheld_;
    m.poseConfidence = 0;
  }
  const Eigen::Vector3d pose = lastGoodPose_.value_or(Eigen::Vector3d::Zero());
  m.x = pose.x();
  m.y = pose.y();
  m.theta = localisation::wrapAngle(pose.z());
  if (const auto own = ownBall(now)) {
    m.ballKnown = true;
    m.ballX = own->onField.x();
    m.ballY = own->onField.y();
    m.ballAge = own->age;
    if (own->velocityOnField.allFinite()) {
      m.ballVX = own->velocityOnField.x();
      m.ballVY = own->velocityOnField.y();
    }
  }
  m.fallen = fallen();
  return m;
}

void TeamModel::cycle() {
  const double t = toSeconds(now());
  self_.set(selfMessage(t));
  const std::vector<worldmodel::TeammateBall> mates = teammateBalls(t);
  // What teammates reported since the own ball came to rest shows the ball this robot sees; what they
  // reported before may show where it lay before a kick or a placement.
  const double resting = ownBallRestingFor(t);
  std::vector<worldmodel::TeammateBall> since;
  std::copy_if(mates.begin(), mates.end(), std::back_inserter(since),
               [&](const worldmodel::TeammateBall& b) { return b.age < resting; });
  worldmodel::TeamBallEstimate team = worldmodel::fuseTeamBall(mates, ownBall(t), teamBallParameters_());
  // The teammates' own consensus, for localisation's symmetry check, of the reports since the rest only
  // (docs/localisation.md, "Symmetry").
  const worldmodel::TeamBallEstimate others =
      worldmodel::fuseTeamBall(since, std::nullopt, teamBallParameters_());
  team.othersKnown = others.known;
  team.othersPosition = others.position;
  team.othersContributors = others.contributors;
  team.othersAge = others.age;
  team.othersOldestAge = others.oldestAge;
  teamBall_.set(team);
  obstacles_.set(obstacles(t));
}

}  // namespace splkit
