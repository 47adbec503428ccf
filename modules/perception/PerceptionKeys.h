#pragma once

// The memory keys perception publishes. Vision (camera mode) and truth perception write the same keys
// with the same types, so everything downstream is the same in both modes.

#include "framework/KeyName.h"
#include "perception/vision/Percepts.h"

namespace splkit::keys {

inline constexpr KeyName<vision::CameraPercepts> visionTop{"vision.top"};
inline constexpr KeyName<vision::CameraPercepts> visionBottom{"vision.bottom"};

}  // namespace splkit::keys
