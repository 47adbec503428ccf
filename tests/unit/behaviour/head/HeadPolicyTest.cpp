#include "behaviour/head/HeadPolicy.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace splkit::behaviour {
namespace {

constexpr double kPlanningDt = 1.0 / 30.0;

HeadPolicyInput ballAt(double t, const Eigen::Vector2d& ball, double age = 0.0) {
  HeadPolicyInput in;
  in.time = t;
  in.ballKnown = true;
  in.ballInRobot = ball;
  in.ballAge = age;
  in.teamBallKnown = true;
  in.teamBallInRobot = {3.0, -1.0};
  in.poseSigma = 0.1;
  in.headingSigma = 0.05;
  in.landmarksInRobot = {{2.0, 1.0}, {-4.0, 0.0}, {1.0, -1.0}, {9.0, 0.0}};
  return in;
}

TEST(HeadPolicy, BallSeenThenLostLooksAtTheTeamBallThenScans) {
  HeadPolicy policy({});
  const Eigen::Vector2d ball(1.5, 0.5);
  double t = 0.0;
  for (; t < 1.0; t += kPlanningDt) {
    const HeadCommand c = policy.decide(ballAt(t, ball));
    ASSERT_EQ(c.activity, HeadActivity::TrackBall);
    EXPECT_TRUE(c.lookAt);
    EXPECT_DOUBLE_EQ(c.target.x(), 1.5);
    EXPECT_DOUBLE_EQ(c.target.z(), 0.05) << "the ball's centre";
  }
  // Not seen any more: its age grows. Under 1.5 s the predicted ball is still followed.
  const double lastSeen = t;
  std::vector<std::pair<double, HeadActivity>> after;
  for (; t < lastSeen + 5.0; t += kPlanningDt)
    after.emplace_back(t - lastSeen, policy.decide(ballAt(t, ball, t - lastSeen)).activity);
  for (const auto& [age, activity] : after) {
    HeadActivity expected = HeadActivity::Scan;
    if (age < 1.5 - 1e-9) {
      expected = HeadActivity::TrackBall;
    } else if (age < 3.5 - 1e-9) {
      expected = HeadActivity::SearchTeamBall;
    }
    if (std::abs(age - 1.5) > 1e-9 && std::abs(age - 3.5) > 1e-9) {
      EXPECT_EQ(activity, expected) << age;
    }
  }
  const HeadCommand search = policy.decide(ballAt(t, ball, 0.2));
  EXPECT_EQ(search.activity, HeadActivity::TrackBall) << "seen again";
}

TEST(HeadPolicy, WithoutATeamBallTheLostBallIsScannedFor) {
  HeadPolicy policy({});
  HeadPolicyInput in = ballAt(0.0, {1, 0});
  in.teamBallKnown = false;
  in.ballKnown = false;
  const HeadCommand c = policy.decide(in);
  EXPECT_EQ(c.activity, HeadActivity::Scan);
  EXPECT_FALSE(c.lookAt);
}

TEST(HeadPolicy, AnUncertainPoseGlancesAtTheNearestLandmarksInTurn) {
  HeadPolicyParameters p;
  HeadPolicy policy(p);
  std::vector<Eigen::Vector3d> glances;
  int tracking = 0;
  HeadActivity previous = HeadActivity::TrackBall;
  for (double t = 0.0; t < 10.0; t += kPlanningDt) {
    HeadPolicyInput in = ballAt(t, {1.5, 0.0});
    in.poseSigma = 0.8;
    const HeadCommand c = policy.decide(in);
    if (c.activity == HeadActivity::Glance && previous != HeadActivity::Glance) glances.push_back(c.target);
    if (c.activity == HeadActivity::TrackBall) ++tracking;
    previous = c.activity;
  }
  // A glance of 0.6 s every 2.6 s: four in 10 s, alternating between the two nearest in reach
  // ((1, -1) and (2, 1); (-4, 0) is behind the head, (9, 0) too far).
  ASSERT_EQ(glances.size(), 4u);
  EXPECT_EQ(glances[0], Eigen::Vector3d(1.0, -1.0, 0.0));
  EXPECT_EQ(glances[1], Eigen::Vector3d(2.0, 1.0, 0.0));
  EXPECT_EQ(glances[2], glances[0]);
  EXPECT_GT(tracking, 200) << "the ball is still watched most of the time";

  HeadPolicy certain(p);
  for (double t = 0.0; t < 10.0; t += kPlanningDt)
    EXPECT_EQ(certain.decide(ballAt(t, {1.5, 0.0})).activity, HeadActivity::TrackBall);
}

TEST(HeadPolicy, NonFiniteInputsAreNotTrustedAndNeverReachTheCommand) {
  HeadPolicy policy({});
  const double nan = std::numeric_limits<double>::quiet_NaN();
  HeadPolicyInput in = ballAt(0.0, {nan, 0.0});
  in.teamBallInRobot = {nan, 1.0};
  in.headingSigma = nan;  // unknown: uncertain, but no landmark is finite either
  in.landmarksInRobot = {{nan, 1.0}};
  const HeadCommand c = policy.decide(in);
  EXPECT_EQ(c.activity, HeadActivity::Scan);
  EXPECT_TRUE(c.target.allFinite());
  in.time = nan;
  EXPECT_EQ(policy.decide(in).activity, HeadActivity::Scan) << "the last command";
  HeadPolicyInput fallen = ballAt(1.0, {1, 0});
  fallen.upright = false;
  EXPECT_EQ(policy.decide(fallen).activity, HeadActivity::Scan);
  HeadPolicyParameters bad;
  bad.lostAfter = -1.0;
  EXPECT_THROW(HeadPolicy{bad}, std::invalid_argument);
}

}  // namespace
}  // namespace splkit::behaviour
