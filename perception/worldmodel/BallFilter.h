#pragma once

// The robot's own ball: a Kalman filter over position and velocity in the robot frame. Between percepts
// the ball rolls at constant velocity slowed by the carpet's rolling deceleration (applied against the
// velocity, so a rolling ball comes to rest instead of rolling on for ever), and the robot's odometry
// step carries the robot frame along. A percept (vision::BallPercept, with its covariance) updates it
// when it is finite, plausible and within the gate; anything else is refused and counted. A run of
// percepts outside the gate means the ball was moved (kicked, or placed by a referee): the track starts
// again at the newest one.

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
  int resetAfterGated = 3;         // this many percepts in a row outside the gate restart the track
  double maxSpeed = 8;             // m/s: no SPL kick is faster; the velocity is held to it
  double lostAfter = 3;            // s without a percept: the ball is no longer known
  double maxDistance = 9;          // m: a percept farther than the field's diagonal is absurd
  double movingSpeed = 0.15;       // m/s: faster is "moving"
  double maxOdometryStep = 0.5;    // m per prediction; a larger step is refused (an odometry reset)
  double maxOdometryTurn = 1.5;    // rad per prediction

  template <class V>
  void visit(V&& v) const {
    v("position_noise", positionNoise, within(0.0, 1.0, "m/sqrt(s), process noise on the position"));
    v("velocity_noise", velocityNoise, within(0.0, 10.0, "m/s/sqrt(s), process noise on the velocity"));
    v("initial_speed_sigma", initialSpeedSigma,
      within(0.01, 10.0, "m/s, the velocity's spread when a track starts"));
    v("gate_chi2", gateChi2, within(0.1, 1000.0, "chi-square gate (2 dof) of a percept"));
    v("reset_after_gated", resetAfterGated,
      within(1, 1000, "percepts in a row outside the gate that restart the track"));
    v("max_speed", maxSpeed, within(0.1, 50.0, "m/s, the fastest ball believed"));
    v("lost_after", lostAfter, within(0.0, 600.0, "s without a percept until the ball is unknown"));
    v("max_distance", maxDistance, within(0.1, 50.0, "m, farther percepts are absurd"));
    v("moving_speed", movingSpeed, within(0.0, 10.0, "m/s above which the ball is moving"));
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
  // False when refused: non-finite, farther than maxDistance, a covariance that is not SPD, or outside
  // the gate (the first resetAfterGated - 1 of a run). `time` in s, as `now` of estimate().
  bool update(const vision::BallPercept& percept, double time);
  // The ball now, on the field by the robot's pose (a non-finite pose is taken as the origin).
  BallEstimate estimate(const localisation::Pose2& robotOnField, double now) const;
  void reset();

  bool tracking() const { return tracking_; }
  std::uint64_t rejected() const { return rejected_; }  // percepts refused, whatever the reason
  std::uint64_t gated() const { return gated_; }        // of those, outside the gate
  std::uint64_t badPredictions() const { return badPredictions_; }

 private:
  using Vector4 = Eigen::Matrix<double, 4, 1>;
  using Matrix4 = Eigen::Matrix<double, 4, 4>;

  void roll(double dt);
  void start(const vision::BallPercept& percept, double time);

  BallFilterParameters parameters_;
  bool tracking_ = false;
  Vector4 state_ = Vector4::Zero();  // px, py, vx, vy in the robot frame
  Matrix4 covariance_ = Matrix4::Identity();
  double lastSeen_ = 0;
  int gatedInARow_ = 0;
  std::uint64_t rejected_ = 0, gated_ = 0, badPredictions_ = 0;
};

}  // namespace splkit::worldmodel
