#pragma once

// Other robots (SPEC 2): non-green regions standing on the field that reach above the field boundary or
// are as tall as a NAO would be there, their foot point projected to the ground, and their team from the
// jersey colour where it is visible.

#include <vector>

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
};

class RobotDetector {
 public:
  explicit RobotDetector(const RobotParameters& params = {});
  std::vector<RobotPercept> detect(const YuyvView& image, const CameraModel& camera,
                                   const FieldColour& colour, const FieldBoundaryPercept& boundary) const;
  const RobotParameters& parameters() const { return params_; }

 private:
  RobotParameters params_;
};

}  // namespace splkit::vision
