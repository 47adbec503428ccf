#pragma once

// Forward kinematics over a BodyModel: link frames, centre of mass and Jacobians, all in the torso frame.
// A link's frame is its parent's, moved to the link's origin and turned by the joint angle about the
// link's axis; geared links (RHipYawPitch) turn by their source's angle.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "motion/kinematics/BodyModel.h"

namespace splkit::motion {

using Poses = std::vector<Eigen::Isometry3d>;

// Every link frame in the torso frame, in link order.
Poses linkPoses(const BodyModel& model, const JointAngles& q);
// The same into a reused buffer (no allocation once it has grown to the link count).
void linkPoses(const BodyModel& model, const JointAngles& q, Poses& out);
// One link's frame, walking only its chain up to the torso.
Eigen::Isometry3d linkPose(const BodyModel& model, const JointAngles& q, int link);

// Centre of mass of the whole body, torso frame.
Eigen::Vector3d centreOfMass(const BodyModel& model, const JointAngles& q);
// The same from frames already computed by linkPoses.
Eigen::Vector3d centreOfMass(const BodyModel& model, const Poses& poses);

// Velocity of a point fixed in `link` per joint velocity: rows 0-2 linear velocity of the point, rows 3-5
// angular velocity of the link, both torso frame. A geared link's motion lands in its source joint's
// column (the shared LHipYawPitch column carries both hips for right-leg links).
Eigen::Matrix<double, 6, joint::Count> jacobian(const BodyModel& model, const JointAngles& q, int link,
                                                const Eigen::Vector3d& pointInLink);
// Velocity of the centre of mass per joint velocity, torso frame.
Eigen::Matrix<double, 3, joint::Count> comJacobian(const BodyModel& model, const JointAngles& q);

}  // namespace splkit::motion
