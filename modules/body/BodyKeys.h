#pragma once

// The memory keys of the body, with their types.

#include "framework/Body.h"
#include "framework/KeyName.h"

namespace splkit::keys {

inline constexpr KeyName<SensorFrame> bodySensors{"body.sensors"};  // this cycle's sensor frame

}  // namespace splkit::keys
