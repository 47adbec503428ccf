#pragma once

// A team number as the GameController carries it: one byte, where 255 means "no team". The one bound and
// the one message for every place a team number is configured (a scenario's teams[].number and
// game.team_numbers, a robot's identity.team_number), so a number passes all of them or none.

#include <cstdint>
#include <string>

#include "framework/Config.h"

namespace splkit {

inline constexpr int kMaxTeamNumber = 254;

// `n` as a team number, or ConfigError at n (file:line) with the legal values.
inline std::uint8_t teamNumberFrom(const ConfigNode& n) {
  const std::string legal =
      "team numbers are whole numbers 1.." + std::to_string(kMaxTeamNumber) + " (255 means no team)";
  if (!n.isScalar()) n.failExpected("a team number (" + legal + ")");
  const double v = n.as<double>();
  if (!(v >= 1.0 && v <= kMaxTeamNumber) || v != static_cast<double>(static_cast<int>(v)))
    n.fail(n.describe() + ": " + legal);
  return static_cast<std::uint8_t>(v);
}

}  // namespace splkit
