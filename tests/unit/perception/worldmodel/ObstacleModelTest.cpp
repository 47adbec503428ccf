// The obstacle model: sightings placed on the field by the pose, merged with each other and with
// teammates' reports by distance, teams from the jerseys, and robots forgotten when no longer seen.

#include "perception/worldmodel/ObstacleModel.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace splkit::worldmodel {
namespace {

using localisation::Pose2;
using vision::JerseyColour;

constexpr std::array<JerseyColour, 2> kOurs{JerseyColour::Blue, JerseyColour::Yellow};

vision::RobotPercept robotAt(double x, double y, JerseyColour jersey = JerseyColour::Unknown,
                             double sigma = 0.1) {
  vision::RobotPercept p;
  p.position = {x, y};
  p.covariance = sigma * sigma * Eigen::Matrix2d::Identity();
  p.jersey = jersey;
  p.confidence = 0.9;
  return p;
}

TEST(ObstacleModel, ASightingIsPlacedOnTheFieldByThePose) {
  ObstacleModel m{ObstacleParameters{}};
  // The robot at (1, 2) facing +y sees a red robot 2 m ahead: at (1, 4) on the field, an opponent.
  ASSERT_TRUE(m.seen(robotAt(2, 0, JerseyColour::Red, 0.1), Pose2{1, 2, M_PI / 2}, kOurs, 5.0));
  const ObstacleList l = m.list(5.0);
  ASSERT_EQ(l.obstacles.size(), 1u);
  EXPECT_NEAR(l.obstacles[0].positionOnField.x(), 1.0, 1e-12);
  EXPECT_NEAR(l.obstacles[0].positionOnField.y(), 4.0, 1e-12);
  EXPECT_EQ(l.obstacles[0].team, 1);
  EXPECT_EQ(l.obstacles[0].player, 0);
  EXPECT_DOUBLE_EQ(l.obstacles[0].age, 0.0);
}

TEST(ObstacleModel, SightingsOfOneRobotMergeAndOthersDoNot) {
  ObstacleModel m{ObstacleParameters{}};
  ASSERT_TRUE(m.seen(robotAt(2.0, 0.0), Pose2{}, kOurs, 0.0));
  ASSERT_TRUE(m.seen(robotAt(2.2, 0.0), Pose2{}, kOurs, 0.0));  // 0.2 m: the same robot
  ASSERT_TRUE(m.seen(robotAt(2.0, 1.5), Pose2{}, kOurs, 0.0));  // 1.5 m: another
  const ObstacleList l = m.list(0.0);
  ASSERT_EQ(l.obstacles.size(), 2u);
  // Equal covariances: the merged position is the mean, its variance halved.
  EXPECT_NEAR(l.obstacles[0].positionOnField.x(), 2.1, 1e-12);
  EXPECT_NEAR(l.obstacles[0].covariance(0, 0), 0.005, 1e-12);
  EXPECT_NEAR(l.obstacles[1].positionOnField.y(), 1.5, 1e-12);
}

TEST(ObstacleModel, OwnAndOpponentJerseysDoNotMerge) {
  ObstacleModel m{ObstacleParameters{}};
  ASSERT_TRUE(m.seen(robotAt(2.0, 0.0, JerseyColour::Blue), Pose2{}, kOurs, 0.0));
  ASSERT_TRUE(m.seen(robotAt(2.2, 0.0, JerseyColour::Red), Pose2{}, kOurs, 0.0));
  const ObstacleList l = m.list(0.0);
  ASSERT_EQ(l.obstacles.size(), 2u);
  EXPECT_EQ(l.obstacles[0].team, 0);
  EXPECT_EQ(l.obstacles[1].team, 1);
}

TEST(ObstacleModel, ATeammatesReportNamesTheRobotSeenWhereItStands) {
  ObstacleModel m{ObstacleParameters{}};
  ASSERT_TRUE(m.seen(robotAt(3.0, 0.0), Pose2{}, kOurs, 10.0));
  // Player 4 said 2 s ago it stood 0.3 m from there: the same robot, now known as player 4; the fresh
  // sighting outweighs the older report.
  ASSERT_TRUE(m.reported(4, {3.3, 0.0}, 8.0));
  // Player 2 stands elsewhere.
  ASSERT_TRUE(m.reported(2, {-2.0, 1.0}, 9.0));
  const ObstacleList l = m.list(10.0);
  ASSERT_EQ(l.obstacles.size(), 2u);
  EXPECT_EQ(l.obstacles[0].player, 4);
  EXPECT_EQ(l.obstacles[0].team, 0);
  EXPECT_GT(l.obstacles[0].positionOnField.x(), 3.0);
  EXPECT_LT(l.obstacles[0].positionOnField.x(), 3.05);
  EXPECT_EQ(l.obstacles[1].player, 2);
  EXPECT_DOUBLE_EQ(l.obstacles[1].age, 1.0);
  // A later report from player 4 updates its own track, however far it walked.
  ASSERT_TRUE(m.reported(4, {0.0, -2.0}, 10.5));
  EXPECT_EQ(m.list(10.5).obstacles.size(), 2u);
}

TEST(ObstacleModel, RobotsAgeOutAndTheirUncertaintyGrows) {
  ObstacleParameters p;
  p.seenMaxAge = 3;
  p.reportedMaxAge = 10;
  ObstacleModel m(p);
  ASSERT_TRUE(m.seen(robotAt(2.0, 0.0), Pose2{}, kOurs, 0.0));
  ASSERT_TRUE(m.reported(3, {-3.0, 0.0}, 0.0));
  const ObstacleList early = m.list(2.0);
  ASSERT_EQ(early.obstacles.size(), 2u);
  EXPECT_DOUBLE_EQ(early.obstacles[0].age, 2.0);
  EXPECT_NEAR(early.obstacles[0].covariance(0, 0), 0.01 + p.walkSpeed * p.walkSpeed * 2.0, 1e-12);
  const ObstacleList later = m.list(4.0);  // the sighting is gone, the report stays
  ASSERT_EQ(later.obstacles.size(), 1u);
  EXPECT_EQ(later.obstacles[0].player, 3);
  EXPECT_TRUE(m.list(10.5).obstacles.empty());
}

TEST(ObstacleModel, BadSightingsAreRefusedAndCounted) {
  ObstacleModel m{ObstacleParameters{}};
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(m.seen(robotAt(nan, 0.0), Pose2{}, kOurs, 0.0));
  EXPECT_FALSE(m.seen(robotAt(20.0, 0.0), Pose2{}, kOurs, 0.0));
  EXPECT_FALSE(m.seen(robotAt(1.0, 0.0), Pose2{nan, 0, 0}, kOurs, 0.0));
  vision::RobotPercept unsure = robotAt(1.0, 0.0);
  unsure.confidence = 0.1;
  EXPECT_FALSE(m.seen(unsure, Pose2{}, kOurs, 0.0));
  vision::RobotPercept notSpd = robotAt(1.0, 0.0);
  notSpd.covariance << 1, 3, 3, 1;
  EXPECT_FALSE(m.seen(notSpd, Pose2{}, kOurs, 0.0));
  EXPECT_FALSE(m.reported(0, {1.0, 0.0}, 0.0));
  EXPECT_FALSE(m.reported(2, {nan, 0.0}, 0.0));
  EXPECT_EQ(m.rejected(), 7u);
  EXPECT_TRUE(m.list(0.0).obstacles.empty());
}

TEST(ObstacleModel, UnknownOwnColoursLeaveTheTeamUnknown) {
  ObstacleModel m{ObstacleParameters{}};
  const std::array<JerseyColour, 2> unknown{JerseyColour::Unknown, JerseyColour::Unknown};
  ASSERT_TRUE(m.seen(robotAt(1.0, 0.0, JerseyColour::Red), Pose2{}, unknown, 0.0));
  EXPECT_EQ(m.list(0.0).obstacles[0].team, -1);
}

TEST(ObstacleModel, TheTrackCountIsBounded) {
  ObstacleParameters p;
  p.maxTracks = 3;
  ObstacleModel m(p);
  for (int i = 0; i < 5; ++i)
    ASSERT_TRUE(m.seen(robotAt(1.0, i * 1.0), Pose2{}, kOurs, i * 0.1));
  const ObstacleList l = m.list(0.4);
  ASSERT_EQ(l.obstacles.size(), 3u);
  EXPECT_NEAR(l.obstacles[0].positionOnField.y(), 2.0, 1e-12);  // the two oldest went
}

}  // namespace
}  // namespace splkit::worldmodel
