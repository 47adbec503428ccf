#pragma once

// The robot's own ball: a Kalman filter over position and velocity in the robot frame. Between percepts
// the ball rolls at constant velocity slowed by the carpet's rolling deceleration (applied against the
// velocity, so a rolling ball comes to rest instead of rolling on for ever), and the robot's odometry
// step carries the robot frame along. A percept (vision::BallPercept, with its covariance) updates it
// when it is finite, plausible and within the gate; anything else is refused and counted.
//
// One percept is not a ball: detectors invent some (false positives on robots' feet, on lines), so a track
// counts as known only once `confirmAfter` percepts agree with it. Percepts outside a confirmed track's
// gate feed a second, candidate track; when that one is confirmed (percepts agreeing with each other,
// each within `candidateWindow` of the last) the ball was moved (kicked, or placed by a referee) and the
// candidate replaces the track. A lone false ball therefore neither becomes the ball nor moves it.
//
// Not seeing the ball is evidence too: the caller says so (missed()) for each image that should have
// shown the ball (the WorldModel module asks each camera's recorded view), and `missesToLose` of them
// since the last sighting lose the ball at once rather than after `lostAfter` (it was kicked or taken
// away while the head looked at where it had been).

#include <cstdint>

#include "framework/Fields.h"
#include "perception/localisation/Pose2.h"
#include "perception/vision/Percepts.h"
#include "perception/worldmodel/WorldTypes.h"

namespace splkit::worldmodel {

struct BallFilterParameters {
  // m/s^2; the field's ball (FieldDescription::ball.rollingDeceleration, 0.33: FACTS 5, B-Human's
  // 0.30-0.35 on SPL turf), so it is set from the field model rather than configured.
  double rollingDeceleration = 0.33;
  double positionNoise = 0.02;     // m/sqrt(s): process noise on the position
  double velocityNoise = 0.3;      // m/s/sqrt(s): process noise on the velocity (pushes, bumps, kicks)
  double initialSpeedSigma = 1.0;  // m/s: the velocity's spread when a track starts
  double gateChi2 = 13.8;          // chi-square, 2 dof, 0.999
  int confirmAfter = 3;            // percepts that agree before a track is the ball (2-3 frames at 30 Hz)
  double candidateWindow = 0.5;    // s: an unconfirmed track not seen for this long is dropped
  double maxSpeed = 8;             // m/s: no SPL kick is faster; the velocity is held to it
  double lostAfter = 3;            // s without a percept: the ball is no longer known
  int missesToLose = 10;           // images that should have shown it and did not: lost (0.17-0.33 s)
  double expectWithin = 3;         // m: nearer, a ball in an image is expected to be found
  double maxDistance = 9;          // m: a percept farther than the field's diagonal is absurd
  double movingSpeed = 0.15;       // m/s: faster is "moving"
  // m: a ball is at rest while its estimate stays this near where it came to rest. By position rather
  // than the velocity estimate, which noisy percepts of a ball lying still push over movingSpeed often.
  double restRadius = 0.25;
  double maxOdometryStep = 0.5;  // m per prediction; a larger step is refused (an odometry reset)
  double maxOdometryTurn = 1.5;  // rad per prediction

  template <class V>
  void visit(V&& v) const {
    v("position_noise", positionNoise, within(0.0, 1.0, "m/sqrt(s), process noise on the position"));
    v("velocity_noise", velocityNoise, within(0.0, 10.0, "m/s/sqrt(s), process noise on the velocity"));
    v("initial_speed_sigma", initialSpeedSigma,
      within(0.01, 10.0, "m/s, the velocity's spread when a track starts"));
    v("gate_chi2", gateChi2, within(0.1, 1000.0, "chi-square gate (2 dof) of a percept"));
    v("confirm_after", confirmAfter, within(1, 1000, "agreeing percepts before a track is the ball"));
    v("candidate_window", candidateWindow,
      within(0.0, 60.0, "s, an unconfirmed track not seen for this long is dropped"));
    v("max_speed", maxSpeed, within(0.1, 50.0, "m/s, the fastest ball believed"));
    v("lost_after", lostAfter, within(0.0, 600.0, "s without a percept until the ball is unknown"));
    v("misses_to_lose", missesToLose,
      within(1, 100000, "images that should have shown the ball and did not, before it is lost"));
    v("expect_within", expectWithin,
      within(0.0, 20.0, "m within which a ball in view is expected to be found"));
    v("max_distance", maxDistance, within(0.1, 50.0, "m, farther percepts are absurd"));
    v("moving_speed", movingSpeed, within(0.0, 10.0, "m/s above which the ball is moving"));
    v("rest_radius", restRadius, within(0.0, 10.0, "m the ball may wander and still be at rest"));
    v("max_odometry_step", maxOdometryStep, within(0.01, 10.0, "m, larger odometry steps are refused"));
    v("max_odometry_turn", maxOdometryTurn, within(0.01, 6.3, "rad, larger odometry turns are refused"));
  }
};

class BallFilter {
 public:
  // Throws std::invalid_argument naming a parameter outside its range.
  explicit BallFilter(const BallFilterParameters& parameters);

  // Moves the ball on by dt seconds and the robot by `odometryStep` (the robot's motion since the last
  // prediction, in the robot frame it started from). False (and counted) for a negative or non-finite
  // dt or an absurd step; a refused step leaves the frame where it was, a refused dt the ball.
  bool predict(double dt, const localisation::Pose2& odometryStep);
  // True when the percept updated (or started, or replaced) the ball's track. False when refused:
  // non-finite, farther than maxDistance, a covariance that is not SPD (rejected), or outside a confirmed
  // track's gate (gated: it went to the candidate, which it may confirm). `time` in s, as `now` of
  // estimate().
  bool update(const vision::BallPercept& percept, double time);
  // An image taken at `time` (s) should have shown the ball and did not; no effect on a ball not known.
  void missed(double time);
  // The ball now, on the field by the robot's pose (a non-finite pose is taken as the origin).
  BallEstimate estimate(const localisation::Pose2& robotOnField, double now) const;
  void reset();

  bool tracking() const { return main_.live; }
  bool confirmed() const { return main_.live && main_.hits >= parameters_.confirmAfter; }
  std::uint64_t rejected() const { return rejected_; }  // percepts refused, whatever the reason
  std::uint64_t gated() const { return gated_; }        // of those, outside the gate
  std::uint64_t badPredictions() const { return badPredictions_; }
  std::uint64_t dismissals() const { return dismissals_; }  // balls lost by misses

 private:
  using Vector4 = Eigen::Matrix<double, 4, 1>;
  using Matrix4 = Eigen::Matrix<double, 4, 4>;

  // One hypothesis of the ball: px, py, vx, vy in the robot frame, its covariance, when it was last seen
  // and by how many percepts.
  struct Track {
    bool live = false;
    Vector4 state = Vector4::Zero();
    Matrix4 covariance = Matrix4::Identity();
    double lastSeen = 0;
    double restSince = 0;  // s: the sighting that put it more than restRadius from the anchor (or the start)
    Eigen::Vector2d anchor = Eigen::Vector2d::Zero();  // where it came to rest, robot frame
    int hits = 0;
    int misses = 0;          // images since the last sighting that should have shown it
    bool dismissed = false;  // lost by misses: kept for its age, known no more
  };

  void roll(Track& track, double dt) const;
  void carry(Track& track, const localisation::Pose2& step) const;
  void start(Track& track, const vision::BallPercept& percept, double time) const;
  // The Kalman update of `track` by a percept within its gate; false (untouched) outside it.
  bool correct(Track& track, const vision::BallPercept& percept, const Eigen::Matrix2d& r, double time) const;
  bool feedCandidate(const vision::BallPercept& percept, const Eigen::Matrix2d& r, double time);

  BallFilterParameters parameters_;
  Track main_, candidate_;
  std::uint64_t rejected_ = 0, gated_ = 0, badPredictions_ = 0, dismissals_ = 0;
};

}  // namespace splkit::worldmodel
