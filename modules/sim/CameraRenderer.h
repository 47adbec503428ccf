#pragma once

// Camera images of the simulated world: what a robot's top or bottom camera would see from a given
// pose, as YUYV bytes. The carpet and its lines come from a texture of the field looked up through the
// ground plane's homography row by row; goals, the ball (its black and white print, shaded) and robots
// (jersey colours) are ray-cast inside their screen bounds with a depth test; the floor and walls of
// the hall lie beyond the carpet. The carpet's colour and the hall's look follow the imaging settings;
// imaging effects (uneven light, blur, motion blur, exposure, colour temperature, white balance, sensor
// noise; ImagingEffects.h) are applied last and are seeded, so a frame is a pure function of scene, pose,
// settings and seeds.

#include <Eigen/Geometry>
#include <cstdint>
#include <memory>
#include <vector>

#include "field/FieldDescription.h"
#include "perception/vision/CameraModel.h"
#include "perception/vision/Percepts.h"

namespace splkit {

struct RenderBall {
  Eigen::Vector3d centre = Eigen::Vector3d(0, 0, 0.05);       // field frame
  Eigen::Matrix3d orientation = Eigen::Matrix3d::Identity();  // turns the print as the ball rolls
  double radius = 0.05;
};

// A NAO drawn from a few primitives posed by its torso (legs, torso in the jersey colour, arms, head).
struct RenderRobot {
  Eigen::Isometry3d torsoToField = Eigen::Isometry3d::Identity();
  double torsoHeight = 0.33;  // torso origin above the soles when standing (legs are drawn this long)
  vision::JerseyColour jersey = vision::JerseyColour::Blue;
};

struct RenderScene {
  const FieldDescription* field = nullptr;
  std::vector<RenderBall> balls;  // usually one; none is allowed
  std::vector<RenderRobot> robots;
};

// What lies beyond the carpet: today's hall (floor, walls with clutter, ceiling and lamps), its walls
// over-exposed to near white, a dim hall, or walls crowded with seeded bright, dark and coloured
// rectangles (spectators, advertising boards).
enum class RenderBackground : std::uint8_t { Hall, Bright, Dark, Cluttered };

// How the camera images the scene. Every default is the renderer's original look, bit for bit (the
// simulator's determinism digests depend on it); randomImaging (ImagingRandomiser.h) draws all of them.
struct ImagingSettings {
  double exposure = 1.0;              // gain on the light (0.3 dark .. 2 bright)
  double colourTemperature = 5000.0;  // K of the light; the camera's white balance assumes 5000 K
  double noiseSigma = 2.0;            // sensor noise on Y (8-bit levels), half of it on U and V
  double blur = 0.0;                  // 0: sharp; 1: a [1 2 1]/4 blur across rows and columns
  std::uint64_t seed = 1;             // noise seed (mixed with the frame number by the caller)

  // The carpet's green (lines stay white): chroma turned by carpetHueShift rad (+ bluer, - yellower),
  // chroma times carpetSaturation, luminance times carpetBrightness.
  double carpetHueShift = 0.0;    // [-pi, pi]
  double carpetSaturation = 1.0;  // [0, 3]
  double carpetBrightness = 1.0;  // [0.1, 3]
  // Uneven light on the image: a linear gradient (gain 1 +- illuminationGradient at the image's
  // corners along illuminationAngle, rad in the image, 0 = rightwards), vignetting (share of light
  // lost at the corners, quadratic in the radius) and hard shadow bands (shadowBands straight bands
  // placed from lookSeed, each darkening by shadowDepth).
  double illuminationGradient = 0.0;  // [-1, 1]
  double illuminationAngle = 0.0;     // rad
  double vignetting = 0.0;            // [0, 1]
  int shadowBands = 0;                // [0, 8]
  double shadowDepth = 0.0;           // [0, 1]
  // The camera's white-balance error: gains on red and blue on top of the light's colour.
  double whiteBalanceRed = 1.0;   // [0.25, 4]
  double whiteBalanceBlue = 1.0;  // [0.25, 4]
  // Optics: a Gaussian blur of blurSigma px (after `blur`), and motion blur: a smear of
  // motionBlurLength px along motionBlurAngle (rad in the image, 0 = horizontal).
  double blurSigma = 0.0;         // [0, 8] px
  double motionBlurLength = 0.0;  // [0, 100] px
  double motionBlurAngle = 0.0;   // rad
  RenderBackground background = RenderBackground::Hall;
  // Seeds the looks that should hold still from frame to frame (shadow bands, cluttered walls),
  // unlike `seed`, which the caller changes every frame.
  std::uint64_t lookSeed = 1;
};

class CameraRenderer {
 public:
  // Builds the field texture (and anything else that depends on the field only).
  explicit CameraRenderer(const FieldDescription& field);

  // Renders the scene as seen by `camera` (its pose given in the field frame) into `yuyv`, resized to
  // width x height x 2 bytes of the camera's intrinsics. Throws std::invalid_argument on invalid
  // intrinsics or an odd width. Safe to call from several threads at once (the simulator renders the
  // robots' cameras in parallel): all per-frame scratch is local to the call.
  void render(const RenderScene& scene, const vision::CameraModel& camera, const ImagingSettings& imaging,
              std::vector<std::uint8_t>& yuyv) const;

 private:
  struct Impl;
  std::shared_ptr<const Impl> impl_;
};

}  // namespace splkit
