#pragma once

// Other robots (SPEC 2): non-green regions standing on the field that reach above the field boundary or
// are as tall as a NAO would be there, their foot point projected to the ground, and their team from the
// jersey colour where it is visible.

#include <vector>

#include "framework/Fields.h"
#include "perception/vision/BodyMask.h"
#include "perception/vision/CameraModel.h"
#include "perception/vision/FieldColour.h"
#include "perception/vision/Percepts.h"
#include "perception/vision/Yuyv.h"

namespace splkit::vision {

struct RobotParameters {
  double robotHeight = 0.57;  // m, a standing NAO
  double robotWidth = 0.27;   // m, shoulder to shoulder
  double maxDistance = 6.0;
  double pixelSigma = 2.0;
  double tiltSigma = 0.01;

  // The tunables once, with their ranges (framework/Fields.h).
  template <class V>
  void visit(V&& v) const {
    v("robot_height", robotHeight, within(0.2, 1.5, "m, a standing robot"));
    v("robot_width", robotWidth, within(0.1, 1.0, "m, shoulder to shoulder"));
    v("max_distance", maxDistance, within(0.5, 50.0, "m; farther robots are not reported"));
    v("pixel_sigma", pixelSigma, within(0.0, 50.0, "px; pixel noise for covariances"));
    v("tilt_sigma", tiltSigma, within(0.0, 0.5, "rad; camera tilt uncertainty for covariances"));
  }
};

class RobotDetector {
 public:
  explicit RobotDetector(const RobotParameters& params = {});
  // `bodyMask` (optional, the image's size): the own body; each column is scanned from above its
  // contour (BodyMask.h), so the own feet and shins are not taken for a robot.
  std::vector<RobotPercept> detect(const YuyvView& image, const CameraModel& camera,
                                   const FieldColour& colour, const FieldBoundaryPercept& boundary,
                                   const BodyMask* bodyMask = nullptr) const;
  const RobotParameters& parameters() const { return params_; }

 private:
  RobotParameters params_;
};

}  // namespace splkit::vision
