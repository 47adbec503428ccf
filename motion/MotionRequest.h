#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>

namespace splkit::motion {

// What is asked of the head, which the head engine lays over whichever engine drives the body. Auto
// leaves the head to that engine (the key pose's angles, or the walk's). Angles are (yaw, pitch) rad;
// LookAt puts the target (robot frame: on the ground under the torso, m) in the middle of `camera`'s
// image (0 top, 1 bottom); Scan sweeps the field's scan pattern. maxSpeed (rad/s) lowers the engine's
// limit when it is above 0.
struct HeadRequest {
  enum class Mode : std::uint8_t { Auto, Angles, LookAt, Scan };
  Mode mode = Mode::Auto;
  Eigen::Vector2f angles = Eigen::Vector2f::Zero();
  Eigen::Vector3f target = Eigen::Vector3f::Zero();
  std::uint8_t camera = 0;
  float maxSpeed = 0.0f;

  template <class V>
  void visit(V&& v) const {
    v("mode", mode), v("angles", angles), v("target", target), v("camera", camera), v("maxSpeed", maxSpeed);
  }
};

// A kick (motion/kick): the ball and where it should stop, robot frame (m); foot 0 either (the engine
// picks), 1 left, 2 right. A kick is an event: the engine plays each id once, so behaviour may hold the
// request while the kick runs and asks for the next kick with a new id. inWalk: kicked inside the walk
// (motion/walk/InWalkKick) without stopping, the request's walk going on around it; else from the stand.
struct KickCommand {
  bool kick = false;
  std::uint32_t id = 0;
  Eigen::Vector2f ball = Eigen::Vector2f::Zero();
  Eigen::Vector2f target = Eigen::Vector2f::Zero();
  std::uint8_t foot = 0;
  bool inWalk = false;

  template <class V>
  void visit(V&& v) const {
    v("kick", kick), v("id", id), v("ball", ball), v("target", target), v("foot", foot), v("inWalk", inWalk);
  }
};

// Walking to a pose (motion/walk/WalkToPose): the target (x, y m, heading rad) in the robot frame at the
// cycle it is given. Motion holds it in its odometry frame and walks there, decelerating into it, then
// stands. A new id or a changed target re-anchors it (behaviour may re-send what its localisation says,
// or send a target once and let odometry carry it); maxSpeed (m/s) lowers the primitive's limit above 0.
struct WalkTarget {
  bool active = false;
  std::uint32_t id = 0;
  Eigen::Vector3f pose = Eigen::Vector3f::Zero();
  float maxSpeed = 0.0f;

  template <class V>
  void visit(V&& v) const {
    v("active", active), v("id", id), v("pose", pose), v("maxSpeed", maxSpeed);
  }
};

// What behaviour asks of motion: a named key pose (stand, sit, ...), walking at a velocity (the walk
// engine on a body moved by its joints, or the body itself where it walks by velocity, like the
// simulator's kinematic mode), walking to a pose (over `walk` and the velocity when active), or a kick
// from the walk's stand (a walking robot stops first).
struct MotionRequest {
  std::string pose;
  double duration = 0.0;  // s, at least; motion lengthens it to respect joint speed limits
  bool walk = false;
  Eigen::Vector3f walkVelocity = Eigen::Vector3f::Zero();  // vx, vy m/s, vtheta rad/s, torso frame
  // Where behaviour wants the head, over the head control's standing request ("motion.head_request")
  // when it is not Auto.
  HeadRequest head;
  KickCommand kick;
  WalkTarget walkTo;

  template <class V>
  void visit(V&& v) const {
    v("pose", pose), v("duration", duration), v("walk", walk), v("walkVelocity", walkVelocity);
    v("head", head), v("kick", kick), v("walkTo", walkTo);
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
  // The kick: the last kick id answered, whether it is being played (or was), and if not why not with the
  // move (dx, dy m, dtheta rad, robot frame) that would make it possible.
  std::uint32_t kickId = 0;
  bool kicking = false;
  std::uint32_t kicks = 0;   // kicks played to the end since the start
  float kickSeconds = 0.0f;  // how long the last of them took, start to standing again
  std::string kickRefusal;
  Eigen::Vector3f kickAlignment = Eigen::Vector3f::Zero();
  // Walking to a pose: the target's id, whether the robot is there (standing within the tolerances),
  // and where the target still is in the robot frame by the odometry.
  std::uint32_t walkToId = 0;
  bool walkToArrived = false;
  Eigen::Vector3f walkToRemaining = Eigen::Vector3f::Zero();
  // In-walk kicks: the last id answered, whether it is still to come (or in its steps), how many were
  // made, the last one's kick step and pre-step (s), and why the last id was refused.
  std::uint32_t walkKickId = 0;
  bool walkKickPending = false;
  std::uint32_t walkKicks = 0;
  float walkKickSeconds = 0.0f;
  float walkKickPreStepSeconds = 0.0f;
  std::string walkKickRefusal;

  template <class V>
  void visit(V&& v) const {
    v("mode", mode), v("pose", pose), v("progress", progress), v("safeStance", safeStance);
    v("walking", walking), v("walkVelocity", walkVelocity), v("leftSupport", leftSupport), v("falls", falls);
    v("fallState", fallState), v("kickId", kickId), v("kicking", kicking), v("kicks", kicks);
    v("kickSeconds", kickSeconds), v("kickRefusal", kickRefusal), v("kickAlignment", kickAlignment);
    v("walkToId", walkToId), v("walkToArrived", walkToArrived), v("walkToRemaining", walkToRemaining);
    v("walkKickId", walkKickId), v("walkKickPending", walkKickPending), v("walkKicks", walkKicks);
    v("walkKickSeconds", walkKickSeconds), v("walkKickPreStepSeconds", walkKickPreStepSeconds);
    v("walkKickRefusal", walkKickRefusal);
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
