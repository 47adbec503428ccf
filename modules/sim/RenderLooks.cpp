#include "modules/sim/RenderLooks.h"

#include <algorithm>
#include <cmath>

#include "framework/Random.h"
#include "perception/vision/Yuyv.h"

namespace splkit::render {

Texel packYuv(int y, int u, int v) {
  auto c = [](int x) { return static_cast<std::uint32_t>(std::clamp(x, 0, 255)); };
  return c(y) | c(u) << 8 | c(y) << 16 | c(v) << 24;
}

Texel packRgb(int r, int g, int b) {
  int y, u, v;
  vision::bgrToYuv(b, g, r, y, u, v);
  return packYuv(y, u, v);
}

bool carpetIsDefault(const ImagingSettings& im) {
  return im.carpetHueShift == 0.0 && im.carpetSaturation == 1.0 && im.carpetBrightness == 1.0;
}

CarpetPalette carpetPalette(const CarpetColours& carpet, const ImagingSettings& im) {
  // The green's chroma turned and scaled about grey (128); with the defaults gu, gv stay the integers.
  const double du = carpet.gu - 128.0, dv = carpet.gv - 128.0;
  const double cs = std::cos(im.carpetHueShift), sn = std::sin(im.carpetHueShift);
  const double gu = carpetIsDefault(im) ? carpet.gu : 128.0 + im.carpetSaturation * (cs * du - sn * dv);
  const double gv = carpetIsDefault(im) ? carpet.gv : 128.0 + im.carpetSaturation * (sn * du + cs * dv);
  CarpetPalette p{};
  for (int y = 0; y < 256; ++y) {
    const double c = std::clamp((y - (carpet.gy + 4.0)) / (carpet.lineY - 4.0 - carpet.gy), 0.0, 1.0);
    // Luminance: the green share dimmed or brightened, the white share kept.
    const int yOut = im.carpetBrightness == 1.0
                         ? y
                         : static_cast<int>(std::lround(y * (c + (1 - c) * im.carpetBrightness)));
    p[static_cast<std::size_t>(y)] = packYuv(yOut, static_cast<int>(std::lround(gu + c * (128 - gu))),
                                             static_cast<int>(std::lround(gv + c * (128 - gv))));
  }
  return p;
}

namespace {

struct Yuv {
  int y, u, v;
};

Yuv unpack(Texel t) {
  return {static_cast<int>(t & 255), static_cast<int>((t >> 8) & 255), static_cast<int>(t >> 24)};
}

// Towards white (k < 1 keeps that share of the distance to white and of the chroma): over-exposure.
Texel washedOut(Texel t, double k) {
  const Yuv c = unpack(t);
  return packYuv(static_cast<int>(std::lround(255 - (255 - c.y) * k)),
                 static_cast<int>(std::lround(128 + (c.u - 128) * k)),
                 static_cast<int>(std::lround(128 + (c.v - 128) * k)));
}

Texel dimmed(Texel t, double k) {
  const Yuv c = unpack(t);
  return packYuv(static_cast<int>(std::lround(4 + c.y * k)),
                 static_cast<int>(std::lround(128 + (c.u - 128) * k)),
                 static_cast<int>(std::lround(128 + (c.v - 128) * k)));
}

// A crowd's and a hall's rectangles: white boards and shirts, dark clothes and gaps, and saturated
// advertising and team colours (any hue).
Texel clutterColour(Random& rng) {
  const double kind = rng.uniform();
  if (kind < 0.3) {
    const int g = static_cast<int>(rng.uniform(205, 255));
    return packRgb(g, g, static_cast<int>(g - rng.uniform(0, 15)));
  }
  if (kind < 0.55) {
    const int g = static_cast<int>(rng.uniform(8, 50));
    return packRgb(g, g, g + static_cast<int>(rng.uniform(0, 10)));
  }
  // HSV with saturation 0.5..1 and value 0.45..1.
  const double h = rng.uniform(0, 6), s = rng.uniform(0.5, 1.0), v = rng.uniform(0.45, 1.0) * 255;
  const double f = h - std::floor(h), p = v * (1 - s), q = v * (1 - s * f), t = v * (1 - s * (1 - f));
  double r = v, g = t, b = p;
  switch (static_cast<int>(h) % 6) {
    case 1:
      r = q, g = v, b = p;
      break;
    case 2:
      r = p, g = v, b = t;
      break;
    case 3:
      r = p, g = q, b = v;
      break;
    case 4:
      r = t, g = p, b = v;
      break;
    case 5:
      r = v, g = p, b = q;
      break;
    default:
      break;
  }
  return packRgb(static_cast<int>(r), static_cast<int>(g), static_cast<int>(b));
}

}  // namespace

HallLook hallLook(const HallLook& hall, RenderBackground background, std::uint64_t lookSeed) {
  HallLook out = hall;
  switch (background) {
    case RenderBackground::Hall:
      break;
    case RenderBackground::Bright:
      // Over-exposed walls, ceiling and panels (real halls with windows or strong lamps clip to white
      // above the carpet); the hall's floor, lit less, keeps more of its colour.
      for (int i = 0; i < kHallColours; ++i)
        out.colours[static_cast<std::size_t>(i)] =
            washedOut(hall.colours[static_cast<std::size_t>(i)], i <= kSeam       ? 0.55
                                                                 : i == kSkirting ? 0.4
                                                                                  : 0.1);
      break;
    case RenderBackground::Dark:
      // A dim hall: everything beyond the carpet at a fifth of its light, the lamps still bright.
      for (int i = 0; i < kHallColours; ++i)
        if (i != kLamp)
          out.colours[static_cast<std::size_t>(i)] = dimmed(hall.colours[static_cast<std::size_t>(i)], 0.2);
      break;
    case RenderBackground::Cluttered: {
      // Every panel recoloured and resized from the look seed: people standing (to 1.9 m), boards,
      // stands rising to 3 m; the wall behind them a seeded grey.
      Random rng(streamSeed(lookSeed, 0xC1u));
      const int wall = static_cast<int>(rng.uniform(60, 230));
      out.colours[kWall] = packRgb(wall, wall, wall - 8);
      for (int i = 0; i < 4 * kPanelsPerWall; ++i) {
        out.colours[static_cast<std::size_t>(kPanels + i)] = clutterColour(rng);
        out.panelTops[static_cast<std::size_t>(i)] = static_cast<float>(rng.uniform(0.3, 3.0));
      }
      break;
    }
  }
  return out;
}

}  // namespace splkit::render
