#include "teamcomm/BudgetGovernor.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace splkit {
namespace {

GameControlData playing(int budget, std::int16_t secsRemaining = 600, bool firstHalf = true) {
  GameControlData g;
  g.state = GameState::Playing;
  g.firstHalf = firstHalf ? 1 : 0;
  g.secsRemaining = secsRemaining;
  g.teams[0].teamNumber = 5;
  g.teams[0].messageBudget = static_cast<std::uint16_t>(budget);
  g.teams[1].teamNumber = 9;
  g.teams[1].messageBudget = 1200;
  return g;
}

TEST(BudgetGovernor, OptionsValidateNamesTheBadOption) {
  struct Case {
    const char* name;
    void (*change)(BudgetOptions&);
  };
  const Case cases[] = {
      {"game_budget", [](BudgetOptions& o) { o.gameBudget = -1; }},
      {"game_budget", [](BudgetOptions& o) { o.gameBudget = 65536; }},
      {"team_size", [](BudgetOptions& o) { o.teamSize = 0; }},
      {"team_size", [](BudgetOptions& o) { o.teamSize = 21; }},
      {"half_seconds", [](BudgetOptions& o) { o.halfSeconds = 0; }},
      {"half_seconds", [](BudgetOptions& o) { o.halfSeconds = std::numeric_limits<double>::infinity(); }},
      {"half_seconds", [](BudgetOptions& o) { o.halfSeconds = std::nan(""); }},
      {"stoppage_seconds", [](BudgetOptions& o) { o.stoppageSecondsPerHalf = -1; }},
      {"floor", [](BudgetOptions& o) { o.floor = -1; }},
      {"credit_cap", [](BudgetOptions& o) { o.creditCap = 0.5; }},
      {"credit_cap", [](BudgetOptions& o) { o.creditCap = std::nan(""); }},
      {"routine_reserve", [](BudgetOptions& o) { o.routineReserve = -0.1; }},
      {"routine_reserve", [](BudgetOptions& o) { o.routineReserve = 3.0; }},  // = credit_cap: never sends
      {"allocation_borrow", [](BudgetOptions& o) { o.allocationBorrow = -1; }},
      {"allocation_borrow",
       [](BudgetOptions& o) { o.allocationBorrow = std::numeric_limits<double>::infinity(); }},
      {"interval", [](BudgetOptions& o) { o.minRoutineInterval = -1; }},
      {"interval", [](BudgetOptions& o) { o.minAllocationInterval = std::nan(""); }},
      {"uncounted_interval", [](BudgetOptions& o) { o.uncountedInterval = 0; }},
  };
  EXPECT_NO_THROW(BudgetOptions{}.validate());
  for (const Case& c : cases) {
    BudgetOptions o;
    c.change(o);
    try {
      o.validate();
      ADD_FAILURE() << c.name << " accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(c.name), std::string::npos) << e.what();
    }
    EXPECT_THROW(BudgetGovernor{o}, std::invalid_argument) << c.name;
  }
}

TEST(BudgetGovernor, OnlyStandbyReadySetAndPlayingCount) {
  EXPECT_FALSE(budgetCounts(GameState::Initial));
  EXPECT_TRUE(budgetCounts(GameState::Standby));
  EXPECT_TRUE(budgetCounts(GameState::Ready));
  EXPECT_TRUE(budgetCounts(GameState::Set));
  EXPECT_TRUE(budgetCounts(GameState::Playing));
  EXPECT_FALSE(budgetCounts(GameState::Finished));
}

TEST(BudgetGovernor, WithoutAGameControllerTheRateComesFromTheGameBudget) {
  BudgetGovernor g;
  g.update(0.0, nullptr, -1, false);
  EXPECT_TRUE(g.counting());
  EXPECT_EQ(g.budgetLeft(), 1200);
  EXPECT_DOUBLE_EQ(g.countedSecondsLeft(), 2 * (600.0 + 120.0));
  EXPECT_NEAR(g.rate(), (1200.0 - 14.0) / (7 * 1440.0), 1e-12);
  EXPECT_DOUBLE_EQ(g.credit(), 1.0);
  g.update(10.0, nullptr, -1, false);
  EXPECT_DOUBLE_EQ(g.countedSecondsLeft(), 1430.0);
  EXPECT_NEAR(g.credit(), 1.0 + 10.0 * (1186.0 / (7 * 1430.0)), 1e-9);
  g.update(1000.0, nullptr, -1, false);
  EXPECT_DOUBLE_EQ(g.credit(), 3.0) << "capped: no hoarding";
  // Sent and heard packets are what is left of the game budget.
  g.sent(1000.0);
  g.heard();
  g.heard();
  EXPECT_EQ(g.budgetLeft(), 1197);
  g.update(1000.1, nullptr, -1, false);
  EXPECT_EQ(g.budgetLeft(), 1197);
  EXPECT_EQ(g.sentCounted(), 1u);
  // An unknown team index is the same as no GameController.
  const GameControlData game = playing(300);
  g.update(1000.2, &game, 2, true);
  EXPECT_EQ(g.budgetLeft(), 1197);
}

TEST(BudgetGovernor, TheGameControllersBudgetReplacesTheCountAtEachNewPacket) {
  BudgetGovernor g;
  GameControlData game = playing(500);
  g.update(0.0, &game, 0, true);
  EXPECT_EQ(g.budgetLeft(), 500);
  g.sent(0.0);
  g.heard();
  EXPECT_EQ(g.budgetLeft(), 498);
  g.update(0.1, &game, 0, false);  // the same packet: our count since it still applies
  EXPECT_EQ(g.budgetLeft(), 498);
  game.teams[0].messageBudget = 497;
  g.update(0.5, &game, 0, true);  // the controller counted them (and one more)
  EXPECT_EQ(g.budgetLeft(), 497);
  // The other team's budget is the other index.
  g.update(0.6, &game, 1, true);
  EXPECT_EQ(g.budgetLeft(), 1200);
  // The rate uses the controller's clock: first half, 300 s left: 1.5 halves of 720 counted seconds.
  game = playing(1000, 300, true);
  g.update(1.0, &game, 0, true);
  EXPECT_DOUBLE_EQ(g.countedSecondsLeft(), 1.5 * 720.0);
  EXPECT_NEAR(g.rate(), (1000.0 - 14.0) / (7 * 1080.0), 1e-12);
  game = playing(1000, 300, false);
  g.update(1.1, &game, 0, true);
  EXPECT_DOUBLE_EQ(g.countedSecondsLeft(), 0.5 * 720.0);
  // Near the end the plan never shrinks below a minute.
  game = playing(100, 5, false);
  g.update(1.2, &game, 0, true);
  EXPECT_NEAR(g.rate(), (100.0 - 14.0) / (7 * 60.0), 1e-12);
  // A smaller team shares it among fewer robots.
  game.playersPerTeam = 5;
  g.update(1.3, &game, 0, true);
  EXPECT_NEAR(g.rate(), (100.0 - 14.0) / (5 * 60.0), 1e-12);
}

TEST(BudgetGovernor, RoutineWaitsForItsReserveAllocationMayBorrow) {
  BudgetOptions o;
  BudgetGovernor g(o);
  GameControlData game = playing(1200);
  g.update(0.0, &game, 0, true);
  // Credit starts at 1: allocation may go, routine must wait for 1 + reserve.
  EXPECT_TRUE(g.mayAllocation(0.0));
  EXPECT_FALSE(g.mayRoutine(0.0));
  g.sent(0.0);
  EXPECT_NEAR(g.credit(), 0.0, 1e-12);
  EXPECT_FALSE(g.mayAllocation(0.05)) << "0.1 s between any two packets";
  g.update(0.1, &game, 0, false);
  EXPECT_TRUE(g.mayAllocation(0.1));
  g.sent(0.1);
  g.update(0.2, &game, 0, false);
  EXPECT_TRUE(g.mayAllocation(0.2)) << "borrowing down to -1";
  g.sent(0.2);
  g.update(0.3, &game, 0, false);
  EXPECT_LT(g.credit(), -1.0 + 0.01);
  EXPECT_FALSE(g.mayAllocation(0.3)) << "borrowed all it may";
  // The credit comes back at the rate; routine needs 2.
  const double rate = g.rate();
  double t = 0.3;
  while (!g.mayRoutine(t) && t < 200.0) {
    t += 0.01;
    g.update(t, &game, 0, false);
  }
  EXPECT_NEAR(t, 4.0 / rate, 0.02) << "4 credits at the rate, from -2 to 2";
  EXPECT_GE(g.credit(), 2.0);
  g.sent(t);
  EXPECT_FALSE(g.mayRoutine(t + 0.01));
}

TEST(BudgetGovernor, RoutineKeepsItsMinimumIntervalEvenWithCredit) {
  BudgetOptions o;
  o.gameBudget = 60000;  // so much that credit is never short
  o.creditCap = 50;
  BudgetGovernor g(o);
  g.update(0.0, nullptr, -1, false);
  g.update(100.0, nullptr, -1, false);
  ASSERT_GT(g.credit(), 10.0);
  int sent = 0;
  for (double t = 100.0; t < 110.0; t += 0.01) {
    g.update(t, nullptr, -1, false);
    if (g.mayRoutine(t)) {
      g.sent(t);
      ++sent;
    }
  }
  EXPECT_GE(sent, 19);
  EXPECT_LE(sent, 20) << "at most one routine packet per 0.5 s";
}

TEST(BudgetGovernor, NothingCountedGoesOutOnceTheBudgetIsDownToTheFloor) {
  BudgetGovernor g;
  GameControlData game = playing(14);  // = floor
  for (double t = 0.0; t < 300.0; t += 0.1) {
    g.update(t, &game, 0, std::fmod(t, 0.5) < 0.05);
    ASSERT_FALSE(g.mayRoutine(t)) << t;
    ASSERT_FALSE(g.mayAllocation(t)) << t;
  }
  // In an uncounted state the robot still talks, at the uncounted pace, and the budget is untouched.
  game.state = GameState::Finished;
  int sent = 0;
  for (double t = 300.0; t < 330.0; t += 0.01) {
    g.update(t, &game, 0, false);
    if (g.mayRoutine(t)) {
      g.sent(t);
      ++sent;
    }
  }
  EXPECT_GE(sent, 29);
  EXPECT_LE(sent, 30);
  EXPECT_EQ(g.sentUncounted(), static_cast<std::uint64_t>(sent));
  EXPECT_EQ(g.sentCounted(), 0u);
  EXPECT_EQ(g.budgetLeft(), 14);
  g.heard();
  EXPECT_EQ(g.budgetLeft(), 14) << "teammates' packets in FINISHED are not counted either";
}

TEST(BudgetGovernor, UncountedStatesDoNotAccumulateCreditOrSpendBudget) {
  BudgetGovernor g;
  GameControlData game = playing(1200);
  game.state = GameState::Initial;
  g.update(0.0, &game, 0, true);
  EXPECT_FALSE(g.counting());
  g.update(500.0, &game, 0, true);
  EXPECT_DOUBLE_EQ(g.credit(), 1.0);
  for (int i = 0; i < 10; ++i)
    g.sent(500.0 + i);
  EXPECT_EQ(g.budgetLeft(), 1200);
  EXPECT_EQ(g.sentUncounted(), 10u);
  game.state = GameState::Standby;
  g.update(520.0, &game, 0, true);
  EXPECT_TRUE(g.counting());
  g.sent(520.0);
  EXPECT_EQ(g.budgetLeft(), 1199);
  EXPECT_EQ(g.sentCounted(), 1u);
}

// Seven governors on an ideal channel (every packet heard by every teammate at once): the team spends
// the budget and stays within it, with or without a GameController.
struct IdealTeam {
  explicit IdealTeam(BudgetOptions o = {}) : robots(7, BudgetGovernor(o)) {}
  std::vector<BudgetGovernor> robots;
  int spent = 0;
  void step(double t, const GameControlData* game, bool newPacket, bool allocation) {
    std::vector<int> senders;
    for (std::size_t i = 0; i < robots.size(); ++i) {
      robots[i].update(t, game, game ? 0 : -1, newPacket);
      const bool may = allocation && i == 0 ? robots[i].mayAllocation(t) : robots[i].mayRoutine(t);
      if (may) senders.push_back(static_cast<int>(i));
    }
    for (int s : senders) {
      const bool counted = robots[static_cast<std::size_t>(s)].counting();
      robots[static_cast<std::size_t>(s)].sent(t);
      for (std::size_t j = 0; j < robots.size(); ++j)
        if (static_cast<int>(j) != s) robots[j].heard();
      if (counted) ++spent;
    }
  }
};

TEST(BudgetGovernor, SevenRobotsWithoutAGameControllerSpendTheGameBudgetAndNoMore) {
  IdealTeam team;
  int spentInPlannedTime = 0;
  for (int k = 0; k <= 2000 * 50; ++k) {  // 2000 s at 50 Hz: longer than the 1440 s planned
    const double t = k * 0.02;
    team.step(t, nullptr, false, k % 500 == 0);
    if (t <= 1440.0) spentInPlannedTime = team.spent;
  }
  EXPECT_LE(team.spent, 1200 - 14 + 7) << "the floor is kept (up to one simultaneous packet per robot)";
  EXPECT_GT(spentInPlannedTime, 1100) << "the budget is used";
  RecordProperty("spent_in_1440_s", spentInPlannedTime);
  RecordProperty("spent_in_2000_s", team.spent);
}

TEST(BudgetGovernor, SevenRobotsWithAGameControllerEndTheGameNearTheFloor) {
  IdealTeam team;
  GameControlData game = playing(1200);
  int counted = 0;
  for (int half = 0; half < 2; ++half) {
    game.firstHalf = half == 0 ? 1 : 0;
    for (int k = 0; k < 600 * 50; ++k) {
      const double t = half * 700.0 + k * 0.02;
      game.secsRemaining = static_cast<std::int16_t>(600 - k / 50);
      const bool newPacket = k % 25 == 0;
      if (newPacket) game.teams[0].messageBudget = static_cast<std::uint16_t>(std::max(0, 1200 - team.spent));
      team.step(t, &game, newPacket, k % 400 == 0);
      counted = team.spent;
    }
  }
  EXPECT_LE(counted, 1200);
  EXPECT_GT(counted, 1050) << "used, not wasted: " << counted;
  RecordProperty("counted", counted);
}

}  // namespace
}  // namespace splkit
