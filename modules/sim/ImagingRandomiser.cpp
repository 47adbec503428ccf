#include "modules/sim/ImagingRandomiser.h"

#include <cmath>

#include "framework/Random.h"

namespace splkit {

namespace {

// With probability p a value from [lo, hi), else `otherwise`.
double sometimes(Random& rng, double p, double lo, double hi, double otherwise) {
  const bool on = rng.uniform() < p;
  const double x = rng.uniform(lo, hi);  // drawn either way, so later draws do not depend on `on`
  return on ? x : otherwise;
}

}  // namespace

// The ranges, and what they cover (the real images are ../shared/data/real-nao, README.md there; "HULKs"
// is the HULKs segmentation dataset's NAO V6 frames from many venues and years, "HTWK" the RoboCup 2015
// Hefei frames, "rUNSWift" the 2019 bottom-camera frame):
// - exposure 0.45 .. 1.6: the dim 2015 Hefei hall (HTWK: a dark carpet and grey hall) to HULKs' sunlit and
//   over-exposed frames; the vision benchmark's own settings span 0.5 (darkest) .. 1.5 (bright).
// - colour temperature 3000 .. 7500 K: warm hall lamps to daylight through windows (HULKs: artificial,
//   mixed and sun light); white balance gains 0.8 .. 1.25 on red and blue: auto white balance that is
//   off by a tint, as several HULKs frames are (bluish or yellowish carpets and lines).
// - carpet hue +- 0.35 rad (about 20 degrees), saturation 0.55 .. 1.3, brightness 0.6 .. 1.25: carpets
//   from bluish to yellowish green and from faded to deep (the HULKs venues' carpets differ visibly;
//   the HTWK carpet is darker than ours).
// - uneven light: gradients to +- 0.4 and vignetting to 0.45 (NAO frames darken towards the corners and
//   halls are lit from one side); hard shadow bands in a quarter of the frames, darkening by 0.2 .. 0.6
//   (HULKs: hard shadows in sunlit halls).
// - noise sigma 1 .. 6 levels (dim frames are grainy); blur [1 2 1] in half of the frames, a Gaussian of
//   up to 1.5 px in a third (soft focus, JPEG-softened sources).
// - motion blur in a third of the frames, 20 .. 40 px and mostly along the rows (within +- 0.35 rad):
//   the HULKs frames with motion blur (00122, 00136, 00148, 00326) smear the ball and lines by about
//   that much as the head turns; otherwise a slight smear of up to 4 px in any direction.
// - background uniformly one of the hall, over-exposed walls (HULKs: an over-exposed hall), a dark hall
//   (HTWK) and a cluttered one (spectators, boards: HULKs' competition frames).
ImagingSettings randomImaging(std::uint64_t seed) {
  Random rng(streamSeed(seed, 0x1A6E));
  ImagingSettings im;
  im.exposure = std::exp(rng.uniform(std::log(0.45), std::log(1.6)));
  im.colourTemperature = rng.uniform(3000, 7500);
  im.whiteBalanceRed = std::exp(rng.uniform(std::log(0.8), std::log(1.25)));
  im.whiteBalanceBlue = std::exp(rng.uniform(std::log(0.8), std::log(1.25)));
  im.carpetHueShift = rng.uniform(-0.35, 0.35);
  im.carpetSaturation = rng.uniform(0.55, 1.3);
  im.carpetBrightness = rng.uniform(0.6, 1.25);
  im.illuminationGradient = rng.uniform(-0.4, 0.4);
  im.illuminationAngle = rng.uniform(-M_PI, M_PI);
  im.vignetting = rng.uniform(0, 0.45);
  const bool shadows = rng.uniform() < 0.25;
  const int bands = 1 + static_cast<int>(rng.uniform(0, 3));
  const double depth = rng.uniform(0.2, 0.6);
  im.shadowBands = shadows ? bands : 0;
  im.shadowDepth = shadows ? depth : 0;
  im.noiseSigma = rng.uniform(1, 6);
  im.blur = sometimes(rng, 0.5, 0, 1, 0);
  im.blurSigma = sometimes(rng, 0.33, 0.3, 1.5, 0);
  const bool smeared = rng.uniform() < 0.33;
  const double length = rng.uniform(20, 40), rowAngle = rng.uniform(-0.35, 0.35);
  const double slight = rng.uniform(0, 4), anyAngle = rng.uniform(-M_PI, M_PI);
  im.motionBlurLength = smeared ? length : slight;
  im.motionBlurAngle = smeared ? rowAngle : anyAngle;
  im.background = static_cast<RenderBackground>(static_cast<int>(rng.uniform(0, 4)) % 4);
  im.seed = seed;
  im.lookSeed = splitmix64(seed ^ 0x100C5EEDull);
  return im;
}

}  // namespace splkit
