// The renderer's randomisable imaging (ImagingSettings beyond exposure, colour temperature, blur and
// noise; randomImaging): defaults keep the original bytes, and each effect changes what it should.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <set>
#include <stdexcept>
#include <vector>

#include "modules/sim/CameraRenderer.h"
#include "modules/sim/ImagingRandomiser.h"
#include "tests/unit/perception/vision/VisionFixture.h"

namespace splkit {
namespace {

// Not `Frame`: a unity batch of this binary meets framework/Memory.h after this file, and its
// splkit::Frame must stay unambiguous.
using RenderedFrame = visiontest::Frame;

std::uint64_t fnv1a(const std::vector<std::uint8_t>& bytes) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (std::uint8_t b : bytes)
    h = (h ^ b) * 0x100000001b3ull;
  return h;
}

CameraRenderer& effectsRenderer() {
  static CameraRenderer renderer(visiontest::standardField());
  return renderer;
}

RenderScene effectsScene() {
  RenderScene scene = visiontest::sceneWithBall({0.3, 0.2});
  scene.robots.push_back(visiontest::standingRobot({1.5, -0.6}, 2.5, vision::JerseyColour::Red));
  return scene;
}

visiontest::View effectsView(vision::Camera camera = vision::Camera::Top, int w = 640, int h = 480) {
  visiontest::View view;
  view.robot = Eigen::Vector3d(-2, 0.3, 0.1);
  view.camera = camera;
  view.width = w, view.height = h;
  return view;
}

RenderedFrame renderWith(const ImagingSettings& im, const visiontest::View& view = effectsView()) {
  return visiontest::render(effectsRenderer(), effectsScene(), view, im);
}

ImagingSettings quiet() {
  ImagingSettings im;
  im.noiseSigma = 0;
  return im;
}

// Mean of a channel (0 Y, 1 U, 2 V) over the pixels where `keep(u, v)`.
template <class Keep>
double meanWhere(const RenderedFrame& f, int channel, Keep keep) {
  const auto view = f.view();
  double sum = 0;
  int n = 0;
  for (int v = 0; v < view.height; ++v)
    for (int u = 0; u < view.width; ++u)
      if (keep(u, v)) {
        sum += channel == 0 ? view.y(u, v) : channel == 1 ? view.cb(u, v) : view.cr(u, v);
        ++n;
      }
  return n > 0 ? sum / n : -1;
}

double channelMean(const RenderedFrame& f, int channel) {
  return meanWhere(f, channel, [](int, int) { return true; });
}

// Sum of |Y differences| between neighbours along the rows (du = 1) or the columns (dv = 1).
double roughness(const RenderedFrame& f, int du, int dv) {
  const auto view = f.view();
  double sum = 0;
  for (int v = dv; v < view.height; ++v)
    for (int u = du; u < view.width; ++u)
      sum += std::abs(view.y(u, v) - view.y(u - du, v - dv));
  return sum;
}

// Recorded on the renderer before these settings existed (commit 54e4d90): the defaults must keep every
// byte, or the simulator's determinism digests change.
TEST(ImagingEffects, DefaultsRenderTheOriginalBytes) {
  ImagingSettings other;  // the original four effects, away from their defaults
  other.exposure = 0.7;
  other.colourTemperature = 3500;
  other.blur = 0.5;
  other.noiseSigma = 4;
  other.seed = 99;
  EXPECT_EQ(fnv1a(renderWith({}).yuyv), 0x17b2645d6bd86b3aull);
  EXPECT_EQ(fnv1a(renderWith({}, effectsView(vision::Camera::Bottom, 320, 240)).yuyv), 0x7c259baaf082d73bull);
  EXPECT_EQ(fnv1a(renderWith(other).yuyv), 0x6ffee62e00100473ull);
}

TEST(ImagingEffects, MotionBlurSmearsAlongItsDirection) {
  const RenderedFrame sharp = renderWith(quiet());
  ImagingSettings im = quiet();
  im.motionBlurLength = 30;
  const RenderedFrame along = renderWith(im);
  im.motionBlurAngle = M_PI / 2;
  const RenderedFrame down = renderWith(im);
  const double rowSharp = roughness(sharp, 1, 0), colSharp = roughness(sharp, 0, 1);
  // Along the rows, vertical edges go soft while horizontal ones keep much more of their contrast.
  EXPECT_LT(roughness(along, 1, 0), 0.4 * rowSharp);
  EXPECT_GT(roughness(along, 0, 1) / colSharp, roughness(along, 1, 0) / rowSharp + 0.2);
  EXPECT_LT(roughness(down, 0, 1), 0.4 * colSharp);
  EXPECT_NEAR(channelMean(along, 0), channelMean(sharp, 0), 1.5);  // the light is kept
}

TEST(ImagingEffects, GaussianBlurSoftensAndKeepsTheLevel) {
  const RenderedFrame sharp = renderWith(quiet());
  ImagingSettings im = quiet();
  im.blurSigma = 2;
  const RenderedFrame soft = renderWith(im);
  EXPECT_LT(roughness(soft, 1, 0), 0.6 * roughness(sharp, 1, 0));
  EXPECT_LT(roughness(soft, 0, 1), 0.6 * roughness(sharp, 0, 1));
  EXPECT_NEAR(channelMean(soft, 0), channelMean(sharp, 0), 1.0);
  EXPECT_NEAR(channelMean(soft, 1), channelMean(sharp, 1), 1.0);
}

TEST(ImagingEffects, CarpetHueSaturationAndBrightness) {
  // A carpet point between lines, and a line point.
  const RenderedFrame plain = renderWith(quiet());
  const auto at = [](const RenderedFrame& f, const Eigen::Vector3d& p, int channel) {
    const auto px = f.fieldCamera.pointToPixel(p);
    EXPECT_TRUE(px && f.fieldCamera.inImage(*px));
    const int u = static_cast<int>(px->x()), v = static_cast<int>(px->y());
    return meanWhere(f, channel, [&](int x, int y) { return std::abs(x - u) <= 2 && std::abs(y - v) <= 2; });
  };
  const Eigen::Vector3d carpet(1.0, 1.3, 0), line(0, 1.2, 0);
  ImagingSettings im = quiet();
  im.carpetHueShift = 0.3;
  const RenderedFrame bluer = renderWith(im);
  im.carpetHueShift = -0.3;
  const RenderedFrame yellower = renderWith(im);
  EXPECT_GT(at(bluer, carpet, 1), at(plain, carpet, 1) + 8);
  // Our green lies near the -U axis: turned towards yellow it gains red (V) and no blue.
  EXPECT_GT(at(yellower, carpet, 2), at(plain, carpet, 2) + 5);
  EXPECT_LT(at(yellower, carpet, 1), at(plain, carpet, 1) + 2);
  EXPECT_LT(at(bluer, carpet, 2), at(plain, carpet, 2) - 5);
  im = quiet();
  im.carpetBrightness = 0.6;
  im.carpetSaturation = 0.5;
  const RenderedFrame dull = renderWith(im);
  EXPECT_LT(at(dull, carpet, 0), 0.7 * at(plain, carpet, 0));
  EXPECT_LT(std::abs(at(dull, carpet, 1) - 128), 0.6 * std::abs(at(plain, carpet, 1) - 128));
  // The lines stay white (what dims is the green blended into a far line's pixels).
  EXPECT_GT(at(dull, line, 0), 0.88 * at(plain, line, 0));
}

TEST(ImagingEffects, BackgroundsChangeWhatIsAboveTheHorizon) {
  const auto aboveHorizon = [](const RenderedFrame& f) {
    return meanWhere(f, 0, [&](int u, int v) { return v < f.fieldCamera.horizonV(u + 0.5) - 10; });
  };
  ImagingSettings im = quiet();
  const double hall = aboveHorizon(renderWith(im));
  im.background = RenderBackground::Bright;
  const double bright = aboveHorizon(renderWith(im));
  im.background = RenderBackground::Dark;
  const double dark = aboveHorizon(renderWith(im));
  ASSERT_GT(hall, 0);
  EXPECT_GT(bright, hall + 30);
  EXPECT_GT(bright, 220);
  EXPECT_LT(dark, 0.4 * hall);
  // Cluttered walls follow the look seed, and the carpet below is untouched.
  im.background = RenderBackground::Cluttered;
  im.lookSeed = 3;
  const RenderedFrame a = renderWith(im), b = renderWith(im);
  im.lookSeed = 4;
  const RenderedFrame c = renderWith(im);
  EXPECT_EQ(a.yuyv, b.yuyv);
  EXPECT_NE(a.yuyv, c.yuyv);
  const RenderedFrame plain = renderWith(quiet());
  const auto below = [](const RenderedFrame& f) {
    return meanWhere(f, 0, [&](int u, int v) { return v > f.fieldCamera.horizonV(u + 0.5) + 60; });
  };
  EXPECT_NEAR(below(a), below(plain), 0.5);
}

TEST(ImagingEffects, WhiteBalanceGainsShiftChroma) {
  const RenderedFrame plain = renderWith(quiet());
  ImagingSettings im = quiet();
  im.whiteBalanceBlue = 1.25;
  const RenderedFrame blue = renderWith(im);
  im.whiteBalanceBlue = 1.0;
  im.whiteBalanceRed = 1.25;
  const RenderedFrame red = renderWith(im);
  EXPECT_GT(channelMean(blue, 1), channelMean(plain, 1) + 3);
  EXPECT_GT(channelMean(red, 2), channelMean(plain, 2) + 3);
}

TEST(ImagingEffects, UnevenLight) {
  const RenderedFrame plain = renderWith(quiet());
  const auto half = [](const RenderedFrame& f, bool right) {
    return meanWhere(f, 0, [&](int u, int) { return (u >= 320) == right; });
  };
  ImagingSettings im = quiet();
  im.illuminationGradient = 0.4;  // brighter to the right
  const RenderedFrame graded = renderWith(im);
  EXPECT_GT(half(graded, true) - half(plain, true), 10);
  EXPECT_LT(half(graded, false) - half(plain, false), -10);
  im = quiet();
  im.vignetting = 0.5;
  const RenderedFrame vignetted = renderWith(im);
  const auto corner = [](const RenderedFrame& f) {
    return meanWhere(f, 0, [](int u, int v) { return u < 40 && v > 440; });
  };
  const auto centre = [](const RenderedFrame& f) {
    return meanWhere(f, 0, [](int u, int v) { return std::abs(u - 320) < 20 && std::abs(v - 240) < 20; });
  };
  EXPECT_LT(corner(vignetted), 0.7 * corner(plain));
  EXPECT_GT(centre(vignetted), 0.95 * centre(plain));
  // Shadow bands darken part of the image, placed by the look seed, not by the noise seed.
  im = quiet();
  im.shadowBands = 2;
  im.shadowDepth = 0.5;
  const RenderedFrame shaded = renderWith(im);
  im.seed = 12345;
  EXPECT_EQ(renderWith(im).yuyv, shaded.yuyv);
  int darker = 0, same = 0;
  for (std::size_t i = 0; i < shaded.yuyv.size(); i += 2) {
    darker += shaded.yuyv[i] < 0.6 * plain.yuyv[i];
    same += shaded.yuyv[i] == plain.yuyv[i];
  }
  EXPECT_GT(darker, 10000);
  EXPECT_GT(same, 10000);
}

TEST(ImagingEffects, RandomImagingIsSeededAndInRange) {
  EXPECT_EQ(renderWith(randomImaging(5)).yuyv, renderWith(randomImaging(5)).yuyv);
  EXPECT_NE(renderWith(randomImaging(5)).yuyv, renderWith(randomImaging(6)).yuyv);
  std::set<int> backgrounds;
  int smeared = 0, shadowed = 0;
  for (std::uint64_t s = 0; s < 300; ++s) {
    const ImagingSettings im = randomImaging(s);
    EXPECT_EQ(im.seed, s);
    EXPECT_GE(im.exposure, 0.45);
    EXPECT_LE(im.exposure, 1.6);
    EXPECT_GE(im.colourTemperature, 3000);
    EXPECT_LE(im.colourTemperature, 7500);
    EXPECT_LE(std::abs(im.carpetHueShift), 0.35);
    EXPECT_LE(im.motionBlurLength, 40);
    backgrounds.insert(static_cast<int>(im.background));
    smeared += im.motionBlurLength >= 20;
    shadowed += im.shadowBands > 0;
  }
  EXPECT_EQ(backgrounds.size(), 4u);
  EXPECT_GT(smeared, 60);
  EXPECT_GT(shadowed, 40);
  // Every draw is a valid setting: rendering it does not throw (a small image, many seeds).
  std::vector<std::uint8_t> out;
  const visiontest::View small = effectsView(vision::Camera::Top, 160, 120);
  for (std::uint64_t s = 0; s < 40; ++s)
    EXPECT_NO_THROW(renderWith(randomImaging(s), small)) << "seed " << s;
}

TEST(ImagingEffects, OutOfRangeSettingsThrow) {
  const auto refused = [](auto change) {
    ImagingSettings im;
    change(im);
    EXPECT_THROW(renderWith(im, effectsView(vision::Camera::Top, 160, 120)), std::invalid_argument);
  };
  refused([](ImagingSettings& im) { im.blurSigma = 9; });
  refused([](ImagingSettings& im) { im.motionBlurLength = -1; });
  refused([](ImagingSettings& im) { im.motionBlurAngle = std::nan(""); });
  refused([](ImagingSettings& im) { im.carpetHueShift = 4; });
  refused([](ImagingSettings& im) { im.carpetBrightness = 0; });
  refused([](ImagingSettings& im) { im.vignetting = 1.5; });
  refused([](ImagingSettings& im) { im.shadowBands = 9; });
  refused([](ImagingSettings& im) { im.whiteBalanceRed = 0.1; });
  refused([](ImagingSettings& im) { im.background = static_cast<RenderBackground>(7); });
}

}  // namespace
}  // namespace splkit
