#include "behaviour/allocation/BehaviourLayer.h"

#include <gtest/gtest.h>

#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace splkit::alloc {
namespace {

// The numbers every hand-computed sequence below uses: with dt = 0.1 s the slow path adds 0.1 a step and
// the fast path 0.5.
BehaviourParams handParams(double threshold = 3) {
  BehaviourParams p;
  p.alpha = 0.5;
  p.beta = 2;
  p.gamma = 1;
  p.fastRate = 5;
  p.slowRate = 1;
  p.threshold = threshold;
  return p;
}

// Step k is at k / 10 s: each time is the double nearest to it, not an accumulated sum of 0.1s.
double at(int k) {
  return k / 10.0;
}

constexpr double kEps = 1e-9;

TEST(BehaviourLayer, BetaPathFastAfterBetaAndKilledAtThreshold) {
  BehaviourLayer layer({handParams()});
  // Steps 1..25. Nothing active for steps 1-2 (slow growth, task_sup = 1), active from 0.25 s on. No
  // teammate ever speaks, so alpha alone never makes it fast; active time passes beta = 2 s between step 22
  // (1.95 s) and step 23 (2.05 s).
  const std::vector<double> expected = {0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0, 1.1,
                                        1.2, 1.3, 1.4, 1.5, 1.6, 1.7, 1.8, 1.9, 2.0, 2.1, 2.2,
                                        2.7,   // 2.2 + 0.5: beta passed
                                        3.2,   // reaches 3: killed
                                        3.7};  // still above: no second kill
  for (int k = 1; k <= 25; ++k) {
    if (k == 3) layer.setActive(0, 0.25);
    const BehaviourUpdate u = layer.step(at(k));
    SCOPED_TRACE("step " + std::to_string(k));
    ASSERT_EQ(u.tasks.size(), 1u);
    EXPECT_NEAR(u.tasks[0].motivation, expected[static_cast<std::size_t>(k - 1)], kEps);
    const bool fast = k >= 23;
    EXPECT_EQ(u.tasks[0].rate, fast ? Rate::Fast : Rate::Slow);
    EXPECT_NEAR(u.tasks[0].impatience, fast ? 0.5 : 0.1, kEps);
    EXPECT_EQ(u.tasks[0].active, k >= 3);
    EXPECT_FALSE(u.tasks[0].suppressed);
    if (k == 24) {
      ASSERT_EQ(u.events.size(), 1u);
      EXPECT_EQ(u.events[0], (BehaviourEvent{EventKind::KilledAtThreshold, 0, -1}));
    } else {
      EXPECT_TRUE(u.events.empty());
    }
  }
  EXPECT_NEAR(layer.motivation(0), 3.7, kEps);
}

TEST(BehaviourLayer, AlphaPathResetOnFirstMessageNotOnSecondThenKilled) {
  BehaviourLayer layer({handParams()});
  struct Row {
    int k;
    double s;
    Rate rate;
    bool reset;
    bool killed;
  };
  // Active from 0.25 s. Teammate 2 says it performs the task at 0.42 s (first message: reset at the step
  // that sees it, 0.5 s) and again at 0.62 s (same stream, 0.2 s after the first: no reset). From 0.8 s the
  // task has been active 0.55 s > alpha and teammate 2 was heard within gamma, so it is fast.
  const Row rows[] = {
      {1, 0.1, Rate::Slow, false, false},  {2, 0.2, Rate::Slow, false, false},
      {3, 0.3, Rate::Slow, false, false},  {4, 0.4, Rate::Slow, false, false},  // 0.42 s not seen yet
      {5, 0.0, Rate::Slow, true, false},                                        // (0.4 + 0.1) -> reset to 0
      {6, 0.1, Rate::Slow, false, false},                                       // active 0.35 s
      {7, 0.2, Rate::Slow, false, false},                                       // 0.62 s seen: no reset
      {8, 0.7, Rate::Fast, false, false},                                       // active 0.55 s > alpha
      {9, 1.2, Rate::Fast, false, false},  {10, 1.7, Rate::Fast, false, false},
      {11, 2.2, Rate::Fast, false, false}, {12, 2.7, Rate::Fast, false, false},
      {13, 3.2, Rate::Fast, false, true},  // 0.62 s is within (0.3, 1.3]: still fast, reaches 3
  };
  for (const Row& r : rows) {
    if (r.k == 3) layer.setActive(0, 0.25);
    if (r.k == 4) layer.heard(0, 2, 0.42);  // told before step 4, received after it
    if (r.k == 6) layer.heard(0, 2, 0.62);
    const BehaviourUpdate u = layer.step(at(r.k));
    SCOPED_TRACE("step " + std::to_string(r.k));
    EXPECT_NEAR(u.tasks[0].motivation, r.s, kEps);
    EXPECT_EQ(u.tasks[0].rate, r.rate);
    EXPECT_EQ(u.has(EventKind::Reset, 0), r.reset);
    EXPECT_EQ(u.has(EventKind::KilledAtThreshold, 0), r.killed);
    if (r.reset) {
      ASSERT_EQ(u.events.size(), 1u);
      EXPECT_EQ(u.events[0].sender, 2);
    }
  }
}

TEST(BehaviourLayer, FastOnlyWhileHeardWithinGammaAndEveryNewStreamResets) {
  BehaviourLayer layer({handParams(100)});
  layer.setActive(0, 0.05);
  layer.heard(0, 2, 0.05);
  struct Row {
    int k;
    double s;
    Rate rate;
    int resetSender;  // -1: no reset
  };
  const Row rows[] = {
      {1, 0.0, Rate::Slow, 2},    // teammate 2's first message: reset
      {2, 0.1, Rate::Slow, -1},   //
      {3, 0.2, Rate::Slow, -1},   //
      {4, 0.3, Rate::Slow, -1},   //
      {5, 0.4, Rate::Slow, -1},   // active 0.45 s, not yet longer than alpha
      {6, 0.9, Rate::Fast, -1},   // active 0.55 s, 0.05 s within (-0.4, 0.6]
      {7, 1.4, Rate::Fast, -1},   //
      {8, 1.9, Rate::Fast, -1},   //
      {9, 2.4, Rate::Fast, -1},   //
      {10, 2.9, Rate::Fast, -1},  // 0.05 s within (0, 1]
      {11, 3.0, Rate::Slow, -1},  // 0.05 s not within (0.1, 1.1]: teammate counts as stopped
      {12, 3.1, Rate::Slow, -1},  // then 2 speaks again at 1.25 s, 1.2 s after its last message
      {13, 0.0, Rate::Fast, 2},   // a new stream: fast this step (3.6), then reset
      {14, 0.5, Rate::Fast, -1},  // then teammate 3 at 1.45 s (its first) and 2 at 1.55 s (same stream)
      {15, 0.0, Rate::Fast, 3},   // teammate 3's first message resets
      {16, 0.5, Rate::Fast, -1},  // teammate 2's 1.55 s does not
      {17, 1.0, Rate::Fast, -1},
  };
  for (const Row& r : rows) {
    if (r.k == 13) layer.heard(0, 2, 1.25);
    if (r.k == 15) layer.heard(0, 3, 1.45);
    if (r.k == 16) layer.heard(0, 2, 1.55);
    const BehaviourUpdate u = layer.step(at(r.k));
    SCOPED_TRACE("step " + std::to_string(r.k));
    EXPECT_NEAR(u.tasks[0].motivation, r.s, kEps);
    EXPECT_EQ(u.tasks[0].rate, r.rate);
    if (r.resetSender < 0) {
      EXPECT_TRUE(u.events.empty());
    } else {
      ASSERT_EQ(u.events.size(), 1u);
      EXPECT_EQ(u.events[0], (BehaviourEvent{EventKind::Reset, 0, r.resetSender}));
    }
  }
}

TEST(BehaviourLayer, AnotherActiveTaskSuppressesAndKillsOnce) {
  BehaviourLayer layer({handParams(), handParams()});
  struct Row {
    int k;
    double s0, s1;
    bool sup0, sup1;
    std::vector<BehaviourEvent> events;
  };
  const std::vector<Row> rows = {
      {1, 0.1, 0.1, false, false, {}},  // nothing active: both grow slowly
      {2, 0.2, 0.2, false, false, {}},
      {3, 0.3, 0.0, false, true, {{EventKind::KilledSuppressed, 1, -1}}},  // task 0 active from 0.2 s
      {4, 0.4, 0.0, false, true, {}},                                      // still 0, killed only once
      {5, 0.5, 0.1, false, false, {}},                                     // none active from 0.45 s
      {6, 0.6, 0.2, false, false, {}},
      {7, 0.0, 0.3, true, false, {{EventKind::KilledSuppressed, 0, -1}}},  // task 1 active from 0.6 s
      {8, 0.0, 0.4, true, false, {{EventKind::Reset, 0, 4}}},              // a reset while suppressed
  };
  for (const Row& r : rows) {
    if (r.k == 3) layer.setActive(0, 0.2);
    if (r.k == 5) layer.setActive(-1, 0.45);
    if (r.k == 7) layer.setActive(1, 0.6);
    if (r.k == 8) layer.heard(0, 4, 0.75);
    const BehaviourUpdate u = layer.step(at(r.k));
    SCOPED_TRACE("step " + std::to_string(r.k));
    EXPECT_NEAR(u.tasks[0].motivation, r.s0, kEps);
    EXPECT_NEAR(u.tasks[1].motivation, r.s1, kEps);
    EXPECT_EQ(u.tasks[0].suppressed, r.sup0);
    EXPECT_EQ(u.tasks[1].suppressed, r.sup1);
    EXPECT_EQ(u.events, r.events);
  }
}

TEST(BehaviourLayer, DtComesFromSuccessiveStepTimes) {
  BehaviourLayer layer({handParams()}, 1.0);
  BehaviourUpdate u = layer.step(1.1);
  EXPECT_NEAR(u.dt, 0.1, kEps);
  EXPECT_NEAR(u.tasks[0].motivation, 0.1, kEps);
  u = layer.step(1.35);
  EXPECT_NEAR(u.dt, 0.25, kEps);
  EXPECT_NEAR(u.tasks[0].impatience, 0.25, kEps);
  EXPECT_NEAR(u.tasks[0].motivation, 0.35, kEps);
  u = layer.step(1.35);  // a repeated time adds nothing
  EXPECT_EQ(u.dt, 0.0);
  EXPECT_NEAR(u.tasks[0].motivation, 0.35, kEps);
  EXPECT_THROW(layer.step(1.3), std::invalid_argument);
}

TEST(BehaviourLayer, ReusedUpdateIsOverwritten) {
  BehaviourLayer layer({handParams(0.15)});
  BehaviourUpdate u;
  layer.step(0.2, u);
  ASSERT_EQ(u.events.size(), 1u);  // 0.2 >= 0.15
  layer.step(0.3, u);
  EXPECT_TRUE(u.events.empty());
  EXPECT_NEAR(u.tasks[0].motivation, 0.3, kEps);
}

TEST(BehaviourLayer, MessageAtTheStepInstantBelongsToThatStep) {
  BehaviourLayer layer({handParams()});
  layer.step(0.1);
  layer.heard(0, 5, 0.2);
  const BehaviourUpdate u = layer.step(0.2);
  EXPECT_TRUE(u.has(EventKind::Reset, 0));
  EXPECT_EQ(u.tasks[0].motivation, 0.0);
}

TEST(BehaviourLayer, LateMessageIsSeenAtTheNextStep) {
  BehaviourLayer layer({handParams()});
  layer.step(0.3);
  layer.heard(0, 5, 0.1);  // received before the last step, delivered after it
  const BehaviourUpdate u = layer.step(0.4);
  EXPECT_TRUE(u.has(EventKind::Reset, 0));
}

TEST(BehaviourLayer, ClearMotivationLetsTheThresholdKillAgain) {
  BehaviourLayer layer({handParams(0.25)});
  layer.setActive(0, 0);
  EXPECT_FALSE(layer.step(0.2).has(EventKind::KilledAtThreshold, 0));
  EXPECT_TRUE(layer.step(0.3).has(EventKind::KilledAtThreshold, 0));
  EXPECT_FALSE(layer.step(0.4).has(EventKind::KilledAtThreshold, 0));
  layer.clearMotivation(0);
  EXPECT_EQ(layer.motivation(0), 0.0);
  EXPECT_FALSE(layer.step(0.6).has(EventKind::KilledAtThreshold, 0));  // 0.2
  EXPECT_TRUE(layer.step(0.7).has(EventKind::KilledAtThreshold, 0));   // 0.3
}

TEST(BehaviourLayer, SettingTheActiveTaskAgainKeepsItsStart) {
  BehaviourLayer layer({handParams()});
  layer.setActive(0, 0.0);
  layer.setActive(0, 1.9);
  EXPECT_EQ(layer.activeSince(), 0.0);
  EXPECT_EQ(layer.step(2.1).tasks[0].rate, Rate::Fast);  // active 2.1 s > beta
  layer.setActive(-1, 2.1);
  EXPECT_EQ(layer.active(), -1);
  EXPECT_EQ(layer.step(2.2).tasks[0].rate, Rate::Slow);
}

TEST(BehaviourLayer, InterComIsHalfOpenPerSenderAndTask) {
  BehaviourLayer layer({handParams(), handParams()});
  layer.heard(1, 2, 1.0);
  EXPECT_TRUE(layer.interCom(2, 1, 0.5, 1.0));
  EXPECT_FALSE(layer.interCom(2, 1, 1.0, 2.0));
  EXPECT_TRUE(layer.interCom(2, 1, 0.999, 1.0));
  EXPECT_FALSE(layer.interCom(3, 1, 0.0, 2.0));
  EXPECT_FALSE(layer.interCom(2, 0, 0.0, 2.0));
  EXPECT_TRUE(layer.interComAny(1, 0.0, 2.0));
  EXPECT_FALSE(layer.interComAny(0, 0.0, 2.0));
}

TEST(BehaviourLayer, HistoryIsForgottenAfterItsHorizonButStreamsAreKept) {
  BehaviourLayer layer({handParams()}, 0, 5);
  layer.heard(0, 2, 1.0);
  layer.step(5.5);
  EXPECT_TRUE(layer.interCom(2, 0, 0.0, 2.0));
  layer.step(6.5);
  EXPECT_FALSE(layer.interCom(2, 0, 0.0, 2.0));
  // 2's stream is remembered: 1.5 s after its last message (> gamma) is a new stream again, 0.5 s is not.
  layer.heard(0, 2, 2.5);
  layer.heard(0, 2, 3.0);
  const BehaviourUpdate u = layer.step(7);
  ASSERT_EQ(u.events.size(), 1u);
  EXPECT_EQ(u.events[0].sender, 2);
}

TEST(BehaviourLayer, RejectsBadParametersAndCalls) {
  BehaviourParams bad = handParams();
  bad.alpha = -1;
  try {
    BehaviourLayer layer({handParams(), bad});
    FAIL() << "negative alpha accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("task 1 alpha"), std::string::npos) << e.what();
  }
  bad = handParams(0);
  EXPECT_THROW(BehaviourLayer({bad}), std::invalid_argument);
  bad = handParams();
  bad.fastRate = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(BehaviourLayer({bad}), std::invalid_argument);

  BehaviourLayer layer({handParams()});
  EXPECT_THROW(layer.heard(1, 2, 0.0), std::invalid_argument);
  EXPECT_THROW(layer.heard(-1, 2, 0.0), std::invalid_argument);
  EXPECT_THROW(layer.heard(0, -2, 0.0), std::invalid_argument);
  layer.heard(0, 2, 1.0);
  EXPECT_THROW(layer.heard(0, 2, 0.5), std::invalid_argument);
  layer.heard(0, 3, 0.5);  // another sender has its own order
  EXPECT_THROW(layer.setActive(1, 0.0), std::invalid_argument);
  EXPECT_THROW(layer.setActive(-2, 0.0), std::invalid_argument);
  EXPECT_THROW(layer.step(std::numeric_limits<double>::infinity()), std::invalid_argument);
  EXPECT_THROW(layer.motivation(3), std::invalid_argument);
}

TEST(BehaviourLayer, EventNames) {
  EXPECT_STREQ(name(EventKind::Reset), "reset");
  EXPECT_STREQ(name(EventKind::KilledAtThreshold), "killed-threshold");
  EXPECT_STREQ(name(EventKind::KilledSuppressed), "killed-suppressed");
}

}  // namespace
}  // namespace splkit::alloc
