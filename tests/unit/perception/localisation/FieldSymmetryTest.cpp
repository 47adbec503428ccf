#include "perception/localisation/FieldSymmetry.h"

#include <gtest/gtest.h>

#include <cmath>

#include "framework/Random.h"

namespace splkit::localisation {
namespace {

constexpr double kSymPi = 3.14159265358979323846;

bool insideRegion(const PoseRegion& r, const Pose2& p) {
  return p.x >= r.min.x() - 1e-9 && p.x <= r.max.x() + 1e-9 && p.y >= r.min.y() - 1e-9 &&
         p.y <= r.max.y() + 1e-9 && std::abs(wrapAngle(p.theta - r.theta)) <= r.thetaSpread + 1e-9;
}

bool inAnyRegion(const std::vector<PoseRegion>& regions, const Pose2& p) {
  for (const PoseRegion& r : regions)
    if (insideRegion(r, p)) return true;
  return false;
}

TEST(FieldSymmetry, TheMirrorIsAnInvolution) {
  Random random(11);
  for (int i = 0; i < 100; ++i) {
    const Pose2 p{random.uniform(-5, 5), random.uniform(-3.5, 3.5), random.uniform(-kSymPi, kSymPi)};
    const Pose2 back = mirrored(mirrored(p));
    EXPECT_NEAR(back.x, p.x, 1e-12);
    EXPECT_NEAR(back.y, p.y, 1e-12);
    EXPECT_NEAR(wrapAngle(back.theta - p.theta), 0, 1e-12);
    EXPECT_GT(std::abs(wrapAngle(mirrored(p).theta - p.theta)), 3.14);
  }
}

TEST(FieldSymmetry, PenaltyReturnsAreLevelWithTheOwnMarkFacingTheField) {
  const FieldDescription field;
  const std::vector<Pose2> returns = penaltyReturns(field);
  ASSERT_EQ(returns.size(), 2u);
  // modules/sim/Referee.cpp puts the robot at (-(L/2 - 1.3), +W/2), facing -pi/2.
  EXPECT_DOUBLE_EQ(returns[0].x, -(4.5 - 1.3));
  EXPECT_DOUBLE_EQ(returns[0].y, 3.0);
  EXPECT_DOUBLE_EQ(returns[0].theta, -kSymPi / 2);
  EXPECT_DOUBLE_EQ(returns[1].x, -(4.5 - 1.3));
  EXPECT_DOUBLE_EQ(returns[1].y, -3.0);
  EXPECT_DOUBLE_EQ(returns[1].theta, kSymPi / 2);
}

TEST(FieldSymmetry, TheOwnHalfHoldsTheEntriesAndReturnsButNotTheirMirrors) {
  const FieldDescription field;
  const std::vector<PoseRegion> half = ownHalf(field);
  std::vector<Pose2> starts = sidelineEntries(field);
  EXPECT_EQ(starts.size(), 8u);
  for (const Pose2& p : penaltyReturns(field))
    starts.push_back(p);
  starts.push_back({-3.0, 0.0, 0.2});  // a kick-off position
  for (const Pose2& p : starts) {
    EXPECT_TRUE(inAnyRegion(half, p)) << p.x << " " << p.y << " " << p.theta;
    EXPECT_FALSE(inAnyRegion(half, mirrored(p))) << p.x << " " << p.y << " " << p.theta;
    EXPECT_LT(p.x, 0);
  }
  for (const Pose2& p : sidelineEntries(field)) {
    EXPECT_DOUBLE_EQ(std::abs(p.y), field.width / 2);
    EXPECT_LT(p.y * std::sin(p.theta), 0);  // facing into the field
  }
}

TEST(FieldSymmetry, TheTeamBallArguesForTheMirrorOnlyOnEvidence) {
  const Pose2 pose{2.0, 1.0, kSymPi};           // believed in the opponent half, facing the own goal
  const Eigen::Vector2d ballInRobot(1.0, 0.0);  // on the field at (1, 1); from the mirror at (-1, -1)
  EXPECT_TRUE(teamBallPrefersMirror(pose, ballInRobot, {-1.2, -0.9}, 0.5));
  EXPECT_FALSE(teamBallPrefersMirror(pose, ballInRobot, {1.1, 1.0}, 0.5));
  EXPECT_FALSE(teamBallPrefersMirror(pose, ballInRobot, {0.0, 3.0}, 0.5));  // near neither
  // A ball at the centre is the same from both: no evidence.
  EXPECT_FALSE(teamBallPrefersMirror({-1.0, 0.0, 0.0}, {1.0, 0.0}, {0.0, 0.0}, 0.5));
  EXPECT_FALSE(teamBallPrefersMirror(pose, {std::nan(""), 0.0}, {-1.0, -1.0}, 0.5));
}

}  // namespace
}  // namespace splkit::localisation
