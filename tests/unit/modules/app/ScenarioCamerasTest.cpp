// The scenario's cameras: section: the renderer's imaging keys with their ranges, randomise, and errors
// at file:line.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "framework/Config.h"
#include "modules/app/Scenario.h"

namespace splkit {
namespace {

const std::filesystem::path kCamerasConfig = SPLKIT_CONFIG_DIR;

Scenario camerasScenario(const std::string& name, const std::string& cameras) {
  const auto path = std::filesystem::path(testing::TempDir()) / (name + ".yaml");
  std::ofstream(path, std::ios::binary) << "teams: [{number: 5, robots: [{player: 1, at: [-1, 0, 0]}]}]\n"
                                        << "cameras: " << cameras << "\n";
  return loadScenario(kCamerasConfig, path.string());
}

std::string camerasError(const std::string& name, const std::string& cameras) {
  try {
    camerasScenario(name, cameras);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(ScenarioCameras, ImagingKeysReachTheRenderer) {
  const Scenario s = camerasScenario(
      "cameras_keys",
      "{blur_sigma: 1.5, motion_blur: 30, motion_blur_angle: 0.1, carpet_hue: -0.2, carpet_saturation: 0.7,"
      " carpet_brightness: 0.8, illumination_gradient: 0.3, illumination_angle: 1.0, vignetting: 0.4,"
      " shadow_bands: 2, shadow_depth: 0.5, white_balance_red: 1.1, white_balance_blue: 0.9,"
      " background: cluttered, look_seed: 42}");
  const ImagingSettings& im = s.cameras.imaging;
  EXPECT_DOUBLE_EQ(im.blurSigma, 1.5);
  EXPECT_DOUBLE_EQ(im.motionBlurLength, 30);
  EXPECT_DOUBLE_EQ(im.motionBlurAngle, 0.1);
  EXPECT_DOUBLE_EQ(im.carpetHueShift, -0.2);
  EXPECT_DOUBLE_EQ(im.carpetSaturation, 0.7);
  EXPECT_DOUBLE_EQ(im.carpetBrightness, 0.8);
  EXPECT_DOUBLE_EQ(im.illuminationGradient, 0.3);
  EXPECT_DOUBLE_EQ(im.illuminationAngle, 1.0);
  EXPECT_DOUBLE_EQ(im.vignetting, 0.4);
  EXPECT_EQ(im.shadowBands, 2);
  EXPECT_DOUBLE_EQ(im.shadowDepth, 0.5);
  EXPECT_DOUBLE_EQ(im.whiteBalanceRed, 1.1);
  EXPECT_DOUBLE_EQ(im.whiteBalanceBlue, 0.9);
  EXPECT_EQ(im.background, RenderBackground::Cluttered);
  EXPECT_EQ(im.lookSeed, 42u);
  EXPECT_FALSE(s.cameras.randomise);
}

TEST(ScenarioCameras, DefaultsAreTheRenderersAndRandomiseIsOff) {
  const Scenario s = camerasScenario("cameras_none", "{top: [640, 480]}");
  const ImagingSettings d;
  EXPECT_EQ(s.cameras.imaging.background, d.background);
  EXPECT_EQ(s.cameras.imaging.motionBlurLength, d.motionBlurLength);
  EXPECT_EQ(s.cameras.imaging.carpetHueShift, d.carpetHueShift);
  EXPECT_FALSE(s.cameras.randomise);
  const Scenario r = camerasScenario("cameras_random", "{randomise: true, randomise_seed: 9}");
  EXPECT_TRUE(r.cameras.randomise);
  EXPECT_EQ(r.cameras.randomiseSeed, 9u);
}

TEST(ScenarioCameras, BadValuesAreRefusedAtTheirLine) {
  for (const auto& [name, cameras, what] : {
           std::tuple<std::string, std::string, std::string>{"cam_sigma", "{blur_sigma: 9}", "out of range"},
           {"cam_motion", "{motion_blur: -1}", "out of range"},
           {"cam_hue", "{carpet_hue: 4}", "out of range"},
           {"cam_bands", "{shadow_bands: 1.5}", "shadow_bands"},
           {"cam_wb", "{white_balance_blue: 0}", "out of range"},
           {"cam_background", "{background: stadium}", "stadium"},
           {"cam_random", "{randomise: maybe}", "randomise"},
           {"cam_seed_alone", "{randomise_seed: 3}", "randomise: true"},
           {"cam_unknown", "{motion_blurr: 3}", "motion_blurr"},
       }) {
    const std::string error = camerasError(name, cameras);
    EXPECT_NE(error.find(name + ".yaml:2"), std::string::npos) << name << ": " << error;
    EXPECT_NE(error.find(what), std::string::npos) << name << ": " << error;
  }
}

}  // namespace
}  // namespace splkit
