#pragma once

// The percepts a camera would deliver, made from the simulator's ground truth: for fast experiments
// (no rendering, no image processing) with the same types and frames as the vision pipeline, so that
// everything downstream runs unchanged. What lies inside the camera's view (in front of it, inside the
// image, nearer than a maximum distance) is reported: balls, the visible part of every straight line,
// the L/T/X junctions of the lines, the centre circle's centre, the penalty marks, the goal posts and
// the other robots, each dropped with a probability and moved by Gaussian noise that grows with the
// distance; pixels are the projections of the noisy points. Optionally (every option off by default,
// which keeps the percepts of before they existed bit for bit) like a real camera: other robots hide
// what lies behind them (TruthOcclusion.h), misses grow with distance, one camera tilt error per frame
// moves every ground percept of the frame (TruthTilt.h), false points appear, and confidences fall
// with distance.

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <optional>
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
  // Like a real camera (docs/simulator.md, "Truth perception", gives a realistic preset):
  bool occlusion = false;           // other robots hide the percepts behind them
  double missPerMetre = 0.0;        // miss probability dropout + missPerMetre * distance ...
  double maxMiss = 0.9;             // ... capped here (never below dropout)
  double tiltSigma = 0.0;           // rad, the per-frame pitch and roll error of the camera
  double falseRate = 0.0;           // false point percepts per camera image (Poisson mean)
  double confidencePerMetre = 0.0;  // confidence 1 / (1 + confidencePerMetre * distance)

  // The probability that a percept at `distance` (m from the robot) is missing.
  double missProbability(double distance) const {
    return std::max(dropout, std::min(maxMiss, dropout + missPerMetre * distance));
  }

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
    v("occlusion", occlusion, described("other robots (0.3 m wide, 0.57 m tall) hide what is behind them"));
    v("miss_per_metre", missPerMetre, within(0.0, 1.0, "miss probability added per metre of distance"));
    v("max_miss", maxMiss, within(0.0, 1.0, "cap of the distance-dependent miss probability"));
    v("tilt_sigma", tiltSigma, within(0.0, 0.5, "rad; one camera pitch and roll error per frame"));
    v("false_rate", falseRate, within(0.0, 20.0, "false points (junction, mark, ball) per camera image"));
    v("confidence_per_metre", confidencePerMetre,
      within(0.0, 10.0, "confidence is 1 / (1 + this * distance in m)"));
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
  // Throws std::invalid_argument on impossible parameters (image sizes, negative noise, a probability
  // outside 0..1, a negative rate).
  TruthPerceiver(const FieldDescription& field, const TruthPerceptionParameters& params);

  // Draws from `random` in a fixed order, so the same view and generator state give the same bits: the
  // frame's tilt error (when tilt_sigma > 0), then each kind of percept in turn, then the false ones
  // (when false_rate > 0). Nothing more is drawn while the realistic options are off.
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
  void seeLinePart(Sight& sight, const Eigen::Vector2d& from, const Eigen::Vector2d& to,
                   vision::CameraPercepts& out) const;
  void seeFalsePoints(Sight& sight, vision::CameraPercepts& out) const;
  std::optional<Eigen::Vector3d> falsePoint(Sight& sight, bool nearLine, double height) const;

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
