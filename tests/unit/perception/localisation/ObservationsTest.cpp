#include "perception/localisation/Observations.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace splkit::localisation {
namespace {

const double kObsNaN = std::numeric_limits<double>::quiet_NaN();

vision::PointPercept pointAt(double x, double y, double sigma = 0.05) {
  vision::PointPercept p;
  p.position = Eigen::Vector2d(x, y);
  p.covariance = sigma * sigma * Eigen::Matrix2d::Identity();
  p.confidence = 1;
  return p;
}

vision::LinePercept lineFromTo(Eigen::Vector2d a, Eigen::Vector2d b) {
  vision::LinePercept l;
  l.from = a;
  l.to = b;
  l.confidence = 1;
  return l;
}

TEST(LocalisationObservations, RejectsAndCountsBadPercepts) {
  vision::CameraPercepts in;
  in.camera = 1;
  in.time = 1234;
  in.penaltyMarks.push_back(pointAt(1, 0));        // good
  in.penaltyMarks.push_back(pointAt(kObsNaN, 0));  // NaN
  in.penaltyMarks.push_back(pointAt(9, 0));        // beyond 8 m
  vision::PointPercept skew = pointAt(1, 1);
  skew.covariance << 0.01, 0.02, 0.02, 0.01;  // symmetric but indefinite
  in.penaltyMarks.push_back(skew);
  vision::PointPercept asym = pointAt(1, 1);
  asym.covariance(0, 1) = 0.001;  // not symmetric
  in.penaltyMarks.push_back(asym);
  in.penaltyMarks.push_back(pointAt(1, 1, 3.0));  // 9 m^2, wider than 4
  vision::PointPercept sure = pointAt(2, 0);
  sure.confidence = 1.5;  // not a probability
  in.penaltyMarks.push_back(sure);
  in.lines.push_back(lineFromTo({1, 0}, {1, 0.1}));  // shorter than 0.15 m
  in.lines.push_back(lineFromTo({1, 0}, {1, kObsNaN}));
  in.lines.push_back(lineFromTo({1, -1}, {1, 1}));  // good
  vision::IntersectionPercept t;
  t.type = IntersectionType::T;
  t.position = Eigen::Vector2d(2, 0);
  t.covariance = 0.01 * Eigen::Matrix2d::Identity();
  t.confidence = 1;
  t.direction = kObsNaN;  // a T needs its direction
  in.intersections.push_back(t);
  const ObservationSet out = observationsFrom(in, ObservationLimits{});
  EXPECT_EQ(out.rejected, 9u);
  ASSERT_EQ(out.items.size(), 2u);
  EXPECT_EQ(out.time, 1234);
  for (const Observation& o : out.items)
    EXPECT_EQ(o.camera, 1);
}

TEST(LocalisationObservations, NearestFirstAndCapped) {
  vision::CameraPercepts in;
  for (double x : {5.0, 1.0, 3.0, 2.0}) {
    vision::GoalPostPercept post;
    post.position = Eigen::Vector2d(x, 0);
    post.covariance = 0.01 * Eigen::Matrix2d::Identity();
    post.confidence = 1;
    in.goalPosts.push_back(post);
  }
  in.lines.push_back(lineFromTo({2.5, -3}, {2.5, 3}));  // nearest point 2.5 m away
  ObservationLimits limits;
  limits.maxPerFrame = 4;
  const ObservationSet out = observationsFrom(in, limits);
  ASSERT_EQ(out.items.size(), 4u);
  EXPECT_EQ(out.rejected, 0u);  // the cap drops, it does not reject
  EXPECT_DOUBLE_EQ(out.items[0].a.x(), 1.0);
  EXPECT_DOUBLE_EQ(out.items[1].a.x(), 2.0);
  EXPECT_EQ(out.items[2].kind, ObservationKind::Line);
  EXPECT_DOUBLE_EQ(out.items[3].a.x(), 3.0);
}

TEST(LocalisationObservations, TheCircleTakesTheDirectionOfALineThroughIt) {
  vision::CameraPercepts in;
  in.centreCircle.push_back(pointAt(2, 0.5));
  in.lines.push_back(lineFromTo({1, 2}, {3, -2}));     // 0.22 m from the centre
  in.lines.push_back(lineFromTo({0.5, 3}, {3.5, 3}));  // far from the centre
  ObservationSet out = observationsFrom(in, ObservationLimits{});
  const Observation* circle = nullptr;
  for (const Observation& o : out.items)
    if (o.kind == ObservationKind::CentreCircle) circle = &o;
  ASSERT_NE(circle, nullptr);
  // The line through (1, 2) and (3, -2) passes (2, 0): 0.5 / sqrt(5) = 0.224 m from (2, 0.5).
  EXPECT_TRUE(circle->hasDirection);
  EXPECT_NEAR(circle->direction, std::atan2(-4.0, 2.0), 1e-12);

  ObservationLimits strict;
  strict.circleLineDistance = 0.2;
  out = observationsFrom(in, strict);
  for (const Observation& o : out.items)
    if (o.kind == ObservationKind::CentreCircle) {
      EXPECT_FALSE(o.hasDirection);
    }
}

TEST(LocalisationObservations, JunctionsKeepTypeAndDirectionButAnXHasNone) {
  vision::CameraPercepts in;
  for (IntersectionType type : {IntersectionType::L, IntersectionType::X}) {
    vision::IntersectionPercept p;
    p.type = type;
    p.position = Eigen::Vector2d(1 + static_cast<int>(type), 0);
    p.covariance = 0.01 * Eigen::Matrix2d::Identity();
    p.direction = 0.7;
    p.confidence = 0.8;
    in.intersections.push_back(p);
  }
  const ObservationSet out = observationsFrom(in, ObservationLimits{});
  ASSERT_EQ(out.items.size(), 2u);
  EXPECT_EQ(out.items[0].type, IntersectionType::L);
  EXPECT_TRUE(out.items[0].hasDirection);
  EXPECT_DOUBLE_EQ(out.items[0].direction, 0.7);
  EXPECT_DOUBLE_EQ(out.items[0].confidence, 0.8);
  EXPECT_EQ(out.items[1].type, IntersectionType::X);
  EXPECT_FALSE(out.items[1].hasDirection);
}

TEST(LocalisationObservations, BallsAndRobotsAreNoLandmarks) {
  vision::CameraPercepts in;
  in.balls.emplace_back();
  in.robots.emplace_back();
  const ObservationSet out = observationsFrom(in, ObservationLimits{});
  EXPECT_TRUE(out.items.empty());
  EXPECT_EQ(out.rejected, 0u);
}

}  // namespace
}  // namespace splkit::localisation
