#pragma once

// Fall detection from the NAO's inertial unit and foot sensors, fed once per body cycle (12 ms).
//
// The states and what moves between them:
//   Upright -> Unstable: tilt beyond unstableAngle (or a fast tilt rate) for confirmSamples samples.
//   Upright or Unstable -> Falling: tilt beyond fallingAngle, still growing at minFallingRate and predicted
//     to pass criticalAngle within predictionHorizon; or tilt beyond fallenAngle whatever the rate (a slow
//     fall); for confirmSamples samples.
//   Unstable -> Upright: tilt below uprightAngle and the rate low for uprightTime.
//   Falling -> Lying: at rest (gyro and |accelerometer| - g small for restTime) with the gravity direction
//     more than lyingTilt from the torso's z axis; Falling -> Unstable: at rest but not lying (caught).
//   Lying -> Recovering: the torso rises below lyingTilt - lyingHysteresis (a get-up is under way).
//   Recovering -> Lying: at rest and lying again (the get-up failed).
//   Lying or Recovering -> Upright: tilt below uprightAngle, the rate low and the feet carrying
//     minStandingLoad, for uprightTime.
// Separate enter and leave thresholds and hold times are the hysteresis that keeps sensor noise from
// flipping a state. Falling is predicted from angle plus angular velocity so that a protective pose can be
// taken before the impact (0.25-0.5 s before it for the simulated NAO pushed at the torso).

#include <Eigen/Core>

namespace splkit::motion {

enum class FallState { Upright, Unstable, Falling, Lying, Recovering };
enum class FallDirection { None, Front, Back, Left, Right };
enum class LyingSide { None, Front, Back, Side };  // Front: on the belly

const char* fallStateName(FallState s);
const char* fallDirectionName(FallDirection d);
const char* lyingSideName(LyingSide s);

struct FallDetectorParams {
  double unstableAngle = 0.25;     // rad of torso tilt: leave Upright
  double unstableRate = 1.5;       // rad/s of tilt rate: leave Upright
  double uprightAngle = 0.15;      // rad: back to Upright below this ...
  double uprightRate = 0.5;        // rad/s ... turning slower than this ...
  double uprightTime = 0.3;        // s ... for this long
  double fallingAngle = 0.35;      // rad: a fall needs at least this tilt ...
  double minFallingRate = 0.3;     // rad/s ... growing at least this fast ...
  double criticalAngle = 0.75;     // rad ... and predicted to pass this ...
  double predictionHorizon = 0.3;  // s ... within this time
  double fallenAngle = 0.8;        // rad: beyond this it is a fall whatever the rate
  int confirmSamples = 2;          // consecutive samples a transition condition must hold
  double restGyro = 0.35;          // rad/s: at rest below this angular speed ...
  double restAccel = 1.5;          // m/s^2 ... with |accelerometer| this close to gravity ...
  double restTime = 0.4;           // s ... for this long
  double lyingTilt = 1.0;          // rad between gravity and the torso's z axis: lying beyond this
  double lyingHysteresis = 0.25;   // rad: Recovering once the torso rises this far below lyingTilt
  double minStandingLoad = 2.0;    // kg on both feet together to be Upright after lying (0: not needed)
  double gravity = 9.81;           // m/s^2
  double accelFilterTime = 0.05;   // s, time constant of the accelerometer's low pass

  // Throws std::invalid_argument naming the first bad field.
  void validate() const;
};

struct FallInput {
  double time = 0.0;  // s, increasing
  Eigen::Vector2d torsoAngle =
      Eigen::Vector2d::Zero();                     // rad: roll (x, > 0 tilts right), pitch (y, > 0 forward)
  Eigen::Vector3d gyro = Eigen::Vector3d::Zero();  // rad/s, torso frame
  Eigen::Vector3d accelerometer{0.0, 0.0, 9.81};   // m/s^2, torso frame (+g on z upright at rest)
  double leftFootLoad = 0.0;                       // kg, sum of the foot's FSRs
  double rightFootLoad = 0.0;
};

struct FallStatus {
  FallState state = FallState::Upright;
  FallDirection direction = FallDirection::None;  // while Falling (kept until Upright again)
  LyingSide lying = LyingSide::None;              // while Lying and Recovering
  double since = 0.0;                             // s: when the state was entered
  double detectedAt = -1.0;                       // s: when the last fall was detected (-1: never)
  double tilt = 0.0;                              // rad, last valid tilt from the torso angle
};

class FallDetector {
 public:
  explicit FallDetector(const FallDetectorParams& params = {});

  // One sample. A sample with any non-finite field, or a time not after the previous sample's, is ignored
  // entirely: it neither changes the state nor enters the filters and timers, so a glitching sensor can
  // neither crash the detector nor fake a fall. Returns the status after the sample.
  const FallStatus& update(const FallInput& in);
  const FallStatus& status() const { return status_; }
  FallState state() const { return status_.state; }
  // Back to Upright with all filters reset (e.g. after the robot was picked up and put down).
  void reset();
  const FallDetectorParams& params() const { return params_; }

 private:
  FallDetectorParams params_;
  FallStatus status_;
  bool started_ = false;
  double lastTime_ = 0.0;
  Eigen::Vector3d accel_ = Eigen::Vector3d::Zero();  // low-passed
  double restSince_ = -1.0;                          // s, -1: not at rest
  double calmSince_ = -1.0;                          // s, -1: not upright and calm
  int pendingCount_ = 0;                             // samples the pending transition has held
  FallState pending_ = FallState::Upright;

  struct Motion;
  void filterAccelerometer(const FallInput& in);
  Motion measure(const FallInput& in) const;
  bool updateRest(const FallInput& in, double t);
  bool updateCalm(const Motion& m, double t);
  void fromUprightOrUnstable(const Motion& m, double t, bool calmLongEnough);
  void fromFalling(double t, bool rested);
  void fromLying(const Motion& m, double t, bool rested, bool calmLongEnough);
  void fromRecovering(double t, bool rested, bool calmLongEnough);
  void enter(FallState s, double t);
  bool confirm(bool condition, FallState target);
  LyingSide lyingSideFromGravity() const;
  double gravityTilt() const;
};

}  // namespace splkit::motion
