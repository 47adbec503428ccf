#pragma once

// A top view of the field (carpet, the paint's centre lines, the centre circle, the goals) with paths
// drawn on it: where a robot truly went and where its localisation believed it was. Pure, like Plot.h:
// the same field and paths always give the same bytes.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "field/FieldDescription.h"
#include "modules/app/plot/Plot.h"

namespace splkit::plot {

struct FieldPath {
  std::string label{};
  std::vector<Eigen::Vector2d> points{};  // field frame, m; a non-finite point breaks the line there
  Rgb rgb{0, 0, 0};
  int thickness = 2;        // pixels, 1 to 20
  bool dots = false;        // a dot on every point as well as the line
  bool startMarker = true;  // a hollow circle where the path begins
};

// The field at `pixelsPerMetre` (10 to 400) with the paths over it and their labels in a legend at the
// top left. Throws std::invalid_argument for a bad scale or thickness, or a field too small to draw.
cv::Mat renderFieldPaths(const FieldDescription& field, const std::vector<FieldPath>& paths,
                         int pixelsPerMetre = 60);

}  // namespace splkit::plot
