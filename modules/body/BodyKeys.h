#pragma once

// The memory keys of the body, with their types.

#include "framework/Body.h"
#include "framework/KeyName.h"

namespace splkit::keys {

inline constexpr KeyName<SensorFrame> bodySensors{"body.sensors"};  // this cycle's sensor frame
// Each camera's newest frame, written by BodyCameras when the body took a new one.
inline constexpr KeyName<CameraFrame> cameraTop{"body.camera_top"};
inline constexpr KeyName<CameraFrame> cameraBottom{"body.camera_bottom"};

}  // namespace splkit::keys
