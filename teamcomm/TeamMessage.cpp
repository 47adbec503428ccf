#include "teamcomm/TeamMessage.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iterator>
#include <numbers>

#include "teamcomm/BitStream.h"

namespace splkit {

namespace {

constexpr std::uint32_t kMagic = 0x5B1;
constexpr int kHeaderBits = 12 + 4 + 8 + 5 + 16 + 4;
constexpr int kKindBits = 3;
constexpr std::size_t kCrcBytes = 2;

// The field grid (m): the carpet is 10.4 x 7.4 m; a little beyond it still encodes.
constexpr double kXMin = -6.0, kXMax = 6.0;
constexpr int kXBits = 12;
constexpr double kYMin = -4.5, kYMax = 4.5;
constexpr int kYBits = 11;
constexpr int kThetaBits = 10;
constexpr int kConfidenceBits = 6;
constexpr int kAgeBits = 8;  // 0.1 s, the top code for "this old or older"
constexpr double kAgeStep = 0.1;
// Ball velocity per axis: a signed step with zero on the grid (a resting ball is sent as resting);
// +-7.65 m/s, beyond the hardest SPL kicks.
constexpr int kSpeedBits = 9;
constexpr double kSpeedStep = 0.03;
constexpr int kProgressBits = 7;
constexpr int kPlayerBits = 5;  // player numbers 1..kMaxPlayers (20)
constexpr int kSerialBits = 8;
constexpr int kTaskBits = kPlayerBits + kSerialBits;
constexpr int kRoleBits = 3;
constexpr int kTaskTypeBits = 6;
constexpr int kCriteriaBits = 3;  // 1..kMaxCosts
constexpr int kCostCountBits = 3;
constexpr int kHalfBits = 16;
constexpr int kMagicBits = 12;
constexpr int kVersionBits = 4;
constexpr int kTeamNumberBits = 8;
constexpr int kSequenceBits = 16;
constexpr int kCountBits = 4;  // messages in the packet, 0..kMaxMessagesPerPacket
static_assert((1u << kPlayerBits) > kMaxPlayers && (1u << kCriteriaBits) > kMaxCosts &&
              (1u << kCostCountBits) > kMaxCosts && (1u << kCountBits) > kMaxMessagesPerPacket);
constexpr int kRoundBits = 4;
constexpr int kBiddingBits = 8;  // 20 ms
constexpr double kBiddingStep = 0.02;

bool sameFloat(float a, float b) {
  return (std::isnan(a) && std::isnan(b)) || a == b;
}

double wrapAngle(double a) {
  a = std::remainder(a, 2.0 * std::numbers::pi);
  return a;
}

void writeTask(BitWriter& w, const TaskId& t) {
  w.write(t.origin, kPlayerBits);
  w.write(t.serial, kSerialBits);
}
TaskId readTask(BitReader& r) {
  TaskId t;
  t.origin = static_cast<std::uint8_t>(r.read(kPlayerBits));
  t.serial = static_cast<std::uint8_t>(r.read(kSerialBits));
  if (t.origin == 0 || t.origin > kMaxPlayers) r.fail();
  return t;
}
void writeX(BitWriter& w, double x) {
  w.write(quantise(x, kXMin, kXMax, kXBits), kXBits);
}
void writeY(BitWriter& w, double y) {
  w.write(quantise(y, kYMin, kYMax, kYBits), kYBits);
}
double readX(BitReader& r) {
  return dequantise(r.read(kXBits), kXMin, kXMax, kXBits);
}
double readY(BitReader& r) {
  return dequantise(r.read(kYBits), kYMin, kYMax, kYBits);
}
void writeUnit(BitWriter& w, double v, int bits) {
  w.write(quantise(v, 0.0, 1.0, bits), bits);
}
double readUnit(BitReader& r, int bits) {
  return dequantise(r.read(bits), 0.0, 1.0, bits);
}
void writeStep(BitWriter& w, double v, double step, int bits) {
  const double top = static_cast<double>((1u << bits) - 1);
  const double code = std::isfinite(v) ? std::clamp(std::round(v / step), 0.0, top) : top;
  w.write(static_cast<std::uint32_t>(code), bits);
}
double readStep(BitReader& r, double step, int bits) {
  return static_cast<double>(r.read(bits)) * step;
}
// Codes 0..2^bits - 2 for -top..top steps around zero (the highest code is unused: a decoded value is
// always one the encoder makes).
void writeSignedStep(BitWriter& w, double v, double step, int bits) {
  const double top = static_cast<double>((1u << (bits - 1)) - 1);
  const double code = std::clamp(std::round(v / step), -top, top) + top;
  w.write(static_cast<std::uint32_t>(code), bits);
}
double readSignedStep(BitReader& r, double step, int bits) {
  const std::uint32_t top = (1u << (bits - 1)) - 1, code = r.read(bits);
  if (code > 2 * top) r.fail();
  return (static_cast<double>(code) - static_cast<double>(top)) * step;
}
void writeHalf(BitWriter& w, float v) {
  w.write(floatToHalf(v), kHalfBits);
}
float readHalf(BitReader& r) {
  return halfToFloat(static_cast<std::uint16_t>(r.read(kHalfBits)));
}

struct Encoder {
  BitWriter& w;
  void operator()(const RobotStateMessage& m) {
    writeX(w, m.x);
    writeY(w, m.y);
    w.write(quantise(wrapAngle(m.theta), -std::numbers::pi, std::numbers::pi, kThetaBits), kThetaBits);
    writeUnit(w, m.poseConfidence, kConfidenceBits);
    w.writeBool(m.ballKnown);
    if (m.ballKnown) {
      writeX(w, m.ballX);
      writeY(w, m.ballY);
      writeStep(w, m.ballAge, kAgeStep, kAgeBits);
      writeSignedStep(w, m.ballVX, kSpeedStep, kSpeedBits);
      writeSignedStep(w, m.ballVY, kSpeedStep, kSpeedBits);
    }
    w.writeBool(m.fallen);
    w.write(static_cast<std::uint32_t>(m.role), kRoleBits);
    w.writeBool(m.task.valid());
    if (m.task.valid()) writeTask(w, m.task);
  }
  void operator()(const TaskAnnouncement& m) {
    writeTask(w, m.task);
    w.write(m.round, kRoundBits);
    w.write(m.taskType, kTaskTypeBits);
    w.write(m.criteria, kCriteriaBits);
    w.writeBool(m.hasTarget);
    if (m.hasTarget) {
      writeX(w, m.targetX);
      writeY(w, m.targetY);
    }
    writeStep(w, m.biddingSeconds, kBiddingStep, kBiddingBits);
  }
  void operator()(const Bid& m) {
    writeTask(w, m.task);
    w.write(m.round, kRoundBits);
    w.write(m.auctioneer, kPlayerBits);
    w.write(m.costs.count, kCostCountBits);
    for (std::size_t i = 0; i < m.costs.count && i < kMaxCosts; ++i)
      writeHalf(w, m.costs.value[i]);
  }
  void operator()(const Award& m) {
    writeTask(w, m.task);
    w.write(m.round, kRoundBits);
    w.write(m.winner, kPlayerBits);
  }
  void operator()(const Acknowledgement& m) {
    writeTask(w, m.task);
    w.write(m.round, kRoundBits);
    writeUnit(w, m.progress, kProgressBits);
  }
  void operator()(const Completion& m) {
    writeTask(w, m.task);
    w.write(m.round, kRoundBits);
    w.writeBool(m.success);
  }
  void operator()(const Heartbeat& m) {
    writeTask(w, m.task);
    w.write(m.round, kRoundBits);
    writeUnit(w, m.progress, kProgressBits);
    writeHalf(w, m.remainingCost);
  }
};

// Fields the encoder would refuse: a bad message is the sender's bug and must not go out half right.
struct Validator {
  bool operator()(const RobotStateMessage& m) const {
    const bool task = !m.task.valid() || m.task.origin <= kMaxPlayers;
    // A ball age of +infinity means "long ago" and encodes as the top code; NaN is nobody's answer.
    return std::isfinite(m.x) && std::isfinite(m.y) && std::isfinite(m.theta) &&
           std::isfinite(m.poseConfidence) &&
           (!m.ballKnown || (std::isfinite(m.ballX) && std::isfinite(m.ballY) && !std::isnan(m.ballAge) &&
                             std::isfinite(m.ballVX) && std::isfinite(m.ballVY))) &&
           m.role <= Role::Other && task;
  }
  static bool task(const TaskId& t) { return t.origin >= 1 && t.origin <= kMaxPlayers; }
  bool operator()(const TaskAnnouncement& m) const {
    return task(m.task) && m.round < (1u << kRoundBits) && m.taskType < (1u << kTaskTypeBits) &&
           m.criteria >= 1 && m.criteria <= kMaxCosts &&
           (!m.hasTarget || (std::isfinite(m.targetX) && std::isfinite(m.targetY))) &&
           std::isfinite(m.biddingSeconds);
  }
  bool operator()(const Bid& m) const {
    return task(m.task) && m.round < (1u << kRoundBits) && m.auctioneer >= 1 && m.auctioneer <= kMaxPlayers &&
           m.costs.count >= 1 && m.costs.count <= kMaxCosts;
  }
  bool operator()(const Award& m) const {
    return task(m.task) && m.round < (1u << kRoundBits) && m.winner >= 1 && m.winner <= kMaxPlayers;
  }
  bool operator()(const Acknowledgement& m) const {
    return task(m.task) && m.round < (1u << kRoundBits) && std::isfinite(m.progress);
  }
  bool operator()(const Completion& m) const { return task(m.task) && m.round < (1u << kRoundBits); }
  bool operator()(const Heartbeat& m) const {
    return task(m.task) && m.round < (1u << kRoundBits) && std::isfinite(m.progress);
  }
};

struct Sizer {
  std::size_t operator()(const RobotStateMessage& m) const {
    return kXBits + kYBits + kThetaBits + kConfidenceBits + 1 +
           (m.ballKnown ? kXBits + kYBits + kAgeBits + 2 * kSpeedBits : 0) + 1 + 3 + 1 +
           (m.task.valid() ? kTaskBits : 0);
  }
  std::size_t operator()(const TaskAnnouncement& m) const {
    return kTaskBits + kRoundBits + 6 + 3 + 1 + (m.hasTarget ? kXBits + kYBits : 0) + kBiddingBits;
  }
  std::size_t operator()(const Bid& m) const {
    return kTaskBits + kRoundBits + kPlayerBits + 3 + 16u * std::min<std::size_t>(m.costs.count, kMaxCosts);
  }
  std::size_t operator()(const Award&) const { return kTaskBits + kRoundBits + kPlayerBits; }
  std::size_t operator()(const Acknowledgement&) const { return kTaskBits + kRoundBits + kProgressBits; }
  std::size_t operator()(const Completion&) const { return kTaskBits + kRoundBits + 1; }
  std::size_t operator()(const Heartbeat&) const { return kTaskBits + kRoundBits + kProgressBits + 16; }
};

std::size_t bytesFor(std::size_t messageBitsTotal) {
  return (kHeaderBits + messageBitsTotal + 7) / 8 + kCrcBytes;
}

// The readers of each message kind: range errors fail with a reason in `why`; a truncated message is
// left to readMessage, which checks the reader once the whole message is read.
bool readRobotState(BitReader& r, TeamMessage& out, std::string& why) {
  RobotStateMessage m;
  m.x = readX(r);
  m.y = readY(r);
  m.theta = dequantise(r.read(kThetaBits), -std::numbers::pi, std::numbers::pi, kThetaBits);
  m.poseConfidence = readUnit(r, kConfidenceBits);
  m.ballKnown = r.readBool();
  if (m.ballKnown) {
    m.ballX = readX(r);
    m.ballY = readY(r);
    m.ballAge = readStep(r, kAgeStep, kAgeBits);
    m.ballVX = readSignedStep(r, kSpeedStep, kSpeedBits);
    m.ballVY = readSignedStep(r, kSpeedStep, kSpeedBits);
  }
  m.fallen = r.readBool();
  const std::uint32_t role = r.read(kRoleBits);
  if (role > static_cast<std::uint32_t>(Role::Other)) {
    why = "robot state: role " + std::to_string(role) + " is not a role";
    return false;
  }
  m.role = static_cast<Role>(role);
  if (r.readBool()) m.task = readTask(r);
  out = m;
  return true;
}

bool readAnnouncement(BitReader& r, TeamMessage& out, std::string& why) {
  TaskAnnouncement m;
  m.task = readTask(r);
  m.round = static_cast<std::uint8_t>(r.read(kRoundBits));
  m.taskType = static_cast<std::uint8_t>(r.read(kTaskTypeBits));
  m.criteria = static_cast<std::uint8_t>(r.read(kCriteriaBits));
  if (!r.failed() && m.criteria == 0) {
    why = "announcement: 0 criteria";
    return false;
  }
  m.hasTarget = r.readBool();
  if (m.hasTarget) {
    m.targetX = readX(r);
    m.targetY = readY(r);
  }
  m.biddingSeconds = readStep(r, kBiddingStep, kBiddingBits);
  out = m;
  return true;
}

bool readBid(BitReader& r, TeamMessage& out, std::string& why) {
  Bid m;
  m.task = readTask(r);
  m.round = static_cast<std::uint8_t>(r.read(kRoundBits));
  m.auctioneer = static_cast<std::uint8_t>(r.read(kPlayerBits));
  m.costs.count = static_cast<std::uint8_t>(r.read(kCostCountBits));
  if (!r.failed() && (m.auctioneer == 0 || m.auctioneer > kMaxPlayers || m.costs.count == 0)) {
    why = "bid: auctioneer " + std::to_string(m.auctioneer) + ", " + std::to_string(m.costs.count) + " costs";
    return false;
  }
  for (std::size_t i = 0; i < m.costs.count; ++i)
    m.costs.value[i] = readHalf(r);
  out = m;
  return true;
}

bool readAward(BitReader& r, TeamMessage& out, std::string& why) {
  Award m;
  m.task = readTask(r);
  m.round = static_cast<std::uint8_t>(r.read(kRoundBits));
  m.winner = static_cast<std::uint8_t>(r.read(kPlayerBits));
  if (!r.failed() && (m.winner == 0 || m.winner > kMaxPlayers)) {
    why = "award: winner " + std::to_string(m.winner) + " is not a player number";
    return false;
  }
  out = m;
  return true;
}

bool readAcknowledgement(BitReader& r, TeamMessage& out, std::string& /*why*/) {
  Acknowledgement m;
  m.task = readTask(r);
  m.round = static_cast<std::uint8_t>(r.read(kRoundBits));
  m.progress = readUnit(r, kProgressBits);
  out = m;
  return true;
}

bool readCompletion(BitReader& r, TeamMessage& out, std::string& /*why*/) {
  Completion m;
  m.task = readTask(r);
  m.round = static_cast<std::uint8_t>(r.read(kRoundBits));
  m.success = r.readBool();
  out = m;
  return true;
}

bool readHeartbeat(BitReader& r, TeamMessage& out, std::string& /*why*/) {
  Heartbeat m;
  m.task = readTask(r);
  m.round = static_cast<std::uint8_t>(r.read(kRoundBits));
  m.progress = readUnit(r, kProgressBits);
  m.remainingCost = readHalf(r);
  out = m;
  return true;
}

// Reads one message of the given kind; range errors fail the reader with a reason.
bool readMessage(BitReader& r, std::uint32_t kind, TeamMessage& out, std::string& why) {
  // Indexed by the kind on the wire, which is the message's index in TeamMessage.
  using Reader = bool (*)(BitReader&, TeamMessage&, std::string&);
  static constexpr Reader kReaders[] = {readRobotState,      readAnnouncement, readBid,      readAward,
                                        readAcknowledgement, readCompletion,   readHeartbeat};
  static_assert(std::size(kReaders) == std::variant_size_v<TeamMessage>);
  if (kind >= std::size(kReaders)) {
    why = "message kind " + std::to_string(kind) + " is unknown";
    return false;
  }
  if (!kReaders[kind](r, out, why)) return false;
  if (r.failed()) {
    why = std::string(messageKindName(out)) + ": truncated or a task from player 0 or above 20";
    return false;
  }
  return true;
}

}  // namespace

const char* roleName(Role r) {
  switch (r) {
    case Role::None:
      return "none";
    case Role::Goalkeeper:
      return "goalkeeper";
    case Role::Striker:
      return "striker";
    case Role::Supporter:
      return "supporter";
    case Role::Defender:
      return "defender";
    case Role::Searcher:
      return "searcher";
    case Role::Other:
      return "other";
  }
  return "?";
}

bool CostVector::operator==(const CostVector& o) const {
  if (count != o.count) return false;
  for (std::size_t i = 0; i < count && i < kMaxCosts; ++i)
    if (!sameFloat(value[i], o.value[i])) return false;
  return true;
}

bool Heartbeat::operator==(const Heartbeat& o) const {
  return task == o.task && round == o.round && progress == o.progress &&
         sameFloat(remainingCost, o.remainingCost);
}

const char* messageKindName(const TeamMessage& m) {
  static constexpr const char* kNames[] = {"robot_state",     "announcement", "bid",      "award",
                                           "acknowledgement", "completion",   "heartbeat"};
  return kNames[m.index()];
}

bool isAllocationMessage(const TeamMessage& m) {
  return !std::holds_alternative<RobotStateMessage>(m);
}

bool isValid(const TeamMessage& m) {
  return std::visit(Validator{}, m);
}

std::size_t messageBits(const TeamMessage& m) {
  return kKindBits + std::visit(Sizer{}, m);
}

bool TeamPacket::add(const TeamMessage& m) {
  if (count >= kMaxMessagesPerPacket) return false;
  std::size_t bits = messageBits(m);
  for (std::size_t i = 0; i < count; ++i)
    bits += messageBits(messages[i]);
  if (bytesFor(bits) > kTeamPacketMaxBytes) return false;
  messages[count++] = m;
  return true;
}

std::size_t TeamPacket::encodedBytes() const {
  std::size_t bits = 0;
  for (std::size_t i = 0; i < count && i < kMaxMessagesPerPacket; ++i)
    bits += messageBits(messages[i]);
  return bytesFor(bits);
}

std::size_t encodeTeamPacket(const TeamPacket& packet, std::span<std::uint8_t, kTeamPacketMaxBytes> out) {
  if (packet.playerNumber == 0 || packet.playerNumber > kMaxPlayers || packet.count > kMaxMessagesPerPacket)
    return 0;
  if (packet.encodedBytes() > kTeamPacketMaxBytes) return 0;
  for (std::size_t i = 0; i < packet.count; ++i)
    if (!std::visit(Validator{}, packet.messages[i])) return 0;
  BitWriter w(std::span<std::uint8_t>(out.data(), out.size() - kCrcBytes));
  w.write(kMagic, kMagicBits);
  w.write(kTeamMessageVersion, kVersionBits);
  w.write(packet.teamNumber, kTeamNumberBits);
  w.write(packet.playerNumber, kPlayerBits);
  w.write(packet.sequence, kSequenceBits);
  w.write(packet.count, kCountBits);
  for (std::size_t i = 0; i < packet.count; ++i) {
    w.write(static_cast<std::uint32_t>(packet.messages[i].index()), kKindBits);
    std::visit(Encoder{w}, packet.messages[i]);
  }
  w.align();
  if (w.failed()) return 0;
  const std::size_t n = w.bytesWritten();
  const std::uint16_t crc = crc16(std::span<const std::uint8_t>(out.data(), n));
  out[n] = static_cast<std::uint8_t>(crc >> 8);
  out[n + 1] = static_cast<std::uint8_t>(crc & 0xFF);
  return n + kCrcBytes;
}

const char* teamPacketErrorName(TeamPacketError e) {
  switch (e) {
    case TeamPacketError::None:
      return "none";
    case TeamPacketError::TooShort:
      return "too_short";
    case TeamPacketError::TooLong:
      return "too_long";
    case TeamPacketError::BadMagic:
      return "bad_magic";
    case TeamPacketError::BadVersion:
      return "bad_version";
    case TeamPacketError::BadChecksum:
      return "bad_checksum";
    case TeamPacketError::Malformed:
      return "malformed";
    case TeamPacketError::ForeignTeam:
      return "foreign_team";
    case TeamPacketError::Own:
      return "own";
    case TeamPacketError::Duplicate:
      return "duplicate";
    case TeamPacketError::kCount:
      break;
  }
  return "?";
}

TeamPacketResult decodeTeamPacket(std::span<const std::uint8_t> bytes) {
  TeamPacketResult res;
  auto fail = [&](TeamPacketError e, std::string detail) {
    res.error = e;
    res.detail = std::move(detail);
    res.packet = TeamPacket{};
    return res;
  };
  const std::size_t minimum = (kHeaderBits + 7) / 8 + kCrcBytes;
  if (bytes.size() < minimum)
    return fail(TeamPacketError::TooShort,
                "length " + std::to_string(bytes.size()) + " bytes, at least " + std::to_string(minimum));
  if (bytes.size() > kTeamPacketMaxBytes)
    return fail(TeamPacketError::TooLong, "length " + std::to_string(bytes.size()) + " bytes, at most 128");
  BitReader r(bytes.first(bytes.size() - kCrcBytes));
  const std::uint32_t magic = r.read(kMagicBits);
  if (magic != kMagic) {
    char text[64];
    std::snprintf(text, sizeof text, "magic 0x%03X, expected 0x%03X (not a splkit packet)", magic, kMagic);
    return fail(TeamPacketError::BadMagic, text);
  }
  const std::uint32_t version = r.read(kVersionBits);
  if (version != kTeamMessageVersion)
    return fail(TeamPacketError::BadVersion, "format version " + std::to_string(version) + ", expected " +
                                                 std::to_string(kTeamMessageVersion));
  const std::size_t n = bytes.size() - kCrcBytes;
  const std::uint16_t crc = static_cast<std::uint16_t>((bytes[n] << 8) | bytes[n + 1]);
  if (crc16(bytes.first(n)) != crc) return fail(TeamPacketError::BadChecksum, "checksum mismatch");
  TeamPacket& p = res.packet;
  p.teamNumber = static_cast<std::uint8_t>(r.read(kTeamNumberBits));
  p.playerNumber = static_cast<std::uint8_t>(r.read(kPlayerBits));
  p.sequence = static_cast<std::uint16_t>(r.read(kSequenceBits));
  const std::uint32_t count = r.read(kCountBits);
  if (p.playerNumber == 0 || p.playerNumber > kMaxPlayers)
    return fail(TeamPacketError::Malformed, "player number " + std::to_string(p.playerNumber));
  for (std::uint32_t i = 0; i < count; ++i) {
    const std::uint32_t kind = r.read(kKindBits);
    std::string why;
    if (r.failed())
      return fail(TeamPacketError::Malformed, "message " + std::to_string(i + 1) + ": truncated");
    if (!readMessage(r, kind, p.messages[i], why))
      return fail(TeamPacketError::Malformed, "message " + std::to_string(i + 1) + ": " + why);
    p.count = static_cast<std::uint8_t>(i + 1);
  }
  // What is left must be the zero padding to the byte, nothing more: a longer packet with a valid
  // checksum is someone else's format or a bug, not something to half-read.
  const std::size_t left = r.bitsLeft();
  if (left >= 8 || r.read(static_cast<int>(left)) != 0)
    return fail(TeamPacketError::Malformed, std::to_string(left) + " bits after the last message");
  return res;
}

}  // namespace splkit
