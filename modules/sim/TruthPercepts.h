#pragma once

// The percepts a camera would deliver, made from the simulator's ground truth: for fast experiments
// (no rendering, no image processing) with the same types and frames as the vision pipeline, so that
// everything downstream runs unchanged. What lies inside the camera's view (in front of it, inside the
// image, nearer than a maximum distance) is reported: balls, the visible part of every straight line,
// the L/T/X junctions of the lines, the centre circle's centre, the penalty marks, the goal posts and
// the other robots, each dropped with a probability and moved by Gaussian noise that grows with the
// distance; pixels are the projections of the noisy points. Occlusion is not modelled.

#include <Eigen/Geometry>
#include <array>
#include <vector>

#include "field/FieldDescription.h"
#include "framework/Fields.h"
#include "framework/Random.h"
#include "perception/vision/CameraModel.h"
#include "perception/vision/CameraMounts.h"
#include "perception/vision/Percepts.h"

namespace splkit {

struct TruthPerceptionParameters {
  std::array<int, 2> topSize{640, 480};  // [width, height] of the images the pixels refer to
  std::array<int, 2> bottomSize{320, 240};
  double maxDistance = 6.0;
  double sigma = 0.01;
  double sigmaPerMetre = 0.02;
  double dropout = 0.0;
  double minLineLength = 0.2;

  const std::array<int, 2>& size(std::size_t camera) const { return camera == 0 ? topSize : bottomSize; }

  // The parameters once, with their ranges (framework/Fields.h); the sizes are checked by TruthPerceiver.
  template <class V>
  void visit(V&& v) const {
    v("top_size", topSize, described("top camera image [width, height] the pixels refer to"));
    v("bottom_size", bottomSize, described("bottom camera image [width, height]"));
    v("max_distance", maxDistance, within(0.1, 50.0, "m from the camera, on the ground; nothing farther"));
    v("sigma", sigma, within(0.0, 5.0, "m, position noise (each axis) next to the robot"));
    v("sigma_per_metre", sigmaPerMetre, within(0.0, 5.0, "m of noise added per metre of distance"));
    v("dropout", dropout, within(0.0, 1.0, "probability that a percept is missing"));
    v("min_line_length", minLineLength, within(0.0, 10.0, "m of a line in view for it to count"));
  }
};

struct TruthRobot {
  Eigen::Isometry3d torsoToField = Eigen::Isometry3d::Identity();
  vision::JerseyColour jersey = vision::JerseyColour::Unknown;
};

// One instant of the truth as a robot's perception sees it.
struct TruthView {
  Eigen::Isometry3d torsoToField = Eigen::Isometry3d::Identity();
  std::array<Eigen::Isometry3d, 2> cameraToField{Eigen::Isometry3d::Identity(),
                                                 Eigen::Isometry3d::Identity()};
  std::vector<Eigen::Vector3d> balls;  // centres, field frame
  std::vector<TruthRobot> robots;      // the others
};

// The robot frame of a torso pose: origin on the ground under the torso, x along its heading.
Eigen::Isometry3d robotToField(const Eigen::Isometry3d& torsoToField);

class TruthPerceiver {
 public:
  // Throws std::invalid_argument on impossible parameters (image sizes, negative noise, dropout
  // outside 0..1).
  TruthPerceiver(const FieldDescription& field, const TruthPerceptionParameters& params);

  // Draws from `random` in a fixed order, so the same view and generator state give the same bits.
  vision::CameraPercepts perceive(vision::Camera camera, const TruthView& view, Random& random) const;
  // The camera model (robot frame) the percepts' pixels come from.
  vision::CameraModel cameraModel(vision::Camera camera, const TruthView& view) const;
  const TruthPerceptionParameters& parameters() const { return params_; }

 private:
  // One camera's view while perceiving: where things project, whether they are seen, and their noise.
  struct Sight;
  void seeBalls(Sight& sight, const TruthView& view, vision::CameraPercepts& out) const;
  void seeLines(Sight& sight, vision::CameraPercepts& out) const;
  void seeJunctions(Sight& sight, vision::CameraPercepts& out) const;
  void seeMarks(Sight& sight, vision::CameraPercepts& out) const;
  void seeGoalPosts(Sight& sight, vision::CameraPercepts& out) const;
  void seeRobots(Sight& sight, const TruthView& view, vision::CameraPercepts& out) const;

  struct Junction {
    vision::IntersectionType type;
    Eigen::Vector2d position;
    Eigen::Vector2d direction;  // unit, field frame
  };

  FieldDescription field_;
  TruthPerceptionParameters params_;
  std::vector<FieldLine> lines_;  // long lines only: the marks' short bars are points, not lines
  std::vector<Junction> junctions_;
  std::vector<Eigen::Vector2d> penaltyMarks_;
  std::vector<Eigen::Vector2d> posts_;
};

}  // namespace splkit
