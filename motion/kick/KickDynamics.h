#pragma once

// The dynamics the kick needs at the contact (SPEC 4.5): how heavy the swinging foot is along the kick
// direction, how fast it must move to launch the ball, and the joint velocities that move it so.
//
// The kicking leg is taken as a chain of its five joints below the hip yaw (HipRoll to AnkleRoll; the
// hip yaw is shared with the standing leg and held), hanging from a torso that the standing leg holds
// still. Its mass matrix M sums every leg link's m Jv^T Jv + Jw^T R I R^T Jw (centre-of-mass Jacobians,
// principal inertias turned into the torso frame). Along the unit direction u at the contact point, the
// foot then weighs 1 / (u^T Jc M^-1 Jc^T u): the mass an impulse there meets.

#include <Eigen/Core>

#include "motion/kinematics/BodyModel.h"

namespace splkit::motion {

using LegVector = Eigen::Matrix<double, 5, 1>;  // HipRoll, HipPitch, KneePitch, AnklePitch, AnkleRoll
using LegMatrix = Eigen::Matrix<double, 5, 5>;

// The kicking leg's joint-space mass matrix at q, kg m^2.
LegMatrix legMassMatrix(const BodyModel& model, const JointAngles& q, Side side);
// The velocity (rows 0-2) and the foot's angular velocity (rows 3-5) per leg joint velocity, for a point
// of the AnkleRoll link (its frame), torso frame.
Eigen::Matrix<double, 6, 5> legPointJacobian(const BodyModel& model, const JointAngles& q, Side side,
                                             const Eigen::Vector3d& pointInFoot);
// The foot's effective mass at that point along `direction` (torso frame, need not be unit), kg.
double virtualMass(const BodyModel& model, const JointAngles& q, Side side,
                   const Eigen::Vector3d& pointInFoot, const Eigen::Vector3d& direction);

// Linear elastic collision of the foot (mass footMass, moving at footSpeed along the line of centres)
// with a ball at rest, restitution e in [0, 1]: the ball leaves at (1 + e) mf / (mf + mb) times the foot's
// speed. footSpeedFor is its inverse.
double ballSpeedAfter(double footSpeed, double footMass, double ballMass, double restitution);
double footSpeedFor(double ballSpeed, double footMass, double ballMass, double restitution);

// Leg joint velocities that move the point at `velocity` (torso frame, m/s): its horizontal part exactly
// (along the kick and across it) where the leg can, its vertical part as nearly as verticalWeight (per
// m/s, against a whole joint's speed limit) buys; the motion shared among the joints in proportion to
// their speed limits. A foot rising or sinking at the contact does not change where a ball struck at its
// centre goes, while insisting on a level strike costs most of the speed a bent leg has.
LegVector legJointVelocities(const BodyModel& model, const JointAngles& q, Side side,
                             const Eigen::Vector3d& pointInFoot, const Eigen::Vector3d& velocity,
                             double verticalWeight = 1.0);

// Writes five leg joint velocities into a 25-joint vector (others untouched), and reads them back.
void setLegVector(const BodyModel& model, Side side, const LegVector& v, JointAngles& out);
LegVector legVector(const BodyModel& model, Side side, const JointAngles& all);

}  // namespace splkit::motion
