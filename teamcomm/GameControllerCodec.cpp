#include "teamcomm/GameControllerCodec.h"

#include <bit>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

namespace splkit {

namespace {

static_assert(std::numeric_limits<float>::is_iec559, "the return packet's floats are IEEE 754 binary32");

constexpr std::array<char, 4> kDataHeader = {'R', 'G', 'm', 'e'};
constexpr std::array<char, 4> kReturnHeader = {'R', 'G', 'r', 't'};
constexpr int kSupportedVersion = 18;
constexpr int kSupportedReturnVersion = 4;

// Offsets of RoboCupGameControlData version 18 (FACTS.md 5).
constexpr std::size_t kVersionOffset = 4;
constexpr std::size_t kTeamsOffset = 18;
constexpr std::size_t kTeamInfoSize = 50;
constexpr std::size_t kPlayersOffset = 10;  // inside TeamInfo
constexpr std::size_t kRobotInfoSize = 2;
static_assert(kTeamsOffset + 2 * kTeamInfoSize == kGameControlDataSize);
static_assert(kPlayersOffset + kMaxPlayers * kRobotInfoSize == kTeamInfoSize);

// Offsets of RoboCupGameControlReturnData version 4.
constexpr std::size_t kReturnPoseOffset = 8;
constexpr std::size_t kReturnBallAgeOffset = 20;
constexpr std::size_t kReturnBallOffset = 24;
static_assert(kReturnBallOffset + 2 * 4 == kReturnDataSize);

// Reads little-endian values at explicit offsets. Out-of-range reads give 0 instead of touching memory
// beyond the span; the decoders check the length first, so this is a second line, not the first.
class LeReader {
 public:
  explicit LeReader(std::span<const std::uint8_t> bytes) : bytes_(bytes) {}
  std::uint8_t u8(std::size_t at) const { return at < bytes_.size() ? bytes_[at] : 0; }
  std::uint16_t u16(std::size_t at) const {
    return static_cast<std::uint16_t>(u8(at) | (static_cast<unsigned>(u8(at + 1)) << 8));
  }
  std::int16_t i16(std::size_t at) const { return std::bit_cast<std::int16_t>(u16(at)); }
  std::uint32_t u32(std::size_t at) const {
    return static_cast<std::uint32_t>(u8(at)) | (static_cast<std::uint32_t>(u8(at + 1)) << 8) |
           (static_cast<std::uint32_t>(u8(at + 2)) << 16) | (static_cast<std::uint32_t>(u8(at + 3)) << 24);
  }
  float f32(std::size_t at) const { return std::bit_cast<float>(u32(at)); }

 private:
  std::span<const std::uint8_t> bytes_;
};

template <std::size_t N>
class LeWriter {
 public:
  void u8(std::uint8_t v) { bytes_.at(pos_++) = v; }
  void u16(std::uint16_t v) {
    u8(static_cast<std::uint8_t>(v & 0xFF));
    u8(static_cast<std::uint8_t>(v >> 8));
  }
  void i16(std::int16_t v) { u16(std::bit_cast<std::uint16_t>(v)); }
  void u32(std::uint32_t v) {
    for (int shift = 0; shift < 32; shift += 8)
      u8(static_cast<std::uint8_t>((v >> shift) & 0xFF));
  }
  void f32(float v) { u32(std::bit_cast<std::uint32_t>(v)); }
  void chars(const std::array<char, 4>& c) {
    for (char ch : c)
      u8(static_cast<std::uint8_t>(ch));
  }
  std::size_t pos() const { return pos_; }
  const std::array<std::uint8_t, N>& bytes() const { return bytes_; }

 private:
  std::array<std::uint8_t, N> bytes_{};
  std::size_t pos_ = 0;
};

// Printable characters as they are, anything else as \xNN, so a detail never carries raw bytes.
std::string quoted(std::span<const std::uint8_t> bytes) {
  static constexpr char kHex[] = "0123456789abcdef";
  std::string s = "'";
  for (std::uint8_t b : bytes) {
    if (b >= 0x20 && b < 0x7F && b != '\'' && b != '\\') {
      s += static_cast<char>(b);
    } else {
      s += "\\x";
      s += kHex[b >> 4];
      s += kHex[b & 0xF];
    }
  }
  return s + "'";
}

std::string quoted(const std::array<char, 4>& c) {
  std::array<std::uint8_t, 4> b{};
  for (std::size_t i = 0; i < 4; ++i)
    b[i] = static_cast<std::uint8_t>(c[i]);
  return quoted(std::span<const std::uint8_t>(b));
}

bool hasHeader(std::span<const std::uint8_t> bytes, const std::array<char, 4>& header) {
  if (bytes.size() < header.size()) return false;
  for (std::size_t i = 0; i < header.size(); ++i) {
    if (bytes[i] != static_cast<std::uint8_t>(header[i])) return false;
  }
  return true;
}

std::string numberText(float v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  return std::to_string(v);
}

// Collects bad fields: the first is reported in full, the rest are counted, so one corrupted packet
// gives one readable line.
class FieldChecker {
 public:
  void bad(const std::string& field, unsigned value, std::size_t offset, const std::string& why) {
    if (count_++ == 0)
      first_ = field + " = " + std::to_string(value) + " " + why + ", byte " + std::to_string(offset);
  }
  void range(const std::string& field, unsigned value, std::size_t offset, unsigned lo, unsigned hi,
             const char* what) {
    if (value < lo || value > hi)
      bad(field, value, offset,
          std::string("is not ") + what + " (" + std::to_string(lo) + ".." + std::to_string(hi) + ")");
  }
  bool ok() const { return count_ == 0; }
  std::string detail() const {
    if (count_ <= 1) return first_;
    return first_ + " (and " + std::to_string(count_ - 1) + " more bad field" + (count_ > 2 ? "s" : "") + ")";
  }

 private:
  int count_ = 0;
  std::string first_;
};

bool isPenalty(std::uint8_t v) {
  return v <= 11 || v == 14 || v == 15;
}

std::string lengthDetail(std::size_t size, std::size_t expected) {
  return "length " + std::to_string(size) + " bytes, expected " + std::to_string(expected);
}

bool protocolSupported(const GameControllerProtocol& p) {
  return p.league == "spl" && p.version == kSupportedVersion && p.returnVersion == kSupportedReturnVersion;
}

std::string unsupportedProtocolDetail(const GameControllerProtocol& p) {
  return "decoder configured for league '" + p.league + "' version " + std::to_string(p.version) +
         " / return version " + std::to_string(p.returnVersion) +
         ", which is not supported (only spl 18 / 4; use GameControllerProtocol::make)";
}

// A wrong length often means another protocol version or the other packet kind; say so when the first
// bytes show it.
std::string lengthHint(std::span<const std::uint8_t> bytes) {
  if (hasHeader(bytes, kDataHeader) && bytes.size() > kVersionOffset &&
      bytes[kVersionOffset] != kSupportedVersion)
    return " (a version " + std::to_string(bytes[kVersionOffset]) + " packet; only version " +
           std::to_string(kSupportedVersion) + " is decoded)";
  if (hasHeader(bytes, kReturnHeader)) return " (header 'RGrt': a return packet, not GameController data)";
  if (hasHeader(bytes, kDataHeader) || bytes.size() < 4) return "";
  return " (header " + quoted(bytes.first(4)) + ")";
}

void checkTeam(FieldChecker& check, const LeReader& in, int t) {
  const std::size_t base = kTeamsOffset + static_cast<std::size_t>(t) * kTeamInfoSize;
  const std::string name = "teams[" + std::to_string(t) + "].";
  // 255 means "no team" in kickingTeam, so no team can carry it; and a game is between two teams, so
  // a packet whose teams share a number is not a real game (the receiver could not tell which is ours).
  const std::uint8_t number = in.u8(base);
  if (number == kNoKickingTeam)
    check.bad(name + "teamNumber", number, base, "is not a team number (0..254; 255 means no team)");
  else if (t == 1 && number == in.u8(kTeamsOffset))
    check.bad(name + "teamNumber", number, base,
              "is also teams[0].teamNumber; the two teams need different numbers");
  check.range(name + "fieldPlayerColour", in.u8(base + 1), base + 1, 0, 9, "a colour");
  check.range(name + "goalkeeperColour", in.u8(base + 2), base + 2, 0, 9, "a colour");
  // GameController3 sends 0 when no goalkeeper is chosen (and no substitute to name), so 0 is valid.
  check.range(name + "goalkeeper", in.u8(base + 3), base + 3, 0, kMaxPlayers, "a player number or 0");
  for (std::size_t p = 0; p < kMaxPlayers; ++p) {
    const std::size_t at = base + kPlayersOffset + p * kRobotInfoSize;
    const std::uint8_t penalty = in.u8(at);
    if (!isPenalty(penalty))
      check.bad(name + "players[" + std::to_string(p) + "].penalty", penalty, at,
                "is not a penalty (0..11, 14 or 15)");
    // secsTillUnpenalised has no invalid value: GameController3 clamps the timer into 0..255, and
    // repeated (incremental) penalties make long times real.
  }
}

TeamInfo readTeam(const LeReader& in, std::size_t base) {
  TeamInfo team;
  team.teamNumber = in.u8(base);
  team.fieldPlayerColour = in.u8(base + 1);
  team.goalkeeperColour = in.u8(base + 2);
  team.goalkeeper = in.u8(base + 3);
  team.score = in.u8(base + 4);
  team.penaltyShot = in.u8(base + 5);
  team.singleShots = in.u16(base + 6);
  team.messageBudget = in.u16(base + 8);
  for (std::size_t p = 0; p < kMaxPlayers; ++p) {
    const std::size_t at = base + kPlayersOffset + p * kRobotInfoSize;
    team.players[p].penalty = static_cast<Penalty>(in.u8(at));
    team.players[p].secsTillUnpenalised = in.u8(at + 1);
  }
  return team;
}

}  // namespace

GameControllerProtocol GameControllerProtocol::make(const std::string& league, int version,
                                                    int returnVersion) {
  const std::string supported =
      "supported: league 'spl' with GameController data version 18 and return version 4";
  if (league != "spl") {
    throw UnsupportedProtocol(
        "GameController protocol: league '" + league + "' is not supported; " + supported +
        " (the 2026 Humanoid Soccer League reuses header 'RGme' version 18 with other meanings, so its "
        "packets are not guessed at)");
  }
  if (version != kSupportedVersion) {
    throw UnsupportedProtocol("GameController protocol: spl version " + std::to_string(version) +
                              " is not supported; " + supported +
                              " (older versions, 14 to 17, have other layouts)");
  }
  if (returnVersion != kSupportedReturnVersion) {
    throw UnsupportedProtocol("GameController protocol: spl return version " + std::to_string(returnVersion) +
                              " is not supported; " + supported);
  }
  return GameControllerProtocol{league, version, returnVersion};
}

const char* gcErrorName(GcError e) {
  switch (e) {
    case GcError::None:
      return "none";
    case GcError::TooShort:
      return "too_short";
    case GcError::TooLong:
      return "too_long";
    case GcError::BadHeader:
      return "bad_header";
    case GcError::BadVersion:
      return "bad_version";
    case GcError::ForeignTeam:
      return "foreign_team";
    case GcError::BadValue:
      return "bad_value";
    case GcError::Stale:
      return "stale";
    case GcError::kCount:
      break;
  }
  return "unknown";
}

std::array<std::uint8_t, kGameControlDataSize> encodeGameControlData(const GameControlData& d) {
  LeWriter<kGameControlDataSize> out;
  out.chars(kDataHeader);
  out.u8(d.version);
  out.u8(d.packetNumber);
  out.u8(d.playersPerTeam);
  out.u8(d.competitionPhase);
  out.u8(d.competitionType);
  out.u8(static_cast<std::uint8_t>(d.gamePhase));
  out.u8(static_cast<std::uint8_t>(d.state));
  out.u8(static_cast<std::uint8_t>(d.setPlay));
  out.u8(d.firstHalf);
  out.u8(d.kickingTeam);
  out.i16(d.secsRemaining);
  out.i16(d.secondaryTime);
  for (const TeamInfo& team : d.teams) {
    out.u8(team.teamNumber);
    out.u8(team.fieldPlayerColour);
    out.u8(team.goalkeeperColour);
    out.u8(team.goalkeeper);
    out.u8(team.score);
    out.u8(team.penaltyShot);
    out.u16(team.singleShots);
    out.u16(team.messageBudget);
    for (const RobotInfo& player : team.players) {
      out.u8(static_cast<std::uint8_t>(player.penalty));
      out.u8(player.secsTillUnpenalised);
    }
  }
  return out.bytes();
}

GcDecodeResult decodeGameControlData(std::span<const std::uint8_t> bytes,
                                     const GameControllerProtocol& protocol) {
  GcDecodeResult result;
  auto fail = [&result](GcError e, std::string detail) {
    result.error = e;
    result.detail = std::move(detail);
    return result;
  };
  if (!protocolSupported(protocol)) return fail(GcError::BadVersion, unsupportedProtocolDetail(protocol));
  if (bytes.size() < kGameControlDataSize)
    return fail(GcError::TooShort, lengthDetail(bytes.size(), kGameControlDataSize) + lengthHint(bytes));
  if (bytes.size() > kGameControlDataSize)
    return fail(GcError::TooLong, lengthDetail(bytes.size(), kGameControlDataSize) + lengthHint(bytes));
  if (!hasHeader(bytes, kDataHeader))
    return fail(GcError::BadHeader, "header " + quoted(bytes.first(4)) + ", expected " + quoted(kDataHeader));
  const LeReader in(bytes);
  if (in.u8(kVersionOffset) != protocol.version)
    return fail(GcError::BadVersion, "version " + std::to_string(in.u8(kVersionOffset)) + ", expected " +
                                         std::to_string(protocol.version));

  FieldChecker check;
  check.range("playersPerTeam", in.u8(6), 6, 0, kMaxPlayers, "a player count");
  check.range("competitionPhase", in.u8(7), 7, 0, 1, "a competition phase");
  check.range("competitionType", in.u8(8), 8, 0, 1, "a competition type");
  check.range("gamePhase", in.u8(9), 9, 0, 3, "a game phase");
  check.range("state", in.u8(10), 10, 0, 5, "a game state");
  check.range("setPlay", in.u8(11), 11, 0, 5, "a set play");
  check.range("firstHalf", in.u8(12), 12, 0, 1, "a flag");
  const std::uint8_t kicking = in.u8(13);
  const std::uint8_t team0 = in.u8(kTeamsOffset), team1 = in.u8(kTeamsOffset + kTeamInfoSize);
  if (kicking != kNoKickingTeam && kicking != team0 && kicking != team1)
    check.bad("kickingTeam", kicking, 13,
              "is neither team (" + std::to_string(team0) + ", " + std::to_string(team1) + ") nor 255");
  checkTeam(check, in, 0);
  checkTeam(check, in, 1);
  if (!check.ok()) return fail(GcError::BadValue, check.detail());

  GameControlData& d = result.data;
  d.version = in.u8(kVersionOffset);
  d.packetNumber = in.u8(5);
  d.playersPerTeam = in.u8(6);
  d.competitionPhase = in.u8(7);
  d.competitionType = in.u8(8);
  d.gamePhase = static_cast<GamePhase>(in.u8(9));
  d.state = static_cast<GameState>(in.u8(10));
  d.setPlay = static_cast<SetPlay>(in.u8(11));
  d.firstHalf = in.u8(12);
  d.kickingTeam = kicking;
  d.secsRemaining = in.i16(14);
  d.secondaryTime = in.i16(16);
  d.teams[0] = readTeam(in, kTeamsOffset);
  d.teams[1] = readTeam(in, kTeamsOffset + kTeamInfoSize);
  return result;
}

std::array<std::uint8_t, kReturnDataSize> encodeReturnData(const GameControlReturnData& d,
                                                           const GameControllerProtocol& protocol) {
  LeWriter<kReturnDataSize> out;
  out.chars(kReturnHeader);
  out.u8(static_cast<std::uint8_t>(protocol.returnVersion));
  out.u8(d.playerNum);
  out.u8(d.teamNum);
  out.u8(d.fallen ? 1 : 0);
  for (float v : d.pose)
    out.f32(v);
  out.f32(d.ballAge);
  for (float v : d.ball)
    out.f32(v);
  return out.bytes();
}

GcReturnDecodeResult decodeReturnData(std::span<const std::uint8_t> bytes,
                                      const GameControllerProtocol& protocol) {
  GcReturnDecodeResult result;
  auto fail = [&result](GcError e, std::string detail) {
    result.error = e;
    result.detail = std::move(detail);
    return result;
  };
  if (!protocolSupported(protocol)) return fail(GcError::BadVersion, unsupportedProtocolDetail(protocol));
  // A GameController data packet sent to the return port is the likely mix-up; name it.
  const std::string hint =
      hasHeader(bytes, kDataHeader) ? " (header 'RGme': GameController data, not a return packet)" : "";
  if (bytes.size() < kReturnDataSize)
    return fail(GcError::TooShort, lengthDetail(bytes.size(), kReturnDataSize) + hint);
  if (bytes.size() > kReturnDataSize)
    return fail(GcError::TooLong, lengthDetail(bytes.size(), kReturnDataSize) + hint);
  if (!hasHeader(bytes, kReturnHeader))
    return fail(GcError::BadHeader,
                "header " + quoted(bytes.first(4)) + ", expected " + quoted(kReturnHeader));
  const LeReader in(bytes);
  if (in.u8(kVersionOffset) != protocol.returnVersion)
    return fail(GcError::BadVersion, "version " + std::to_string(in.u8(kVersionOffset)) + ", expected " +
                                         std::to_string(protocol.returnVersion));

  FieldChecker check;
  check.range("playerNum", in.u8(5), 5, 1, kMaxPlayers, "a player number");
  check.range("fallen", in.u8(7), 7, 0, 1, "a flag");
  GameControlReturnData& d = result.data;
  d.playerNum = in.u8(5);
  d.teamNum = in.u8(6);
  d.fallen = in.u8(7) == 1;
  struct FloatField {
    const char* name;
    std::size_t offset;
    float* target;
  };
  const FloatField floats[] = {
      {"pose[0]", kReturnPoseOffset, &d.pose[0]},     {"pose[1]", kReturnPoseOffset + 4, &d.pose[1]},
      {"pose[2]", kReturnPoseOffset + 8, &d.pose[2]}, {"ballAge", kReturnBallAgeOffset, &d.ballAge},
      {"ball[0]", kReturnBallOffset, &d.ball[0]},     {"ball[1]", kReturnBallOffset + 4, &d.ball[1]}};
  std::string floatProblem;
  int badFloats = 0;
  for (const FloatField& f : floats) {
    *f.target = in.f32(f.offset);
    if (!std::isfinite(*f.target) && badFloats++ == 0)
      floatProblem = std::string(f.name) + " = " + numberText(*f.target) + " is not finite, byte " +
                     std::to_string(f.offset);
  }
  if (!check.ok() || badFloats > 0) {
    result.data = GameControlReturnData{};
    // The integer fields come first in the packet, so they are named first.
    std::string detail = check.ok() ? floatProblem : check.detail();
    if (!check.ok() && badFloats > 0)
      detail += " (and " + std::to_string(badFloats) + " non-finite float" + (badFloats > 1 ? "s" : "") + ")";
    else if (check.ok() && badFloats > 1)
      detail += " (and " + std::to_string(badFloats - 1) + " more non-finite float" +
                (badFloats > 2 ? "s" : "") + ")";
    return fail(GcError::BadValue, detail);
  }
  return result;
}

GameControllerReceiver::GameControllerReceiver(std::uint8_t ownTeamNumber, GameControllerProtocol protocol)
    : ownTeamNumber_(ownTeamNumber), protocol_(std::move(protocol)) {}

bool GameControllerReceiver::accept(std::span<const std::uint8_t> bytes) {
  GcDecodeResult r = decodeGameControlData(bytes, protocol_);
  if (!r.ok()) {
    reject(r.error, r.detail);
    return false;
  }
  int index = -1;
  if (ownTeamNumber_ != 0) {
    // The decoder refuses a packet whose two teams share a number, so at most one is ours.
    if (r.data.teams[0].teamNumber == ownTeamNumber_) {
      index = 0;
    } else if (r.data.teams[1].teamNumber == ownTeamNumber_) {
      index = 1;
    } else {
      reject(GcError::ForeignTeam, "teams " + std::to_string(r.data.teams[0].teamNumber) + " and " +
                                       std::to_string(r.data.teams[1].teamNumber) + ", not our team " +
                                       std::to_string(ownTeamNumber_));
      return false;
    }
  }
  // The GameController numbers its packets (mod 256): the same number again is a duplicate of the
  // air, one up to 4 behind a late packet (2 s at 2 Hz); either would put old content (an old
  // messageBudget) over new. Further behind is a restarted controller, accepted.
  if (lastNumber_) {
    const auto behind = static_cast<std::uint8_t>(*lastNumber_ - r.data.packetNumber);
    if (behind <= 4) {
      reject(GcError::Stale, "packet number " + std::to_string(r.data.packetNumber) + ", last " +
                                 std::to_string(*lastNumber_));
      return false;
    }
  }
  lastNumber_ = r.data.packetNumber;
  last_ = std::move(r.data);
  ownTeamIndex_ = index;
  ++accepted_;
  return true;
}

std::uint64_t GameControllerReceiver::rejected(GcError reason) const {
  const auto i = static_cast<std::size_t>(reason);
  return i < rejected_.size() ? rejected_[i] : 0;
}

std::uint64_t GameControllerReceiver::rejectedTotal() const {
  std::uint64_t total = 0;
  for (std::uint64_t n : rejected_)
    total += n;
  return total;
}

void GameControllerReceiver::reject(GcError reason, const std::string& detail) {
  ++rejected_[static_cast<std::size_t>(reason)];
  lastRejection_ = std::string(gcErrorName(reason)) + ": " + detail;
}

}  // namespace splkit
