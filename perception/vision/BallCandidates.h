#pragma once

// Where a ball might be, found without the field's exact green (issue 21): the ball is a round patch of
// black and white print, nearly neutral in colour, usually brighter than what surrounds it. Windows of
// many sizes are scored on a half-resolution copy of the image from integral images of brightness, its
// square and chroma: high contrast inside (the print), little colour inside against the ring around it,
// and brighter than the ring. A non-maximum suppression keeps the best few; the patch classifier
// (BallClassifier) decides. With a camera pose the size of a ball at each row is known and only sizes
// near it are tried; without one (an image of unknown pose) every size in the range is.

#include <Eigen/Core>
#include <functional>
#include <vector>

#include "framework/Fields.h"
#include "perception/vision/Yuyv.h"

namespace splkit::vision {

struct BallCandidate {
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();  // full-resolution pixels
  double radius = 0;                                 // px
  double score = 0;                                  // the window's score (higher is more ball-like)
};

struct BallCandidateParameters {
  double minRadius = 5.0;       // px, without a pose
  double maxRadius = 80.0;      // px, without a pose
  double scaleStep = 1.25;      // ratio between tried radii
  double sizeTolerance = 0.35;  // with a pose: radii within this share of the expected one are tried
  int maxCandidates = 64;       // kept after non-maximum suppression, best first
  double minScore = 0.08;

  template <class V>
  void visit(V&& v) const {
    v("min_radius", minRadius, within(2.0, 200.0, "px; smallest ball tried when the pose is unknown"));
    v("max_radius", maxRadius, within(4.0, 400.0, "px; largest ball tried when the pose is unknown"));
    v("scale_step", scaleStep, within(1.05, 2.0, "ratio between tried ball radii"));
    v("size_tolerance", sizeTolerance, within(0.05, 1.0, "share of the expected radius tried either way"));
    v("max_candidates", maxCandidates, within(1, 500, "candidates kept per image, best first"));
    v("min_score", minScore, within(0.0, 10.0, "window score a candidate needs"));
  }
};

// The expected radius (px) of a ball centred at a full-resolution pixel, 0 where no ball can be; empty
// when the camera's pose is unknown. `masked` says which full-resolution pixels are the robot's own body
// (empty: none).
struct CandidateContext {
  std::function<double(double u, double v)> expectedRadius;
  std::function<bool(int u, int v)> masked;
  std::function<double(double u)> upperLimit;  // no centres above this row (the field boundary); empty: 0
};

std::vector<BallCandidate> findBallCandidates(const YuyvView& image, const BallCandidateParameters& params,
                                              const CandidateContext& context = {});

}  // namespace splkit::vision
