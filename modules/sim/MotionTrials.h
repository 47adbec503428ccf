#pragma once

// Repeatable trials of whole-body motions in the dynamic simulator, for tests and benchmarks (`splkit
// bench walk` reports getup_success_rate from getUpTrial): each trial builds its own world, so trials are
// independent and a seed reproduces one bit for bit.

#include <cstdint>
#include <string>

#include "field/FieldDescription.h"
#include "modules/robot/RobotDescription.h"

namespace splkit {

struct GetUpTrialOptions {
  bool front = true;       // lying on the belly (getup_front) or on the back (getup_back)
  std::uint64_t seed = 1;  // position, yaw, starting pose and joint perturbation
  // Where the robot lies: x uniform in +-positionRange (m), y in +-2/3 of it, any yaw.
  double positionRange = 3.0;
  double jointNoise = 0.1;       // rad, uniform +- on every joint of the starting pose
  double settleTime = 1.0;       // s lying at low stiffness before the get-up starts
  double holdTime = 2.0;         // s the robot must stay up after the sequence
  double minTorsoHeight = 0.25;  // m: "up" is not fallen() and the torso origin at least this high
};

struct GetUpTrialResult {
  bool success = false;
  double getUpTime = 0.0;              // s of simulated time the sequence took
  double finalTorsoHeight = 0.0;       // m
  double finalTilt = 0.0;              // rad between the torso's z axis and the vertical
  double minHeightWhileHolding = 0.0;  // m, lowest torso height in the hold phase
};

// Lays the robot on its front or back (SimRobotPlacement::lying) at a seeded position and yaw, in its
// protective fall pose (even seeds) or the stand pose (odd seeds), each joint perturbed, lets it settle at
// stiffness 0.2, then plays the robot description's getup_front or getup_back from the measured joint angles
// every body cycle, holds the sequence's last frame for holdTime and judges it.
GetUpTrialResult runGetUpTrial(const FieldDescription& field, const RobotDescription& robot,
                               const GetUpTrialOptions& options);
// The same with the default options.
bool getUpTrial(const FieldDescription& field, const RobotDescription& robot, bool front, std::uint64_t seed);

}  // namespace splkit
