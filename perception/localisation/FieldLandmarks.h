#pragma once

// The field's landmarks as localisation matches percepts against them: the long lines (the marks' short
// bars dropped, by the rule truth perception uses), every L/T/X, the centre circle, the penalty marks and
// the goal posts, all in the field frame (+x toward the opponent goal).

#include <Eigen/Core>
#include <cstddef>
#include <vector>

#include "field/FieldDescription.h"

namespace splkit::localisation {

struct FieldLandmarks {
  explicit FieldLandmarks(const FieldDescription& field);

  // Lines at most this long are the marks' bars: vision and truth perception report neither (the same
  // rule as modules/sim/TruthPercepts.cpp, so that both modes see the same set).
  static double shortLineLimit(const FieldDescription& field);

  std::vector<FieldLine> lines;  // long ones only, in the field's order
  std::vector<FieldIntersection> intersections;
  Eigen::Vector2d circleCentre = Eigen::Vector2d::Zero();
  double circleRadius = 0;
  std::vector<Eigen::Vector2d> penaltyMarks, goalPosts;  // posts in the field's order
  std::size_t halfwayLine = 0;                           // index into lines
  // Half the carpet's extent (m): a pose further out than this explains nothing.
  Eigen::Vector2d halfCarpet = Eigen::Vector2d::Zero();
  double goalWidth = 0;  // between the post centres of one goal (m)
};

}  // namespace splkit::localisation
