#pragma once

// The renderer's colour tables and what the imaging settings make of them: the carpet's palette (a
// texel's Y to its packed colour) with the carpet's hue, saturation and brightness, and the hall's
// colours and wall-panel heights for each background. Internal to the renderer (splkit_sim_render).

#include <array>
#include <cstdint>
#include <vector>

#include "modules/sim/CameraRenderer.h"

namespace splkit::render {

// Texels hold [Y, U, Y, V] so that an even pixel takes the low half (Y U) and an odd pixel the high half
// (Y V) of the same word: the image is written directly in YUYV order, U sampled at the pair's left
// pixel and V at its right one.
using Texel = std::uint32_t;

Texel packYuv(int y, int u, int v);
Texel packRgb(int r, int g, int b);

// The hall's colours by code: 64 floor tiles, then the fixed colours, then the wall panels.
enum HallCode : int { kSeam = 64, kLamp, kCeiling, kSkirting, kBeam, kWall, kPanels };
inline constexpr int kPanelsPerWall = 40;
inline constexpr int kHallColours = kPanels + 4 * kPanelsPerWall;

// The carpet's base colours: its green (YUV) and the lines' luminance.
struct CarpetColours {
  int gy = 0, gu = 128, gv = 128;
  double lineY = 232;
};

using CarpetPalette = std::array<Texel, 256>;

// Chroma of a texel from its Y (the share of line white in a blend of green and white), the green part
// recoloured by the settings' carpet hue, saturation and brightness. With their defaults this is the
// renderer's original palette.
CarpetPalette carpetPalette(const CarpetColours& carpet, const ImagingSettings& imaging);
bool carpetIsDefault(const ImagingSettings& imaging);

// The hall's colours (by HallCode) and each wall panel's top (m) as the background shows them.
struct HallLook {
  std::vector<Texel> colours;
  std::vector<float> panelTops;
};

// From the hall's own look, the look of `background` (Cluttered seeded by lookSeed).
HallLook hallLook(const HallLook& hall, RenderBackground background, std::uint64_t lookSeed);

}  // namespace splkit::render
