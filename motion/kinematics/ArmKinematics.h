#pragma once

// Placing a hand: the four arm joints that bring the hand point (BodyModel::handOffset in the WristYaw
// link frame) to a position in the torso frame.

#include <Eigen/Core>
#include <array>

#include "motion/kinematics/BodyModel.h"

namespace splkit::motion {

struct ArmIk {
  std::array<double, 4> angles{};  // ShoulderPitch, ShoulderRoll, ElbowYaw, ElbowRoll
  bool reachable = false;          // the hand point is met within 1e-6 m
  double positionError = 0.0;      // m; infinite for a non-finite target
};

// Damped least squares within the joint limits, starting from the arm joints of `seed` (its WristYaw,
// which moves the hand point a little, is kept). An arm has one joint more than a position needs, so the
// answer is the one the iteration finds nearest the seed. Out of reach: the nearest point it finds, with
// reachable = false.
ArmIk solveArm(const BodyModel& model, Side side, const Eigen::Vector3d& handInTorso,
               const JointAngles& seed);

// The hand point for the arm joints of `q`, torso frame.
Eigen::Vector3d handPosition(const BodyModel& model, Side side, const JointAngles& q);

}  // namespace splkit::motion
