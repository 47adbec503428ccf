#pragma once

// Everything that shapes the walk, in SI units, with defaults tuned on the simulated NAO V6. visit() declares
// each tunable once (the module reads them from its `walk` section); `validate` names the first field out
// of range.

#include <string>

#include "framework/Fields.h"

namespace splkit::motion {

struct WalkParameters {
  double cycleTime = 0.012;  // s, one call of WalkEngine::cycle: the robot's cycle, not a tunable
  double stepDuration = 0.23;
  double minStepFraction = 0.75;
  double maxStepFraction = 1.3;
  double stepHeight = 0.015;
  double torsoHeight = 0.0;
  double footSeparation = 0.1;
  double minFootSeparation = 0.095;
  double comOffsetX = 0.0;
  double torsoPitch = 0.0;
  double zmpFraction = 0.2;
  double comHeight = 0.0;
  double maxForward = 0.3;
  double maxBackward = 0.15;
  double maxSideways = 0.18;
  double maxTurn = 1.2;
  double maxAcceleration = 0.4;
  double maxTurnAcceleration = 2.0;
  double gyroPitchGain = 0.04;
  double gyroRollGain = 0.05;
  double gyroFilter = 0.3;
  double placementGain = 0.5;
  double maxPlacementShift = 0.04;
  double unstableTilt = 0.1;
  double headingGain = 0.5;
  double maxHeadingCorrection = 0.1;
  double armSwing = 0.8;
  double startDuration = 0.3;
  double odometryScaleX = 1.0;
  double odometryScaleY = 1.0;
  double odometrySlipBack = 0.09;

  // The tunables, once: configuration name, range, what each does (framework/Fields.h).
  template <class V>
  void visit(V&& v) const {
    v("step_duration", stepDuration, within(0.1, 1.0, "s, nominal single-support time of one step"));
    // The step ends early when the swing foot carries more load than the support foot after this fraction
    // of the nominal duration (it has landed), and at the latest after max_step_fraction.
    v("min_step_fraction", minStepFraction, within(0.3, 1.0, "earliest end of a step, of step_duration"));
    v("max_step_fraction", maxStepFraction, within(1.0, 3.0, "latest end of a step, of step_duration"));
    v("step_height", stepHeight, within(0.0, 0.08, "m, swing foot lift"));
    v("torso_height", torsoHeight, within(0.0, 0.5, "m, torso origin above the ankles; 0: the stand's"));
    v("foot_separation", footSeparation, within(0.05, 0.3, "m, nominal distance between the ankles"));
    v("min_foot_separation", minFootSeparation, within(0.05, 0.3, "m, closest the feet come sideways"));
    v("com_offset_x", comOffsetX, within(-0.05, 0.05, "m, centre of mass ahead of the walk frame"));
    v("torso_pitch", torsoPitch, within(-0.3, 0.5, "rad, forward lean of the torso while walking"));
    // Lateral sway from the linear inverted pendulum with its zero-moment point this fraction of the way
    // from the walk frame to the support foot's centre (1: under the centre of the sole).
    v("zmp_fraction", zmpFraction, within(0.0, 1.5, "sway: ZMP toward the support foot"));
    v("com_height", comHeight, within(0.0, 0.5, "m, pendulum height; 0: the stand's centre of mass"));
    // Limits of the request (the walk scales a request outside the ellipsoid they span back onto it).
    v("max_forward", maxForward, within(0.0, 1.0, "m/s, forward speed limit"));
    v("max_backward", maxBackward, within(0.0, 1.0, "m/s, backward speed limit"));
    v("max_sideways", maxSideways, within(0.0, 1.0, "m/s, sideways speed limit"));
    v("max_turn", maxTurn, within(0.0, 4.0, "rad/s, turn rate limit"));
    v("max_acceleration", maxAcceleration, within(0.01, 10.0, "m/s^2, forward and sideways ramps"));
    v("max_turn_acceleration", maxTurnAcceleration, within(0.01, 50.0, "rad/s^2, turn ramp"));
    // Balance feedback (joint offsets per rad/s of the filtered gyro).
    v("gyro_pitch_gain", gyroPitchGain, within(-1.0, 1.0, "ankle pitch per torso pitch rate"));
    v("gyro_roll_gain", gyroRollGain, within(-1.0, 1.0, "ankle and hip roll per torso roll rate"));
    v("gyro_filter", gyroFilter, within(0.0, 1.0, "low-pass weight of the newest gyro sample"));
    // Foot placement: the swing foot moves this part of the way toward the body's capture point.
    v("placement_gain", placementGain, within(0.0, 3.0, "share of the way to the capture point"));
    v("max_placement_shift", maxPlacementShift, within(0.0, 0.1, "m, most the placement shifts in x, y"));
    // Tipping (rad of tilt plus Tc times the tilt rate) beyond which the walk slows down: to nothing at
    // twice it.
    v("unstable_tilt", unstableTilt, within(0.01, 1.0, "rad, tipping at which the walk slows down"));
    // Heading hold: the part of the gap between the planned and the gyro's heading that each step turns
    // back, and at most how much.
    v("heading_gain", headingGain, within(0.0, 1.0, "share of the heading error turned back per step"));
    v("max_heading_correction", maxHeadingCorrection, within(0.0, 0.5, "rad, most turned back per step"));
    v("arm_swing", armSwing, within(0.0, 5.0, "shoulder pitch per metre of the opposite foot's offset"));
    v("start_duration", startDuration,
      within(0.05, 5.0, "s to shift the weight onto one foot before the first step (and after the last)"));
    // Odometry calibration: the share of the planned forward and sideways motion the feet really make,
    // and how far the body slips back for every metre stepped forward or backward (the carpet's slip,
    // unseen by every sensor). Measured per robot and carpet, as SPL teams calibrate theirs: walks
    // against an external reference (docs/motion.md).
    v("odometry_scale_x", odometryScaleX, within(0.5, 1.5, "share of the planned forward motion walked"));
    v("odometry_scale_y", odometryScaleY, within(0.5, 1.5, "share of the planned sideways motion walked"));
    v("odometry_slip_back", odometrySlipBack,
      within(-0.3, 0.3, "m slipped backward per m of planned forward or backward motion"));
  }

  // Empty if every field is in range (the cycle time too), else what is wrong with which field.
  std::string validate() const;
};

}  // namespace splkit::motion
