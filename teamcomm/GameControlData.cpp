#include "teamcomm/GameControlData.h"

#include <iterator>

namespace splkit {

const char* gameStateName(GameState s) {
  switch (s) {
    case GameState::Initial:
      return "INITIAL";
    case GameState::Ready:
      return "READY";
    case GameState::Set:
      return "SET";
    case GameState::Playing:
      return "PLAYING";
    case GameState::Finished:
      return "FINISHED";
    case GameState::Standby:
      return "STANDBY";
  }
  return "?";
}

const char* setPlayName(SetPlay s) {
  switch (s) {
    case SetPlay::None:
      return "none";
    case SetPlay::GoalKick:
      return "goal kick";
    case SetPlay::PushingFreeKick:
      return "pushing free kick";
    case SetPlay::CornerKick:
      return "corner kick";
    case SetPlay::KickIn:
      return "kick-in";
    case SetPlay::PenaltyKick:
      return "penalty kick";
  }
  return "?";
}

const char* gamePhaseName(GamePhase p) {
  switch (p) {
    case GamePhase::Normal:
      return "NORMAL";
    case GamePhase::PenaltyShootout:
      return "PENALTYSHOOT";
    case GamePhase::Overtime:
      return "OVERTIME";
    case GamePhase::Timeout:
      return "TIMEOUT";
  }
  return "?";
}

const char* penaltyName(Penalty p) {
  switch (p) {
    case Penalty::None:
      return "NONE";
    case Penalty::IllegalBallContact:
      return "ILLEGAL_BALL_CONTACT";
    case Penalty::PlayerPushing:
      return "PLAYER_PUSHING";
    case Penalty::IllegalMotionInSet:
      return "ILLEGAL_MOTION_IN_SET";
    case Penalty::InactivePlayer:
      return "INACTIVE_PLAYER";
    case Penalty::IllegalPosition:
      return "ILLEGAL_POSITION";
    case Penalty::LeavingTheField:
      return "LEAVING_THE_FIELD";
    case Penalty::RequestForPickup:
      return "REQUEST_FOR_PICKUP";
    case Penalty::LocalGameStuck:
      return "LOCAL_GAME_STUCK";
    case Penalty::IllegalPositionInSet:
      return "ILLEGAL_POSITION_IN_SET";
    case Penalty::PlayerStance:
      return "PLAYER_STANCE";
    case Penalty::IllegalMotionInStandby:
      return "ILLEGAL_MOTION_IN_STANDBY";
    case Penalty::Substitute:
      return "SUBSTITUTE";
    case Penalty::Manual:
      return "MANUAL";
  }
  return "?";
}

const char* competitionPhaseName(std::uint8_t competitionPhase) {
  switch (competitionPhase) {
    case 0:
      return "ROUNDROBIN";
    case 1:
      return "PLAYOFF";
    default:
      return "?";
  }
}

const char* competitionTypeName(std::uint8_t competitionType) {
  switch (competitionType) {
    case 0:
      return "NORMAL";
    case 1:
      return "MOST_PASSES";
    default:
      return "?";
  }
}

const char* teamColourName(std::uint8_t colour) {
  static constexpr const char* kNames[] = {"blue",  "red",    "yellow", "black", "white",
                                           "green", "orange", "purple", "brown", "gray"};
  return colour < std::size(kNames) ? kNames[colour] : "?";
}

}  // namespace splkit
