#include "modules/perception/Localisation.h"

#include <cmath>
#include <stdexcept>

#include "framework/Random.h"
#include "motion/fall/FallDetector.h"

namespace splkit {

namespace {

localisation::GameContext::Phase phaseOf(GameState s) {
  using P = localisation::GameContext::Phase;
  switch (s) {
    case GameState::Initial:
      return P::Initial;
    case GameState::Ready:
      return P::Ready;
    case GameState::Set:
      return P::Set;
    case GameState::Playing:
      return P::Playing;
    case GameState::Finished:
      return P::Finished;
    case GameState::Standby:
      return P::Standby;
  }
  return P::Unknown;
}

localisation::BodyState bodyStateOf(const motion::MotionStatus& s) {
  using motion::FallState, motion::fallStateName, localisation::BodyState;
  if (s.fallState == fallStateName(FallState::Falling)) return BodyState::Falling;
  if (s.fallState == fallStateName(FallState::Lying)) return BodyState::Lying;
  if (s.fallState == fallStateName(FallState::Recovering)) return BodyState::GettingUp;
  return BodyState::Upright;
}

}  // namespace

Localisation::Localisation() : Module(kName, kDescription) {}

void Localisation::init() {
  const Services* services = environment().services;
  const auto* field = services ? services->find<const FieldDescription>() : nullptr;
  if (field == nullptr) throw std::runtime_error("Localisation: the run lends no field description");
  identity_ = requireIdentity(services, kName);
  const std::uint64_t seed =
      mixSeeds(static_cast<std::uint64_t>(seed_()), identity_.teamNumber * 256u + identity_.playerNumber);
  localiser_ = std::make_unique<localisation::Localiser>(*field, filter_(), seed);
  if (startKnown_()) {
    const auto [x, y, theta] = startPose_();
    const auto [sxy, st] = startSigma_();
    if (!std::isfinite(x + y + theta + sxy + st) || sxy <= 0 || st <= 0)
      throw std::invalid_argument("Localisation: start_pose and start_sigma must be finite, sigmas above 0");
    localiser_->knownStart({x, y, theta}, Eigen::Vector3d(sxy * sxy, sxy * sxy, st * st).asDiagonal());
  }
}

void Localisation::takeGame() {
  const GameControlData* g = game_().get();
  if (g == nullptr) return;
  localisation::GameContext c;
  c.phase = phaseOf(g->state);
  for (const TeamInfo& t : g->teams) {
    if (t.teamNumber != identity_.teamNumber) continue;
    const std::size_t i = identity_.playerNumber - 1u;
    c.penalised = i < t.players.size() && t.players[i].penalty != Penalty::None;
    c.goalkeeper = t.goalkeeper == identity_.playerNumber;
  }
  localiser_->game(c);
}

void Localisation::takeBody() {
  if (const motion::MotionStatus* s = status_().get()) localiser_->body(bodyStateOf(*s));
  const auto odometry = odometry_();
  if (odometry.get() != nullptr && odometry.sequence() != lastOdometry_) {
    lastOdometry_ = odometry.sequence();
    localiser_->odometry(odometry.get()->pose.cast<double>());
  }
}

void Localisation::takeFrame(Input<vision::CameraPercepts>& in, std::uint64_t& lastSequence) {
  const auto frame = in();
  if (frame.get() == nullptr || frame.sequence() == lastSequence) return;
  lastSequence = frame.sequence();
  localiser_->percepts(*frame.get());
}

void Localisation::cycle() {
  takeGame();
  takeBody();
  takeFrame(top_, lastTop_);
  takeFrame(bottom_, lastBottom_);
  const worldmodel::TeamBallEstimate* team = teamBall_().get();
  const worldmodel::BallEstimate* own = ownBall_().get();
  if (team != nullptr && own != nullptr) localiser_->teamBall(*team, *own);
  pose_.set(localiser_->estimate());
}

}  // namespace splkit
