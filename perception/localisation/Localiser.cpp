#include "perception/localisation/Localiser.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "perception/localisation/FieldSymmetry.h"
#include "perception/localisation/PoseCandidates.h"

namespace splkit::localisation {

namespace {

constexpr double kFrameEvidence = 4.0;
constexpr double kKeeperMargin = 2.0;  // m past the halfway line
// Two lines fit many poses (a corner seen from anywhere along a diagonal); three features pin one.
constexpr int kMinExplained = 3;

// A cluster's covariance, kept symmetric and positive definite for the Kalman filter's start.
Eigen::Matrix3d regularised(const Eigen::Matrix3d& c) {
  Eigen::Matrix3d s = 0.5 * (c + c.transpose());
  s.diagonal() += Eigen::Vector3d(1e-4, 1e-4, 1e-4);
  return s;
}

// The confidence a covariance stands for: 1 when the position is known to a few centimetres and the
// heading to a few degrees, falling toward 0 as either spreads over a metre or a radian.
double confidenceOf(const Eigen::Matrix3d& c) {
  const double positionSigma = std::sqrt(std::max(0.0, c(0, 0) + c(1, 1)));
  const double headingSigma = std::sqrt(std::max(0.0, c(2, 2)));
  const double v = std::exp(-positionSigma / 0.5) * std::exp(-headingSigma / 0.5);
  return std::isfinite(v) ? std::clamp(v, 0.0, 1.0) : 0.0;
}

}  // namespace

Localiser::Localiser(const FieldDescription& field, const LocaliserParameters& p, std::uint64_t seed)
    : field_(field),
      p_(p),
      landmarks_(field),
      measurement_(landmarks_, p.measurement),
      motion_(p.motion),
      particles_(p.particles, seed),
      kalman_(p.kalman),
      nis_(p.kalman.nisWindow, p.kalman.nisBound) {
  logLikelihood_.resize(static_cast<std::size_t>(std::max(1, p.particles.count)));
  particles_.initUniform(ownHalf(field));
}

void Localiser::resetTo(const Pose2& pose, const Eigen::Matrix3d& covariance) {
  particles_.initAround({pose}, covariance);
  mode_ = FilterMode::Particles;
  framesLost_ = 0;
  updated_ = true;  // a known pose is an estimate before anything is seen
  const HandOverParameters& h = p_.handOver;
  // A narrow belief is one mode already: the Kalman filter takes it as it is (the cloud's clusters would
  // cut its tails off at the cluster radius).
  if (std::sqrt(std::max(covariance(0, 0), covariance(1, 1))) <= h.unimodalSigma &&
      std::sqrt(covariance(2, 2)) <= h.unimodalSigmaTheta && kalman_.reset(pose, regularised(covariance))) {
    nis_.reset();
    mode_ = FilterMode::Kalman;
    ++counters_.toKalman;
  }
}

void Localiser::knownStart(const Pose2& pose, const Eigen::Matrix3d& covariance) {
  start_.emplace(pose, covariance);
  resetTo(pose, covariance);
}

void Localiser::resetUniform(const std::vector<PoseRegion>& regions) {
  particles_.initUniform(regions);
  mode_ = FilterMode::Particles;
  framesLost_ = 0;
}

void Localiser::game(const GameContext& g) {
  using P = GameContext::Phase;
  const GameContext before = game_;
  game_ = g;
  if (g.phase == P::Initial || g.phase == P::Standby) playedSinceSideline_ = false;
  if (g.phase == P::Playing) playedSinceSideline_ = true;
  // A robot switched on, or a game (re)started: it stands at a side line of its own half.
  if (g.phase == P::Initial && before.phase != P::Initial) {
    if (start_)
      resetTo(start_->first, start_->second);
    else
      resetUniform(ownHalf(field_));
  }
  // Back from a penalty: the referee puts it at a side line of its own half, at the penalty cross's
  // height, facing the field (FACTS.md, penalties). Where it was before says nothing any more.
  if (before.penalised && !g.penalised) {
    std::vector<Pose2> returns = penaltyReturns(field_);
    const Eigen::Matrix3d spread = Eigen::Vector3d(0.3 * 0.3, 0.2 * 0.2, 0.3 * 0.3).asDiagonal();
    particles_.initAround(returns, spread);
    mode_ = FilterMode::Particles;
    framesLost_ = 0;
  }
}

void Localiser::odometry(const Eigen::Vector3d& cumulative) {
  if (!cumulative.allFinite()) {
    ++counters_.odometryRejected;
    return;
  }
  if (!lastOdometry_) {
    lastOdometry_ = cumulative;
    return;
  }
  const std::optional<Pose2> step = motion_.step(*lastOdometry_, cumulative);
  lastOdometry_ = cumulative;
  if (!step) {  // an odometry reset or garbage: take the new value as the reference and move on
    ++counters_.odometryRejected;
    return;
  }
  if (mode_ == FilterMode::Particles)
    particles_.predict(*step, motion_, body_);
  else
    kalman_.predict(*step, motion_.covariance(*step, body_));
  if (body_ != BodyState::Upright && mode_ == FilterMode::Kalman) toParticles(nullptr);
}

void Localiser::percepts(const vision::CameraPercepts& frame) {
  if (frame.time > time_) time_ = frame.time;
  // A falling, lying or rising body's camera does not look from where the robot frame assumes (upright,
  // on the ground under the torso): what it sees would mislead, so it only predicts.
  if (body_ != BodyState::Upright) return;
  const ObservationSet obs = observationsFrom(frame, p_.limits);
  counters_.perceptsRejected += obs.rejected;
  if (obs.items.empty()) return;
  counters_.perceptsUsed += obs.items.size();
  if (mode_ == FilterMode::Particles)
    updateParticles(obs);
  else
    updateKalman(obs);
  if (inOwnHalfByRule(game_.phase, playedSinceSideline_) || game_.goalkeeper) enforceOwnHalf();
  updated_ = true;
}

void Localiser::updateParticles(const ObservationSet& obs) {
  const std::vector<Particle>& cloud = particles_.particles();
  logLikelihood_.resize(cloud.size());
  measurement_.logLikelihoods(cloud, obs, logLikelihood_);
  // A frame's percepts share one camera pose, so their errors are correlated (the tilt moves them all):
  // a frame counts as at most kFrameEvidence independent observations. That also keeps the likelihood's
  // scale independent of how much a frame holds, which the injection's averages need.
  const double n = static_cast<double>(obs.items.size());
  const double temper = std::min(n, kFrameEvidence) / n;
  for (double& v : logLikelihood_)
    v *= temper;
  if (!particles_.weigh(logLikelihood_)) {
    counters_.perceptsRejected += obs.items.size();
    return;
  }
  particles_.resampleIfNeeded();
  // Two ways poses that explain what is seen now replace the lightest particles (sensor resetting): the
  // likelihood has collapsed against its long-run average (a kidnap, augmented MCL), or the best
  // cluster explains too little of the frame (the cloud never covered the true pose).
  const double collapse = particles_.injectionShare();
  if (collapse > 0.0) {
    injectCandidates(obs, std::nullopt);
  } else {
    const std::vector<PoseCluster> clusters = particles_.clusters();
    if (clusters.empty() || fitOf(clusters.front().mean, obs) < p_.handOver.minFit)
      injectCandidates(obs, p_.handOver.resetShare);
  }
  toKalmanIfUnimodal(&obs);
}

// How many of a frame's observations a pose explains inside the gate, and which share.
int Localiser::explainedBy(const Pose2& pose, const ObservationSet& obs) const {
  int explained = 0;
  for (const Observation& o : obs.items)
    explained += measurement_.associate(pose, o).landmark >= 0 ? 1 : 0;
  return explained;
}
double Localiser::fitOf(const Pose2& pose, const ObservationSet& obs) const {
  return obs.items.empty() ? 0.0 : explainedBy(pose, obs) / static_cast<double>(obs.items.size());
}

void Localiser::injectCandidates(const ObservationSet& obs, std::optional<double> share) {
  std::vector<Pose2> candidates = poseCandidates(obs, landmarks_);
  if (candidates.empty()) return;
  // A view fits a pose and its mirror alike, so of each pair the one on the belief's side is taken: the
  // rules' own half where they apply, else the side the robot believed it was on (after a kidnap a guess
  // that the team ball corrects, teamBall()).
  const bool byRule = inOwnHalfByRule(game_.phase, playedSinceSideline_) || game_.goalkeeper;
  const double margin = inOwnHalfByRule(game_.phase, playedSinceSideline_) ? 0.5 : kKeeperMargin;
  const Pose2 reference = estimatePose();
  for (Pose2& c : candidates) {
    const Pose2 m = mirrored(c);
    bool toMirror = false;
    if (byRule) {
      toMirror = c.x > margin;
    } else {
      // The side the cloud covers (the own half at the start); where it covers neither (a kidnap), the
      // side of the belief.
      const int here = particlesNear(c), there = particlesNear(m);
      toMirror = here != there ? there > here
                               : std::hypot(m.x - reference.x, m.y - reference.y) <
                                     std::hypot(c.x - reference.x, c.y - reference.y);
    }
    if (toMirror) c = m;
  }
  const Eigen::Matrix3d spread = Eigen::Vector3d(0.1 * 0.1, 0.1 * 0.1, 0.1 * 0.1).asDiagonal();
  if (particles_.inject(candidates, spread, share) > 0) ++counters_.injections;
}

int Localiser::particlesNear(const Pose2& pose) const {
  int n = 0;
  for (const Particle& p : particles_.particles())
    n += (p.pose.x - pose.x) * (p.pose.x - pose.x) + (p.pose.y - pose.y) * (p.pose.y - pose.y) < 1.0 ? 1 : 0;
  return n;
}

void Localiser::toKalmanIfUnimodal(const ObservationSet* obs) {
  const std::vector<PoseCluster> clusters = particles_.clusters();
  if (clusters.empty()) return;
  const PoseCluster& best = clusters.front();
  const HandOverParameters& h = p_.handOver;
  const double positionSigma = std::sqrt(std::max(best.covariance(0, 0), best.covariance(1, 1)));
  const double headingSigma = std::sqrt(best.covariance(2, 2));
  if (best.weight < h.unimodalWeight || positionSigma > h.unimodalSigma ||
      headingSigma > h.unimodalSigmaTheta)
    return;
  if (obs != nullptr && (fitOf(best.mean, *obs) < h.minFit || explainedBy(best.mean, *obs) < kMinExplained))
    return;
  kalman_.reset(best.mean, regularised(best.covariance));
  nis_.reset();
  framesLost_ = 0;
  mode_ = FilterMode::Kalman;
  ++counters_.toKalman;
}

void Localiser::updateKalman(const ObservationSet& obs) {
  const std::vector<LinearMeasurement> linear =
      measurement_.linearise(kalman_.pose(), kalman_.poseCovariance(), obs);
  int accepted = 0;
  for (const LinearMeasurement& m : linear) {
    const std::optional<double> nis = kalman_.update(m);
    if (!nis) continue;
    ++accepted;
    nis_.add(*nis, static_cast<int>(m.residual.size()));
  }
  const double fit = accepted / static_cast<double>(obs.items.size());
  framesLost_ = fit >= p_.handOver.lostFit ? 0 : framesLost_ + 1;
  if (!nis_.consistent() || framesLost_ >= p_.handOver.lostFrames) toParticles(&obs);
}

void Localiser::toParticles(const ObservationSet* obs) {
  const double s = p_.handOver.reseedSigma;
  Eigen::Matrix3d spread = kalman_.poseCovariance();
  spread.diagonal() += Eigen::Vector3d(s * s, s * s, 0.25 * s * s);
  particles_.initAround({kalman_.pose()}, regularised(spread));
  if (obs != nullptr) injectCandidates(*obs, 0.5);
  mode_ = FilterMode::Particles;
  framesLost_ = 0;
  sideConfirmed_ = false;  // which half it comes back in is a guess until the team's ball agrees
  ++counters_.toParticles;
}

// By the rules a robot is in its own half here: a belief in the other half is its mirror image. The
// goalkeeper may run out for the ball, so only a belief well inside the other half is taken for the
// mirror of its own (it guards the goal at x = -4.5).
void Localiser::enforceOwnHalf() {
  // m: the kick-off robot stands at the centre circle's edge, so a belief just past the halfway line is
  // noise, not the mirror.
  const double margin = inOwnHalfByRule(game_.phase, playedSinceSideline_) ? 0.5 : kKeeperMargin;
  if (estimatePose().x > margin) mirrorBelief();
}

void Localiser::mirrorBelief() {
  if (mode_ == FilterMode::Kalman)
    kalman_.reset(mirrored(kalman_.pose()), kalman_.poseCovariance());
  else
    particles_.mirror();
  mirrorVotes_ = 0;
  ++counters_.symmetryFlips;
}

void Localiser::teamBall(const worldmodel::TeamBallEstimate& team, const worldmodel::BallEstimate& own) {
  const HandOverParameters& h = p_.handOver;
  // Only a converged pose is worth flipping (a wrong particle cloud is the particle filter's business),
  // only the teammates' ball is evidence (the fused one leans on the own), and only a fresh report (one
  // message per 7 s each: an old report may show where the ball was; the own sighting fresher still,
  // since it is the robot's own view that is on trial). Every report must be younger than the own ball's
  // rest: a report from before the ball was kicked or placed shows it elsewhere, and the mirror of that
  // place may happen to be where the ball now lies. One teammate may be the one that
  // is mirrored, so it takes two, unless this robot's side is itself a guess (re-localised since it last
  // agreed with the team).
  const int needed = sideConfirmed_ ? 2 : 1;
  const bool usable = mode_ == FilterMode::Kalman && team.othersKnown && team.othersContributors >= needed &&
                      team.othersAge <= h.mirrorMaxAge && own.known && own.age <= h.mirrorOwnMaxAge &&
                      team.othersOldestAge < own.restingFor &&
                      !inOwnHalfByRule(game_.phase, playedSinceSideline_);
  if (!usable) {
    mirrorVotes_ = 0;
    return;
  }
  const Pose2 pose = kalman_.pose();
  const Eigen::Vector2d seen = pose.apply(own.positionInRobot);
  const bool distinct = (seen - (-seen)).norm() >= h.mirrorMargin;  // far enough from the centre
  if (distinct && (seen - team.othersPosition).norm() <= h.mirrorTolerance) sideConfirmed_ = true;
  const bool prefersMirror =
      teamBallPrefersMirror(pose, own.positionInRobot, team.othersPosition, h.mirrorTolerance) &&
      (seen - team.othersPosition).norm() >= h.mirrorMargin;
  mirrorVotes_ = prefersMirror ? mirrorVotes_ + 1 : 0;
  if (mirrorVotes_ >= h.mirrorFrames) {
    mirrorBelief();
    sideConfirmed_ = true;
  }
}

Pose2 Localiser::estimatePose() const {
  if (mode_ == FilterMode::Kalman) return kalman_.pose();
  const std::vector<PoseCluster> clusters = particles_.clusters();
  return clusters.empty() ? Pose2{} : clusters.front().mean;
}

PoseEstimate Localiser::estimate() const {
  PoseEstimate e = counters_;
  e.mode = mode_;
  e.time = time_;
  if (mode_ == FilterMode::Kalman) {
    e.pose = kalman_.pose().vector();
    e.covariance = kalman_.poseCovariance();
    e.hypotheses.push_back({e.pose, 1.0});
    e.odometryScale = kalman_.scale();
    e.slip = kalman_.slip();
    e.confidence = confidenceOf(e.covariance);
  } else {
    const std::vector<PoseCluster> clusters = particles_.clusters();
    for (std::size_t i = 0; i < clusters.size() && i < 4; ++i)
      e.hypotheses.push_back({clusters[i].mean.vector(), clusters[i].weight});
    if (!clusters.empty()) {
      e.pose = clusters.front().mean.vector();
      e.covariance = clusters.front().covariance;
      e.confidence = confidenceOf(e.covariance) * clusters.front().weight;
    }
  }
  e.valid = updated_ && e.pose.allFinite() && e.covariance.allFinite();
  return e;
}

}  // namespace splkit::localisation
