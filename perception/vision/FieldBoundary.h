#pragma once

// The field boundary (SPEC 2): the upper edge of the carpet in the image. Each of a number of columns is
// scanned from the bottom up for the highest run of field colour that is reached without crossing a long
// stretch of something else, so that lines, balls and robots in front of the carpet are crossed while a
// green banner or a green shirt in the hall beyond a wall is not. The column tops are then fitted by the
// lower convex hull (in image rows): the carpet is a convex region on the ground, and a pinhole camera
// maps it to a convex image region whose upper edge v(u) is a convex function, so robots standing on the
// field, which push single columns down, are bridged; single columns far above their neighbours (green
// beyond the carpet) are dropped before the fit. Carpet beyond the lines is the same colour and counts
// as field.

#include "framework/Fields.h"
#include "perception/vision/CameraModel.h"
#include "perception/vision/FieldColour.h"
#include "perception/vision/Percepts.h"
#include "perception/vision/Yuyv.h"

namespace splkit::vision {

struct FieldBoundaryParameters {
  int columns = 32;              // columns scanned across the width
  int rowStep = 2;               // rows between two samples of a column
  int minRun = 4;                // the score a column's carpet reaches at least
  double nonFieldPenalty = 2.0;  // a non-field sample counts this much against the field samples
  // Share of the height scanned above the camera's horizon, for a pose that may be off. 0 by default:
  // the carpet then never lies above the horizon, which keeps the robot detector's test "stands below
  // the boundary" as before (0.1 cost robot_recall_4m 0.97 -> 0.92 in `splkit bench vision`).
  double horizonMargin = 0.0;
  double outlierFraction = 0.03;  // a column this share of the height above its neighbours is an outlier
  int minFieldColumns = 3;        // fewer columns with field than this: no boundary

  template <class V>
  void visit(V&& v) const {
    v("columns", columns, within(2, 640, "columns scanned for the field boundary"));
    v("row_step", rowStep, within(1, 16, "px between two samples of a column"));
    v("min_run", minRun, within(1, 64, "score (field samples) a column's carpet reaches at least"));
    v("non_field_penalty", nonFieldPenalty,
      within(0.1, 20.0, "weight of a non-field sample against a field sample in a column's score"));
    v("horizon_margin", horizonMargin, within(0.0, 1.0, "share of the height scanned above the horizon"));
    v("outlier_fraction", outlierFraction,
      within(0.0, 1.0, "share of the height a column may lie above its neighbours"));
    v("min_field_columns", minFieldColumns, within(1, 640, "columns with field needed for a boundary"));
  }
};

// The boundary as a polyline from u = 0 to u = width, clamped to the image's rows (0 where the carpet
// reaches the image top). Empty when the colour is invalid, the image too small, or too few columns see
// field; never throws on image content (an empty image view or odd width is an ImageError, as elsewhere).
// `camera` may be null (no pose known): then the whole height is scanned; with a camera the scan stops a
// horizon (or `horizonMargin` above it).
FieldBoundaryPercept estimateFieldBoundary(const YuyvView& image, const FieldColour& colour,
                                           const CameraModel* camera,
                                           const FieldBoundaryParameters& params = {});

// The boundary of an image whose camera pose is unknown (a photo, a log frame without joints): the field
// colour estimated without a pose, then the boundary from it; empty where no field colour is found.
FieldBoundaryPercept fieldBoundaryWithoutPose(const YuyvView& image);

}  // namespace splkit::vision
