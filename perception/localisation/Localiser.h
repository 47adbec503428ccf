#pragma once

// Where the robot is, from the walk's odometry and the field features vision sees: a particle filter while
// the belief has several modes (at the start, after a kidnap, when the field's symmetry is unresolved), a
// Kalman filter once the cloud has gathered into one (cheaper, smoother, and it learns the odometry's scale
// and sideways slip), and back to particles when the Kalman filter's innovations stop agreeing with its
// covariance (NIS) or nothing it sees fits. SPEC.md section 3. Pure: no threads, no clock; the caller
// feeds odometry, percepts, the game and the team ball in time order.

#include <optional>

#include "framework/Fields.h"

#include "field/FieldDescription.h"
#include "perception/localisation/FieldLandmarks.h"
#include "perception/localisation/GameContext.h"
#include "perception/localisation/MeasurementModel.h"
#include "perception/localisation/NisMonitor.h"
#include "perception/localisation/Observations.h"
#include "perception/localisation/OdometryMotionModel.h"
#include "perception/localisation/ParticleFilter.h"
#include "perception/localisation/PoseEstimate.h"
#include "perception/localisation/PoseKalmanFilter.h"
#include "perception/vision/Percepts.h"
#include "perception/worldmodel/WorldTypes.h"

namespace splkit::localisation {

struct HandOverParameters {
  double unimodalWeight = 0.9;      // the heaviest cluster's share of the weight to hand to the Kalman filter
  double unimodalSigma = 0.25;      // m, and its position spread at most this
  double unimodalSigmaTheta = 0.3;  // rad
  int lostFrames = 10;              // frames in a row explaining less than lost_fit: back to particles
  double reseedSigma = 0.3;         // m (and rad / 2): the cloud re-seeded around the Kalman filter's pose
  double mirrorTolerance = 0.5;     // m: the mirrored own ball lies this near the teammates' ball ...
  double mirrorMargin = 2.0;        // m: ... and the own ball at least this far from it
  double mirrorMaxAge = 2.0;        // s: the teammates' newest report at most this old ...
  double mirrorOwnMaxAge = 0.5;     // s: ... and the own ball's last sighting
  int mirrorFrames = 30;            // consecutive updates that must prefer the mirror before it flips
  double minFit = 0.6;              // share of a frame's observations the cluster must explain to hand over
  double lostFit = 0.5;             // the Kalman filter is lost in a frame explaining less than this share
  double resetShare = 0.1;          // share of the cloud replaced by pose candidates while it fits badly

  template <class V>
  void visit(V&& v) const {
    v("unimodal_weight", unimodalWeight, within(0.5, 1.0, "cluster share to hand to the Kalman filter"));
    v("unimodal_sigma", unimodalSigma, within(0.01, 2.0, "m, cluster position spread to hand over"));
    v("unimodal_sigma_theta", unimodalSigmaTheta, within(0.01, 3.0, "rad, cluster heading spread"));
    v("lost_frames", lostFrames, within(1, 1000, "frames with nothing inside the gate before handing back"));
    v("reseed_sigma", reseedSigma, within(0.01, 3.0, "m, spread of the cloud re-seeded at hand-back"));
    v("mirror_tolerance", mirrorTolerance, within(0.05, 5.0, "m, the mirrored own ball near the team's"));
    v("mirror_margin", mirrorMargin, within(0.1, 10.0, "m, the own ball at least this far from the team's"));
    v("mirror_max_age", mirrorMaxAge, within(0.0, 60.0, "s, the newest teammate's report a flip rests on"));
    v("mirror_own_max_age", mirrorOwnMaxAge, within(0.0, 60.0, "s, the own sighting a flip rests on"));
    v("mirror_frames", mirrorFrames, within(1, 1000, "updates preferring the mirror before it flips"));
    v("min_fit", minFit, within(0.0, 1.0, "share of observations explained to hand to the Kalman filter"));
    v("lost_fit", lostFit, within(0.0, 1.0, "share of observations explained below which Kalman is lost"));
    v("reset_share", resetShare, within(0.0, 1.0, "share of particles replaced by candidates on a bad fit"));
  }
};

struct LocaliserParameters {
  ParticleParameters particles;
  MotionNoiseParameters motion;
  MeasurementParameters measurement;
  ObservationLimits limits;
  KalmanParameters kalman;
  HandOverParameters handOver;

  template <class V>
  void visit(V&& v) const {
    v("particles", particles, described("the particle filter"));
    v("motion", motion, described("the odometry's noise"));
    v("measurement", measurement, described("the percepts' noise and gates"));
    v("limits", limits, described("which percepts are taken"));
    v("kalman", kalman, described("the Kalman filter"));
    v("hand_over", handOver, described("switching between the filters, and the symmetry"));
  }
};

class Localiser {
 public:
  Localiser(const FieldDescription& field, const LocaliserParameters& p, std::uint64_t seed);

  void game(const GameContext& g);
  void body(BodyState s) { body_ = s; }
  // The walk's cumulative odometry (x, y m, theta rad, its start frame); the step since the last call is
  // checked and predicted. The first call only sets the reference.
  void odometry(const Eigen::Vector3d& cumulative);
  // One camera's percepts; an empty or fully rejected frame changes nothing.
  void percepts(const vision::CameraPercepts& frame);
  // The team's ball against the own one (both in the own team's frame): a mirrored pose explains the
  // teammates' ball where the own pose cannot.
  void teamBall(const worldmodel::TeamBallEstimate& team, const worldmodel::BallEstimate& own);

  PoseEstimate estimate() const;
  FilterMode mode() const { return mode_; }
  // Where the team places the robot at INITIAL, when its configuration says: the belief starts there
  // (now and at every INITIAL) instead of anywhere in the own half.
  void knownStart(const Pose2& p, const Eigen::Matrix3d& covariance);
  // Put the belief somewhere (tests, the bench, a known start).
  void resetTo(const Pose2& p, const Eigen::Matrix3d& covariance);
  void resetUniform(const std::vector<PoseRegion>& regions);

 private:
  void updateParticles(const ObservationSet& obs);
  void updateKalman(const ObservationSet& obs);
  void toKalmanIfUnimodal(const ObservationSet* obs);
  double fitOf(const Pose2& pose, const ObservationSet& obs) const;
  int explainedBy(const Pose2& pose, const ObservationSet& obs) const;
  int particlesNear(const Pose2& pose) const;  // within 1 m
  void injectCandidates(const ObservationSet& obs, std::optional<double> share);
  void toParticles(const ObservationSet* obs);
  void enforceOwnHalf();
  Pose2 estimatePose() const;
  void mirrorBelief();

  const FieldDescription& field_;
  LocaliserParameters p_;
  FieldLandmarks landmarks_;
  MeasurementModel measurement_;
  OdometryMotionModel motion_;
  ParticleFilter particles_;
  PoseKalmanFilter kalman_;
  NisMonitor nis_;
  FilterMode mode_ = FilterMode::Particles;
  BodyState body_ = BodyState::Upright;
  GameContext game_;
  // PLAYING came since the last INITIAL or STANDBY: a READY now follows a goal (inOwnHalfByRule). False
  // at the start: a run that begins in READY begins with the robots entering, as a game does.
  bool playedSinceSideline_ = false;
  std::optional<Eigen::Vector3d> lastOdometry_;
  std::optional<std::pair<Pose2, Eigen::Matrix3d>> start_;
  std::vector<double> logLikelihood_;  // scratch, one per particle
  int framesLost_ = 0;
  int mirrorVotes_ = 0;
  bool sideConfirmed_ = true;  // by the rules' own half, or by the team's ball since the last hand-back
  bool updated_ = false;
  std::int64_t time_ = 0;
  PoseEstimate counters_;  // the counters only
};

}  // namespace splkit::localisation
