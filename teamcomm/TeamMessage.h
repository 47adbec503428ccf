#pragma once

// The team message: one UDP payload of at most 128 bytes (FACTS.md 4) holding several logical
// messages. Layout, most significant bit first (BitStream):
//
//   header   magic 12 bits (0x5B1), format version 4, team number 8, player number 5, sequence 16,
//            message count 4
//   messages each a 3-bit kind and its fields (below); values in SI units, quantised
//   pad      zero bits to the byte
//   crc      CRC-16/CCITT-FALSE over everything before it (2 bytes)
//
// Field widths and ranges are chosen for the SPL field: positions on a 12 m x 9 m grid at 3-4 mm,
// headings at 0.35 degrees, ages at 0.1 s, ball velocities at 0.03 m/s (zero exactly), costs as half
// floats (three significant digits; a missing cost is NaN and stays distinguishable from zero, SPEC.md
// 7.1). A packet with only the robot's state (ball seen, no task) is 21 bytes.

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <variant>

#include "teamcomm/GameControlData.h"

namespace splkit {

inline constexpr std::size_t kTeamPacketMaxBytes = 128;
// 2: heartbeats carry the round; 3: the robot state carries the ball's velocity
inline constexpr std::uint8_t kTeamMessageVersion = 3;
inline constexpr std::size_t kMaxMessagesPerPacket = 15;
inline constexpr std::size_t kMaxCosts = 7;
inline constexpr std::uint16_t kTeamPortBase = 10000;

enum class Role : std::uint8_t { None = 0, Goalkeeper, Striker, Supporter, Defender, Searcher, Other };
const char* roleName(Role r);

// A task is named by the robot that first announced it and that robot's serial number for it, so two
// robots never collide without coordination.
struct TaskId {
  std::uint8_t origin = 0;  // player number 1..20 (0: none)
  std::uint8_t serial = 0;
  bool valid() const { return origin != 0; }
  bool operator==(const TaskId&) const = default;
  template <class V>
  void visit(V&& v) const {
    v("origin", origin), v("serial", serial);
  }
};

struct RobotStateMessage {
  double x = 0, y = 0, theta = 0;  // pose on the field (m, m, rad)
  double poseConfidence = 0;       // 0..1
  bool ballKnown = false;
  double ballX = 0, ballY = 0;  // on the field (m)
  double ballAge = 0;           // s since the ball was last seen, at the time of sending
  // m/s on the field, at the time of sending: a teammate rolls the ball on from the report with the
  // field's rolling deceleration instead of taking a rolling ball for one that stopped where it was sent.
  double ballVX = 0, ballVY = 0;
  bool fallen = false;
  Role role = Role::None;
  TaskId task;  // the task being performed, if any
  bool operator==(const RobotStateMessage&) const = default;
  template <class V>
  void visit(V&& v) const {
    v("x", x), v("y", y), v("theta", theta), v("poseConfidence", poseConfidence), v("ballKnown", ballKnown);
    v("ballX", ballX), v("ballY", ballY), v("ballAge", ballAge), v("ballVX", ballVX), v("ballVY", ballVY);
    v("fallen", fallen), v("role", role);
    v("task", task);
  }
};

struct CostVector {
  std::uint8_t count = 0;
  std::array<float, kMaxCosts> value{};  // NaN: this bidder cannot estimate the cost
  bool operator==(const CostVector& o) const;
  template <class V>
  void visit(V&& v) const {
    v("count", count), v("value", value);
  }
};

struct TaskAnnouncement {
  TaskId task;
  std::uint8_t round = 0;     // 0..15; a re-auction announces the next round
  std::uint8_t taskType = 0;  // 0..63; the task's nature (its criteria matrix) is configuration
  std::uint8_t criteria = 0;  // costs each bid must carry, 1..7
  bool hasTarget = false;
  double targetX = 0, targetY = 0;  // on the field (m)
  double biddingSeconds = 0;        // time left to bid, 0..5.1 s in steps of 20 ms
  bool operator==(const TaskAnnouncement&) const = default;
  template <class V>
  void visit(V&& v) const {
    v("task", task), v("round", round), v("taskType", taskType), v("criteria", criteria);
    v("hasTarget", hasTarget), v("targetX", targetX), v("targetY", targetY),
        v("biddingSeconds", biddingSeconds);
  }
};

struct Bid {
  TaskId task;
  std::uint8_t round = 0;
  std::uint8_t auctioneer = 0;  // player number the bid is meant for
  CostVector costs;             // marginal cost of inserting the task into the bidder's plan
  bool operator==(const Bid&) const = default;
  template <class V>
  void visit(V&& v) const {
    v("task", task), v("round", round), v("auctioneer", auctioneer), v("costs", costs);
  }
};

struct Award {
  TaskId task;
  std::uint8_t round = 0;
  std::uint8_t winner = 0;
  bool operator==(const Award&) const = default;
  template <class V>
  void visit(V&& v) const {
    v("task", task), v("round", round), v("winner", winner);
  }
};

struct Acknowledgement {
  TaskId task;
  std::uint8_t round = 0;
  double progress = 0;  // 0..1
  bool operator==(const Acknowledgement&) const = default;
  template <class V>
  void visit(V&& v) const {
    v("task", task), v("round", round), v("progress", progress);
  }
};

struct Completion {
  TaskId task;
  std::uint8_t round = 0;
  bool success = true;
  bool operator==(const Completion&) const = default;
  template <class V>
  void visit(V&& v) const {
    v("task", task), v("round", round), v("success", success);
  }
};

// "I am doing task j" (SPEC.md 7.4): what the behaviour layer's inter_com counts.
struct Heartbeat {
  TaskId task;
  std::uint8_t round = 0;   // the round the holder won (a take-over is a later round)
  double progress = 0;      // 0..1
  float remainingCost = 0;  // the holder's own estimate (half float); NaN if unknown
  bool operator==(const Heartbeat& o) const;
  template <class V>
  void visit(V&& v) const {
    v("task", task), v("round", round), v("progress", progress), v("remainingCost", remainingCost);
  }
};

using TeamMessage =
    std::variant<RobotStateMessage, TaskAnnouncement, Bid, Award, Acknowledgement, Completion, Heartbeat>;
const char* messageKindName(const TeamMessage& m);
// Allocation traffic (everything but the routine state) has priority in the budget.
bool isAllocationMessage(const TeamMessage& m);
// Whether the encoder takes it: task ids 1..20, rounds 0..15, 1-7 costs, finite positions, progress and
// times and ball velocities (a ball age may be +infinity: long ago).
bool isValid(const TeamMessage& m);
// Encoded size of one message, in bits.
std::size_t messageBits(const TeamMessage& m);

struct TeamPacket {
  std::uint8_t teamNumber = 0;
  std::uint8_t playerNumber = 0;  // 1..20
  std::uint16_t sequence = 0;
  std::uint8_t count = 0;
  std::array<TeamMessage, kMaxMessagesPerPacket> messages{};

  // False (and nothing added) when the message would not fit the count or the 128 bytes.
  bool add(const TeamMessage& m);
  std::size_t encodedBytes() const;
};

// Writes the packet; returns the number of bytes, or 0 when it does not fit or a field is invalid
// (player number outside 1..20, a non-finite pose, more costs than allowed).
std::size_t encodeTeamPacket(const TeamPacket& packet, std::span<std::uint8_t, kTeamPacketMaxBytes> out);

enum class TeamPacketError : std::uint8_t {
  None,
  TooShort,
  TooLong,
  BadMagic,
  BadVersion,
  BadChecksum,
  Malformed,    // fields that cannot be: unknown kind, player 0, truncated message, trailing data
  ForeignTeam,  // another team's number on our port
  Own,          // our own broadcast coming back
  Duplicate,    // a sequence number this sender already used recently
  kCount
};
const char* teamPacketErrorName(TeamPacketError e);

struct TeamPacketResult {
  TeamPacketError error = TeamPacketError::None;
  std::string detail;  // what and where, for the log
  TeamPacket packet;
  bool ok() const { return error == TeamPacketError::None; }
};

// Stateless decode: length, magic, version, checksum, every field.
TeamPacketResult decodeTeamPacket(std::span<const std::uint8_t> bytes);

}  // namespace splkit
