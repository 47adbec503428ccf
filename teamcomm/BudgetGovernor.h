#pragma once

// Spends the team's message budget (1200 packets per game, FACTS.md 4) evenly over the game, one
// robot's share at a time, with allocation traffic first.
//
// Each robot holds a credit of packets that grows at its fair share of the pace the team can afford:
//   rate = (budget left - floor) / (robots sharing it * counted seconds left)
// and is capped (unused credit is not hoarded for a burst at the end). A packet costs one credit.
// Allocation messages (auction, award, acknowledgement, completion, heartbeat) may go as soon as
// one credit is there, and may borrow a little beyond it so that a bid is not late for its auction;
// routine state waits until a reserve of credit remains after it, so it never takes the packet an
// auction message would need. Because the rate is recomputed from the budget left, borrowing now is
// paid back by slower routine traffic later, and the team ends the game with about `floor` packets
// unspent whatever mix of traffic it had.
//
// The budget left comes from the GameController (TeamInfo.messageBudget, counted by the controller
// itself) minus the packets this robot sent and heard from teammates since that packet; without a
// GameController, from the configured game budget minus everything sent and heard. "Heard" counts
// what teammates sent, not only what arrived: the caller passes the gap in a teammate's sequence
// numbers, so packets lost on the way to this robot are paid too (with 20 % loss and no
// GameController, counting arrivals alone let a team spend 1422 of 1200). Only STANDBY,
// READY, SET and PLAYING count; in INITIAL and FINISHED a robot sends at a fixed, uncounted pace.

#include <cstdint>
#include <optional>

#include "teamcomm/GameControlData.h"

namespace splkit {

struct BudgetOptions {
  int gameBudget = 1200;  // used when no GameController reports the budget
  int teamSize = 7;       // robots sharing the budget, unless the GameController says
  double halfSeconds = 600.0;
  double stoppageSecondsPerHalf = 120.0;  // counted time outside PLAYING expected per half (READY, SET)
  int floor = 14;                         // packets never spent: the margin for clocks and lost counts
  double creditCap = 3.0;                 // packets a robot may save up
  double routineReserve = 1.0;            // credit routine state leaves for allocation traffic
  double allocationBorrow = 2.0;          // credit allocation traffic may borrow
  double minRoutineInterval = 0.5;        // s; never more than this pace of routine state per robot
  double minAllocationInterval = 0.1;     // s; between any two packets of one robot
  double uncountedInterval = 1.0;         // s; routine pace in INITIAL and FINISHED
  // 0..1: where in the pace this robot starts (TeamChannel gives each player its share), so that a
  // team's robots do not all send in the same instant: the start credit is 1 + phase, the first
  // uncounted packet goes at phase * uncountedInterval.
  double phase = 0.0;

  // Throws std::invalid_argument naming the option that is out of range.
  void validate() const;
};

bool budgetCounts(GameState state);

class BudgetGovernor {
 public:
  explicit BudgetGovernor(BudgetOptions options = {});

  // Once per cycle, before asking. game: the last valid GameController packet (nullptr if none);
  // team: our index in it; newPacket: it arrived since the last call (its budget is fresh).
  void update(double now, const GameControlData* game, int team, bool newPacket);

  bool mayRoutine(double now) const;
  bool mayAllocation(double now) const;
  // Record our own packet and teammates' (both count against the team's budget): `packets` is how
  // many a teammate sent, as its sequence numbers tell, counting those that did not reach us.
  void sent(double now);
  void heard(std::uint64_t packets = 1);

  bool counting() const { return counting_; }
  double credit() const { return credit_; }
  double rate() const { return rate_; }           // packets per second for this robot
  int budgetLeft() const { return budgetLeft_; }  // the team's, as best known
  double countedSecondsLeft() const { return secondsLeft_; }
  std::uint64_t sentCounted() const { return sentCounted_; }
  std::uint64_t sentUncounted() const { return sentUncounted_; }

 private:
  BudgetOptions o_;
  bool counting_ = true;
  double lastUpdate_ = 0.0;
  bool started_ = false;
  double lastSent_ = -1e9;
  double credit_ = 1.0;
  double rate_ = 0.0;
  double secondsLeft_ = 0.0;
  int budgetLeft_ = 0;
  bool haveGame_ = false;
  int gameBudget_ = 0;           // at the last GameController packet
  std::uint64_t sinceGame_ = 0;  // packets sent and heard since then (counted states only)
  std::uint64_t total_ = 0;      // the same since the start, for runs without a GameController
  std::uint64_t sentCounted_ = 0, sentUncounted_ = 0;
  double elapsedCounted_ = 0.0;
  int sharing_ = 7;
};

}  // namespace splkit
