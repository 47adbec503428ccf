#pragma once

// Analytic inverse kinematics of the NAO legs. Each leg has six joints: HipYawPitch (about the axis tilted
// 45 degrees, shared by both legs through one motor), HipRoll, HipPitch, KneePitch, AnklePitch, AnkleRoll.
// The target is the AnkleRoll link frame (the ankle) in the torso frame; leg dimensions come from the
// BodyModel. Results always lie within the model's joint limits and are finite for any input.

#include <Eigen/Geometry>
#include <array>
#include <cstdint>

#include "motion/kinematics/BodyModel.h"

namespace splkit::motion {

struct LegIk {
  // HipYawPitch, HipRoll, HipPitch, KneePitch, AnklePitch, AnkleRoll.
  std::array<double, 6> angles{};
  bool reachable = true;  // the pose is met within 1e-6 m and 1e-6 rad
  // Of the ankle frame the angles reach against the target (m, rad); infinite for a non-finite target.
  double positionError = 0.0;
  double rotationError = 0.0;
};

// All six joints. A target out of reach (too far, or past a joint limit) yields the nearest the solver
// finds: the leg stretched toward it, angles clamped to their limits, reachable = false.
LegIk solveLeg(const BodyModel& model, Side side, const Eigen::Isometry3d& ankleInTorso);

// With the HipYawPitch angle imposed (the two legs share one motor): the other five joints meet the
// position exactly when it can be met. For the orientation they keep the sole normal (the ankle's z axis)
// exact, since a foot must land flat; what remains is a turn about that normal.
LegIk solveLegWithHipYaw(const BodyModel& model, Side side, const Eigen::Isometry3d& ankleInTorso,
                         double hipYawPitch);

struct LegsIk {
  JointAngles q{};
  bool reachable = false;
  double maxPositionError = 0.0;
  double maxRotationError = 0.0;
};

// Both legs: writes the 11 leg joints of `q` and keeps the others. When the legs want different hip yaws,
// both get their mean and solveLegWithHipYaw, which spreads the yaw error over both feet.
LegsIk solveLegs(const BodyModel& model, const Eigen::Isometry3d& leftAnkle,
                 const Eigen::Isometry3d& rightAnkle, JointAngles q);

// The ankle frame target for a target at the sole centre (same orientation).
Eigen::Isometry3d soleToAnkle(const BodyModel& model, Side side, const Eigen::Isometry3d& soleInTorso);
// And back.
Eigen::Isometry3d ankleToSole(const BodyModel& model, Side side, const Eigen::Isometry3d& ankleInTorso);

// The ankle frame reached by six leg angles (FK of the leg chain only).
Eigen::Isometry3d legAnkle(const BodyModel& model, Side side, const std::array<double, 6>& angles);

// Writes one leg's six angles into a LoLA joint vector (the right hip yaw goes to LHipYawPitch).
void setLegAngles(const BodyModel& model, Side side, const std::array<double, 6>& angles, JointAngles& q);

// For benchmarks and tests: FK of IK over `samples` random poses reached by random joint angles inside the
// limits (single legs and both legs with the shared hip yaw); the largest position error, m.
double legIkRoundTripMaxError(const BodyModel& model, int samples, std::uint64_t seed);

}  // namespace splkit::motion
