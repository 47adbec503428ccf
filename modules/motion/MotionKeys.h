#pragma once

// The memory keys of motion, with their types: what is asked of it, what it commands the body, and what it
// reports.

#include "framework/Body.h"
#include "framework/KeyName.h"
#include "motion/MotionRequest.h"

namespace splkit::keys {

inline constexpr KeyName<motion::MotionRequest> motionRequest{"motion.request"};
inline constexpr KeyName<ActuatorFrame> motionCommand{"motion.command"};  // to the body
inline constexpr KeyName<motion::MotionStatus> motionStatus{"motion.status"};
inline constexpr KeyName<motion::Odometry> odometry{"motion.odometry"};
// The head control's request (planning thread, HeadControl); the motion request's own head wins over it.
inline constexpr KeyName<motion::HeadRequest> headRequest{"motion.head_request"};
// (vx, vy m/s, vtheta rad/s) for a body that walks by velocity (BodyTraits), written while it changes.
inline constexpr KeyName<Eigen::Vector3f> walkVelocity{"motion.walk_velocity"};

}  // namespace splkit::keys
