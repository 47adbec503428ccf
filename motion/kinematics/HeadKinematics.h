#pragma once

// Pointing the head: the HeadYaw and HeadPitch angles that put a point on a camera's optical axis.

#include <Eigen/Geometry>

#include "motion/kinematics/BodyModel.h"

namespace splkit::motion {

struct HeadTarget {
  double yaw = 0.0;    // HeadYaw, rad
  double pitch = 0.0;  // HeadPitch, rad (positive looks down)
  bool reachable = false;
};

// Head angles that put `pointInTorso` on the optical axis (x) of a camera at `cameraInHead` (its pose in
// the HeadPitch link frame), in front of the camera. Exact for points the head can aim at; otherwise the
// angles clamped to the limits (with pitch re-aimed for a clamped yaw) and reachable = false.
HeadTarget lookAt(const BodyModel& model, const Eigen::Vector3d& pointInTorso,
                  const Eigen::Isometry3d& cameraInHead);

// The pitch range the shell allows at a given yaw (FACTS.md 1: -0.672..0.515 at yaw 0, -0.449..0.330 at
// |yaw| 2.086). Only those two points are known, so the range shrinks linearly in |yaw| between them; the
// model's own HeadPitch limits apply on top.
double headPitchLower(double yaw);
double headPitchUpper(double yaw);

// The camera's pose in the torso frame for given head angles.
Eigen::Isometry3d cameraInTorso(const BodyModel& model, double yaw, double pitch,
                                const Eigen::Isometry3d& cameraInHead);

}  // namespace splkit::motion
