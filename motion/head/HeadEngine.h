#pragma once

// The head's two joints, laid by motion over whichever engine drives the body: a head request (fixed
// angles, a point to look at, or the field scan) becomes HeadYaw and HeadPitch targets within the joint
// limits, approached within a speed and an acceleration limit so the camera image does not smear and the
// head does not jerk the torso.

#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <vector>

#include "framework/Fields.h"
#include "motion/MotionRequest.h"
#include "motion/kinematics/BodyModel.h"

namespace splkit::motion {

struct HeadAngles {
  double yaw = 0.0;    // HeadYaw, rad
  double pitch = 0.0;  // HeadPitch, rad (positive looks down)
};

struct HeadEngineParameters {
  // The NAO's head joints reach 8.27 (yaw) and 7.19 rad/s (pitch) unloaded (config/robots/nao_v6.yaml);
  // 3 rad/s keeps a 30 Hz frame's motion blur under 0.1 rad while still crossing the field in a second.
  double maxSpeed = 3.0;
  double maxAcceleration = 30.0;
  double scanSpeed = 1.2;
  // A scan waypoint counts as reached this close (rad, each axis), and the scan moves on to the next.
  double scanTolerance = 0.02;

  template <class V>
  void visit(V&& v) const {
    v("max_speed", maxSpeed, within(0.1, 8.0, "rad/s, fastest a head joint is moved"));
    v("max_acceleration", maxAcceleration, within(1.0, 500.0, "rad/s^2, fastest a head joint speeds up"));
    v("scan_speed", scanSpeed, within(0.1, 8.0, "rad/s, speed of each joint along the field scan"));
    v("scan_tolerance", scanTolerance, within(0.001, 0.2, "rad, a scan waypoint is reached this close"));
  }
};

class HeadEngine {
 public:
  // `cameraInHead`: each camera's pose in the HeadPitch link frame (0 top, 1 bottom; the caller knows the
  // mounts, motion/ does not). `scan`: the waypoints Scan visits in turn, looping (fieldScan()); empty
  // makes Scan hold the head. Throws std::invalid_argument for a model without a head or parameters out
  // of range.
  HeadEngine(const BodyModel& model, const HeadEngineParameters& parameters,
             std::array<Eigen::Isometry3d, 2> cameraInHead, std::vector<HeadAngles> scan);

  // One body cycle of dt s from `current` (the angles last commanded). `robotToTorso` maps the robot frame
  // (ground under the torso) into the torso frame, for LookAt. Auto, a non-finite request or pose, an
  // unknown camera or a dt that is not positive hold `current` (clamped to the limits) and stop the head;
  // the non-finite ones are counted in rejected(). The joint limits win over the acceleration limit: a
  // pitch still moving (after a reversed request) when the pitch range, which narrows with |yaw|, closes
  // on it stops at the limit.
  HeadAngles cycle(const HeadRequest& request, const HeadAngles& current,
                   const Eigen::Isometry3d& robotToTorso, double dt);
  // Forgets the head's speed and the scan's progress: the next cycle starts from rest (when another
  // engine had the head in between).
  void reset();

  // The target clamped to the joint limits: yaw to the model's HeadYaw range (±2.0857 rad on the NAO),
  // pitch to headPitchLower/Upper at that yaw and the model's HeadPitch range. Non-finite -> 0.
  HeadAngles limited(const HeadAngles& target) const;
  // Where the current request wants the head (after the limits), as of the last cycle.
  const HeadAngles& target() const { return target_; }
  std::uint64_t rejected() const { return rejected_; }
  std::size_t scanIndex() const { return scanIndex_; }

 private:
  HeadAngles aim(const HeadRequest& request, const HeadAngles& current, const Eigen::Isometry3d& robotToTorso,
                 bool& ok);
  HeadAngles scanTarget(const HeadAngles& current);
  double move(double from, double to, double& velocity, double speed, double dt) const;

  BodyModel model_;
  HeadEngineParameters parameters_;
  std::array<Eigen::Isometry3d, 2> cameraInHead_;
  std::vector<HeadAngles> scan_;
  int yawJoint_ = -1, pitchJoint_ = -1;
  Eigen::Vector2d velocity_ = Eigen::Vector2d::Zero();  // rad/s, yaw and pitch, of the last cycle
  HeadAngles target_;
  bool scanning_ = false;
  std::size_t scanIndex_ = 0;
  std::uint64_t rejected_ = 0;
};

}  // namespace splkit::motion
