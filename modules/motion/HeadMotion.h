#pragma once

// The head over the body: MotionEngine's holder of motion/head's HeadEngine, with what the engine leaves
// to its caller: the camera mounts (perception/vision/CameraMounts.h), where the robot frame is (the torso
// pose from the measured joints and IMU, modules/perception/TorsoPose), and the hand-back to the body's
// engine when the request returns to Auto (the head is moved to the body's angles within the same limits,
// then released, so nothing jumps).

#include <optional>

#include "framework/Body.h"
#include "modules/perception/TorsoPose.h"
#include "modules/robot/RobotDescription.h"
#include "motion/MotionRequest.h"
#include "motion/head/HeadEngine.h"
#include "perception/vision/CameraMounts.h"

namespace splkit {

class HeadMotion {
 public:
  // Throws std::invalid_argument for a robot model without head links or parameters out of range.
  HeadMotion(const RobotDescription& robot, const motion::HeadEngineParameters& parameters,
             double standingHeight, const vision::CameraMountParameters& mounts = {});

  // Lays the head's angles over `cmd` (the body engine's command of this cycle; `from`: the last cycle's
  // command) for `request`, dt s after the last cycle. Auto leaves `cmd` alone, after the hand-back.
  void apply(const motion::HeadRequest& request, const SensorFrame& sensed, const JointArray<float>& from,
             double dt, ActuatorFrame& cmd);
  // Another engine owns the head (a fall, the safe stance): start afresh next time.
  void release();
  bool active() const { return active_; }
  std::uint64_t rejected() const { return engine_.rejected(); }

 private:
  motion::HeadEngine engine_;
  TorsoPose torso_;
  bool active_ = false;  // the head is ours (a request, or handing back)
};

// The camera mounts as motion::lookAt takes them: each camera's pose in the HeadPitch frame (top, bottom).
std::array<Eigen::Isometry3d, 2> cameraInHead(const vision::CameraMountParameters& mounts);

}  // namespace splkit
