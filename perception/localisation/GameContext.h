#pragma once

// What localisation needs to know of the game to resolve the field's symmetry: the GameController's state
// (at INITIAL and SET every robot is in its own half, at READY too when it entered from the side lines),
// whether this robot is penalised (it comes back
// at a side line of its own half), and whether it keeps goal (it stays in its own half). Plain values, so
// that perception needs nothing of the GameController's packet; the module fills them in.

#include <cstdint>

namespace splkit::localisation {

struct GameContext {
  enum class Phase : std::uint8_t { Unknown, Initial, Ready, Set, Playing, Finished, Standby };
  Phase phase = Phase::Unknown;
  bool penalised = false;
  bool goalkeeper = false;
};

// At these phases no robot may be in the opponent half (the side lines of INITIAL and STANDBY, the rules'
// positioning at SET), so the own half breaks the symmetry. READY counts only when the robots entered
// from the side lines (no PLAYING since INITIAL or STANDBY): the READY after a goal starts with robots
// wherever play left them, and they walk back during it.
inline bool inOwnHalfByRule(GameContext::Phase p, bool playedSinceSideline) {
  using P = GameContext::Phase;
  return p == P::Initial || p == P::Set || p == P::Standby || (p == P::Ready && !playedSinceSideline);
}

}  // namespace splkit::localisation
