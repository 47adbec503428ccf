#pragma once

// The GameController's wire formats (FACTS.md 5): RoboCupGameControlData version 18 (118 bytes, the
// GameController's broadcast on UDP 3838) and RoboCupGameControlReturnData version 4 (32 bytes, a
// robot's status to UDP 3939). Little-endian and packed; read and written byte by byte at fixed
// offsets, so the host's layout, padding and byte order never matter.
//
// The packets carry no checksum, so a corrupted or foreign packet can only be recognised by its length,
// header, version and by values the protocol cannot hold; the decoders check all of them and say which
// field is wrong and where. Decoding never throws and never reads outside the given bytes.

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>

#include "teamcomm/GameControlData.h"

namespace splkit {

// Which protocol a decoder serves. It is configuration, not something to guess from the bytes: the
// 2026 Humanoid Soccer League reuses header "RGme" version 18 with other meanings, and older SPL
// versions have other layouts.
// A league or version this codec does not read; says what is supported.
class UnsupportedProtocol : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

struct GameControllerProtocol {
  std::string league = "spl";
  int version = 18;
  int returnVersion = 4;

  // Throws UnsupportedProtocol naming what is supported for anything but spl / 18 / 4.
  static GameControllerProtocol make(const std::string& league, int version, int returnVersion);
};

inline constexpr std::size_t kGameControlDataSize = 118, kReturnDataSize = 32;
inline constexpr std::uint16_t kGameControllerPort = 3838, kGameControllerReturnPort = 3939;

enum class GcError : std::uint8_t {
  None,
  TooShort,
  TooLong,
  BadHeader,
  BadVersion,
  ForeignTeam,
  BadValue,
  Stale,  // the receiver's: a packet number already seen or just behind it (duplicated, reordered)
  kCount
};

// Stable snake_case names ("too_short") for counters, logs and JSON.
const char* gcErrorName(GcError e);

struct GcDecodeResult {
  GcError error = GcError::None;
  // What and where, e.g. "teams[1].players[3].penalty = 12 is not a penalty". Empty when ok.
  std::string detail;
  // The decoded packet when ok(); default-constructed otherwise (a rejected packet yields no values).
  GameControlData data;
  bool ok() const { return error == GcError::None; }
};

// Writes every field as given, the version byte included: the encoder does not judge, the decoder does
// (so a test or the simulator can also produce packets a robot must reject).
std::array<std::uint8_t, kGameControlDataSize> encodeGameControlData(const GameControlData& data);

// Checks, in this order: length, header "RGme", version, then every enumerated or ranged field (team
// numbers 0..254 and different from each other: 255 is kickingTeam's "no team"). The
// first bad field is named in detail (with how many more are bad). Own-team checks belong to
// GameControllerReceiver, so this never returns ForeignTeam.
GcDecodeResult decodeGameControlData(std::span<const std::uint8_t> bytes,
                                     const GameControllerProtocol& protocol);

// RoboCupGameControlReturnData content. Units as on the wire: mm, rad, s.
struct GameControlReturnData {
  std::uint8_t playerNum = 0, teamNum = 0;
  bool fallen = false;
  std::array<float, 3> pose{};  // x mm, y mm, theta rad; field frame, +x toward the opponent goal
  float ballAge = -1;           // s since the ball was last seen, -1 if never
  std::array<float, 2> ball{};  // mm, robot frame (x forward, y left)
};

struct GcReturnDecodeResult {
  GcError error = GcError::None;
  std::string detail;
  GameControlReturnData data;
  bool ok() const { return error == GcError::None; }
};

// Header "RGrt" and protocol.returnVersion, then the fields as given.
std::array<std::uint8_t, kReturnDataSize> encodeReturnData(const GameControlReturnData& data,
                                                           const GameControllerProtocol& protocol);
// Checks length, header "RGrt", version, playerNum 1..20, fallen 0/1 and that every float is finite.
GcReturnDecodeResult decodeReturnData(std::span<const std::uint8_t> bytes,
                                      const GameControllerProtocol& protocol);

// The robot's side of the GameController: keeps the last valid packet for our team and counts why the
// others were dropped. A rejected packet never changes last().
class GameControllerReceiver {
 public:
  // ownTeamNumber 0 accepts packets for any teams (tools, monitors).
  GameControllerReceiver(std::uint8_t ownTeamNumber, GameControllerProtocol protocol);

  // True if the packet is valid and one of its two teams is ours.
  bool accept(std::span<const std::uint8_t> bytes);

  const std::optional<GameControlData>& last() const { return last_; }
  std::uint64_t accepted() const { return accepted_; }
  std::uint64_t rejected(GcError reason) const;
  std::uint64_t rejectedTotal() const;
  // "bad_value: teams[0].goalkeeperColour = 12 is not a colour"; empty until the first rejection.
  const std::string& lastRejection() const { return lastRejection_; }
  // Index (0 or 1) of our team in last(); -1 before the first valid packet or with ownTeamNumber 0.
  int ownTeamIndex() const { return ownTeamIndex_; }

 private:
  void reject(GcError reason, const std::string& detail);

  std::uint8_t ownTeamNumber_;
  GameControllerProtocol protocol_;
  std::optional<GameControlData> last_;
  std::uint64_t accepted_ = 0;
  std::array<std::uint64_t, static_cast<std::size_t>(GcError::kCount)> rejected_{};
  std::string lastRejection_;
  int ownTeamIndex_ = -1;
  std::optional<std::uint8_t> lastNumber_;
};

}  // namespace splkit
