#include "perception/localisation/PoseCandidates.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace splkit::localisation {
namespace {

constexpr double kCandPi = 3.14159265358979323846;

bool containsPose(const std::vector<Pose2>& poses, const Pose2& p, double metres = 0.05,
                  double radians = 0.05) {
  return std::any_of(poses.begin(), poses.end(), [&](const Pose2& q) {
    return std::hypot(q.x - p.x, q.y - p.y) <= metres && std::abs(wrapAngle(q.theta - p.theta)) <= radians;
  });
}

Observation candidatePoint(ObservationKind kind, const Eigen::Vector2d& z) {
  Observation o;
  o.kind = kind;
  o.a = o.b = z;
  o.covariance = 0.01 * Eigen::Matrix2d::Identity();
  return o;
}

Observation candidateLine(const Pose2& truth, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  Observation o;
  o.kind = ObservationKind::Line;
  o.a = truth.toLocal(a);
  o.b = truth.toLocal(b);
  o.direction = std::atan2(o.b.y() - o.a.y(), o.b.x() - o.a.x());
  o.hasDirection = true;
  return o;
}

struct PoseCandidates : ::testing::Test {
  FieldLandmarks landmarks{FieldDescription{}};
};

TEST_F(PoseCandidates, AJunctionGivesTheTruePoseAndItsMirror) {
  const Pose2 truth{-2.0, 1.2, 2.5};
  for (IntersectionType type : {IntersectionType::L, IntersectionType::T}) {
    const FieldIntersection& x = *std::find_if(landmarks.intersections.begin(), landmarks.intersections.end(),
                                               [&](const FieldIntersection& j) { return j.type == type; });
    ObservationSet set;
    Observation o = candidatePoint(ObservationKind::Intersection, truth.toLocal(x.point));
    o.type = type;
    o.hasDirection = true;
    o.direction = wrapAngle(x.direction - truth.theta);
    set.items.push_back(o);
    const std::vector<Pose2> out = poseCandidates(set, landmarks);
    EXPECT_TRUE(containsPose(out, truth));
    EXPECT_TRUE(containsPose(out, mirrored(truth)));
    for (const Pose2& p : out)
      EXPECT_TRUE(std::abs(p.x) <= landmarks.halfCarpet.x() && std::abs(p.y) <= landmarks.halfCarpet.y());
  }
}

TEST_F(PoseCandidates, TheCircleWithItsLineGivesTwoPoses) {
  const Pose2 truth{-1.0, -0.4, 0.3};
  ObservationSet set;
  Observation c = candidatePoint(ObservationKind::CentreCircle, truth.toLocal(landmarks.circleCentre));
  c.hasDirection = true;
  c.direction = wrapAngle(-kCandPi / 2 - truth.theta);
  set.items.push_back(c);
  const std::vector<Pose2> out = poseCandidates(set, landmarks);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_TRUE(containsPose(out, truth));
  EXPECT_TRUE(containsPose(out, mirrored(truth)));
  c.hasDirection = false;  // without its line the circle fixes no heading
  set.items = {c};
  EXPECT_TRUE(poseCandidates(set, landmarks).empty());
}

TEST_F(PoseCandidates, APostPairGivesThePose) {
  const Pose2 truth{3.0, 0.5, 0.2};
  ObservationSet set;
  set.items.push_back(candidatePoint(ObservationKind::GoalPost, truth.toLocal(landmarks.goalPosts[3])));
  set.items.push_back(candidatePoint(ObservationKind::GoalPost, truth.toLocal(landmarks.goalPosts[2])));
  const std::vector<Pose2> out = poseCandidates(set, landmarks);
  EXPECT_TRUE(containsPose(out, truth));
  EXPECT_TRUE(containsPose(out, mirrored(truth)));
  EXPECT_LE(out.size(), 4u);
}

TEST_F(PoseCandidates, AMarkWithALineGivesThePoseFirstWhenOthersAgree) {
  const Pose2 truth{-2.5, 0.8, -0.4};
  ObservationSet set;
  set.items.push_back(candidatePoint(ObservationKind::PenaltyMark, truth.toLocal(landmarks.penaltyMarks[0])));
  // The penalty area's front line (x = -2.875) and the goal area's (x = -3.925).
  set.items.push_back(candidateLine(truth, {-2.875, -1}, {-2.875, 1}));
  set.items.push_back(candidateLine(truth, {-3.925, -0.5}, {-3.925, 0.5}));
  const std::vector<Pose2> out = poseCandidates(set, landmarks);
  ASSERT_FALSE(out.empty());
  // All three observations fit the truth and its mirror only; they come first.
  EXPECT_TRUE(containsPose({out.begin(), out.begin() + std::min<std::size_t>(2, out.size())}, truth));
  EXPECT_TRUE(containsPose(out, mirrored(truth)));
}

TEST_F(PoseCandidates, DeduplicatedCappedAndDeterministic) {
  const Pose2 truth{-2.0, 1.2, 2.5};
  ObservationSet set;
  for (const FieldIntersection& x : landmarks.intersections) {
    if (x.type == IntersectionType::X) continue;
    Observation o = candidatePoint(ObservationKind::Intersection, truth.toLocal(x.point));
    o.type = x.type;
    o.hasDirection = true;
    o.direction = wrapAngle(x.direction - truth.theta);
    set.items.push_back(o);
    set.items.push_back(o);  // the same twice: its candidates merge
  }
  const std::vector<Pose2> a = poseCandidates(set, landmarks, 10), b = poseCandidates(set, landmarks, 10);
  ASSERT_EQ(a.size(), 10u);
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].vector(), b[i].vector());
    for (std::size_t j = 0; j < i; ++j)
      EXPECT_FALSE(containsPose({a[j]}, a[i], 0.1, 0.1));
  }
  // Every junction fits the truth and its mirror: they rank first.
  EXPECT_TRUE(containsPose({a[0], a[1]}, truth));
  EXPECT_TRUE(containsPose({a[0], a[1]}, mirrored(truth)));
}

TEST_F(PoseCandidates, NonFiniteObservationsGiveNothing) {
  ObservationSet set;
  Observation o = candidatePoint(ObservationKind::Intersection, {std::nan(""), 0});
  o.type = IntersectionType::L;
  o.hasDirection = true;
  set.items.push_back(o);
  EXPECT_TRUE(poseCandidates(set, landmarks).empty());
}

}  // namespace
}  // namespace splkit::localisation
