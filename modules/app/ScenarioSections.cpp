#include "modules/app/ScenarioSections.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>

namespace splkit {

namespace {

void parseLink(const ConfigNode& node, LinkOptions& l) {
  auto p = [&](const char* key, double& v) {
    if (node.has(key)) v = node[key].asInRange<double>(0.0, 1.0);
  };
  auto sec = [&](const char* key, double& v) {
    if (node.has(key)) v = node[key].asInRange<double>(0.0, 60.0);
  };
  p("loss", l.loss);
  p("duplicate", l.duplicate);
  p("reorder", l.reorder);
  p("corrupt", l.corrupt);
  sec("delay", l.delay);
  sec("jitter", l.jitter);
  sec("reorder_delay", l.reorderDelay);
}

}  // namespace

void parseSensorsSection(const ConfigNode& n, SensorNoise& noise) {
  n.checkKeys({"joint_rad", "gyro_rad_per_s", "gyro_bias_rad_per_s", "accel_m_per_s2", "accel_bias_m_per_s2",
               "torso_angle_rad", "fsr_kg", "sonar_m"});
  auto sigma = [&](const char* key, double& value) {
    if (n.has(key)) value = n[key].asInRange<double>(0.0, 10.0);
  };
  sigma("joint_rad", noise.jointRad);
  sigma("gyro_rad_per_s", noise.gyroRadPerS);
  sigma("gyro_bias_rad_per_s", noise.gyroBiasRadPerS);
  sigma("accel_m_per_s2", noise.accelMPerS2);
  sigma("accel_bias_m_per_s2", noise.accelBiasMPerS2);
  sigma("torso_angle_rad", noise.torsoAngleRad);
  sigma("fsr_kg", noise.fsrKg);
  sigma("sonar_m", noise.sonarM);
}

void parseKinematicSection(const ConfigNode& k, KinematicOptions& o) {
  k.checkKeys({"velocity_noise", "slip", "max_velocity", "get_up_seconds"});
  if (k.has("velocity_noise")) o.velocityNoise = k["velocity_noise"].asInRange<double>(0.0, 1.0);
  if (k.has("slip")) o.slip = k["slip"].asInRange<double>(0.0, 0.9);
  if (k.has("max_velocity")) {
    o.maxVelocity = scenarioNumbers<3>(k["max_velocity"], "[vx, vy, vtheta]");
    if (!(o.maxVelocity.array() > 0.0).all()) k["max_velocity"].fail("speeds are > 0");
  }
  if (k.has("get_up_seconds")) o.getUpSeconds = k["get_up_seconds"].asInRange<double>(0.0, 60.0);
}

void parseNetworkSection(const ConfigNode& n, LinkOptions& network, LinkOptions& gameController) {
  n.checkKeys(
      {"loss", "delay", "jitter", "duplicate", "reorder", "reorder_delay", "corrupt", "gamecontroller"});
  parseLink(n, network);
  // The GameController's broadcast travels the same air unless the scenario says otherwise, but is not
  // corrupted by default: it carries no checksum of its own, and on a real link UDP's checksum and the
  // radio's drop damaged frames (team packets keep the corruption to test their CRC).
  gameController = network;
  gameController.corrupt = 0.0;
  if (n.has("gamecontroller")) {
    const ConfigNode g = n["gamecontroller"];
    g.checkKeys({"loss", "delay", "jitter", "duplicate", "reorder", "reorder_delay", "corrupt"});
    parseLink(g, gameController);
  }
}

namespace {

// The renderer's randomisable imaging keys (ImagingSettings in modules/sim/CameraRenderer.h), with the
// renderer's ranges.
void parseCameraLooks(const ConfigNode& c, ImagingSettings& im) {
  auto number = [&](const char* key, double& value, double lo, double hi) {
    if (c.has(key)) value = c[key].asInRange<double>(lo, hi);
  };
  number("blur_sigma", im.blurSigma, 0.0, 8.0);
  number("motion_blur", im.motionBlurLength, 0.0, 100.0);
  number("motion_blur_angle", im.motionBlurAngle, -M_PI, M_PI);
  number("carpet_hue", im.carpetHueShift, -M_PI, M_PI);
  number("carpet_saturation", im.carpetSaturation, 0.0, 3.0);
  number("carpet_brightness", im.carpetBrightness, 0.1, 3.0);
  number("illumination_gradient", im.illuminationGradient, -1.0, 1.0);
  number("illumination_angle", im.illuminationAngle, -M_PI, M_PI);
  number("vignetting", im.vignetting, 0.0, 1.0);
  number("shadow_depth", im.shadowDepth, 0.0, 1.0);
  number("white_balance_red", im.whiteBalanceRed, 0.25, 4.0);
  number("white_balance_blue", im.whiteBalanceBlue, 0.25, 4.0);
  if (c.has("shadow_bands")) im.shadowBands = c["shadow_bands"].asInRange<int>(0, 8);
  if (c.has("look_seed")) im.lookSeed = c["look_seed"].asInRange<std::uint64_t>(0, ~std::uint64_t{0});
  if (c.has("background")) {
    const std::string b = c["background"].as<std::string>();
    if (b == "hall") {
      im.background = RenderBackground::Hall;
    } else if (b == "bright") {
      im.background = RenderBackground::Bright;
    } else if (b == "dark") {
      im.background = RenderBackground::Dark;
    } else if (b == "cluttered") {
      im.background = RenderBackground::Cluttered;
    } else {
      c["background"].fail("background is hall, bright, dark or cluttered, not '" + b + "'");
    }
  }
}

}  // namespace

void parseCamerasSection(const ConfigNode& c, SimCameraSettings& cameras) {
  c.checkKeys({"top",
               "bottom",
               "exposure",
               "colour_temperature",
               "noise",
               "blur",
               "blur_sigma",
               "motion_blur",
               "motion_blur_angle",
               "carpet_hue",
               "carpet_saturation",
               "carpet_brightness",
               "illumination_gradient",
               "illumination_angle",
               "vignetting",
               "shadow_bands",
               "shadow_depth",
               "white_balance_red",
               "white_balance_blue",
               "background",
               "look_seed",
               "randomise",
               "randomise_seed"});
  for (std::size_t i = 0; i < 2; ++i) {
    const char* key = i == 0 ? "top" : "bottom";
    if (!c.has(key)) continue;
    if (!c[key].isSequence() || c[key].elements().size() != 2) c[key].fail("expected [width, height]");
    const int w = c[key].elements()[0].asInRange<int>(1, 4096),
              h = c[key].elements()[1].asInRange<int>(1, 4096);
    // The NAO's camera modes (4:3, so the lens's field of view maps onto the image unchanged).
    const bool known =
        (w == 160 && h == 120) || (w == 320 && h == 240) || (w == 640 && h == 480) || (w == 1280 && h == 960);
    if (!known) c[key].fail("a camera image is 160x120, 320x240, 640x480 or 1280x960");
    cameras.width[i] = w;
    cameras.height[i] = h;
  }
  if (c.has("exposure")) cameras.imaging.exposure = c["exposure"].asInRange<double>(0.05, 10.0);
  if (c.has("colour_temperature"))
    cameras.imaging.colourTemperature = c["colour_temperature"].asInRange<double>(1500.0, 15000.0);
  if (c.has("noise")) cameras.imaging.noiseSigma = c["noise"].asInRange<double>(0.0, 100.0);
  if (c.has("blur")) cameras.imaging.blur = c["blur"].asInRange<double>(0.0, 1.0);
  parseCameraLooks(c, cameras.imaging);
  if (c.has("randomise")) cameras.randomise = c["randomise"].as<bool>();
  if (c.has("randomise_seed")) {
    if (!cameras.randomise) c["randomise_seed"].fail("randomise_seed needs randomise: true");
    cameras.randomiseSeed = c["randomise_seed"].asInRange<std::uint64_t>(0, ~std::uint64_t{0});
  }
}

void parsePicturesSection(const ConfigNode& p, std::size_t robotCount, std::vector<int>& localisation) {
  if (!p.isMap()) p.fail("pictures is a map, such as {localisation: [1]}");
  p.checkKeys({"localisation"});
  if (!p.has("localisation")) return;
  const ConfigNode list = p["localisation"];
  if (!list.isSequence()) list.fail("pictures.localisation lists robots, such as [1, 2]");
  for (const ConfigNode& e : list.elements()) {
    const int r = e.as<int>();
    if (r < 1 || static_cast<std::size_t>(r) > robotCount)
      e.fail("robot " + std::to_string(r) + " does not exist (the scenario has " +
             std::to_string(robotCount) + ", numbered from 1)");
    if (std::find(localisation.begin(), localisation.end(), r - 1) != localisation.end())
      e.fail("robot " + std::to_string(r) + " is listed twice");
    localisation.push_back(r - 1);
  }
}

}  // namespace splkit
