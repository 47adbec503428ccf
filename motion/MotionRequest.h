#pragma once

#include <Eigen/Core>
#include <string>

namespace splkit::motion {

// What behaviour asks of motion: a named key pose (stand, sit, ...), or walking at a velocity. Until the
// walk engine arrives, only bodies that walk by velocity (the simulator's kinematic mode) can walk;
// kick requests join with the kick engine.
struct MotionRequest {
  std::string pose;
  double duration = 0.0;  // s, at least; motion lengthens it to respect joint speed limits
  bool walk = false;
  Eigen::Vector3f walkVelocity = Eigen::Vector3f::Zero();  // vx, vy m/s, vtheta rad/s, torso frame

  template <class V>
  void visit(V&& v) const {
    v("pose", pose), v("duration", duration), v("walk", walk), v("walkVelocity", walkVelocity);
  }
};

struct MotionStatus {
  std::string pose;         // the pose being played or held
  float progress = 0.0f;    // 0..1
  bool safeStance = false;  // overriding requests because the watchdog tripped
  bool walking = false;
  Eigen::Vector3f walkVelocity = Eigen::Vector3f::Zero();  // as handed to the body

  template <class V>
  void visit(V&& v) const {
    v("pose", pose), v("progress", progress), v("safeStance", safeStance), v("walking", walking);
    v("walkVelocity", walkVelocity);
  }
};

}  // namespace splkit::motion
