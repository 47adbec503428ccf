// The team ball: weights from pose confidence and age, stale and contradicting teammates, the own fresh
// ball as the consensus, velocities averaged; the roll of a report.

#include "perception/worldmodel/TeamBall.h"

#include "field/BallRoll.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

namespace splkit::worldmodel {
namespace {

TeammateBall report(int player, double x, double y, double age = 0.5, double confidence = 0.8) {
  TeammateBall b;
  b.player = player;
  b.onField = {x, y};
  b.age = age;
  b.poseConfidence = confidence;
  return b;
}

TEST(TeamBall, NothingToFuseIsUnknown) {
  const TeamBallEstimate e = fuseTeamBall({}, std::nullopt, TeamBallParameters{});
  EXPECT_FALSE(e.known);
  EXPECT_EQ(e.contributors, 0);
}

TEST(TeamBall, WeightsAreConfidenceTimesTheAgeDecay) {
  // Two agreeing teammates half a metre apart: weights 1 * 2^(-0/1.5) and 0.5 * 2^(-1.5/1.5) = 0.25,
  // so the mean lies a fifth of the way from the first to the second.
  const std::vector<TeammateBall> mates{report(2, 1.0, 0.0, 0.0, 1.0), report(3, 1.5, 0.0, 1.5, 0.5)};
  const TeamBallEstimate e = fuseTeamBall(mates, std::nullopt, TeamBallParameters{});
  ASSERT_TRUE(e.known);
  EXPECT_EQ(e.contributors, 2);
  EXPECT_NEAR(e.position.x(), 1.0 + 0.5 * 0.25 / 1.25, 1e-12);
  EXPECT_NEAR(e.position.y(), 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(e.age, 0.0);
  EXPECT_DOUBLE_EQ(e.oldestAge, 1.5);
  EXPECT_TRUE(e.outliers.empty());
}

TEST(TeamBall, AReportNineSecondsOldIsIgnored) {
  const std::vector<TeammateBall> mates{report(2, 1.0, 1.0, 0.5), report(3, -3.0, 2.0, 9.0)};
  const TeamBallEstimate e = fuseTeamBall(mates, std::nullopt, TeamBallParameters{});
  ASSERT_TRUE(e.known);
  EXPECT_EQ(e.contributors, 1);
  EXPECT_TRUE(e.outliers.empty());  // stale, not an outlier: it is left out before the consensus
  EXPECT_NEAR(e.position.x(), 1.0, 1e-12);
  EXPECT_NEAR(e.position.y(), 1.0, 1e-12);
  // Only stale reports: unknown.
  const std::vector<TeammateBall> stale{report(3, -3.0, 2.0, 9.0)};
  EXPECT_FALSE(fuseTeamBall(stale, std::nullopt, TeamBallParameters{}).known);
}

TEST(TeamBall, ATeammateThreeMetresOffIsAnOutlier) {
  const std::vector<TeammateBall> mates{report(2, 1.0, 0.0), report(3, 1.2, 0.1), report(4, 1.1, -0.1),
                                        report(5, 4.0, 0.5, 0.2, 1.0)};
  const TeamBallEstimate e = fuseTeamBall(mates, std::nullopt, TeamBallParameters{});
  ASSERT_TRUE(e.known);
  EXPECT_EQ(e.contributors, 3);
  ASSERT_EQ(e.outliers.size(), 1u);
  EXPECT_EQ(e.outliers[0], 5);
  EXPECT_NEAR(e.position.x(), 1.1, 1e-12);  // the three agreeing ones have equal weights
  EXPECT_NEAR(e.position.y(), 0.0, 1e-12);
}

TEST(TeamBall, TheOwnFreshBallOutweighsStaleTeammatesAndLendsItsVelocity) {
  // A moving ball: four teammates saw it 3 s ago where it was, the robot sees it now 2 m further on.
  std::vector<TeammateBall> mates;
  for (int p = 2; p <= 5; ++p)
    mates.push_back(report(p, 0.0, 0.0, 3.0, 1.0));
  TeammateBall own = report(1, 2.0, 0.0, 0.0, 0.9);
  own.velocityOnField = {0.6, 0.0};
  const TeamBallEstimate e = fuseTeamBall(mates, own, TeamBallParameters{});
  ASSERT_TRUE(e.known);
  EXPECT_EQ(e.contributors, 1);
  EXPECT_EQ(e.outliers, (std::vector<int>{2, 3, 4, 5}));
  EXPECT_NEAR(e.position.x(), 2.0, 1e-12);
  EXPECT_NEAR(e.velocity.x(), 0.6, 1e-12);
  // Without the own ball, the teammates' (resting) reports make a resting ball where they saw it.
  const TeamBallEstimate theirs = fuseTeamBall(mates, std::nullopt, TeamBallParameters{});
  EXPECT_EQ(theirs.velocity, Eigen::Vector2d::Zero());
  EXPECT_DOUBLE_EQ(theirs.age, 3.0);
}

TEST(TeamBall, AFreshOwnBallIsTheConsensusEvenWhenTheTeamOutweighsIt) {
  // Six teammates agree on where the ball lay 1 s ago (weights 6 * 0.9 * 2^(-1/1.5) = 3.4, against the
  // own 2 * 0.8 = 1.6): the weighted median would be theirs. The robot sees the ball now, 2 m away.
  std::vector<TeammateBall> mates;
  for (int p = 2; p <= 7; ++p)
    mates.push_back(report(p, -1.0, 1.0, 1.0, 0.9));
  TeammateBall own = report(1, 1.0, 1.0, 0.1, 0.8);
  const TeamBallEstimate e = fuseTeamBall(mates, own, TeamBallParameters{});
  EXPECT_EQ(e.contributors, 1);
  EXPECT_EQ(e.outliers, (std::vector<int>{2, 3, 4, 5, 6, 7}));
  EXPECT_NEAR(e.position.x(), 1.0, 1e-12);
  // The own ball seen 0.6 s ago, or with a pose this robot is unsure of, is judged by the team instead.
  for (const auto& [age, confidence] : {std::pair{0.6, 0.8}, std::pair{0.1, 0.4}}) {
    own = report(1, 1.0, 1.0, age, confidence);
    const TeamBallEstimate judged = fuseTeamBall(mates, own, TeamBallParameters{});
    EXPECT_EQ(judged.outliers, (std::vector<int>{1})) << age << " " << confidence;
    EXPECT_NEAR(judged.position.x(), -1.0, 1e-12);
  }
}

TEST(TeamBall, TheVelocityIsTheInliersWeightedMean) {
  // Two teammates, weights 1 and 0.25 (as above), one sending 1 m/s along x, the other 0.5 along y.
  std::vector<TeammateBall> mates{report(2, 1.0, 0.0, 0.0, 1.0), report(3, 1.5, 0.0, 1.5, 0.5)};
  mates[0].velocityOnField = {1.0, 0.0};
  mates[1].velocityOnField = {0.0, 0.5};
  const TeamBallEstimate e = fuseTeamBall(mates, std::nullopt, TeamBallParameters{});
  EXPECT_NEAR(e.velocity.x(), 1.0 / 1.25, 1e-12);
  EXPECT_NEAR(e.velocity.y(), 0.5 * 0.25 / 1.25, 1e-12);
}

TEST(TeamBall, ABallRollsToRestAtVSquaredOverTwoA) {
  // 1.2 m/s along (0.6, 0.8) at 0.3 m/s^2: at rest after 4 s, 2.4 m on; halfway in time, 1.8 m on.
  const Eigen::Vector2d p(1.0, -1.0), v(0.72, 0.96);
  const RolledBall half = rollBall(p, v, 2.0, 0.3);
  EXPECT_NEAR((half.position - p).norm(), 1.2 * 2.0 - 0.5 * 0.3 * 4.0, 1e-12);
  EXPECT_NEAR(half.velocity.norm(), 0.6, 1e-12);
  for (double dt : {4.0, 10.0}) {
    const RolledBall end = rollBall(p, v, dt, 0.3);
    EXPECT_NEAR(end.position.x(), 1.0 + 2.4 * 0.6, 1e-12) << dt;
    EXPECT_NEAR(end.position.y(), -1.0 + 2.4 * 0.8, 1e-12) << dt;
    EXPECT_EQ(end.velocity, Eigen::Vector2d::Zero()) << dt;
  }
  // Steps add up to the one long step; a resting ball stays.
  RolledBall stepped{p, v};
  for (int i = 0; i < 30; ++i)
    stepped = rollBall(stepped.position, stepped.velocity, 0.1, 0.3);
  const RolledBall once = rollBall(p, v, 3.0, 0.3);
  EXPECT_NEAR((stepped.position - once.position).norm(), 0.0, 1e-9);
  EXPECT_NEAR((stepped.velocity - once.velocity).norm(), 0.0, 1e-9);
  EXPECT_EQ(rollBall(p, Eigen::Vector2d::Zero(), 5.0, 0.3).position, p);
}

TEST(TeamBall, AnOwnBallOutvotedByTheTeamIsAnOutlierWithoutItsVelocity) {
  std::vector<TeammateBall> mates;
  for (int p = 2; p <= 6; ++p)
    mates.push_back(report(p, -1.0, 2.0, 0.2, 1.0));
  TeammateBall own = report(1, 3.0, -2.0, 0.0, 0.3);
  own.velocityOnField = {1.0, 1.0};
  const TeamBallEstimate e = fuseTeamBall(mates, own, TeamBallParameters{});
  EXPECT_EQ(e.outliers, (std::vector<int>{1}));
  EXPECT_EQ(e.velocity, Eigen::Vector2d::Zero());
  EXPECT_NEAR(e.position.x(), -1.0, 1e-12);
}

TEST(TeamBall, FallenNonFiniteAndUnsureReportsAreLeftOut) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<TeammateBall> mates{report(2, 1.0, 1.0), report(3, nan, 0.0), report(4, 0.0, 0.0, nan),
                                  report(5, 0.0, 0.0, 0.5, 0.0), report(6, -2.0, 0.0)};
  mates.back().fallen = true;
  const TeamBallEstimate e = fuseTeamBall(mates, std::nullopt, TeamBallParameters{});
  ASSERT_TRUE(e.known);
  EXPECT_EQ(e.contributors, 1);
  EXPECT_TRUE(e.position.allFinite());
  EXPECT_NEAR(e.position.x(), 1.0, 1e-12);
}

TEST(TeamBall, TheOrderOfTheReportsDoesNotMatter) {
  std::vector<TeammateBall> mates{report(4, 1.3, 0.2, 1.0), report(2, 1.0, 0.0, 2.0, 0.5),
                                  report(3, 1.1, -0.3, 0.1, 0.7), report(5, -2.0, 0.0)};
  const TeamBallEstimate a = fuseTeamBall(mates, std::nullopt, TeamBallParameters{});
  std::reverse(mates.begin(), mates.end());
  const TeamBallEstimate b = fuseTeamBall(mates, std::nullopt, TeamBallParameters{});
  EXPECT_EQ(a.position, b.position);  // bit for bit
  EXPECT_EQ(a.outliers, b.outliers);
  EXPECT_EQ(a.outliers, (std::vector<int>{5}));
}

}  // namespace
}  // namespace splkit::worldmodel
