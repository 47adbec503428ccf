#pragma once

// The simulator's referee: runs the game the way a GameController operator and the field referees
// would, from ground truth, and keeps the GameController packet content (GameControlData) that every
// robot receives.
//
// - States: INITIAL -> STANDBY -> READY -> SET -> PLAYING on a timeline (a state with duration 0 is
//   skipped); PLAYING -> FINISHED when the half's clock runs out, then the second half with ends swapped
//   and the other team kicking off.
// - The game clock runs in PLAYING only. secondaryTime counts down READY, SET, the kick-off's 10 s and a
//   set play's 30 s.
// - Goal: the ball wholly over the goal line, between the posts, under the crossbar. The conceding
//   team kicks off after READY and SET.
// - Ball out over a side line: kick-in for the team that did not touch it last, on the line where it
//   left. Over a goal line: goal kick for the defenders (placed at the goal area's corner) if the
//   attackers or nobody known touched it last, else corner kick for the attackers. The caller moves the
//   ball to the placement the event names.
// - Penalties (45 s by default) for leaving the field, lying fallen too long and inactivity, or given by
//   hand; the event tells the caller to take the robot off, and a later one where to put it back.
// - Team messages (FACTS.md 4): every packet a team sends in STANDBY, READY, SET or PLAYING takes one
//   from its messageBudget. A packet over 128 bytes, or one more when the budget is spent, is illegal
//   communication: the team's score becomes 0 and stays 0, as the rules say.

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "field/FieldDescription.h"
#include "framework/Time.h"
#include "teamcomm/GameControlData.h"

namespace splkit {

struct RefereeRules {
  double initialSeconds = 1.0;
  double standbySeconds = 0.0;
  double readySeconds = 45.0;
  double setSeconds = 5.0;
  double halfSeconds = 600.0;
  double halfTimeBreakSeconds = 0.0;
  double kickOffFreeSeconds = 10.0;
  double setPlaySeconds = 30.0;
  double penaltySeconds = 45.0;
  double fallenLimitSeconds = 15.0;    // lying longer is "inactive player"
  double inactiveLimitSeconds = 20.0;  // not moving longer in PLAYING is "inactive player"
  bool secondHalf = true;              // play both halves
};

struct RefereeRobot {
  int team = 0;    // 0 or 1 (index into GameControlData::teams)
  int player = 1;  // 1..20
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  bool fallen = false;
  bool moving = true;  // moved recently (an honest walk or a kick); inactivity counts while false
};

struct RefereeInput {
  Eigen::Vector3d ball = Eigen::Vector3d::Zero();
  int lastTouchTeam = -1;  // -1: unknown
  std::vector<RefereeRobot> robots;
};

struct RefereeEvent {
  enum class Kind { State, Goal, BallOut, SetPlayOver, Penalty, Unpenalised, IllegalCommunication };
  Kind kind;
  Time time;
  int team = -1;
  int player = 0;
  GameState state = GameState::Initial;
  SetPlay setPlay = SetPlay::None;
  Penalty penalty = Penalty::None;
  Eigen::Vector2d placement = Eigen::Vector2d::Zero();  // ball (goal, ball out) or robot (unpenalised)
  std::string describe() const;
};

class Referee {
 public:
  Referee(const FieldDescription& field, const RefereeRules& rules, std::array<std::uint8_t, 2> teamNumbers,
          int kickOffTeam = 0);

  // Call once per referee cycle with the ground truth; returns what happened since the last call.
  std::vector<RefereeEvent> update(Time now, const RefereeInput& input);
  void penalize(Time now, int team, int player, Penalty penalty);
  // A team packet the GameController heard (team 0 or 1); returns an IllegalCommunication event the
  // first time the team breaks the rules.
  std::optional<RefereeEvent> teamMessage(Time now, int team, std::size_t bytes);
  bool illegalCommunication(int team) const { return illegal_[static_cast<std::size_t>(team & 1)]; }
  std::uint64_t countedMessages(int team) const { return counted_[static_cast<std::size_t>(team & 1)]; }

  const GameControlData& data() const { return data_; }
  // +1 when teams[team] attacks the goal at +x in the current half.
  int attackSign(int team) const;

 private:
  void playingClock(Time now, const RefereeInput& in, std::vector<RefereeEvent>& events);
  void enter(GameState s, Time now, std::vector<RefereeEvent>& events);
  void checkBall(Time now, const RefereeInput& in, std::vector<RefereeEvent>& events);
  void startSetPlay(const RefereeEvent& ballOut, std::vector<RefereeEvent>& events);
  void checkRobots(Time now, double dt, const RefereeInput& in, std::vector<RefereeEvent>& events);
  void tickPenalties(Time now, double dt, std::vector<RefereeEvent>& events);
  double stateSeconds(Time now) const { return toSeconds(now - stateSince_); }

  FieldDescription field_;
  RefereeRules rules_;
  GameControlData data_;
  int kickOffTeam_;
  int firstKickOffTeam_;
  Time stateSince_ = 0;
  Time lastUpdate_ = 0;
  double playedBefore_ = 0.0;  // game clock of this half before the current PLAYING stretch
  Time playingSince_ = 0;
  Time setPlaySince_ = 0;
  Eigen::Vector2d setPlayBall_ = Eigen::Vector2d::Zero();
  bool ballPlacementPending_ = false;
  struct RobotTimers {
    double fallen = 0.0, still = 0.0, penaltyLeft = 0.0;
  };
  std::array<std::array<RobotTimers, kMaxPlayers>, 2> timers_{};
  bool started_ = false;
  std::array<bool, 2> illegal_{};
  std::array<std::uint64_t, 2> counted_{};
};

}  // namespace splkit
