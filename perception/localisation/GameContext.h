#pragma once

// What localisation needs to know of the game to resolve the field's symmetry: the GameController's state
// (at INITIAL, READY and SET every robot is in its own half), whether this robot is penalised (it comes back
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

// At these phases no robot may be in the opponent half (the rules' positioning in READY and SET, and the
// side lines of INITIAL), so the own half breaks the symmetry.
inline bool inOwnHalfByRule(GameContext::Phase p) {
  using P = GameContext::Phase;
  return p == P::Initial || p == P::Ready || p == P::Set || p == P::Standby;
}

}  // namespace splkit::localisation
