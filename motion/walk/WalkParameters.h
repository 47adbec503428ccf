#pragma once

// Everything that shapes the walk, in SI units, with defaults tuned on the simulated NAO V6. The module
// fills it from its parameters; `validate` names the first field out of range.

#include <string>

namespace splkit::motion {

struct WalkParameters {
  double cycleTime = 0.012;    // s, one call of WalkEngine::cycle
  double stepDuration = 0.23;  // s, nominal single-support time of one step
  // The step ends early when the swing foot carries more load than the support foot after this fraction
  // of the nominal duration (it has landed), and at the latest after maxStepFraction.
  double minStepFraction = 0.75;
  double maxStepFraction = 1.3;
  double stepHeight = 0.015;    // m, swing foot lift
  double torsoHeight = 0.0;     // m, torso origin above the ankles; 0: taken from the stand pose
  double footSeparation = 0.1;  // m, nominal distance between the ankles (the hips are 0.1 m apart)
  double minFootSeparation = 0.095;
  double comOffsetX = 0.0;  // m, where the centre of mass rides ahead of the walk frame
  double torsoPitch = 0.0;  // rad, forward lean of the torso while walking
  // Lateral sway from the linear inverted pendulum with its zero-moment point this fraction of the way
  // from the walk frame to the support foot's centre (1: under the centre of the sole).
  double zmpFraction = 0.2;
  double comHeight = 0.0;  // m, pendulum height; 0: the stand pose's centre of mass height
  // Limits of the request (the walk scales a request outside the ellipsoid they span back onto it).
  double maxForward = 0.3;           // m/s
  double maxBackward = 0.15;         // m/s
  double maxSideways = 0.18;         // m/s
  double maxTurn = 1.2;              // rad/s
  double maxAcceleration = 0.4;      // m/s^2, forward and sideways ramps
  double maxTurnAcceleration = 2.0;  // rad/s^2
  // Balance feedback (joint offsets per rad/s of the filtered gyro).
  double gyroPitchGain = 0.04;  // ankle pitch per torso pitch rate
  double gyroRollGain = 0.05;   // ankle and hip roll per torso roll rate
  double gyroFilter = 0.3;      // low-pass weight of the newest gyro sample
  // Foot placement: the swing foot moves this part of the way toward the body's capture point, by at most
  // maxPlacementShift (m) in x and y.
  double placementGain = 0.5;
  double maxPlacementShift = 0.04;
  // Tipping (rad of tilt plus Tc times the tilt rate) beyond which the walk slows down: to nothing at twice
  // it.
  double unstableTilt = 0.1;
  // Heading hold: the part of the gap between the planned and the gyro's heading that each step turns
  // back, and at most how much (rad).
  double headingGain = 0.5;
  double maxHeadingCorrection = 0.1;
  double armSwing = 0.8;  // shoulder pitch per metre of the opposite foot's forward offset
  double startDuration =
      0.3;  // s to shift the weight onto one foot before the first step (and back after the last)

  // Empty if every field is in range, else what is wrong with which field.
  std::string validate() const;
};

}  // namespace splkit::motion
