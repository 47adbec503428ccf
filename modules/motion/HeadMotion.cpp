#include "modules/motion/HeadMotion.h"

#include <cmath>

#include "modules/robot/KinematicModel.h"
#include "motion/head/HeadScan.h"

namespace splkit {

namespace {

constexpr auto kOverlayYawJoint = static_cast<std::size_t>(Joint::HeadYaw);
constexpr auto kOverlayPitchJoint = static_cast<std::size_t>(Joint::HeadPitch);
constexpr double kHandedBack = 1e-6;  // rad: the head is at the body's angles

}  // namespace

std::array<Eigen::Isometry3d, 2> cameraInHead(const vision::CameraMountParameters& mounts) {
  // cameraToTorso at zero head angles, less the neck (the HeadYaw and HeadPitch axes meet there).
  const Eigen::Isometry3d neck(Eigen::Translation3d(0, 0, mounts.neckOffsetZ));
  return {neck.inverse() * vision::cameraToTorso(vision::Camera::Top, 0, 0, mounts),
          neck.inverse() * vision::cameraToTorso(vision::Camera::Bottom, 0, 0, mounts)};
}

HeadMotion::HeadMotion(const RobotDescription& robot, const motion::HeadEngineParameters& parameters,
                       double standingHeight, const vision::CameraMountParameters& mounts)
    : engine_(kinematicModel(robot), parameters, cameraInHead(mounts), motion::fieldScan()),
      torso_(kinematicModel(robot), standingHeight) {}

void HeadMotion::release() {
  active_ = false;
  engine_.reset();
}

void HeadMotion::apply(const motion::HeadRequest& request, const SensorFrame& sensed,
                       const JointArray<float>& from, double dt, ActuatorFrame& cmd) {
  motion::HeadRequest wanted = request;
  if (request.mode == motion::HeadRequest::Mode::Auto) {
    if (!active_) return;
    // Hand back: to the body engine's angles of this cycle, then let go.
    wanted.mode = motion::HeadRequest::Mode::Angles;
    wanted.angles = {cmd.position[kOverlayYawJoint], cmd.position[kOverlayPitchJoint]};
    wanted.maxSpeed = 0.0f;
  }
  if (!active_) engine_.reset();
  active_ = true;
  const motion::HeadAngles current{from[kOverlayYawJoint], from[kOverlayPitchJoint]};
  const motion::HeadAngles next = engine_.cycle(wanted, current, torso_.torsoToRobot(&sensed).inverse(), dt);
  cmd.position[kOverlayYawJoint] = static_cast<float>(next.yaw);
  cmd.position[kOverlayPitchJoint] = static_cast<float>(next.pitch);
  // Handed back once at the body's angles (as near as the limits allow: a body pose beyond the range
  // that narrows with the yaw is taken back by the body's engine from there).
  const motion::HeadAngles& target = engine_.target();
  if (request.mode == motion::HeadRequest::Mode::Auto && std::abs(next.yaw - target.yaw) < kHandedBack &&
      std::abs(next.pitch - target.pitch) < kHandedBack)
    release();
}

}  // namespace splkit
