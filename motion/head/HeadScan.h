#pragma once

// The field scan: head waypoints that, visited in turn, let the top camera see the whole field around the
// robot, far and near, and how much of a yaw range a set of waypoints covers.

#include <vector>

#include "motion/head/HeadEngine.h"

namespace splkit::motion {

// Two rows, looping: the far row (farPitch, near the horizon) from -maxYaw to +maxYaw, then the near row
// (nearPitch, the ground a metre or two ahead) back from +maxYaw to -maxYaw. Neighbouring waypoints are at
// most kFieldScanStep apart in yaw, so the images taken at them overlap with any field of view above it.
// A non-finite or negative maxYaw gives a scan at yaw 0 only.
inline constexpr double kFieldScanStep = 0.6;  // rad; the NAO camera's horizontal fov is 1.063 (60.9 deg)
std::vector<HeadAngles> fieldScan(double maxYaw = 1.8, double nearPitch = 0.35, double farPitch = 0.05);

// The fraction of [fromYaw, toYaw] that the images at the waypoints see: the union of
// [yaw - hfov/2, yaw + hfov/2] over the waypoints (the head sweeps between them, so the real coverage is
// at least this). 0 for an empty range or non-finite arguments.
double yawCoverage(const std::vector<HeadAngles>& scan, double hfov, double fromYaw, double toYaw);

}  // namespace splkit::motion
