#include "modules/sim/Referee.h"
#include "tests/unit/modules/sim/SimRig.h"

#include <gtest/gtest.h>

using namespace splkit;

namespace {

struct Game {
  explicit Game(RefereeRules rules = {}) : referee(test::spl2025Field(), rules, {5, 12}) {}
  Referee referee;
  RefereeInput input;
  Time now = 0;
  std::vector<RefereeEvent> log;
  // Runs the referee in 100 ms cycles until `seconds` (absolute).
  void runTo(double seconds) {
    while (now <= fromSeconds(seconds)) {
      for (auto& e : referee.update(now, input))
        log.push_back(e);
      now += fromMilliseconds(100);
    }
  }
  const RefereeEvent* last(RefereeEvent::Kind kind) const {
    for (auto it = log.rbegin(); it != log.rend(); ++it) {
      if (it->kind == kind) return &*it;
    }
    return nullptr;
  }
  void toPlaying() {
    runTo(51.0);  // INITIAL 1 s, READY 45 s, SET 5 s
    ASSERT_EQ(referee.data().state, GameState::Playing);
  }
};

}  // namespace

TEST(Referee, TheTimelineRunsInitialReadySetPlaying) {
  Game g;
  g.runTo(0.5);
  EXPECT_EQ(g.referee.data().state, GameState::Initial);
  g.runTo(10.0);
  EXPECT_EQ(g.referee.data().state, GameState::Ready);
  EXPECT_EQ(g.referee.data().secondaryTime, 36);  // READY since 1 s, 45 s long
  EXPECT_EQ(g.referee.data().kickingTeam, 5);
  g.runTo(47.0);
  EXPECT_EQ(g.referee.data().state, GameState::Set);
  g.runTo(52.0);
  EXPECT_EQ(g.referee.data().state, GameState::Playing);
  EXPECT_EQ(g.referee.data().secsRemaining, 599);
  EXPECT_EQ(g.referee.data().secondaryTime, 9);  // kick-off: ball free for the defenders after 10 s
  std::vector<GameState> states;
  for (const auto& e : g.log) {
    if (e.kind == RefereeEvent::Kind::State) states.push_back(e.state);
  }
  EXPECT_EQ(states, (std::vector<GameState>{GameState::Initial, GameState::Ready, GameState::Set,
                                            GameState::Playing}));
}

TEST(Referee, HalvesEndAndTheSecondHalfSwapsEndsAndKickOff) {
  RefereeRules rules;
  rules.halfSeconds = 10.0;
  Game g(rules);
  g.toPlaying();
  EXPECT_EQ(g.referee.attackSign(0), 1);
  g.runTo(61.15);
  // Half over at 61 s; with no break the second half starts with the next cycle.
  EXPECT_EQ(g.referee.data().firstHalf, 0);
  EXPECT_EQ(g.referee.attackSign(0), -1);
  g.runTo(62.5);
  EXPECT_EQ(g.referee.data().state, GameState::Ready);
  EXPECT_EQ(g.referee.data().kickingTeam, 12);
  g.runTo(200.0);
  EXPECT_EQ(g.referee.data().state, GameState::Finished);
  EXPECT_EQ(g.referee.data().secsRemaining, 0);
}

TEST(Referee, AGoalScoresAndTheConcedingTeamKicksOff) {
  Game g;
  g.toPlaying();
  g.input.ball = {4.6, 0.2, 0.05};  // wholly over the line between the posts
  g.runTo(52.0);
  EXPECT_EQ(g.referee.data().teams[0].score, 1);
  EXPECT_EQ(g.referee.data().state, GameState::Ready);
  EXPECT_EQ(g.referee.data().kickingTeam, 12);
  ASSERT_NE(g.last(RefereeEvent::Kind::Goal), nullptr);
  EXPECT_EQ(g.last(RefereeEvent::Kind::Goal)->team, 0);
  // The ball goes back to the centre; after READY and SET the other team scores at the other end.
  g.input.ball = {0.0, 0.0, 0.05};
  g.runTo(103.0);
  ASSERT_EQ(g.referee.data().state, GameState::Playing);
  g.input.ball = {-4.7, -0.5, 0.05};
  g.runTo(104.0);
  EXPECT_EQ(g.referee.data().teams[1].score, 1);
}

TEST(Referee, OverTheGoalLineBesideTheGoalIsAGoalKickOrACorner) {
  {
    Game g;
    g.toPlaying();
    g.input.lastTouchTeam = 0;  // the attackers
    g.input.ball = {4.7, 1.2, 0.05};
    g.runTo(52.0);
    const RefereeEvent* e = g.last(RefereeEvent::Kind::BallOut);
    ASSERT_NE(e, nullptr);
    EXPECT_EQ(e->setPlay, SetPlay::GoalKick);
    EXPECT_EQ(e->team, 1);
    EXPECT_DOUBLE_EQ(e->placement.x(), 3.9);
    EXPECT_DOUBLE_EQ(e->placement.y(), 1.1);
    EXPECT_EQ(g.referee.data().setPlay, SetPlay::GoalKick);
    EXPECT_EQ(g.referee.data().kickingTeam, 12);
  }
  {
    Game g;
    g.toPlaying();
    g.input.lastTouchTeam = 1;  // the defenders
    g.input.ball = {4.7, -1.2, 0.05};
    g.runTo(52.0);
    const RefereeEvent* e = g.last(RefereeEvent::Kind::BallOut);
    ASSERT_NE(e, nullptr);
    EXPECT_EQ(e->setPlay, SetPlay::CornerKick);
    EXPECT_EQ(e->team, 0);
    EXPECT_DOUBLE_EQ(e->placement.x(), 4.5);
    EXPECT_DOUBLE_EQ(e->placement.y(), -3.0);
  }
}

TEST(Referee, OverASideLineIsAKickInForTheOtherTeamAndEndsWhenTheBallMoves) {
  Game g;
  g.toPlaying();
  g.input.lastTouchTeam = 0;
  g.input.ball = {1.0, 3.2, 0.05};
  g.runTo(52.0);
  const RefereeEvent* e = g.last(RefereeEvent::Kind::BallOut);
  ASSERT_NE(e, nullptr);
  EXPECT_EQ(e->setPlay, SetPlay::KickIn);
  EXPECT_EQ(e->team, 1);
  EXPECT_DOUBLE_EQ(e->placement.y(), 3.0);
  g.input.ball = {1.0, 3.0, 0.05};  // placed
  g.runTo(55.0);
  EXPECT_EQ(g.referee.data().setPlay, SetPlay::KickIn);
  EXPECT_EQ(g.referee.data().secondaryTime, 27);
  g.input.ball = {1.0, 2.5, 0.05};  // kicked in
  g.runTo(55.2);
  EXPECT_EQ(g.referee.data().setPlay, SetPlay::None);
  EXPECT_NE(g.last(RefereeEvent::Kind::SetPlayOver), nullptr);
}

TEST(Referee, LeavingTheFieldIsPenalisedFor45SecondsThenTheRobotReturns) {
  Game g;
  g.toPlaying();
  g.input.robots = {{0, 3, {2.0, 3.3}, false, true}};
  g.runTo(52.0);
  const RefereeEvent* p = g.last(RefereeEvent::Kind::Penalty);
  ASSERT_NE(p, nullptr);
  EXPECT_EQ(p->penalty, Penalty::LeavingTheField);
  EXPECT_EQ(g.referee.data().teams[0].players[2].penalty, Penalty::LeavingTheField);
  g.input.robots.clear();  // taken off the field
  g.runTo(72.0);
  EXPECT_EQ(g.referee.data().teams[0].players[2].secsTillUnpenalised, 25);
  g.runTo(97.5);
  EXPECT_EQ(g.referee.data().teams[0].players[2].penalty, Penalty::None);
  const RefereeEvent* back = g.last(RefereeEvent::Kind::Unpenalised);
  ASSERT_NE(back, nullptr);
  EXPECT_DOUBLE_EQ(back->placement.x(), -3.2);  // own half, level with the penalty mark
  EXPECT_DOUBLE_EQ(back->placement.y(), 3.0);
}

// The simulator puts a robot back after the update that ends its penalty; in that update it is still
// where it waited, off the field, which must not count as leaving it.
TEST(Referee, ARobotWhosePenaltyEndsIsNotCalledOutWhereItWaited) {
  Game g;
  g.toPlaying();
  g.input.robots = {{0, 3, {2.0, 3.3}, false, true}};
  g.runTo(52.0);
  ASSERT_EQ(g.referee.data().teams[0].players[2].penalty, Penalty::LeavingTheField);
  g.input.robots = {{0, 3, {0.0, 5.0}, false, true}};  // off the field, waiting
  double t = 52.0;
  while (t < 120.0 && g.referee.data().teams[0].players[2].penalty != Penalty::None)
    g.runTo(t += 0.05);
  ASSERT_NE(g.last(RefereeEvent::Kind::Unpenalised), nullptr);
  EXPECT_LT(t, 100.0) << "called out again as it came back";
  g.input.robots = {{0, 3, {-3.2, 3.0}, false, true}};  // where the simulator puts it
  g.runTo(t + 5.0);
  EXPECT_EQ(g.referee.data().teams[0].players[2].penalty, Penalty::None);
}

TEST(Referee, ARobotStandingOnTheSideLineAfterItsReturnHasNotLeftTheField) {
  Game g;
  g.toPlaying();
  g.input.robots = {{0, 3, {-3.2, 3.06}, false, true}};  // its centre over the line's outer edge
  g.runTo(60.0);
  EXPECT_EQ(g.referee.data().teams[0].players[2].penalty, Penalty::None);
}

TEST(Referee, LyingFallenOrStandingStillTooLongIsInactivity) {
  Game g;
  g.toPlaying();
  g.input.robots = {{1, 2, {1.0, 0.0}, true, true}, {0, 4, {-1.0, 0.0}, false, false}};
  g.runTo(51.0 + 14.5);
  EXPECT_EQ(g.referee.data().teams[1].players[1].penalty, Penalty::None);
  g.runTo(51.0 + 15.5);
  EXPECT_EQ(g.referee.data().teams[1].players[1].penalty, Penalty::InactivePlayer);
  EXPECT_EQ(g.referee.data().teams[0].players[3].penalty, Penalty::None);
  g.runTo(51.0 + 20.5);
  EXPECT_EQ(g.referee.data().teams[0].players[3].penalty, Penalty::InactivePlayer);
}

TEST(Referee, BadArgumentsAreErrors) {
  EXPECT_THROW(Referee(test::spl2025Field(), {}, {7, 7}), std::invalid_argument);
  EXPECT_THROW(Referee(test::spl2025Field(), {}, {7, 8}, 2), std::invalid_argument);
  Referee r(test::spl2025Field(), {}, {7, 8});
  EXPECT_THROW(r.penalize(0, 2, 1, Penalty::Manual), std::invalid_argument);
  EXPECT_THROW(r.penalize(0, 0, 21, Penalty::Manual), std::invalid_argument);
}

TEST(Referee, TeamMessagesCountOnlyInCountedStatesAndOverspendingZeroesTheScore) {
  Game g;
  g.runTo(0.5);  // INITIAL: free
  EXPECT_FALSE(g.referee.teamMessage(g.now, 0, 40).has_value());
  EXPECT_EQ(g.referee.data().teams[0].messageBudget, 1200);
  EXPECT_EQ(g.referee.countedMessages(0), 0u);
  g.runTo(10.0);  // READY counts
  for (int i = 0; i < 1199; ++i)
    EXPECT_FALSE(g.referee.teamMessage(g.now, 0, 40).has_value());
  EXPECT_EQ(g.referee.data().teams[0].messageBudget, 1);
  EXPECT_EQ(g.referee.data().teams[1].messageBudget, 1200);       // the other team's is its own
  EXPECT_FALSE(g.referee.teamMessage(g.now, 0, 40).has_value());  // the last one is still allowed
  EXPECT_EQ(g.referee.data().teams[0].messageBudget, 0);
  EXPECT_FALSE(g.referee.illegalCommunication(0));
  const auto e = g.referee.teamMessage(g.now, 0, 40);  // one too many
  ASSERT_TRUE(e.has_value());
  EXPECT_EQ(e->kind, RefereeEvent::Kind::IllegalCommunication);
  EXPECT_EQ(e->team, 0);
  EXPECT_TRUE(g.referee.illegalCommunication(0));
  EXPECT_FALSE(g.referee.teamMessage(g.now, 0, 40).has_value());  // reported once
  EXPECT_EQ(g.referee.countedMessages(0), 1202u);
  // A goal for that team no longer counts.
  g.toPlaying();
  g.input.ball = Eigen::Vector3d(g.referee.attackSign(0) * 4.7, 0.0, 0.05);
  g.runTo(52.0);
  ASSERT_NE(g.last(RefereeEvent::Kind::Goal), nullptr);  // the goal happened, it just does not count
  EXPECT_EQ(g.referee.data().teams[0].score, 0);
}

TEST(Referee, APacketOverTheSizeLimitIsIllegalEvenInInitial) {
  Game g;
  g.runTo(0.5);
  EXPECT_FALSE(g.referee.teamMessage(g.now, 1, 128).has_value());
  const auto e = g.referee.teamMessage(g.now, 1, 129);
  ASSERT_TRUE(e.has_value());
  EXPECT_EQ(e->team, 1);
  EXPECT_TRUE(g.referee.illegalCommunication(1));
  EXPECT_FALSE(g.referee.illegalCommunication(0));
  EXPECT_EQ(g.referee.data().teams[1].messageBudget, 1200);  // INITIAL: not counted
}
