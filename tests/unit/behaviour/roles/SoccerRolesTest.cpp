#include "behaviour/roles/SoccerRoles.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "behaviour/allocation/Ahp.h"

namespace splkit::roles {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

BallView ballAt(double x, double y) {
  BallView b;
  b.known = true;
  b.position = Eigen::Vector2d(x, y);
  return b;
}

// Ball positions over the whole field: centre, each half, near the touch lines, corners and goal lines.
std::vector<Eigen::Vector2d> fieldBalls() {
  std::vector<Eigen::Vector2d> balls;
  for (double x = -4.5; x <= 4.5 + 1e-9; x += 0.75) {
    for (double y = -3.0; y <= 3.0 + 1e-9; y += 0.5)
      balls.emplace_back(x, y);
  }
  return balls;
}

// 2D cross product: 0 when a and b are parallel.
double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

bool insideField(const Eigen::Vector2d& p, const FieldGeometry& f) {
  return std::abs(p.x()) <= f.halfLength + 1e-12 && std::abs(p.y()) <= f.halfWidth + 1e-12;
}
bool insidePenaltyArea(const Eigen::Vector2d& p, const FieldGeometry& f) {
  return p.x() < -f.halfLength + f.penaltyAreaDepth && std::abs(p.y()) < f.penaltyAreaHalfWidth;
}
bool insideGoalArea(const Eigen::Vector2d& p, const FieldGeometry& f) {
  return p.x() > -f.halfLength && p.x() <= -f.halfLength + f.goalAreaDepth + 1e-12 &&
         std::abs(p.y()) <= f.goalAreaHalfWidth + 1e-12;
}

// Runs `call` and expects std::invalid_argument whose message names `field`.
void expectThrowsNaming(const std::function<void()>& call, const std::string& field) {
  try {
    call();
    ADD_FAILURE() << "no exception; expected one naming " << field;
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what() << " does not name " << field;
  }
}

TEST(SoccerRoles, NamesRoundTripAndIndexInAllocatorOrder) {
  EXPECT_STREQ(name(SoccerRole::Goalkeeper), "goalkeeper");
  EXPECT_STREQ(name(SoccerRole::Striker), "striker");
  EXPECT_STREQ(name(SoccerRole::Supporter), "supporter");
  EXPECT_STREQ(name(SoccerRole::Defender), "defender");
  for (SoccerRole r : kAllSoccerRoles)
    EXPECT_EQ(parseSoccerRole(name(r)), r);
  EXPECT_FALSE(parseSoccerRole("keeper"));
  EXPECT_FALSE(parseSoccerRole("Striker"));
  EXPECT_FALSE(parseSoccerRole(""));
  // RoleAssigner indexes its arrays by these values.
  for (std::size_t i = 0; i < kAllSoccerRoles.size(); ++i)
    EXPECT_EQ(static_cast<std::size_t>(kAllSoccerRoles[i]), i);
}

TEST(SoccerRoles, StrikerStandsBehindTheBallOnTheLineFromTheOpponentGoal) {
  const FieldGeometry f;
  const TargetParams p;
  const Eigen::Vector2d goal = f.opponentGoal();
  for (const Eigen::Vector2d& b :
       {Eigen::Vector2d(0, 0), Eigen::Vector2d(2, 1), Eigen::Vector2d(-3, -2), Eigen::Vector2d(4, 2.5),
        Eigen::Vector2d(3.5, 0.3), Eigen::Vector2d(-4.4, 2.9)}) {
    SCOPED_TRACE(testing::Message() << "ball " << b.transpose());
    const RolePose s = rolePose(SoccerRole::Striker, ballAt(b.x(), b.y()), f, p);
    EXPECT_NEAR((s.position - b).norm(), p.kickDistance, 1e-12);
    // On the far side of the ball from the goal, on the goal-ball line.
    EXPECT_NEAR((s.position - goal).norm(), (b - goal).norm() + p.kickDistance, 1e-9);
    EXPECT_NEAR(cross(s.position - b, b - goal), 0, 1e-9);
    // Facing the goal: the kick direction.
    const Eigen::Vector2d toGoal = (goal - s.position).normalized();
    EXPECT_NEAR(std::cos(s.heading), toGoal.x(), 1e-9);
    EXPECT_NEAR(std::sin(s.heading), toGoal.y(), 1e-9);
  }
  // On the centre line the striker is straight behind, facing +x.
  const RolePose centre = rolePose(SoccerRole::Striker, ballAt(1, 0), f, p);
  EXPECT_NEAR(centre.position.x(), 0.8, 1e-12);
  EXPECT_NEAR(centre.position.y(), 0.0, 1e-12);
  EXPECT_NEAR(centre.heading, 0.0, 1e-12);
}

TEST(SoccerRoles, DefenderIsBetweenTheBallAndItsGoalOutsideThePenaltyArea) {
  const FieldGeometry f;
  const TargetParams p;
  const Eigen::Vector2d goal = f.ownGoal();
  // A far ball: exactly a third of the way from the goal centre.
  const Eigen::Vector2d third = roleTarget(SoccerRole::Defender, ballAt(3, 0), f, p);
  EXPECT_NEAR(third.x(), -2.0, 1e-12);
  EXPECT_NEAR(third.y(), 0.0, 1e-12);
  for (const Eigen::Vector2d& b :
       {Eigen::Vector2d(0, 0), Eigen::Vector2d(2, -2), Eigen::Vector2d(-1, 2.5), Eigen::Vector2d(-2, 0.5),
        Eigen::Vector2d(4.5, 3), Eigen::Vector2d(-2.2, -2.9)}) {
    SCOPED_TRACE(testing::Message() << "ball " << b.transpose());
    const RolePose d = rolePose(SoccerRole::Defender, ballAt(b.x(), b.y()), f, p);
    // On the segment ball -> goal centre, strictly between them.
    EXPECT_NEAR(cross(d.position - goal, b - goal), 0, 1e-9);
    const double t = (d.position - goal).dot(b - goal) / (b - goal).squaredNorm();
    EXPECT_GT(t, 0.0);
    EXPECT_LT(t, 1.0);
    EXPECT_GE(t, p.defenderFraction - 1e-12);
    EXPECT_FALSE(insidePenaltyArea(d.position, f)) << d.position.transpose();
    EXPECT_TRUE(insideField(d.position, f));
  }
  // A ball inside the penalty area: the defender waits just outside it, on the field.
  for (const Eigen::Vector2d& b :
       {Eigen::Vector2d(-4, 0.5), Eigen::Vector2d(-3.2, -1.8), Eigen::Vector2d(-4.5, 0)}) {
    SCOPED_TRACE(testing::Message() << "ball " << b.transpose());
    const Eigen::Vector2d d = roleTarget(SoccerRole::Defender, ballAt(b.x(), b.y()), f, p);
    EXPECT_FALSE(insidePenaltyArea(d, f)) << d.transpose();
    EXPECT_TRUE(insideField(d, f));
    // At the nearest point outside the area (with its margin), so no farther than the area is deep.
    EXPECT_LE((d - b).norm(), f.penaltyAreaDepth + p.defenderAreaMargin + 1e-12);
  }
}

TEST(SoccerRoles, GoalkeeperStaysInsideItsAreaBetweenBallAndGoal) {
  const FieldGeometry f;
  const TargetParams p;
  const Eigen::Vector2d goal = f.ownGoal();
  const Eigen::Vector2d home = roleTarget(SoccerRole::Goalkeeper, ballAt(0, 0), f, p);
  EXPECT_NEAR(home.x(), -4.0, 1e-12);
  EXPECT_NEAR(home.y(), 0.0, 1e-12);
  for (const Eigen::Vector2d& b : fieldBalls()) {
    SCOPED_TRACE(testing::Message() << "ball " << b.transpose());
    const RolePose k = rolePose(SoccerRole::Goalkeeper, ballAt(b.x(), b.y()), f, p);
    EXPECT_TRUE(insideGoalArea(k.position, f)) << k.position.transpose();
    EXPECT_TRUE(insidePenaltyArea(k.position, f)) << k.position.transpose();
    EXPECT_GE(k.position.x(), -f.halfLength + p.keeperLineMargin - 1e-12);
    if (b.x() > -f.halfLength + f.goalAreaDepth) {
      // A ball outside the goal area: on the goal-ball line, nearer the ball than the goal centre is.
      EXPECT_NEAR(cross(k.position - goal, b - goal), 0, 1e-9);
      EXPECT_LT((k.position - b).norm(), (goal - b).norm());
      EXPECT_GT((k.position - b).dot(goal - b), 0) << "the keeper must be on the goal's side of the ball";
    }
  }
}

TEST(SoccerRoles, SupporterIsAheadOnTheRoomierSideClearOfTheStrikerInsideTheField) {
  const FieldGeometry f;
  for (const double side : {1.5, 0.3}) {  // 0.3: too little offset, the separation rule must step in
    TargetParams p;
    p.supporterSide = side;
    for (const Eigen::Vector2d& b : fieldBalls()) {
      SCOPED_TRACE(testing::Message() << "supporterSide " << side << " ball " << b.transpose());
      const BallView ball = ballAt(b.x(), b.y());
      const Eigen::Vector2d s = roleTarget(SoccerRole::Supporter, ball, f, p);
      const Eigen::Vector2d striker = roleTarget(SoccerRole::Striker, ball, f, p);
      EXPECT_GE((s - striker).norm(), 1.0)
          << "supporter " << s.transpose() << " striker " << striker.transpose();
      EXPECT_GE((s - striker).norm(), p.supporterSeparation - 1e-12);
      EXPECT_TRUE(insideField(s, f)) << s.transpose();
      // Toward the opponent goal line, as far as the field allows.
      EXPECT_GE(s.x(), std::min(b.x() + p.supporterForward, f.halfLength - p.fieldMargin) - 1e-12);
      // Toward the touch line with more room.
      const double roomier = b.y() > 0 ? -1.0 : 1.0;
      EXPECT_GT(roomier * (s.y() - b.y()), 0) << s.transpose();
    }
  }
}

TEST(SoccerRoles, UnknownOrStaleBallGivesSearchAndHomePositions) {
  const FieldGeometry f;
  const TargetParams p;
  BallView unknown;
  unknown.known = false;
  unknown.position = Eigen::Vector2d(kNaN, kNaN);  // ignored while unknown
  unknown.age = kNaN;
  const Eigen::Vector2d striker = roleTarget(SoccerRole::Striker, unknown, f, p);
  const Eigen::Vector2d supporter = roleTarget(SoccerRole::Supporter, unknown, f, p);
  EXPECT_TRUE(striker.isApprox(Eigen::Vector2d(0, 0)));
  EXPECT_NEAR(supporter.x(), 1.5, 1e-12);
  EXPECT_NEAR(supporter.y(), -1.0, 1e-12);
  EXPECT_GE((striker - supporter).norm(), 1.0);
  // Goalkeeper and defender at home: their places for a kick-off ball.
  const BallView kickOff = ballAt(0, 0);
  EXPECT_TRUE(roleTarget(SoccerRole::Goalkeeper, unknown, f, p)
                  .isApprox(roleTarget(SoccerRole::Goalkeeper, kickOff, f, p)));
  EXPECT_TRUE(roleTarget(SoccerRole::Defender, unknown, f, p)
                  .isApprox(roleTarget(SoccerRole::Defender, kickOff, f, p)));
  EXPECT_FALSE(insidePenaltyArea(roleTarget(SoccerRole::Defender, unknown, f, p), f));
  EXPECT_FALSE(currentBall(unknown, f, p));
  // A ball older than maxBallAge counts as unknown.
  BallView stale = ballAt(3, 2);
  stale.age = p.maxBallAge + 0.1;
  EXPECT_FALSE(currentBall(stale, f, p));
  for (SoccerRole r : kAllSoccerRoles) {
    EXPECT_TRUE(roleTarget(r, stale, f, p).isApprox(roleTarget(r, unknown, f, p), 1e-12)) << name(r);
  }
  // The search positions are fractions of the field's half extents.
  TargetParams moved = p;
  moved.strikerSearch = Eigen::Vector2d(-0.5, 0.5);
  EXPECT_TRUE(roleTarget(SoccerRole::Striker, unknown, f, moved).isApprox(Eigen::Vector2d(-2.25, 1.5)));
  stale.age = p.maxBallAge - 0.1;
  ASSERT_TRUE(currentBall(stale, f, p));
  EXPECT_TRUE(currentBall(stale, f, p)->isApprox(Eigen::Vector2d(3, 2)));
}

TEST(SoccerRoles, AnOldRollingBallIsBroughtUpToNow) {
  const FieldGeometry f;
  TargetParams p;
  p.maxBallAge = 20;
  BallView b = ballAt(0, 0);
  b.velocity = Eigen::Vector2d(1, 0);
  b.age = 1;  // still rolling: 1 * 1 - 0.35 / 2
  ASSERT_TRUE(currentBall(b, f, p));
  EXPECT_NEAR(currentBall(b, f, p)->x(), 0.825, 1e-12);
  EXPECT_NEAR(roleTarget(SoccerRole::Striker, b, f, p).x(), 0.625, 1e-12);
  b.age = 10;  // stopped after 1 / 0.35 s, having rolled 1 / 0.7 m
  EXPECT_NEAR(currentBall(b, f, p)->x(), 1.0 / 0.7, 1e-12);
  b.velocity = Eigen::Vector2d(0, 3);  // would roll over the touch line: clamped to it
  EXPECT_NEAR(currentBall(b, f, p)->y(), f.halfWidth, 1e-12);
}

TEST(SoccerRoles, CostsByHand) {
  RobotCondition r;
  r.position = Eigen::Vector2d(0, 0);
  r.heading = 0;
  r.speed = 0.25;
  r.turnRate = 0.8;
  const CostParams p;
  // Straight ahead, already facing the final heading.
  alloc::Costs c = poseCosts(r, {Eigen::Vector2d(2, 0), 0.0}, p);
  EXPECT_DOUBLE_EQ(c[0], 8.0);
  EXPECT_DOUBLE_EQ(c[1], 2.0);
  EXPECT_DOUBLE_EQ(c[2], 2.0);
  // Facing left: a long walk turns to the target first (pi/2), then is aligned.
  r.heading = kPi / 2;
  c = poseCosts(r, {Eigen::Vector2d(2, 0), 0.0}, p);
  EXPECT_DOUBLE_EQ(c[0], 8.0 + (kPi / 2) / 0.8);
  // ... and to the final heading (facing back, pi) on arrival: pi/2 + pi.
  c = poseCosts(r, {Eigen::Vector2d(2, 0), kPi}, p);
  EXPECT_NEAR(c[0], 8.0 + (kPi / 2 + kPi) / 0.8, 1e-12);
  // A short step side-steps and turns once, straight to the final heading.
  c = poseCosts(r, {Eigen::Vector2d(0.3, 0), 0.0}, p);
  EXPECT_NEAR(c[0], 0.3 / 0.25 + (kPi / 2) / 0.8, 1e-12);
  // Everything at once: (walk 8 s + get-up 6 s) / confidence 0.5; energy 2 m * (1 + 2 * 0.25) / 0.5.
  r.heading = 0;
  r.fallen = true;
  r.localisationConfidence = 0.5;
  r.battery = 0.5;
  r.temperature = 0.5;
  c = poseCosts(r, {Eigen::Vector2d(2, 0), 0.0}, p);
  EXPECT_DOUBLE_EQ(c[0], 28.0);
  EXPECT_DOUBLE_EQ(c[1], 6.0);
  EXPECT_DOUBLE_EQ(c[2], 2.0);
  // roleCosts is poseCosts to the role's pose.
  const BallView ball = ballAt(1.5, -1);
  for (SoccerRole role : kAllSoccerRoles) {
    const alloc::Costs byRole = roleCosts(role, r, ball);
    const alloc::Costs byPose = poseCosts(r, rolePose(role, ball), p);
    EXPECT_EQ(byRole, byPose) << name(role);
    EXPECT_DOUBLE_EQ(byRole[2], (roleTarget(role, ball) - r.position).norm()) << name(role);
  }
}

TEST(SoccerRoles, CostsGrowWithDistance) {
  const FieldGeometry f;
  const BallView ball = ballAt(1, 1);
  for (SoccerRole role : kAllSoccerRoles) {
    const RolePose target = rolePose(role, ball, f);
    // Robots on one ray from the target, all facing the same way (not at the target): farther is costlier
    // on every criterion.
    for (const double bearing : {0.3, 2.0, -2.5}) {
      alloc::Costs previous{-1, -1, -1};
      for (double d = 0.0; d <= 6.0; d += 0.25) {
        RobotCondition r;
        r.position = target.position + d * Eigen::Vector2d(std::cos(bearing), std::sin(bearing));
        r.heading = 1.0;
        const alloc::Costs c = roleCosts(role, r, ball, f);
        SCOPED_TRACE(testing::Message() << name(role) << " bearing " << bearing << " d " << d);
        EXPECT_NEAR(c[2], d, 1e-9);
        EXPECT_GT(c[0], previous[0]);
        EXPECT_GT(c[1], previous[1]);
        EXPECT_GT(c[2], previous[2]);
        previous = c;
      }
    }
  }
}

RobotCondition standardRobot() {
  RobotCondition r;
  r.position = Eigen::Vector2d(-1, 2);
  r.heading = -0.5;
  return r;
}

TEST(SoccerRoles, EnergyGrowsAsTheBatteryEmptiesOnlyEnergy) {
  const BallView ball = ballAt(2, -1);
  for (SoccerRole role : kAllSoccerRoles) {
    RobotCondition r = standardRobot();
    const alloc::Costs full = roleCosts(role, r, ball);
    alloc::Costs previous = full;
    for (double battery = 0.9; battery >= 0.05 - 1e-12; battery -= 0.05) {
      r.battery = battery;
      const alloc::Costs c = roleCosts(role, r, ball);
      EXPECT_GT(c[1], previous[1]) << name(role) << " battery " << battery;
      EXPECT_DOUBLE_EQ(c[0], full[0]);
      EXPECT_DOUBLE_EQ(c[2], full[2]);
      previous = c;
    }
    // Below the floor a flat battery stays finite and no worse than the floor.
    r.battery = 0;
    EXPECT_DOUBLE_EQ(roleCosts(role, r, ball)[1], previous[1]) << name(role);
    EXPECT_TRUE(std::isfinite(previous[1]));
  }
}

TEST(SoccerRoles, EnergyGrowsWithJointTemperatureOnlyEnergy) {
  const BallView ball = ballAt(-2, 0.5);
  for (SoccerRole role : kAllSoccerRoles) {
    RobotCondition r = standardRobot();
    const alloc::Costs cool = roleCosts(role, r, ball);
    alloc::Costs previous = cool;
    for (double t = 0.1; t <= 1.0 + 1e-12; t += 0.1) {
      r.temperature = t;
      const alloc::Costs c = roleCosts(role, r, ball);
      EXPECT_GT(c[1], previous[1]) << name(role) << " temperature " << t;
      EXPECT_DOUBLE_EQ(c[0], cool[0]);
      EXPECT_DOUBLE_EQ(c[2], cool[2]);
      previous = c;
    }
    EXPECT_NEAR(previous[1], 3 * cool[1], 1e-9) << "at the limit walking costs 1 + 2 times as much";
  }
}

TEST(SoccerRoles, TimeGrowsAsLocalisationConfidenceFalls) {
  const BallView ball = ballAt(0.5, 2);
  for (SoccerRole role : kAllSoccerRoles) {
    RobotCondition r = standardRobot();
    const alloc::Costs sure = roleCosts(role, r, ball);
    alloc::Costs previous = sure;
    for (double conf = 0.9; conf >= 0.1 - 1e-12; conf -= 0.1) {
      r.localisationConfidence = conf;
      const alloc::Costs c = roleCosts(role, r, ball);
      EXPECT_GT(c[0], previous[0]) << name(role) << " confidence " << conf;
      EXPECT_DOUBLE_EQ(c[1], sure[1]);
      EXPECT_DOUBLE_EQ(c[2], sure[2]);
      previous = c;
    }
    EXPECT_NEAR(previous[0], 10 * sure[0], 1e-9);
    // Below the floor a lost robot is no worse than at the floor: finite and still comparable.
    r.localisationConfidence = 0;
    EXPECT_NEAR(roleCosts(role, r, ball)[0], previous[0], 1e-9) << name(role);
  }
}

TEST(SoccerRoles, AFallenRobotIsCostlier) {
  const BallView ball = ballAt(1, 0);
  const CostParams p;
  for (SoccerRole role : kAllSoccerRoles) {
    for (const double conf : {1.0, 0.4}) {
      RobotCondition r = standardRobot();
      r.localisationConfidence = conf;
      const alloc::Costs up = roleCosts(role, r, ball, {}, p);
      r.fallen = true;
      const alloc::Costs down = roleCosts(role, r, ball, {}, p);
      EXPECT_GT(down[0], up[0]) << name(role);
      EXPECT_NEAR(down[0] - up[0], p.getUpSeconds / conf, 1e-9) << name(role);
      EXPECT_DOUBLE_EQ(down[1], up[1]);
      EXPECT_DOUBLE_EQ(down[2], up[2]);
    }
    // Even standing on its target, a fallen robot has to get up first.
    RobotCondition there;
    const RolePose target = rolePose(role, ball);
    there.position = target.position;
    there.heading = target.heading;
    EXPECT_NEAR(roleCosts(role, there, ball)[0], 0, 1e-12);
    there.fallen = true;
    EXPECT_NEAR(roleCosts(role, there, ball)[0], p.getUpSeconds, 1e-12);
  }
}

TEST(SoccerRoles, NaturesAreReciprocalAndConsistent) {
  for (SoccerRole role : kAllSoccerRoles) {
    SCOPED_TRACE(name(role));
    const Eigen::Matrix3d a = defaultNature(role);
    for (int i = 0; i < 3; ++i) {
      EXPECT_DOUBLE_EQ(a(i, i), 1.0);
      for (int j = 0; j < 3; ++j) {
        EXPECT_GT(a(i, j), 0);
        EXPECT_NEAR(a(i, j) * a(j, i), 1.0, 1e-12);
      }
    }
    const ahp::Priorities column = ahp::priorities(a, ahp::WeightMethod::ColumnMean);
    EXPECT_LE(column.cr, 0.1);
    EXPECT_LE(ahp::priorities(a, ahp::WeightMethod::Eigenvector).cr, 0.1);
    EXPECT_NO_THROW(ahp::makeNature(name(role), {"time", "energy", "distance"}, a, ahp::Settings{}));
    const Eigen::Vector3d w = defaultCriteriaWeights(role);
    EXPECT_NEAR(w.sum(), 1.0, 1e-12);
    EXPECT_TRUE(w.isApprox(column.weights, 1e-12));
  }
  // The characters the judgements promise.
  const Eigen::Vector3d striker = defaultCriteriaWeights(SoccerRole::Striker);
  EXPECT_GT(striker(0), 0.6);  // time >> the rest
  EXPECT_GT(striker(2), striker(1));
  const Eigen::Vector3d keeper = defaultCriteriaWeights(SoccerRole::Goalkeeper);
  EXPECT_LT(keeper(0), keeper(1));  // time matters least
  EXPECT_LT(keeper(1), keeper(2));
  const Eigen::Vector3d supporter = defaultCriteriaWeights(SoccerRole::Supporter);
  EXPECT_GT(supporter(0), supporter(1));
  EXPECT_GT(supporter(1), supporter(2));
  const Eigen::Vector3d defender = defaultCriteriaWeights(SoccerRole::Defender);
  EXPECT_GT(defender(2), defender(0));
  EXPECT_GT(defender(0), defender(1));
  // Different roles, different natures: the same bidders are ranked differently.
  EXPECT_FALSE(striker.isApprox(keeper, 0.1));
}

TEST(SoccerRoles, BadInputThrowsNamingTheField) {
  const BallView ball = ballAt(1, 1);
  const auto costsWith = [&](const std::function<void(RobotCondition&)>& edit) {
    return [&ball, edit] {
      RobotCondition r;
      edit(r);
      (void)roleCosts(SoccerRole::Striker, r, ball);
    };
  };
  expectThrowsNaming(costsWith([](RobotCondition& r) { r.position.x() = kNaN; }), "robot.position.x");
  expectThrowsNaming(costsWith([](RobotCondition& r) { r.position.y() = INFINITY; }), "robot.position.y");
  expectThrowsNaming(costsWith([](RobotCondition& r) { r.heading = kNaN; }), "robot.heading");
  expectThrowsNaming(costsWith([](RobotCondition& r) { r.speed = 0; }), "robot.speed");
  expectThrowsNaming(costsWith([](RobotCondition& r) { r.speed = -0.2; }), "robot.speed");
  expectThrowsNaming(costsWith([](RobotCondition& r) { r.turnRate = 0; }), "robot.turnRate");
  expectThrowsNaming(costsWith([](RobotCondition& r) { r.battery = 1.5; }), "robot.battery");
  expectThrowsNaming(costsWith([](RobotCondition& r) { r.battery = kNaN; }), "robot.battery");
  expectThrowsNaming(costsWith([](RobotCondition& r) { r.temperature = -0.1; }), "robot.temperature");
  expectThrowsNaming(costsWith([](RobotCondition& r) { r.localisationConfidence = 2; }),
                     "robot.localisationConfidence");

  const auto targetWith = [](const BallView& b) {
    return [b] { (void)roleTarget(SoccerRole::Defender, b); };
  };
  BallView bad = ballAt(kNaN, 0);
  expectThrowsNaming(targetWith(bad), "ball.position.x");
  bad = ballAt(0, 0);
  bad.velocity.y() = kNaN;
  expectThrowsNaming(targetWith(bad), "ball.velocity.y");
  bad = ballAt(0, 0);
  bad.age = -1;
  expectThrowsNaming(targetWith(bad), "ball.age");

  FieldGeometry field;
  field.halfLength = 0;
  expectThrowsNaming([&] { (void)roleTarget(SoccerRole::Goalkeeper, ball, field); }, "field.halfLength");
  field = FieldGeometry{};
  field.penaltyAreaHalfWidth = 4;  // wider than the field
  expectThrowsNaming([&] { (void)roleTarget(SoccerRole::Goalkeeper, ball, field); },
                     "field.penaltyAreaHalfWidth");

  TargetParams targets;
  targets.kickDistance = -0.1;
  expectThrowsNaming([&] { (void)roleTarget(SoccerRole::Striker, ball, {}, targets); },
                     "params.kickDistance");
  targets = TargetParams{};
  targets.supporterSeparation = 3;  // no room to keep it on a 6 m wide field
  expectThrowsNaming([&] { (void)roleTarget(SoccerRole::Supporter, ball, {}, targets); },
                     "params.supporterSeparation");
  CostParams costs;
  costs.confidenceFloor = 0;
  expectThrowsNaming([&] { (void)roleCosts(SoccerRole::Striker, RobotCondition{}, ball, {}, costs); },
                     "params.confidenceFloor");
  expectThrowsNaming(
      [&] {
        (void)poseCosts(RobotCondition{}, {Eigen::Vector2d(kNaN, 0), 0.0});
      },
      "target.position.x");

  const auto bogus = static_cast<SoccerRole>(9);
  EXPECT_STREQ(name(bogus), "unknown");
  expectThrowsNaming([&] { (void)roleTarget(bogus, ball); }, "role");
  expectThrowsNaming([&] { (void)defaultNature(bogus); }, "role");
  expectThrowsNaming([&] { (void)roleTask(SoccerRole::Striker, ball, {}, {}, -1); }, "radius");
  // The defaults themselves are valid.
  EXPECT_NO_THROW(validate(CostParams{}, FieldGeometry{}));
}

TEST(SoccerRoles, RoleTaskCarriesTheTarget) {
  const BallView ball = ballAt(-1.5, 2);
  for (SoccerRole role : kAllSoccerRoles) {
    const alloc::Task t = roleTask(role, ball, {}, {}, 0.3);
    EXPECT_TRUE(t.target.isApprox(roleTarget(role, ball))) << name(role);
    EXPECT_DOUBLE_EQ(t.radius, 0.3);
  }
  // Distinct roles, distinct places.
  EXPECT_GT((roleTarget(SoccerRole::Goalkeeper, ball) - roleTarget(SoccerRole::Defender, ball)).norm(), 0.5);
  EXPECT_GT((roleTarget(SoccerRole::Striker, ball) - roleTarget(SoccerRole::Supporter, ball)).norm(), 1.0);
}

}  // namespace
}  // namespace splkit::roles
