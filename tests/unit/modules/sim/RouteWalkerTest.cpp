#include "modules/sim/RouteWalker.h"

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "framework/Broker.h"
#include "framework/Controller.h"
#include "framework/Services.h"
#include "modules/assembly/RobotModels.h"
#include "modules/teamcomm/Identity.h"

namespace splkit {
namespace {

TEST(RouteWalk, TheSameSeedGivesTheSameRouteInsideTheMargin) {
  const FieldDescription field;
  RouteWalk a(field, 7, 0.2), b(field, 7, 0.2), c(field, 8, 0.2);
  EXPECT_EQ(a.waypoint(), b.waypoint());
  EXPECT_NE(a.waypoint(), c.waypoint());
  // Standing on each waypoint in turn moves on to the next: the same sequence, each inside the margin
  // and at least a leg from the last.
  for (int i = 0; i < 50; ++i) {
    const Eigen::Vector2d before = a.waypoint();
    EXPECT_LE(std::abs(before.x()), field.length / 2 - 0.5);
    EXPECT_LE(std::abs(before.y()), field.width / 2 - 0.5);
    a.velocity({before.x(), before.y(), 0.0});
    b.velocity({before.x(), before.y(), 0.0});
    EXPECT_EQ(a.waypoint(), b.waypoint());
    EXPECT_GE((a.waypoint() - before).norm(), RouteWalk::kMinimumLeg);
  }
  EXPECT_EQ(a.reached(), 50);
}

TEST(RouteWalk, TurnsTowardTheWaypointAndWalksWhenFacingIt) {
  const FieldDescription field;
  RouteWalk r(field, 3, 0.25);
  const Eigen::Vector2d w = r.waypoint();
  const Eigen::Vector2d from = w - Eigen::Vector2d(2.0, 0.0);  // 2 m behind it in -x
  // Facing it: straight ahead at the speed, no turn.
  Eigen::Vector3d v = r.velocity({from.x(), from.y(), 0.0});
  EXPECT_NEAR(v.x(), 0.25, 1e-12);
  EXPECT_NEAR(v.z(), 0.0, 1e-12);
  // Facing away (+y): turn right in place (the waypoint is to the right).
  v = r.velocity({from.x(), from.y(), M_PI / 2});
  EXPECT_EQ(v.x(), 0.0);
  EXPECT_LT(v.z(), 0.0);
  EXPECT_GE(v.z(), -RouteWalk::kMaxTurn);
  // Slightly off: walk and turn a little left.
  v = r.velocity({from.x(), from.y(), -0.2});
  EXPECT_GT(v.x(), 0.2);
  EXPECT_GT(v.z(), 0.0);
  EXPECT_EQ(r.reached(), 0);
  EXPECT_EQ(r.velocity({NAN, 0.0, 0.0}), Eigen::Vector3d::Zero());
}

TEST(RouteWalk, GivesWayToARobotInFrontAndPassesItOnTheRight) {
  const FieldDescription field;
  RouteWalk r(field, 3, 0.25);
  const Eigen::Vector2d w = r.waypoint();
  const Eigen::Vector2d from = w - Eigen::Vector2d(2.5, 0.0);
  const Eigen::Vector3d pose{from.x(), from.y(), 0.0};
  const Eigen::Vector3d free = r.velocity(pose);
  // A robot 0.7 m ahead on the line: slower, and turning right (negative), to pass it on its right.
  const Eigen::Vector3d near = r.velocity(pose, {from + Eigen::Vector2d(0.7, 0.0)});
  EXPECT_LT(near.x(), free.x());
  EXPECT_LT(near.z(), -0.1);
  // At contact in front: no step toward it.
  EXPECT_EQ(r.velocity(pose, {from + Eigen::Vector2d(RouteWalk::kContact, 0.05)}).x(), 0.0);
  // Behind, or beyond the influence: the free velocity.
  EXPECT_EQ(r.velocity(pose, {from - Eigen::Vector2d(1.5, 0.0)}), free);
  EXPECT_EQ(r.velocity(pose, {from + Eigen::Vector2d(RouteWalk::kInfluence + 0.01, 0.0)}), free);
  // Not finite: ignored.
  EXPECT_EQ(r.velocity(pose, {Eigen::Vector2d(NAN, 0.0)}), free);
  EXPECT_EQ(r.reached() + r.givenUp(), 0);
}

TEST(RouteWalk, GivesUpAWaypointThatIsTakenOrNotApproached) {
  const FieldDescription field;
  RouteWalk r(field, 5, 0.2);
  // Another robot on the waypoint: a new one, clear of it.
  const Eigen::Vector2d taken = r.waypoint();
  r.velocity({0.0, 0.0, 0.0}, {taken});
  EXPECT_EQ(r.givenUp(), 1);
  EXPECT_GE((r.waypoint() - taken).norm(), RouteWalk::kOccupied);
  // Standing still (held by something the route cannot see) longer than the patience: given up.
  const Eigen::Vector2d w = r.waypoint();
  const Eigen::Vector3d stuck{w.x() - 2.0, w.y(), 0.0};
  for (double t = 0; t <= RouteWalk::kPatience; t += 1.0)
    r.velocity(stuck, {}, t);
  EXPECT_EQ(r.givenUp(), 1);
  r.velocity(stuck, {}, RouteWalk::kPatience + 1.5);
  EXPECT_EQ(r.givenUp(), 2);
  EXPECT_EQ(r.reached(), 0);
}

// Seven robots on routes of their own, moved as the velocities say (no dynamics): two minutes with
// every pair kept apart, where the same routes without giving way meet.
double closestApproach(bool giveWay) {
  const FieldDescription field;
  std::vector<RouteWalk> routes;
  std::vector<Eigen::Vector3d> poses;
  for (int i = 0; i < 7; ++i) {
    routes.emplace_back(field, 40 + static_cast<std::uint64_t>(i), 0.25);
    poses.emplace_back(-3.5 + i, i % 2 == 0 ? 1.5 : -1.5, 0.0);
  }
  double closest = INFINITY;
  constexpr double dt = 1.0 / 30;
  for (double t = 0; t < 120; t += dt) {
    for (std::size_t i = 0; i < poses.size(); ++i) {
      std::vector<Eigen::Vector2d> others;
      for (std::size_t j = 0; j < poses.size(); ++j)
        if (j != i) {
          others.push_back(poses[j].head<2>());
          closest = std::min(closest, (poses[j] - poses[i]).head<2>().norm());
        }
      const Eigen::Vector3d v =
          routes[i].velocity(poses[i], giveWay ? others : std::vector<Eigen::Vector2d>{}, t);
      const double c = std::cos(poses[i].z()), s = std::sin(poses[i].z());
      poses[i] += dt * Eigen::Vector3d(c * v.x() - s * v.y(), s * v.x() + c * v.y(), v.z());
    }
  }
  return closest;
}

TEST(RouteWalk, SevenRobotsOnRoutesKeepApart) {
  const double blind = closestApproach(false), giving = closestApproach(true);
  RecordProperty("closest_blind_m", std::to_string(blind));
  RecordProperty("closest_giving_way_m", std::to_string(giving));
  EXPECT_LT(blind, 0.3);
  EXPECT_GT(giving, 0.3);
}

TEST(RouteWalk, RejectsBadSpeedAndMargin) {
  const FieldDescription field;
  EXPECT_THROW(RouteWalk(field, 1, 0.0), std::invalid_argument);
  EXPECT_THROW(RouteWalk(field, 1, 2.0), std::invalid_argument);
  EXPECT_THROW(RouteWalk(field, 1, 0.2, -1.0), std::invalid_argument);
  EXPECT_THROW(RouteWalk(field, 1, 0.2, 2.9), std::invalid_argument);
}

// The module: listed players walk from the truth, others stand; without the field or identity it says so.
class RouteWalkerModule : public ::testing::Test {
 protected:
  void configure(int player, const std::string& players) {
    factory_.add<RouteWalker>();
    provideModels(Config::loadFile(std::string(SPLKIT_CONFIG_DIR) + "/fields/spl2025.yaml"), nullptr,
                  services_, models_);
    identity_ = RobotIdentity{5, static_cast<std::uint8_t>(player)};
    services_.provide<const RobotIdentity>(&identity_);
    threads_ = Config::fromString(
        "threads:\n  - {name: planning, rate_hz: 30, modules: [RouteWalker]}\n"
        "external_keys: [sim.truth, gamecontroller.data]\n",
        "threads.yaml");
    parameters_ =
        Config::fromString("RouteWalker: {players: " + players + ", seed: 4, speed: 0.3}\n", "p.yaml");
    controller_.emplace(memory_, broker_, factory_,
                        ModuleEnvironment{nullptr, nullptr, nullptr, nullptr, &services_});
    controller_->configure(threads_.root(), parameters_.root());
    controller_->start();
  }
  motion::MotionRequest stepWith(const Eigen::Vector3d& pose) {
    SimTruth t;
    t.groundPose = pose;
    memory_.insertData(memory_.key(keys::simTruth), t);
    controller_->stepTo(now_);
    now_ += fromSeconds(1.0 / 30);
    return *memory_.getData(keys::motionRequest);
  }

  ModuleFactory factory_;
  Services services_;
  RobotModels models_;
  RobotIdentity identity_;
  Config threads_, parameters_;
  Time now_ = 0;
  Memory memory_;
  Broker broker_;
  std::optional<Controller> controller_;  // last: it goes first
};

TEST_F(RouteWalkerModule, AListedPlayerWalksAndOthersStand) {
  configure(2, "[1, 2]");
  const motion::MotionRequest r = stepWith({0.0, 0.0, 0.0});
  EXPECT_TRUE(r.walk);
  EXPECT_LE(r.walkVelocity.x(), 0.3f + 1e-6f);
  EXPECT_LE(std::abs(r.walkVelocity.z()), float(RouteWalk::kMaxTurn) + 1e-6f);
}

TEST_F(RouteWalkerModule, AnUnlistedPlayerStands) {
  configure(3, "[1, 2]");
  const motion::MotionRequest r = stepWith({0.0, 0.0, 0.0});
  EXPECT_FALSE(r.walk);
  EXPECT_EQ(r.pose, "stand");
}

TEST_F(RouteWalkerModule, StandsUnlessPlaying) {
  configure(1, "[1]");
  GameControlData gc;
  gc.state = GameState::Set;
  gc.teams[0].teamNumber = 5;
  memory_.insertData(memory_.key(keys::gameControllerData), gc);
  EXPECT_FALSE(stepWith({0.0, 0.0, 0.0}).walk);
  gc.state = GameState::Playing;
  gc.teams[0].players[0].penalty = Penalty::PlayerPushing;
  memory_.insertData(memory_.key(keys::gameControllerData), gc);
  EXPECT_FALSE(stepWith({0.0, 0.0, 0.0}).walk);
  gc.teams[0].players[0].penalty = Penalty::None;
  memory_.insertData(memory_.key(keys::gameControllerData), gc);
  EXPECT_TRUE(stepWith({0.0, 0.0, 0.0}).walk);
}

}  // namespace
}  // namespace splkit
