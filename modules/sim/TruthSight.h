#pragma once

// One camera's view while TruthPerceiver perceives (private to TruthPercepts.cpp and
// TruthFalsePoints.cpp): where things project, whether they are in view or hidden, whether they are
// missed, and their noise, tilt error, covariance and confidence.

#include <optional>
#include <utility>
#include <vector>

#include "modules/sim/TruthOcclusion.h"
#include "modules/sim/TruthPercepts.h"
#include "modules/sim/TruthTilt.h"

namespace splkit {

struct TruthPerceiver::Sight {
  const vision::CameraModel& model;
  const TruthPerceptionParameters& params;
  Random& random;
  Eigen::Isometry3d fieldToRobot;
  Eigen::Isometry3d robotToCamera;
  Eigen::Vector2d cameraGround;
  // The realistic options; all idle by default.
  std::optional<TruthOccluders> occluders = std::nullopt;  // with occlusion
  bool tilted = false;                                     // with tilt_sigma > 0
  TruthTilt tilt = {};
  std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> linesInView = {};  // where false points go

  Eigen::Vector3d toRobot(const Eigen::Vector2d& field, double z = 0.0) const {
    return Eigen::Vector3d(fieldToRobot * Eigen::Vector3d(field.x(), field.y(), z));
  }
  // In view: in front, inside the image, below the horizon, near enough.
  std::optional<Eigen::Vector2d> visible(const Eigen::Vector3d& p) const {
    if ((p.head<2>() - cameraGround).norm() > params.maxDistance) return std::nullopt;
    const auto px = model.pointToPixel(p);
    if (!px || !model.inImage(*px) || px->y() < model.horizonV(px->x())) return std::nullopt;
    return px;
  }
  bool hidden(const Eigen::Vector3d& p, int ignore = -1) const {
    return occluders && occluders->hides(p, ignore);
  }
  // One uniform draw per percept in view, as before the distance term existed.
  bool missed(double distance) { return random.uniform() < params.missProbability(distance); }
  double sigmaAt(const Eigen::Vector2d& p) const { return params.sigma + params.sigmaPerMetre * p.norm(); }
  double confidenceAt(double distance) const { return 1.0 / (1.0 + params.confidencePerMetre * distance); }
  Eigen::Vector2d noisy(const Eigen::Vector2d& p) {
    const double s = sigmaAt(p);
    const double dx = random.normal(0.0, s), dy = random.normal(0.0, s);
    return Eigen::Vector2d(p.x() + dx, p.y() + dy);
  }
  // Where the pipeline would report a (noisy) point at height z: moved by the frame's tilt error;
  // nothing where the tilted ray no longer comes down to the ground.
  std::optional<Eigen::Vector2d> placed(const Eigen::Vector2d& p, double z = 0.0) const {
    if (!tilted) return p;
    return tilt.apply(model.position(), Eigen::Vector3d(p.x(), p.y(), z));
  }
  Eigen::Matrix2d covariance(const Eigen::Vector2d& p, double z = 0.0) const {
    const double s = sigmaAt(p);
    Eigen::Matrix2d c = Eigen::Matrix2d::Identity() * std::max(s * s, 1e-8);
    if (tilted)
      c += TruthTilt::covariance(model.position(), Eigen::Vector3d(p.x(), p.y(), z), params.tiltSigma);
    return c;
  }
  // The noisy point's pixel; the true one where the noise pushed it behind the camera. Pixels are what
  // the image shows, so the tilt error does not move them.
  Eigen::Vector2d pixelOf(const Eigen::Vector2d& p, double z, const Eigen::Vector2d& fallback) const {
    const auto px = model.pointToPixel(Eigen::Vector3d(p.x(), p.y(), z));
    return px ? *px : fallback;
  }
};

}  // namespace splkit
