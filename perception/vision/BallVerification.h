#pragma once

// The check of one ball candidate (BallVerification.cpp), shared by BallDetector, which verifies the
// seeds it finds, and BallTracker, which refines a tracked ball with it. Internal to perception/vision.

#include <optional>

#include "perception/vision/BallDetector.h"

namespace splkit::vision::detail {

inline bool greenAt(const YuyvView& im, const FieldColour& c, int u, int v) {
  const YuyvPixel p = im.pixel(u, v);
  return c.isGreen(p.y, p.u, p.v);
}

// The expected image radius of a ball whose centre is seen at `pixel`; 0 when no ball on the ground can be
// seen there (above the horizon of the ball-centre plane, or too far).
inline double expectedRadius(const CameraModel& camera, const Eigen::Vector2d& pixel, double radius,
                             double maxDistance) {
  const auto g = camera.pixelToGround(pixel, radius, maxDistance);
  if (!g) return 0.0;
  return camera.sphereRadiusPixels(*g, radius);
}

// Checks whether a ball is seen around `seed` (a pixel believed to lie on it, where a ball would have
// about `seedRadius` pixels) and measures it.
std::optional<BallPercept> verifyBall(const YuyvView& im, const CameraModel& camera,
                                      const FieldColour& colour, const BallParameters& params,
                                      const Eigen::Vector2d& seed, double seedRadius);

}  // namespace splkit::vision::detail
