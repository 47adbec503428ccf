// The Localiser as a whole on synthetic percepts: global localisation from the own half, the hand-over
// to the Kalman filter and back, a kidnap recovered, the symmetry held by the game state and broken by a
// teammate's ball, and garbage that never reaches the estimate.

#include "perception/localisation/Localiser.h"

#include <gtest/gtest.h>

#include "tests/unit/perception/localisation/SyntheticPercepts.h"

namespace splkit::localisation {
namespace {

constexpr std::int64_t kFrameNs = 33'333'333;

// A robot walking a slow circle, its odometry reporting 10 % short (the walk's measured drift).
class Walker {
 public:
  explicit Walker(Pose2 start) : truth_(start) {}
  void step(Localiser& l, const FieldDescription& field, Random& rng, const Pose2& move = {0.01, 0, 0.01}) {
    truth_ = truth_ * move;
    odometry_ = odometry_ * Pose2{0.9 * move.x, 0.9 * move.y, move.theta};
    l.odometry(odometry_.vector());
    time_ += kFrameNs;
    l.percepts(testing::perceive(field, truth_, rng, time_));
  }
  Pose2& truth() { return truth_; }

 private:
  Pose2 truth_;
  Pose2 odometry_;
  std::int64_t time_ = 0;
};

double positionError(const PoseEstimate& e, const Pose2& truth) {
  return std::hypot(e.pose.x() - truth.x, e.pose.y() - truth.y);
}
double headingError(const PoseEstimate& e, const Pose2& truth) {
  return std::abs(wrapAngle(e.pose.z() - truth.theta));
}

GameContext phase(GameContext::Phase p) {
  GameContext g;
  g.phase = p;
  return g;
}

TEST(Localiser, FindsItselfInTheOwnHalfAndHandsOverToTheKalmanFilter) {
  const FieldDescription field;
  Localiser l(field, {}, 7);
  l.game(phase(GameContext::Phase::Initial));
  Random rng(3);
  Walker w({-2.0, -1.0, 0.4});
  for (int i = 0; i < 150; ++i)
    w.step(l, field, rng);
  const PoseEstimate e = l.estimate();
  ASSERT_TRUE(e.valid);
  EXPECT_LT(positionError(e, w.truth()), 0.15);
  EXPECT_LT(headingError(e, w.truth()), 0.1);
  EXPECT_EQ(e.mode, FilterMode::Kalman);
  EXPECT_GE(e.toKalman, 1u);
}

TEST(Localiser, RecoversFromAKidnapThroughTheParticleFilter) {
  const FieldDescription field;
  Localiser l(field, {}, 11);
  l.game(phase(GameContext::Phase::Playing));
  l.resetTo({-2.0, -1.0, 0.4}, Eigen::Vector3d(0.01, 0.01, 0.01).asDiagonal());
  Random rng(5);
  Walker w({-2.0, -1.0, 0.4});
  for (int i = 0; i < 60; ++i)
    w.step(l, field, rng);
  ASSERT_LT(positionError(l.estimate(), w.truth()), 0.2);
  // Picked up and put down without a word, in the half it was in: which half, nothing it sees can tell
  // (the field is point-symmetric); the team ball can (ATeammatesBallFlipsAMirroredBelief).
  w.truth() = {-0.8, 1.8, -2.0};
  int recovered = -1;
  for (int i = 0; i < 600 && recovered < 0; ++i) {
    w.step(l, field, rng);
    const PoseEstimate e = l.estimate();
    if (positionError(e, w.truth()) < 0.3 && headingError(e, w.truth()) < 0.26) recovered = i;
  }
  ASSERT_GE(recovered, 0) << "not recovered in 20 s";
  const PoseEstimate e = l.estimate();
  EXPECT_GE(e.toParticles, 1u);
  EXPECT_GE(e.injections, 1u);
}

TEST(Localiser, KeepsTheOwnHalfAtTheStartOfAGame) {
  const FieldDescription field;
  Random rng(9);
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    Localiser l(field, {}, seed);
    l.game(phase(GameContext::Phase::Initial));
    Walker w({-1.5, 2.9, -M_PI / 2});  // at the side line, facing the field
    for (int i = 0; i < 120; ++i)
      w.step(l, field, rng, {0.005, 0, 0});
    const PoseEstimate e = l.estimate();
    EXPECT_LT(positionError(e, w.truth()), 0.3) << "seed " << seed;
    EXPECT_LT(e.pose.x(), 0.0) << "seed " << seed;
  }
}

// After a goal the READY begins with robots wherever play left them: a robot in the opponent half stays
// there, where a READY entered from the side lines would have taken that belief for the mirror.
TEST(Localiser, TheReadyAfterAGoalKeepsARobotInTheOpponentHalf) {
  const FieldDescription field;
  for (const bool played : {true, false}) {
    Localiser l(field, {}, 5);
    l.game(phase(played ? GameContext::Phase::Playing : GameContext::Phase::Initial));
    l.resetTo({2.0, 1.0, 2.5}, Eigen::Vector3d(0.01, 0.01, 0.01).asDiagonal());
    Random rng(4);
    Walker w({2.0, 1.0, 2.5});
    for (int i = 0; i < 30; ++i)
      w.step(l, field, rng);
    l.game(phase(GameContext::Phase::Ready));
    for (int i = 0; i < 30; ++i)
      w.step(l, field, rng);
    const PoseEstimate e = l.estimate();
    if (played) {
      EXPECT_LT(positionError(e, w.truth()), 0.3);
      EXPECT_EQ(e.symmetryFlips, 0u);
    } else {
      EXPECT_LT(e.pose.x(), 0.0) << "a READY from the side lines: the own half by the rules";
    }
  }
}

TEST(Localiser, ComesBackFromAPenaltyAtTheOwnSideLine) {
  const FieldDescription field;
  Localiser l(field, {}, 13);
  GameContext g = phase(GameContext::Phase::Playing);
  l.game(g);
  l.resetTo({2.0, 0.0, 0.0}, Eigen::Vector3d(0.01, 0.01, 0.01).asDiagonal());
  g.penalised = true;
  l.game(g);
  g.penalised = false;
  l.game(g);
  Random rng(2);
  const Pose2 entry{-(field.length / 2 - field.penaltyMarkDistance), -field.width / 2, M_PI / 2};
  Walker w(entry);
  for (int i = 0; i < 90; ++i)
    w.step(l, field, rng, {0.005, 0, 0});
  const PoseEstimate e = l.estimate();
  EXPECT_LT(positionError(e, w.truth()), 0.3);
  EXPECT_LT(headingError(e, w.truth()), 0.26);
}

TEST(Localiser, ATeammatesBallFlipsAMirroredBelief) {
  const FieldDescription field;
  Localiser l(field, {}, 17);
  l.game(phase(GameContext::Phase::Playing));
  const Pose2 truth{-2.0, 1.0, 0.3};
  l.resetTo(mirrored(truth), Eigen::Vector3d(0.01, 0.01, 0.01).asDiagonal());
  Random rng(4);
  Walker w(truth);
  const Eigen::Vector2d ball{-2.5, 0.5};  // far enough from the centre for its mirror to differ
  worldmodel::BallEstimate own;
  worldmodel::TeamBallEstimate team;
  team.known = true;
  team.contributors = 3;
  team.othersKnown = true;
  team.othersContributors = 3;
  team.othersPosition = ball;
  team.position = ball;
  for (int i = 0; i < 60; ++i) {
    w.step(l, field, rng, {0.0, 0, 0});
    own.known = true;
    own.restingFor = 10;  // at rest since long before the teammates' reports
    own.positionInRobot = w.truth().toLocal(ball);
    l.teamBall(team, own);
  }
  const PoseEstimate e = l.estimate();
  EXPECT_GE(e.symmetryFlips, 1u);
  EXPECT_LT(positionError(e, w.truth()), 0.3);
}

TEST(Localiser, RejectsGarbageAndCountsIt) {
  const FieldDescription field;
  Localiser l(field, {}, 19);
  const Pose2 truth{-2.0, -1.0, 0.4};
  l.resetTo(truth, Eigen::Vector3d(0.01, 0.01, 0.01).asDiagonal());
  Random rng(6);
  l.odometry({0, 0, 0});
  l.odometry({std::nan(""), 0, 0});
  l.odometry({50, 0, 0});  // 50 m in one frame: a reset, not a step
  vision::CameraPercepts bad = testing::perceive(field, truth, rng, kFrameNs);
  ASSERT_FALSE(bad.intersections.empty());
  bad.intersections[0].position.x() = std::nan("");
  bad.goalPosts.push_back({});
  bad.goalPosts.back().position = {1e9, 0};
  l.percepts(bad);
  l.percepts(vision::CameraPercepts{});  // nothing seen: prediction only
  const PoseEstimate e = l.estimate();
  EXPECT_GE(e.odometryRejected, 2u);
  EXPECT_GE(e.perceptsRejected, 2u);
  EXPECT_TRUE(e.pose.allFinite());
  EXPECT_LT(positionError(e, truth), 0.2);
}

}  // namespace
}  // namespace splkit::localisation

namespace splkit::localisation {
namespace {

TEST(Localiser, DeadReckonsOnOdometryAloneFromAKnownStart) {
  const FieldDescription field;
  Localiser l(field, {}, 23);
  l.knownStart({-3.0, 1.0, 0.0}, Eigen::Vector3d(0.04, 0.04, 0.04).asDiagonal());
  l.game(phase(GameContext::Phase::Initial));  // the known start, not the whole own half
  ASSERT_TRUE(l.estimate().valid);
  const double startVariance = l.estimate().covariance(0, 0);
  Pose2 odometry{0.4, -0.2, 0.1};  // the walk's frame need not start at the robot's pose
  l.odometry(odometry.vector());
  for (int i = 0; i < 30; ++i) {
    odometry = odometry * Pose2{0.05, 0.0, 0.0};
    l.odometry(odometry.vector());
  }
  const PoseEstimate e = l.estimate();
  EXPECT_NEAR(e.pose.x(), -1.5, 0.05);
  EXPECT_NEAR(e.pose.y(), 1.0, 0.05);
  EXPECT_NEAR(e.pose.z(), 0.0, 0.02);
  EXPECT_GT(e.covariance(0, 0), startVariance);  // the belief widens while nothing is seen
}

}  // namespace
}  // namespace splkit::localisation

namespace splkit::localisation {
namespace {

// A stale report, a single teammate, a ball near the centre (where the mirror lies close by) or reports
// from before the ball came to rest (it was kicked or placed since) are no reason to turn a good pose
// round; the same evidence without those flaws does turn it (the control).
TEST(Localiser, WeakTeamBallEvidenceFlipsNothing) {
  const FieldDescription field;
  const Pose2 truth{-2.0, 1.0, 0.3};
  worldmodel::TeamBallEstimate good;
  good.known = good.othersKnown = true;
  good.contributors = good.othersContributors = 3;
  const Eigen::Vector2d ball{-2.5, 0.5};
  good.othersPosition = -ball;  // where the mirror of the truth would see it
  auto stale = good, single = good, central = good, moved = good;
  stale.othersAge = 5.0;
  single.othersContributors = 1;
  central.othersPosition = Eigen::Vector2d(-0.3, -0.2);
  moved.othersOldestAge = 4.0;  // the own ball has rested 3 s (below)
  for (const auto& [name, team] : {std::pair{"stale", stale},
                                   {"single", single},
                                   {"central", central},
                                   {"moved", moved},
                                   {"control", good}}) {
    Localiser l(field, {}, 29);
    l.game(phase(GameContext::Phase::Playing));
    l.resetTo(truth, Eigen::Vector3d(0.01, 0.01, 0.01).asDiagonal());
    Random rng(8);
    Walker w(truth);
    worldmodel::BallEstimate own;
    own.known = true;
    own.restingFor = 3.0;
    for (int i = 0; i < 90; ++i) {
      w.step(l, field, rng, {0.0, 0, 0});
      own.positionInRobot =
          w.truth().toLocal(std::string(name) == "central" ? Eigen::Vector2d(0.3, 0.2) : ball);
      l.teamBall(team, own);
    }
    EXPECT_EQ(l.estimate().symmetryFlips, std::string(name) == "control" ? 1u : 0u) << name;
  }
}

}  // namespace
}  // namespace splkit::localisation

namespace splkit::localisation {
namespace {

// While the body is down the camera looks from nowhere the robot frame expects: percepts then change
// nothing, and the fall hands the Kalman filter's belief back to the particles, widened.
TEST(Localiser, AFallWidensTheBeliefAndItsPerceptsAreIgnored) {
  const FieldDescription field;
  Localiser l(field, {}, 31);
  const Pose2 truth{-2.0, 1.0, 0.3};
  l.resetTo(truth, Eigen::Vector3d(0.01, 0.01, 0.01).asDiagonal());
  ASSERT_EQ(l.mode(), FilterMode::Kalman);
  Random rng(3);
  l.odometry({0, 0, 0});
  l.body(BodyState::Lying);
  l.odometry({0.01, 0, 0});
  EXPECT_EQ(l.mode(), FilterMode::Particles);
  const std::uint64_t used = l.estimate().perceptsUsed;
  l.percepts(testing::perceive(field, {2.0, -1.0, 0.0}, rng, kFrameNs));  // a view from elsewhere
  EXPECT_EQ(l.estimate().perceptsUsed, used);
  l.body(BodyState::Upright);
  l.percepts(testing::perceive(field, truth, rng, 2 * kFrameNs));
  EXPECT_GT(l.estimate().perceptsUsed, used);
  EXPECT_LT(std::hypot(l.estimate().pose.x() - truth.x, l.estimate().pose.y() - truth.y), 0.3);
}

}  // namespace
}  // namespace splkit::localisation
