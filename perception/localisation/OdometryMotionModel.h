#pragma once

// The odometry motion model of both filters: the step between two cumulative odometry poses, checked, and
// the noise that step carries. Noise grows with the distance walked and the angle turned; a body that is
// not upright (falling, lying, getting up) widens it by a fixed amount, because where a fall leaves the
// robot does not follow from its odometry.

#include <Eigen/Core>
#include <cstdint>
#include <optional>

#include "framework/Fields.h"
#include "framework/Random.h"
#include "perception/localisation/Pose2.h"

namespace splkit::localisation {

enum class BodyState : std::uint8_t { Upright, Falling, Lying, GettingUp };

struct MotionNoiseParameters {
  double perMetre = 0.15;                      // sigma of x and y per metre walked
  double perRadian = 0.1;                      // sigma of theta per radian turned
  double rotationPerMetre = 0.05;              // sigma of theta per metre walked (rad/m)
  double minXy = 0.002, minTheta = 0.002;      // sigma of every step, also standing (m, rad)
  double maxStepXy = 0.3, maxStepTheta = 1.0;  // a longer step is a reset or garbage
  double fallXy = 0.05, fallTheta = 0.6;       // sigma added once per step taken in a fall state

  template <class V>
  void visit(V&& v) const {
    v("per_metre", perMetre, within(0.0, 2.0, "sigma of x and y per metre walked"));
    v("per_radian", perRadian, within(0.0, 2.0, "sigma of theta per radian turned"));
    v("rotation_per_metre", rotationPerMetre, within(0.0, 2.0, "rad/m, sigma of theta per metre walked"));
    v("min_xy", minXy, within(0.0, 0.5, "m, sigma of x and y of every step"));
    v("min_theta", minTheta, within(0.0, 0.5, "rad, sigma of theta of every step"));
    v("max_step_xy", maxStepXy, within(0.01, 5.0, "m, a longer odometry step is rejected (a reset)"));
    v("max_step_theta", maxStepTheta, within(0.01, 3.2, "rad, a larger turn in one step is rejected"));
    v("fall_xy", fallXy, within(0.0, 2.0, "m, sigma of x and y added by a step in a fall state"));
    v("fall_theta", fallTheta, within(0.0, 3.2, "rad, sigma of theta added by a step in a fall state"));
  }
};

class OdometryMotionModel {
 public:
  explicit OdometryMotionModel(const MotionNoiseParameters& params) : params_(params) {}

  // The step from `before` to `after` (cumulative odometry: x, y, theta in the odometry's start frame),
  // in the robot's frame at `before`. nullopt when a value is not finite or the step is longer than
  // maxStepXy or turns more than maxStepTheta: an odometry reset (a jump back to the origin) or garbage.
  // A short step backwards is an ordinary step (the walk goes backwards too).
  std::optional<Pose2> step(const Eigen::Vector3d& before, const Eigen::Vector3d& after) const;

  // `pose` moved by `step` with noise drawn from covariance(step, state), in the robot's frame at `pose`.
  Pose2 sample(const Pose2& pose, const Pose2& step, BodyState state, Random& random) const;

  // The step's noise, diagonal, in the robot's frame at the step's start (x, y, theta):
  //   sigma_xy    = minXy + perMetre * d,  sigma_theta = minTheta + perRadian * |dtheta| + rotationPerMetre *
  //   d
  // with d the distance walked. A state other than Upright adds fallXy^2 and fallTheta^2 to the variances
  // of this one step: the widening is per call, not per second. The caller hands the worst state seen
  // since the last step, so a fall widens the belief once (the walk writes no odometry while the robot
  // falls, lies or gets up, so the step spanning the fall is the first one after it).
  Eigen::Matrix3d covariance(const Pose2& step, BodyState state) const;

  const MotionNoiseParameters& parameters() const { return params_; }

 private:
  // The three sigmas of covariance(), without building the matrix (sample() runs per particle).
  Eigen::Vector3d sigmas(const Pose2& step, BodyState state) const;

  MotionNoiseParameters params_;
};

}  // namespace splkit::localisation
