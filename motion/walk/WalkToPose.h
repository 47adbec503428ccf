#pragma once

// Walking to a pose: the planner's primitive. Given where the target still is (robot frame: x, y m,
// heading rad), each cycle answers the walk request that takes the robot there and decelerates into it,
// and whether it has arrived.
//
// Far from the target the robot turns to face it and walks forward (the walk is fastest and its odometry
// best that way); inside `near_distance` it walks omnidirectionally and turns to the target's heading;
// between the two the heading it turns to blends from one to the other. The speed toward the target is
// at most what lets the walk brake into it at `braking` (v = sqrt(2 a d)), and proportional to the
// distance at the end, so that the walk's own ramp (it changes speed once per step) does not carry it
// past. Arrival has a hysteresis: arrived within the tolerances, walking again only beyond twice them.

#include <string>

#include "framework/Fields.h"
#include "motion/walk/Pose2D.h"

namespace splkit::motion {

struct WalkToPoseParameters {
  double positionTolerance = 0.02;
  double angleTolerance = 0.05;
  double nearDistance = 0.4;
  double farDistance = 0.8;
  double positionGain = 1.5;
  double turnGain = 1.5;
  double braking = 0.25;
  double turnBraking = 1.5;
  double maxSpeed = 0.25;
  double maxTurn = 1.0;
  double turnFirstAngle = 0.6;

  template <class V>
  void visit(V&& v) const {
    v("position_tolerance", positionTolerance, within(0.001, 0.5, "m, arrived within this distance"));
    v("angle_tolerance", angleTolerance, within(0.005, 1.0, "rad, arrived within this heading error"));
    v("near_distance", nearDistance, within(0.0, 5.0, "m, omnidirectional to the target's heading inside"));
    v("far_distance", farDistance, within(0.0, 20.0, "m, facing the target beyond (walking forward)"));
    v("position_gain", positionGain, within(0.1, 10.0, "1/s, speed per metre left near the end"));
    v("turn_gain", turnGain, within(0.1, 10.0, "1/s, turn rate per radian left near the end"));
    v("braking", braking, within(0.01, 5.0, "m/s^2, deceleration planned into the target"));
    v("turn_braking", turnBraking, within(0.01, 20.0, "rad/s^2, turn deceleration into the heading"));
    v("max_speed", maxSpeed, within(0.01, 1.0, "m/s, fastest walked toward the target"));
    v("max_turn", maxTurn, within(0.01, 4.0, "rad/s, fastest turn"));
    // Facing away by more than this, the robot turns on the spot (far) before it walks.
    v("turn_first_angle", turnFirstAngle, within(0.05, 3.2, "rad, turn before walking beyond this"));
  }

  // Empty if every field is in range and near_distance <= far_distance, else what is wrong.
  std::string validate() const;
};

struct WalkToPoseStep {
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();  // the walk request: vx, vy m/s, vtheta rad/s
  bool arrived = false;
};

class WalkToPose {
 public:
  // Throws std::invalid_argument for bad parameters.
  explicit WalkToPose(const WalkToPoseParameters& params);
  // A new target: forgets an arrival.
  void restart() { arrived_ = false; }
  // `remaining`: the target in the robot's frame now. Non-finite: stop (arrived is false).
  WalkToPoseStep step(const Pose2D& remaining);
  const WalkToPoseParameters& parameters() const { return p_; }

 private:
  double headingToTurn(const Pose2D& remaining, double distance) const;
  WalkToPoseParameters p_;
  bool arrived_ = false;
};

}  // namespace splkit::motion
