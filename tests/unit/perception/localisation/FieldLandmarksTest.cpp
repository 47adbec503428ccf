#include "perception/localisation/FieldLandmarks.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace splkit::localisation {
namespace {

TEST(FieldLandmarks, KeepsTheLongLinesTruthPerceptionKeeps) {
  FieldDescription field;
  for (double markSize : {0.1, 0.2}) {  // below and above the 0.3 m floor of the rule
    field.penaltyMarkSize = markSize;
    // modules/sim/TruthPercepts.cpp keeps a line longer than max(2 * mark size, 0.3 m); computed here
    // from the field, since perception may not include the simulator.
    std::vector<FieldLine> expected;
    for (const FieldLine& l : field.lines())
      if ((l.to - l.from).norm() > std::max(2 * field.penaltyMarkSize, 0.3)) expected.push_back(l);
    const FieldLandmarks landmarks(field);
    ASSERT_EQ(landmarks.lines.size(), expected.size());
    for (std::size_t i = 0; i < expected.size(); ++i) {
      EXPECT_EQ(landmarks.lines[i].from, expected[i].from);
      EXPECT_EQ(landmarks.lines[i].to, expected[i].to);
    }
  }
}

TEST(FieldLandmarks, StandardFieldHasSeventeenLongLinesAndTheHalfwayLine) {
  const FieldLandmarks landmarks{FieldDescription{}};
  // 4 outer lines, the halfway line, and per half 3 lines each for the goal and the penalty area.
  EXPECT_EQ(landmarks.lines.size(), 17u);
  for (const FieldLine& l : landmarks.lines)
    EXPECT_GT((l.to - l.from).norm(), 0.3);
  ASSERT_LT(landmarks.halfwayLine, landmarks.lines.size());
  const FieldLine& half = landmarks.lines[landmarks.halfwayLine];
  EXPECT_DOUBLE_EQ(half.from.x(), 0.0);
  EXPECT_DOUBLE_EQ(half.to.x(), 0.0);
  EXPECT_NEAR((half.to - half.from).norm(), 6.0 - 0.05, 1e-12);
}

TEST(FieldLandmarks, CopiesThePointLandmarks) {
  const FieldDescription field;
  const FieldLandmarks landmarks(field);
  EXPECT_EQ(landmarks.intersections.size(), 24u);
  EXPECT_EQ(landmarks.penaltyMarks, field.penaltyMarks());
  EXPECT_EQ(landmarks.goalPosts, field.goalPosts());
  EXPECT_DOUBLE_EQ(landmarks.circleRadius, field.centreCircleRadius());
  EXPECT_DOUBLE_EQ(landmarks.goalWidth, (field.goalPosts()[1] - field.goalPosts()[0]).norm());
  EXPECT_DOUBLE_EQ(landmarks.halfCarpet.x(), field.carpetLength() / 2);
}

}  // namespace
}  // namespace splkit::localisation
