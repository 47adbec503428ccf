#pragma once

// The cameras' way into memory: in the perception thread, the body's newest frame of each camera
// (Body::camera) written to body.camera_top and body.camera_bottom, each only when it is new (its
// sequence number changed), so a reader sees a key's sequence move once per frame taken. The pixels are
// shared (CameraFrame::pixels), never copied. Like BodySensors it needs a body: init throws without one.

#include <array>
#include <cstdint>

#include "framework/Body.h"
#include "framework/Module.h"
#include "modules/body/BodyKeys.h"

namespace splkit {

class BodyCameras final : public Module {
 public:
  static constexpr const char* kName = "BodyCameras";
  static constexpr const char* kDescription =
      "Publishes each camera's new frame as body.camera_top / body.camera_bottom (perception thread)";

  BodyCameras();
  void init() override;
  void cycle() override;

 private:
  Output<CameraFrame> top_{this, keys::cameraTop};
  Output<CameraFrame> bottom_{this, keys::cameraBottom};
  std::array<std::uint64_t, 2> lastSequence_{};
  std::array<bool, 2> written_{};
};

}  // namespace splkit
