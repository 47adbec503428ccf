#include "teamcomm/GameControlData.h"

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

}  // namespace splkit
