#pragma once

// What the other robots hide from a camera in truth perception: each robot is an upright cylinder (the
// size of a standing NAO, about 0.3 m across and 0.57 m tall), and a point is hidden when the straight
// ray from the camera to it passes through one. Everything is in the robot frame (z up, the ground at
// z = 0). Pure geometry, no randomness.

#include <Eigen/Core>
#include <utility>
#include <vector>

namespace splkit {

class TruthOccluders {
 public:
  // A NAO's shoulders and arms are about 0.3 m across and it stands 0.57 m tall (the same height as
  // robotBox in TruthPercepts.cpp; the RobotDescription's torso and arm widths give the width).
  static constexpr double kRadius = 0.15;
  static constexpr double kHeight = 0.57;

  // `robots`: where the other robots stand (ground, robot frame); `camera`: the camera's centre.
  TruthOccluders(std::vector<Eigen::Vector2d> robots, const Eigen::Vector3d& camera);

  // Whether a robot stands between the camera and `point`. Robot number `ignore` (an index into
  // `robots`, -1 for none) does not count, nor does a robot whose footprint holds the point (the point
  // is on or at that robot: a ball at its feet, its own foot).
  bool hides(const Eigen::Vector3d& point, int ignore = -1) const;

  // The parts [t0, t1] (0 <= t0 < t1 <= 1, in order) of the ground segment from a to b that no robot
  // hides. Sampled every `step` metres, each edge of a hidden part then bisected to a millimetre's
  // fraction; a robot's shadow on the ground is at least its width, so a 0.05 m step misses none.
  std::vector<std::pair<double, double>> visibleParts(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                                                      double step = 0.05) const;

  bool empty() const { return robots_.empty(); }

 private:
  bool hiddenBy(const Eigen::Vector2d& robot, const Eigen::Vector3d& point) const;
  bool groundHidden(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double t) const;

  std::vector<Eigen::Vector2d> robots_;
  Eigen::Vector3d camera_;
};

}  // namespace splkit
