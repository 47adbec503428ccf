#pragma once

// Randomised imaging for rendered frames ("domain randomisation"): every knob of ImagingSettings drawn
// from a range that covers what real RoboCup SPL halls and NAO cameras show, so that vision that passes
// on rendered frames is more likely to pass on a real field. Ranges and where they come from:
// ImagingRandomiser.cpp.

#include <cstdint>

#include "modules/sim/CameraRenderer.h"

namespace splkit {

// Imaging settings drawn from `seed` alone (framework/Random.h: the same bits on every platform). The
// returned `seed` (noise) is `seed` itself and `lookSeed` is derived from it.
ImagingSettings randomImaging(std::uint64_t seed);

}  // namespace splkit
