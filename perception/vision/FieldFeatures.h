#pragma once

// The field's own features in one image (SPEC 2): the field boundary, and through an inverse
// perspective mapping of the field area to a bird's-eye view, the field lines, their L/T/X
// intersections, the centre circle, penalty marks and the goal posts (white and vertical, which the
// bird's-eye view tells from the flat white lines).

#include <opencv2/core.hpp>
#include <vector>

#include "framework/Fields.h"
#include "perception/vision/BodyMask.h"
#include "perception/vision/CameraModel.h"
#include "perception/vision/FieldColour.h"
#include "perception/vision/Percepts.h"
#include "perception/vision/Yuyv.h"

namespace splkit::vision {

struct FieldFeatureParameters {
  // Field knowledge (FACTS 3).
  double lineWidth = 0.05;
  double centreCircleRadius = 0.725;  // to the centre of the painted line
  double penaltyMarkSize = 0.1;
  double goalPostDiameter = 0.1;
  double goalHeight = 0.8;
  // Bird's-eye view.
  double birdsEyeCell = 0.02;  // m per cell
  double birdsEyeRange = 6.0;  // m, farthest ground distance mapped
  // Uncertainty model for covariances.
  double pixelSigma = 1.5;
  double tiltSigma = 0.01;
  // Boundary: columns sampled.
  int boundaryColumns = 32;
  // Lines: shortest line reported, and how far apart two pieces of one line may be (occlusion).
  double minLineLength = 0.3;
  double maxMergeGap = 1.5;
  // Intersections: a line passes through a point when it extends at least this far (m) beyond it on
  // both sides, and ends there when it stops within endTolerance of it.
  double passTolerance = 0.12;
  double endTolerance = 0.08;

  // The tunables (framework/Fields.h); the markings' sizes are the field's (field knowledge above), set
  // from the field model, not tuned.
  template <class V>
  void visit(V&& v) const {
    v("birds_eye_cell", birdsEyeCell, within(0.005, 0.2, "m per cell of the bird's-eye view"));
    v("birds_eye_range", birdsEyeRange, within(1.0, 20.0, "m, farthest ground distance mapped"));
    v("pixel_sigma", pixelSigma, within(0.0, 50.0, "px; pixel noise for covariances"));
    v("tilt_sigma", tiltSigma, within(0.0, 0.5, "rad; camera tilt uncertainty for covariances"));
    v("boundary_columns", boundaryColumns, within(4, 640, "columns sampled for the field boundary"));
    v("min_line_length", minLineLength, within(0.05, 5.0, "m, shortest line reported"));
    v("max_merge_gap", maxMergeGap, within(0.0, 5.0, "m, widest gap between two pieces of one line"));
    v("pass_tolerance", passTolerance, within(0.0, 1.0, "m a line extends beyond a point it passes"));
    v("end_tolerance", endTolerance, within(0.0, 1.0, "m from a point within which a line ends there"));
  }
};

// The bird's-eye view of the field area, kept for annotation and tests.
// The grid is aligned with the camera's heading (yaw) so that every cell lies in front of the camera:
// the column index grows along the heading (away from the camera), the row index to the left of it.
struct BirdsEyeView {
  cv::Mat white;    // CV_8U, 255 where white on the ground
  cv::Mat classes;  // CV_8U: 0 unknown (not seen, above the boundary, other colours), 1 green, 2 white
  Eigen::Vector2d origin = Eigen::Vector2d::Zero();  // robot-frame point of cell (0, 0)'s corner
  double cell = 0.02;                                // m per cell
  double yaw = 0;                                    // rad, robot frame: the direction of the columns

  // The robot-frame ground point at (fractional) cell coordinates; cell (c, r)'s centre is (c+0.5, r+0.5).
  Eigen::Vector2d toGround(double col, double row) const;
  // The inverse: fractional cell coordinates of a robot-frame ground point.
  Eigen::Vector2d toCell(const Eigen::Vector2d& ground) const;
};

class FieldFeatureDetector {
 public:
  explicit FieldFeatureDetector(const FieldFeatureParameters& params = {});

  // `bodyMask` (optional, the image's size): the own body, where neither the boundary nor the features
  // are looked for (below its contour, BodyMask.h, the colour classes are "unknown").
  FieldBoundaryPercept detectBoundary(const YuyvView& image, const CameraModel& camera,
                                      const FieldColour& colour, const BodyMask* bodyMask = nullptr) const;
  // Lines, intersections, centre circle, penalty marks and goal posts into `out` (its other fields are
  // left alone). `view`, when given, receives the bird's-eye view.
  void detect(const YuyvView& image, const CameraModel& camera, const FieldColour& colour,
              const FieldBoundaryPercept& boundary, CameraPercepts& out, BirdsEyeView* view = nullptr,
              const BodyMask* bodyMask = nullptr) const;

  const FieldFeatureParameters& parameters() const { return params_; }

 private:
  FieldFeatureParameters params_;
};

}  // namespace splkit::vision
