#pragma once

// The camera's imaging effects on a rendered YUYV image that the renderer's original four (exposure,
// colour temperature, [1 2 1] blur, noise) lack: uneven light (gradient, vignetting, hard shadow bands),
// a Gaussian blur and motion blur. Each is skipped at its default, so default settings leave the bytes
// alone. Internal to the renderer (splkit_sim_render).

#include <cstdint>

#include "modules/sim/CameraRenderer.h"

namespace splkit::render {

// Throws std::invalid_argument naming the first setting outside its range (CameraRenderer.h).
void validateImaging(const ImagingSettings& imaging);

// Whether the gradient, vignetting or shadow bands change anything.
bool hasUnevenLight(const ImagingSettings& imaging);
// The gain of the scene's light at each pixel pair on Y and on chroma about 128.
void applyUnevenLight(std::uint8_t* yuyv, int width, int height, const ImagingSettings& imaging);

// A Gaussian of sigma px (chroma, sampled at half the width, with half of it across).
void gaussianBlur(std::uint8_t* yuyv, int width, int height, double sigma);

// The mean of the image along a segment of `length` px at `angle` rad (0 = along the rows) centred on
// each pixel: what a camera sees while it turns during the exposure. Pixels off the image repeat the
// edge's.
void motionBlur(std::uint8_t* yuyv, int width, int height, double length, double angle);

}  // namespace splkit::render
