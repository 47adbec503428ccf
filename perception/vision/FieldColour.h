#pragma once

// Adaptive colour classes for one image (SPEC 2): the field's green is found from a chroma histogram of
// the image below the horizon rather than from fixed thresholds, and white and black are judged against
// the field's brightness, so that the classes follow exposure and colour temperature.

#include <cstdint>
#include <optional>

#include "framework/Fields.h"
#include "perception/vision/CameraModel.h"
#include "perception/vision/Yuyv.h"

namespace splkit::vision {

struct FieldColourParameters {
  int sampleStep = 8;       // sample every n-th pixel in both directions for the histogram
  int minChromaRadius = 5;  // green accepts chroma within at least this distance of the peak
  int maxChromaRadius = 30;
  double smoothing = 0.3;        // weight of this frame's estimate against the previous one (0..1]
  int whiteMargin = 40;          // white is at most this much brighter than the field's mean Y
  int whiteMaxChroma = 40;       // |U-uWhite| + |V-vWhite| at most
  int minWhiteMargin = 14;       // white is at least this much brighter than the field's mean Y
  double whiteFraction = 0.45;   // ...or this share of the field's mean Y when that is less (dark)
  int minWhiteSamples = 6;       // bright neutral samples needed to measure the white point
  int maxWhiteCast = 90;         // |U-128| + |V-128| of a plausible white point at most
  int blackMargin = 50;          // black is this much darker than the field's mean Y (or half of it)
  int minGreenChroma = 10;       // the peak's (128-U) + (128-V) at least: grey is not a field
  double minPeakFraction = 0.1;  // the green peak holds at least this share of the samples
  int yMargin = 6;               // added below and above the green samples' Y range

  // The tunables once, with their ranges (framework/Fields.h).
  template <class V>
  void visit(V&& v) const {
    v("sample_step", sampleStep, within(1, 64, "px; every n-th pixel both ways enters the histogram"));
    v("min_chroma_radius", minChromaRadius,
      within(0, 255, "green accepts chroma at least this near the peak"));
    v("max_chroma_radius", maxChromaRadius, within(0, 255, "... and at most this far from it"));
    v("smoothing", smoothing, within(0.01, 1.0, "weight of this frame's estimate against the previous"));
    v("white_margin", whiteMargin, within(0, 255, "white is at most this much brighter than the field"));
    v("white_max_chroma", whiteMaxChroma, within(0, 255, "|U-uWhite| + |V-vWhite| of white at most"));
    v("min_white_margin", minWhiteMargin,
      within(0, 255, "white is at least this much brighter than the field"));
    v("white_fraction", whiteFraction, within(0.0, 1.0, "... or this share of the field's Y when less"));
    v("min_white_samples", minWhiteSamples, within(1, 100000, "bright neutral samples to measure white"));
    v("max_white_cast", maxWhiteCast, within(0, 255, "|U-128| + |V-128| of a plausible white at most"));
    v("black_margin", blackMargin, within(0, 255, "black is this much darker than the field (or half)"));
    v("min_green_chroma", minGreenChroma, within(0, 255, "the peak's (128-U) + (128-V) at least"));
    v("min_peak_fraction", minPeakFraction, within(0.0, 1.0, "share of the samples the green peak holds"));
    v("y_margin", yMargin, within(0, 255, "added below and above the green samples' Y range"));
  }
};

struct FieldColour {
  bool valid = false;  // a green peak was found
  int uPeak = 128, vPeak = 128, chromaRadius = 0;
  int yMin = 0, yMax = 255, yMean = 0;
  int whiteY = 255, whiteMaxChroma = 0, blackY = 0;
  // The white point: the chroma of white under this frame's light (not neutral under a colour cast),
  // and the Y of the white samples it came from (0 when none were seen).
  int uWhite = 128, vWhite = 128, yWhite = 0;

  bool isGreen(int y, int u, int v) const {
    const int du = u - uPeak, dv = v - vPeak;
    return valid && y >= yMin && y <= yMax && du * du + dv * dv <= chromaRadius * chromaRadius;
  }
  bool isWhite(int y, int u, int v) const {
    const int du = u - uWhite, dv = v - vWhite;
    return y >= whiteY && (du < 0 ? -du : du) + (dv < 0 ? -dv : dv) <= whiteMaxChroma;
  }
  bool isBlack(int y, int /*u*/, int /*v*/) const { return y <= blackY; }

  template <class V>
  void visit(V&& v) const {
    v("valid", valid), v("uPeak", uPeak), v("vPeak", vPeak), v("chromaRadius", chromaRadius);
    v("yMin", yMin), v("yMax", yMax), v("yMean", yMean), v("whiteY", whiteY), v("blackY", blackY);
    v("uWhite", uWhite), v("vWhite", vWhite), v("yWhite", yWhite);
  }
};

// Estimates the classes from the image; `previous` (the last frame's estimate of the same camera)
// smooths them over frames. The camera tells which rows lie below the horizon; without one (null: no
// pose known, e.g. an image from a file) the whole image is sampled, its lower rows weighing more.
// An empty image or an odd width is an ImageError, bad parameters std::invalid_argument; an image
// without field (or too small to tell) gives valid = false.
FieldColour estimateFieldColour(const YuyvView& image, const CameraModel* camera,
                                const FieldColourParameters& params, const FieldColour* previous = nullptr);
FieldColour estimateFieldColour(const YuyvView& image, const CameraModel& camera,
                                const FieldColourParameters& params, const FieldColour* previous = nullptr);

}  // namespace splkit::vision
