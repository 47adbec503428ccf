#include "modules/sim/RouteWalker.h"

#include <cmath>
#include <stdexcept>
#include <string>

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
