#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>

namespace splkit::motion {

// What behaviour asks of motion: a named key pose (stand, sit, ...), or walking at a velocity (the walk
// engine on a body moved by its joints, or the body itself where it walks by velocity, like the
// simulator's kinematic mode). Kick requests join with the kick engine.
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
  std::string mode;         // which motion owns the joints: pose, to_walk, walk, fall, lying, getup, safe
  std::string pose;         // the pose being played or held
  float progress = 0.0f;    // 0..1
  bool safeStance = false;  // overriding requests because the watchdog tripped
  bool walking = false;
  Eigen::Vector3f walkVelocity = Eigen::Vector3f::Zero();  // walked now (ramped), or handed to the body
  bool leftSupport = true;
  int falls = 0;  // falls detected since the start
  std::string fallState;

  template <class V>
  void visit(V&& v) const {
    v("mode", mode), v("pose", pose), v("progress", progress), v("safeStance", safeStance);
    v("walking", walking), v("walkVelocity", walkVelocity), v("leftSupport", leftSupport), v("falls", falls);
    v("fallState", fallState);
  }
};

// Where the walk believes the robot has gone since the start: the planned motion of the feet, with no
// slip (x, y m, theta rad in the frame the robot started in).
struct Odometry {
  Eigen::Vector3f pose = Eigen::Vector3f::Zero();
  std::uint64_t steps = 0;

  template <class V>
  void visit(V&& v) const {
    v("pose", pose), v("steps", steps);
  }
};

}  // namespace splkit::motion
