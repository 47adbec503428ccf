#include "perception/localisation/FieldLandmarks.h"

#include <algorithm>
#include <cmath>

namespace splkit::localisation {

double FieldLandmarks::shortLineLimit(const FieldDescription& field) {
  // modules/sim/TruthPercepts.cpp: a line counts when it is longer than max(2 * mark size, 0.3 m).
  return std::max(2 * field.penaltyMarkSize, 0.3);
}

FieldLandmarks::FieldLandmarks(const FieldDescription& field)
    : intersections(field.intersections()),
      circleCentre(field.centreCircleCentre()),
      circleRadius(field.centreCircleRadius()),
      penaltyMarks(field.penaltyMarks()),
      goalPosts(field.goalPosts()),
      halfCarpet(field.carpetLength() / 2, field.carpetWidth() / 2),
      goalWidth(field.goal.innerWidth + field.goal.postDiameter) {
  const double limit = shortLineLimit(field);
  for (const FieldLine& l : field.lines())
    if ((l.to - l.from).norm() > limit) lines.push_back(l);
  halfwayLine = lines.size();
  for (std::size_t i = 0; i < lines.size(); ++i) {
    // The halfway line is the long line on x = 0 (the centre mark's bar, also on it, is short).
    if (std::abs(lines[i].from.x()) < 1e-9 && std::abs(lines[i].to.x()) < 1e-9) halfwayLine = i;
  }
}

}  // namespace splkit::localisation
