#include "behaviour/roles/RoleAssigner.h"

#include <gtest/gtest.h>

namespace splkit::roles {
namespace {

constexpr int kGoalie = static_cast<int>(SoccerRole::Goalkeeper);
constexpr int kStriker = static_cast<int>(SoccerRole::Striker);
constexpr int kSupporter = static_cast<int>(SoccerRole::Supporter);
constexpr int kDefender = static_cast<int>(SoccerRole::Defender);

// Costs that make robot `best` clearly the best for `role` and everyone mediocre elsewhere.
RoleBid bid(int player, double t, std::array<double, kRoleCount> seconds) {
  RoleBid b;
  b.player = player;
  b.time = t;
  for (int r = 0; r < kRoleCount; ++r) {
    const double s = seconds[static_cast<std::size_t>(r)];
    b.costs[static_cast<std::size_t>(r)] = {s, s * 0.5, s * 0.2};
  }
  return b;
}

TEST(RoleAssigner, EachRoleGoesToTheRobotItSuitsBest) {
  RoleAssigner a;
  // order: goalkeeper, striker, supporter, defender
  a.update(bid(1, 0, {2, 30, 30, 20}));
  a.update(bid(2, 0, {30, 3, 12, 25}));
  a.update(bid(3, 0, {30, 14, 4, 25}));
  a.update(bid(4, 0, {25, 25, 20, 5}));
  const auto& roles = a.assign(0);
  EXPECT_EQ(roles.at(1), SoccerRole::Goalkeeper);
  EXPECT_EQ(roles.at(2), SoccerRole::Striker);
  EXPECT_EQ(roles.at(3), SoccerRole::Supporter);
  EXPECT_EQ(roles.at(4), SoccerRole::Defender);
  (void)kGoalie, (void)kStriker, (void)kSupporter, (void)kDefender;
}

// Robots 2 and 3 are equally good strikers and supporters; their costs wobble by +-5 % each cycle (the
// ball moves, the estimates are noisy). With hysteresis the first decision holds; without, roles flap.
int flaps(double hysteresis) {
  RoleParams p;
  p.hysteresis = hysteresis;
  p.ahp.ratios = ahp::RatioMode::Exact;  // the lookup table would hide a 5 % wobble entirely
  RoleAssigner a(p);
  for (int cycle = 0; cycle < 100; ++cycle) {
    const double w = cycle % 2 == 0 ? 1.05 : 0.95;
    const double t = cycle * 0.1;
    a.update(bid(1, t, {2, 30, 30, 20}));
    a.update(bid(2, t, {30, 10 * w, 10 / w, 25}));
    a.update(bid(3, t, {30, 10 / w, 10 * w, 25}));
    a.update(bid(4, t, {25, 25, 20, 5}));
    a.assign(t);
  }
  return a.changes();
}

TEST(RoleAssigner, HysteresisKeepsRolesFromFlappingWhenCostsAreNearEqual) {
  EXPECT_EQ(flaps(0.15), 0);
  EXPECT_GT(flaps(0.0), 50) << "without hysteresis the wobble swaps striker and supporter every cycle";
}

TEST(RoleAssigner, ASilentTeammatesRoleGoesToTheOthersByPriority) {
  RoleAssigner a;
  a.update(bid(1, 0, {2, 30, 30, 20}));
  a.update(bid(2, 0, {30, 3, 12, 25}));
  a.update(bid(3, 0, {30, 14, 4, 25}));
  a.update(bid(4, 0, {25, 25, 20, 5}));
  a.assign(0);
  // Robot 1 (goalkeeper) falls silent; the others keep talking.
  for (int p = 2; p <= 4; ++p) {
    RoleBid b = bid(p, 5.0, {30, 3, 12, 25});
    if (p == 3) b = bid(3, 5.0, {30, 14, 4, 25});
    if (p == 4) b = bid(4, 5.0, {25, 25, 20, 5});
    a.update(b);
  }
  const auto& roles = a.assign(5.0);
  EXPECT_EQ(roles.count(1), 0u);
  // Three robots: goalkeeper, striker and defender are filled first; the supporter role is left.
  int goalies = 0, supporters = 0;
  for (const auto& [player, role] : roles)
    goalies += role == SoccerRole::Goalkeeper, supporters += role == SoccerRole::Supporter;
  EXPECT_EQ(goalies, 1);
  EXPECT_EQ(supporters, 0);
  EXPECT_EQ(roles.at(2), SoccerRole::Striker);
}

TEST(RoleAssigner, RobotsBeyondTheRolesBecomeSupporters) {
  RoleAssigner a;
  for (int p = 1; p <= 6; ++p)
    a.update(bid(p, 0, {10.0 + p, 10.0 + 2 * p, 10.0 + p, 10.0 + 3 * p}));
  const auto& roles = a.assign(0);
  ASSERT_EQ(roles.size(), 6u);
  int supporters = 0;
  for (const auto& [player, role] : roles)
    supporters += role == SoccerRole::Supporter;
  EXPECT_EQ(supporters, 3);
}

}  // namespace
}  // namespace splkit::roles
