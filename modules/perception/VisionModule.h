#pragma once

// Vision in the perception thread: the newest frame of each camera (body.camera_top and
// body.camera_bottom, which BodyCameras writes from the body), each processed once by its own
// VisionPipeline (the colour estimate and the ball track carry over between a camera's
// frames), the percepts written to vision.top and vision.bottom. The camera's pose in the robot frame
// comes from the frame's camera-to-torso pose (the body's head kinematics at capture) and the torso's
// height and attitude (TorsoPose: leg kinematics of the measured joints, IMU torso angle). A bad frame
// (empty, wrong size) is logged with its camera and sequence number and skipped; the cycle goes on.
// Each frame gets the own body's mask (BodyMaskParts: feet, legs, forearms from the measured joints,
// placed by the same torso pose as the camera), which the pipeline does not look for things in.

#include <array>
#include <optional>

#include "framework/Body.h"
#include "framework/Module.h"
#include "modules/body/BodyKeys.h"
#include "modules/perception/BodyMaskParts.h"
#include "modules/perception/PerceptionKeys.h"
#include "modules/perception/TorsoPose.h"
#include "perception/vision/VisionPipeline.h"

namespace splkit {

class VisionModule final : public Module {
 public:
  static constexpr const char* kName = "VisionModule";
  static constexpr const char* kDescription =
      "Camera frames to percepts (vision.top, vision.bottom) with the vision pipeline";

  VisionModule();
  void init() override;
  void cycle() override;

  std::uint64_t framesProcessed(CameraId id) const { return processed_[static_cast<std::size_t>(id)]; }
  // The body mask the camera's last processed frame was given (empty without joint angles or a model).
  const vision::BodyMask& bodyMask(CameraId id) const { return masks_[static_cast<std::size_t>(id)]; }

 private:
  void process(CameraId id, const CameraFrame& frame, const SensorFrame* sensors);
  const vision::BodyMask* updateBodyMask(std::size_t c, const vision::CameraModel& camera,
                                         const Eigen::Isometry3d& torsoToRobot, const SensorFrame* sensors);

  Input<SensorFrame> sensors_{this, keys::bodySensors, Need::Optional};
  // Optional: a run without a body (or without BodyCameras) has no frames, and vision writes nothing.
  Input<CameraFrame> topCamera_{this, keys::cameraTop, Need::Optional};
  Input<CameraFrame> bottomCamera_{this, keys::cameraBottom, Need::Optional};
  Output<vision::CameraPercepts> top_{this, keys::visionTop};
  Output<vision::CameraPercepts> bottom_{this, keys::visionBottom};

  Parameter<std::array<int, 2>> topSize_{
      this, "top_size", {640, 480}, "expected top camera image [width, height]"};
  Parameter<std::array<int, 2>> bottomSize_{
      this, "bottom_size", {320, 240}, "expected bottom camera image [width, height]"};
  Parameter<vision::VisionParameters> pipeline_{
      this, "pipeline", {}, "The vision pipeline's tunables (perception/vision/*Parameters)"};
  Parameter<double> standingHeight_{
      this, "standing_height", 0.32, "m; torso height used while no joint angles are known", 0.1, 1.0};
  Parameter<bool> bodyMask_{this, "body_mask", true,
                            "mask the own body (feet, legs, forearms) in the images from the joint angles"};
  Parameter<double> bodyMaskMargin_{
      this, "body_mask_margin", 0.01, "m the body's parts are grown by for the mask", 0.0, 0.1};

  std::optional<TorsoPose> torso_;
  std::optional<BodyMaskParts> bodyParts_;
  std::vector<vision::BodyBox> partBoxes_;
  std::array<vision::BodyMask, 2> masks_;
  std::array<std::optional<vision::VisionPipeline>, 2> pipelines_;
  std::array<std::uint64_t, 2> lastSequence_{};
  std::array<std::uint64_t, 2> processed_{};
  std::array<std::uint64_t, 2> bad_{};
};

}  // namespace splkit
