#pragma once

// The content of a GameController packet (RoboCupGameControlData version 18, FACTS.md 5) as plain
// data with the protocol's field names. The simulator's referee fills it; GameControllerCodec.h turns it
// into bytes and back.

#include <array>
#include <cstdint>

namespace splkit {

enum class GameState : std::uint8_t {
  Initial = 0,
  Ready = 1,
  Set = 2,
  Playing = 3,
  Finished = 4,
  Standby = 5
};
enum class SetPlay : std::uint8_t {
  None = 0,
  GoalKick = 1,
  PushingFreeKick = 2,
  CornerKick = 3,
  KickIn = 4,
  PenaltyKick = 5,
};
enum class Penalty : std::uint8_t {
  None = 0,
  IllegalBallContact = 1,
  PlayerPushing = 2,
  IllegalMotionInSet = 3,
  InactivePlayer = 4,
  IllegalPosition = 5,
  LeavingTheField = 6,
  RequestForPickup = 7,
  LocalGameStuck = 8,
  IllegalPositionInSet = 9,
  PlayerStance = 10,
  IllegalMotionInStandby = 11,
  Substitute = 14,
  Manual = 15,
};
enum class GamePhase : std::uint8_t { Normal = 0, PenaltyShootout = 1, Overtime = 2, Timeout = 3 };

const char* gameStateName(GameState s);
const char* setPlayName(SetPlay s);
// Readable names for tools and logs (the names of RoboCupGameControlData.h's constants where it has them;
// colours in lower case). The byte-valued fields take the raw byte, so a value outside the protocol
// still gets a name ("?").
const char* gamePhaseName(GamePhase p);
const char* penaltyName(Penalty p);
const char* competitionPhaseName(std::uint8_t competitionPhase);
const char* competitionTypeName(std::uint8_t competitionType);
const char* teamColourName(std::uint8_t colour);

inline constexpr std::size_t kMaxPlayers = 20;
inline constexpr std::uint8_t kNoKickingTeam = 255;

struct RobotInfo {
  Penalty penalty = Penalty::None;
  std::uint8_t secsTillUnpenalised = 0;

  template <class V>
  void visit(V&& v) const {
    v("penalty", penalty), v("secsTillUnpenalised", secsTillUnpenalised);
  }
};

struct TeamInfo {
  std::uint8_t teamNumber = 0;
  std::uint8_t fieldPlayerColour = 0;  // 0 blue, 1 red, 2 yellow, 3 black, 4 white, ...
  std::uint8_t goalkeeperColour = 0;
  std::uint8_t goalkeeper = 1;  // player number
  std::uint8_t score = 0;
  std::uint8_t penaltyShot = 0;
  std::uint16_t singleShots = 0;
  std::uint16_t messageBudget = 1200;
  std::array<RobotInfo, kMaxPlayers> players{};

  template <class V>
  void visit(V&& v) const {
    v("teamNumber", teamNumber), v("fieldPlayerColour", fieldPlayerColour),
        v("goalkeeperColour", goalkeeperColour);
    v("goalkeeper", goalkeeper), v("score", score), v("penaltyShot", penaltyShot),
        v("singleShots", singleShots);
    v("messageBudget", messageBudget), v("players", players);
  }
};

struct GameControlData {
  std::uint8_t version = 18;
  std::uint8_t packetNumber = 0;
  std::uint8_t playersPerTeam = 7;
  std::uint8_t competitionPhase = 0;  // 0 round robin, 1 playoff
  std::uint8_t competitionType = 0;   // 0 normal
  GamePhase gamePhase = GamePhase::Normal;
  GameState state = GameState::Initial;
  SetPlay setPlay = SetPlay::None;
  std::uint8_t firstHalf = 1;
  std::uint8_t kickingTeam = kNoKickingTeam;  // team number
  std::int16_t secsRemaining = 600;
  std::int16_t secondaryTime = 0;
  std::array<TeamInfo, 2> teams{};

  template <class V>
  void visit(V&& v) const {
    v("version", version), v("packetNumber", packetNumber), v("playersPerTeam", playersPerTeam);
    v("competitionPhase", competitionPhase), v("competitionType", competitionType), v("gamePhase", gamePhase);
    v("state", state), v("setPlay", setPlay), v("firstHalf", firstHalf), v("kickingTeam", kickingTeam);
    v("secsRemaining", secsRemaining), v("secondaryTime", secondaryTime), v("teams", teams);
  }
};

}  // namespace splkit
