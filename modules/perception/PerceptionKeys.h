#pragma once

// The memory keys perception publishes. Vision (camera mode) and truth perception write the same keys
// with the same types, so everything downstream is the same in both modes.

namespace splkit {

inline constexpr const char* kVisionTopKey = "vision.top";        // vision::CameraPercepts
inline constexpr const char* kVisionBottomKey = "vision.bottom";  // vision::CameraPercepts

}  // namespace splkit
