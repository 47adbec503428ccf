#include "teamcomm/TeamMessage.h"

#include <gtest/gtest.h>

#include <array>
#include <bit>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <map>
#include <numbers>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "teamcomm/BitStream.h"

namespace splkit {
namespace {

constexpr double kPi = std::numbers::pi;
// The documented grid steps (TeamMessage.h, BitStream.h: (hi - lo) / (2^bits - 1)).
constexpr double kXStep = 12.0 / 4095.0;
constexpr double kYStep = 9.0 / 2047.0;
constexpr double kThetaStep = 2.0 * kPi / 1023.0;
constexpr double kConfidenceStep = 1.0 / 63.0;
constexpr double kProgressStep = 1.0 / 127.0;
constexpr double kAgeStep = 0.1;
constexpr double kSpeedStep = 0.03;  // signed, zero on the grid, +-255 steps
constexpr double kBiddingStep = 0.02;
constexpr double kSlack = 1e-9;
const float kMissing = std::numeric_limits<float>::quiet_NaN();

std::vector<std::uint8_t> encode(const TeamPacket& p) {
  std::array<std::uint8_t, kTeamPacketMaxBytes> out{};
  const std::size_t n = encodeTeamPacket(p, out);
  return {out.begin(), out.begin() + static_cast<std::ptrdiff_t>(n)};
}

TeamPacket packetOf(std::initializer_list<TeamMessage> messages, std::uint8_t team = 42,
                    std::uint8_t player = 3, std::uint16_t sequence = 777) {
  TeamPacket p;
  p.teamNumber = team;
  p.playerNumber = player;
  p.sequence = sequence;
  for (const TeamMessage& m : messages) {
    if (!p.add(m)) ADD_FAILURE() << "message " << messageKindName(m) << " did not fit";
  }
  return p;
}

// Encodes, decodes, and checks that encoding the decoded packet gives the very same bytes.
TeamPacket roundTrip(const TeamPacket& p) {
  const std::vector<std::uint8_t> bytes = encode(p);
  EXPECT_FALSE(bytes.empty()) << "the encoder refused a valid packet";
  const TeamPacketResult r = decodeTeamPacket(bytes);
  EXPECT_TRUE(r.ok()) << teamPacketErrorName(r.error) << ": " << r.detail;
  EXPECT_EQ(encode(r.packet), bytes) << "decode(encode(decode(x))) must be x";
  EXPECT_EQ(r.packet.teamNumber, p.teamNumber);
  EXPECT_EQ(r.packet.playerNumber, p.playerNumber);
  EXPECT_EQ(r.packet.sequence, p.sequence);
  EXPECT_EQ(r.packet.count, p.count);
  for (std::size_t i = 0; i < p.count && i < r.packet.count; ++i)
    EXPECT_EQ(r.packet.messages[i].index(), p.messages[i].index()) << "message " << i;
  return r.packet;
}

template <class M>
M roundTripOne(const M& m) {
  const TeamPacket back = roundTrip(packetOf({m}));
  if (back.count != 1 || !std::holds_alternative<M>(back.messages[0])) {
    ADD_FAILURE() << "the decoded packet does not hold the message";
    return M{};
  }
  return std::get<M>(back.messages[0]);
}

// Builds raw packets bit by bit with a valid checksum, for the decoder's field checks.
class RawPacket {
 public:
  RawPacket() : w_(std::span<std::uint8_t>(buf_.data(), buf_.size() - 2)) {}
  RawPacket& bits(std::uint32_t v, int n) {
    w_.write(v, n);
    return *this;
  }
  RawPacket& header(std::uint32_t team, std::uint32_t player, std::uint32_t sequence, std::uint32_t count,
                    std::uint32_t magic = 0x5B1, std::uint32_t version = kTeamMessageVersion) {
    return bits(magic, 12).bits(version, 4).bits(team, 8).bits(player, 5).bits(sequence, 16).bits(count, 4);
  }
  RawPacket& task(std::uint32_t origin, std::uint32_t serial) { return bits(origin, 5).bits(serial, 8); }
  // Pads with zeros (or the given bits) and appends the CRC.
  std::vector<std::uint8_t> finish(std::uint32_t padBits = 0) {
    const int pad = static_cast<int>((8 - w_.bitsWritten() % 8) % 8);
    if (pad > 0) w_.write(padBits & ((1u << pad) - 1u), pad);
    EXPECT_FALSE(w_.failed());
    std::vector<std::uint8_t> out(buf_.begin(),
                                  buf_.begin() + static_cast<std::ptrdiff_t>(w_.bytesWritten()));
    return withCrc(out);
  }
  static std::vector<std::uint8_t> withCrc(std::vector<std::uint8_t> body) {
    const std::uint16_t crc = crc16(body);
    body.push_back(static_cast<std::uint8_t>(crc >> 8));
    body.push_back(static_cast<std::uint8_t>(crc & 0xFF));
    return body;
  }
  std::size_t bitsWritten() const { return w_.bitsWritten(); }

 private:
  std::array<std::uint8_t, 256> buf_{};
  BitWriter w_;
};

// A valid packet's body (without its CRC) with a fresh CRC.
std::vector<std::uint8_t> recrc(std::vector<std::uint8_t> packet) {
  packet.resize(packet.size() - 2);
  return RawPacket::withCrc(std::move(packet));
}

RobotStateMessage fullState() {
  RobotStateMessage s;
  s.x = -3.2571;
  s.y = 2.0123;
  s.theta = 1.234;
  s.poseConfidence = 0.77;
  s.ballKnown = true;
  s.ballX = 4.4321;
  s.ballY = -1.111;
  s.ballAge = 3.46;
  s.ballVX = 1.234;
  s.ballVY = -0.456;
  s.fallen = true;
  s.role = Role::Striker;
  s.task = {5, 201};
  return s;
}

Bid bidWith(std::initializer_list<float> costs) {
  Bid b;
  b.task = {2, 9};
  b.round = 3;
  b.auctioneer = 2;
  b.costs.count = static_cast<std::uint8_t>(costs.size());
  std::size_t i = 0;
  for (float c : costs)
    b.costs.value[i++] = c;
  return b;
}

// One message of every kind, the largest variants.
std::vector<TeamMessage> oneOfEach() {
  TaskAnnouncement a;
  a.task = {4, 17};
  a.round = 15;
  a.taskType = 63;
  a.criteria = 7;
  a.hasTarget = true;
  a.targetX = 1.5;
  a.targetY = -2.25;
  a.biddingSeconds = 0.5;
  Award aw{{4, 17}, 15, 20};
  Acknowledgement ack{{4, 17}, 15, 0.5};
  Completion done{{4, 17}, 15, false};
  Heartbeat hb;
  hb.task = {4, 17};
  hb.progress = 0.25;
  hb.remainingCost = 12.5f;
  return {fullState(), a, bidWith({1, 2, 3, 4, 5, 6, 7}), aw, ack, done, hb};
}

// ---------------------------------------------------------------------------------------------
// Round trips

TEST(TeamMessage, RobotStateWithBallAndTaskRoundTripsWithinTheSteps) {
  const RobotStateMessage s = fullState();
  const RobotStateMessage back = roundTripOne(s);
  EXPECT_NEAR(back.x, s.x, kXStep / 2 + kSlack);
  EXPECT_NEAR(back.y, s.y, kYStep / 2 + kSlack);
  EXPECT_NEAR(back.theta, s.theta, kThetaStep / 2 + kSlack);
  EXPECT_NEAR(back.poseConfidence, s.poseConfidence, kConfidenceStep / 2 + kSlack);
  EXPECT_TRUE(back.ballKnown);
  EXPECT_NEAR(back.ballX, s.ballX, kXStep / 2 + kSlack);
  EXPECT_NEAR(back.ballY, s.ballY, kYStep / 2 + kSlack);
  EXPECT_NEAR(back.ballAge, s.ballAge, kAgeStep / 2 + kSlack);
  EXPECT_NEAR(back.ballVX, s.ballVX, kSpeedStep / 2 + kSlack);
  EXPECT_NEAR(back.ballVY, s.ballVY, kSpeedStep / 2 + kSlack);
  EXPECT_TRUE(back.fallen);
  EXPECT_EQ(back.role, Role::Striker);
  EXPECT_EQ(back.task, (TaskId{5, 201}));
  // The steps are what the header promises: positions at 3-4 mm, headings at 0.35 degrees.
  EXPECT_LT(kXStep, 0.004);
  EXPECT_LT(kYStep, 0.0045);
  EXPECT_LT(kThetaStep * 180.0 / kPi, 0.36);
}

TEST(TeamMessage, RobotStateWithoutBallOrTaskCarriesNeither) {
  RobotStateMessage s;
  s.x = 5.9;
  s.y = -4.4;
  s.theta = -2.0;
  s.poseConfidence = 0.1;
  s.ballKnown = false;
  s.ballX = 3.0;  // not sent: the ball is unknown
  s.ballY = 1.0;
  s.ballAge = 7.0;
  s.role = Role::Goalkeeper;
  const RobotStateMessage back = roundTripOne(s);
  EXPECT_NEAR(back.x, s.x, kXStep / 2 + kSlack);
  EXPECT_NEAR(back.y, s.y, kYStep / 2 + kSlack);
  EXPECT_NEAR(back.theta, s.theta, kThetaStep / 2 + kSlack);
  EXPECT_NEAR(back.poseConfidence, s.poseConfidence, kConfidenceStep / 2 + kSlack);
  EXPECT_FALSE(back.ballKnown);
  EXPECT_EQ(back.ballX, 0.0);
  EXPECT_EQ(back.ballY, 0.0);
  EXPECT_EQ(back.ballAge, 0.0);
  EXPECT_FALSE(back.fallen);
  EXPECT_EQ(back.role, Role::Goalkeeper);
  EXPECT_FALSE(back.task.valid());

  // The sizes: the header says a state with the ball and no task is 21 bytes.
  RobotStateMessage withBall = s;
  withBall.ballKnown = true;
  EXPECT_EQ(packetOf({withBall}).encodedBytes(), 21u);
  EXPECT_EQ(encode(packetOf({withBall})).size(), 21u);
  EXPECT_LT(encode(packetOf({s})).size(), 21u);
  RobotStateMessage withTask = withBall;
  withTask.task = {1, 0};
  EXPECT_GT(encode(packetOf({withTask})).size(), 21u);
}

TEST(TeamMessage, PositionsAndAgesOutsideTheGridClampToItsEdge) {
  RobotStateMessage s;
  s.x = 20.0;
  s.y = -20.0;
  s.poseConfidence = 3.0;
  s.ballKnown = true;
  s.ballX = -9.0;
  s.ballY = 9.0;
  s.ballAge = 1000.0;
  const RobotStateMessage back = roundTripOne(s);
  EXPECT_DOUBLE_EQ(back.x, 6.0);
  EXPECT_DOUBLE_EQ(back.y, -4.5);
  EXPECT_DOUBLE_EQ(back.poseConfidence, 1.0);
  EXPECT_DOUBLE_EQ(back.ballX, -6.0);
  EXPECT_DOUBLE_EQ(back.ballY, 4.5);
  EXPECT_NEAR(back.ballAge, 25.5, kSlack);  // the top code: "this old or older"
  s.ballAge = -1.0;
  EXPECT_EQ(roundTripOne(s).ballAge, 0.0);
}

TEST(TeamMessage, BallVelocityKeepsZeroAndClampsBeyondTheHardestKick) {
  RobotStateMessage s;
  s.ballKnown = true;
  s.ballVX = 0.0;
  s.ballVY = -0.0;
  RobotStateMessage back = roundTripOne(s);
  EXPECT_EQ(back.ballVX, 0.0);  // a resting ball is sent as resting, not at half a step
  EXPECT_EQ(back.ballVY, 0.0);
  s.ballVX = 20.0;
  s.ballVY = -20.0;
  back = roundTripOne(s);
  EXPECT_NEAR(back.ballVX, 255 * kSpeedStep, kSlack);
  EXPECT_NEAR(back.ballVY, -255 * kSpeedStep, kSlack);
  // A non-finite velocity is the sender's bug: the state is not encodable.
  s.ballVX = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(isValid(TeamMessage{s}));
}

TEST(TeamMessage, AnglesWrapIntoMinusPiToPi) {
  const struct {
    double theta, expected;
  } cases[] = {{3.2, 3.2 - 2 * kPi}, {-3.5, -3.5 + 2 * kPi},
               {7.0, 7.0 - 2 * kPi}, {-20.0, -20.0 + 6 * kPi},
               {kPi, kPi},           {0.0, 0.0}};
  for (const auto& c : cases) {
    RobotStateMessage s;
    s.theta = c.theta;
    const double back = roundTripOne(s).theta;
    EXPECT_NEAR(back, c.expected, kThetaStep / 2 + kSlack) << c.theta;
    EXPECT_GE(back, -kPi);
    EXPECT_LE(back, kPi);
  }
  RobotStateMessage s;
  s.theta = 3.2;
  EXPECT_NEAR(roundTripOne(s).theta, -3.08, 0.005);
}

// Every code of every quantised field decodes to a grid point that encodes to the same code.
TEST(TeamMessage, EveryGridPointIsAFixedPointOfTheCodec) {
  for (std::uint32_t c = 0; c < 4096; c += 1) {
    RobotStateMessage s;
    s.x = dequantise(c, -6.0, 6.0, 12);
    s.y = dequantise(c % 2048, -4.5, 4.5, 11);
    s.theta = dequantise(c % 1024, -kPi, kPi, 10);
    s.poseConfidence = dequantise(c % 64, 0.0, 1.0, 6);
    s.ballKnown = true;
    s.ballX = dequantise(4095 - c, -6.0, 6.0, 12);
    s.ballY = dequantise((c * 7) % 2048, -4.5, 4.5, 11);
    s.ballAge = (c % 256) * 0.1;
    s.ballVX = (static_cast<double>(c % 511) - 255.0) * kSpeedStep;
    s.ballVY = (static_cast<double>((c * 3) % 511) - 255.0) * kSpeedStep;
    const TeamPacket p = packetOf({s});
    const std::vector<std::uint8_t> bytes = encode(p);
    const TeamPacketResult r = decodeTeamPacket(bytes);
    ASSERT_TRUE(r.ok()) << c;
    const auto& back = std::get<RobotStateMessage>(r.packet.messages[0]);
    ASSERT_EQ(back.x, s.x) << c;
    ASSERT_EQ(back.y, s.y) << c;
    ASSERT_EQ(back.theta, s.theta) << c;
    ASSERT_EQ(back.poseConfidence, s.poseConfidence) << c;
    ASSERT_EQ(back.ballX, s.ballX) << c;
    ASSERT_EQ(back.ballY, s.ballY) << c;
    ASSERT_NEAR(back.ballAge, s.ballAge, 1e-12) << c;
    ASSERT_NEAR(back.ballVX, s.ballVX, 1e-12) << c;
    ASSERT_NEAR(back.ballVY, s.ballVY, 1e-12) << c;
    ASSERT_EQ(encode(r.packet), bytes) << c;
  }
}

TEST(TeamMessage, TaskAnnouncementRoundTripsWithAndWithoutTarget) {
  TaskAnnouncement a;
  a.task = {20, 255};
  a.round = 9;
  a.taskType = 42;
  a.criteria = 3;
  a.hasTarget = true;
  a.targetX = -1.234;
  a.targetY = 3.9;
  a.biddingSeconds = 0.733;
  TaskAnnouncement back = roundTripOne(a);
  EXPECT_EQ(back.task, a.task);
  EXPECT_EQ(back.round, 9);
  EXPECT_EQ(back.taskType, 42);
  EXPECT_EQ(back.criteria, 3);
  EXPECT_TRUE(back.hasTarget);
  EXPECT_NEAR(back.targetX, a.targetX, kXStep / 2 + kSlack);
  EXPECT_NEAR(back.targetY, a.targetY, kYStep / 2 + kSlack);
  EXPECT_NEAR(back.biddingSeconds, a.biddingSeconds, kBiddingStep / 2 + kSlack);

  const std::size_t withTarget = packetOf({a}).encodedBytes();
  a.hasTarget = false;
  a.targetX = 2.0;  // not sent
  a.criteria = 7;
  a.biddingSeconds = 99.0;  // beyond 5.1 s: the top code
  back = roundTripOne(a);
  EXPECT_FALSE(back.hasTarget);
  EXPECT_EQ(back.targetX, 0.0);
  EXPECT_EQ(back.criteria, 7);
  EXPECT_NEAR(back.biddingSeconds, 5.1, kSlack);
  EXPECT_LT(packetOf({a}).encodedBytes(), withTarget);
}

TEST(TeamMessage, BidsCarryOneToSevenCostsWithMissingCostsDistinctFromZero) {
  const std::array<float, 7> pool{0.0f, kMissing, 3.14159f, 0.001f, 1234.5f, 60000.0f, 0.5f};
  for (std::uint8_t n = 1; n <= 7; ++n) {
    Bid b;
    b.task = {7, 3};
    b.round = n;
    b.auctioneer = 20;
    b.costs.count = n;
    for (std::size_t i = 0; i < n; ++i)
      b.costs.value[i] = pool[(i + n) % pool.size()];
    const Bid back = roundTripOne(b);
    EXPECT_EQ(back.task, b.task);
    EXPECT_EQ(back.round, n);
    EXPECT_EQ(back.auctioneer, 20);
    ASSERT_EQ(back.costs.count, n);
    for (std::size_t i = 0; i < n; ++i) {
      const float sent = b.costs.value[i];
      const float got = back.costs.value[i];
      if (std::isnan(sent)) {
        EXPECT_TRUE(std::isnan(got)) << "a missing cost stays missing, n=" << int(n) << " i=" << i;
      } else if (sent == 0.0f) {
        EXPECT_EQ(got, 0.0f);
        EXPECT_FALSE(std::isnan(got)) << "zero is a cost, not a missing one";
      } else {
        EXPECT_LE(std::abs(got - sent) / sent, std::ldexp(1.0f, -11)) << sent;
      }
    }
    EXPECT_EQ(roundTripOne(back), back) << "a decoded bid is a fixed point (NaN equal to NaN)";
    EXPECT_EQ(messageBits(b), messageBits(bidWith({1})) + 16u * (n - 1u)) << "each cost adds 16 bits";
  }
  // NaN compares equal to NaN in a CostVector, and differs from 0.
  EXPECT_EQ(bidWith({kMissing, 1.0f}), bidWith({kMissing, 1.0f}));
  EXPECT_NE(bidWith({kMissing, 1.0f}), bidWith({0.0f, 1.0f}));
  EXPECT_NE(bidWith({1.0f}), bidWith({1.0f, 1.0f}));
}

TEST(TeamMessage, AwardAcknowledgementCompletionAndHeartbeatRoundTrip) {
  const Award aw = roundTripOne(Award{{11, 44}, 7, 19});
  EXPECT_EQ(aw, (Award{{11, 44}, 7, 19}));

  const Acknowledgement ack = roundTripOne(Acknowledgement{{1, 0}, 15, 0.4242});
  EXPECT_EQ(ack.task, (TaskId{1, 0}));
  EXPECT_EQ(ack.round, 15);
  EXPECT_NEAR(ack.progress, 0.4242, kProgressStep / 2 + kSlack);

  for (bool success : {true, false}) {
    const Completion c = roundTripOne(Completion{{20, 128}, 2, success});
    EXPECT_EQ(c, (Completion{{20, 128}, 2, success}));
  }

  Heartbeat hb;
  hb.task = {6, 66};
  hb.progress = 0.987;
  hb.remainingCost = 17.3f;
  Heartbeat back = roundTripOne(hb);
  EXPECT_EQ(back.task, hb.task);
  EXPECT_NEAR(back.progress, hb.progress, kProgressStep / 2 + kSlack);
  EXPECT_LE(std::abs(back.remainingCost - 17.3f) / 17.3f, std::ldexp(1.0f, -11));
  hb.remainingCost = kMissing;
  back = roundTripOne(hb);
  EXPECT_TRUE(std::isnan(back.remainingCost));
  hb.remainingCost = 0.0f;
  back = roundTripOne(hb);
  EXPECT_EQ(back.remainingCost, 0.0f);
}

TEST(TeamMessage, SeveralMessagesShareOnePacketInOrder) {
  const std::vector<TeamMessage> all = oneOfEach();
  TeamPacket p;
  p.teamNumber = 200;
  p.playerNumber = 20;
  p.sequence = 65535;
  for (const TeamMessage& m : all)
    ASSERT_TRUE(p.add(m)) << messageKindName(m);
  const TeamPacket back = roundTrip(p);
  ASSERT_EQ(back.count, all.size());
  for (std::size_t i = 0; i < all.size(); ++i)
    EXPECT_EQ(back.messages[i].index(), i) << "kinds in the order they were added";
  EXPECT_EQ(std::get<Award>(back.messages[3]), std::get<Award>(all[3]));
  EXPECT_EQ(std::get<Bid>(back.messages[2]), std::get<Bid>(all[2]));
  EXPECT_EQ(std::get<Completion>(back.messages[5]), std::get<Completion>(all[5]));
  EXPECT_EQ(back.teamNumber, 200);
  EXPECT_EQ(back.sequence, 65535);
}

TEST(TeamMessage, RandomPacketsReencodeToTheSameBytes) {
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  auto player = [&] { return static_cast<std::uint8_t>(1 + rng() % 20); };
  auto task = [&] { return TaskId{player(), static_cast<std::uint8_t>(rng() % 256)}; };
  auto cost = [&]() -> float {
    const double r = u(rng);
    if (r < 0.1) return kMissing;
    if (r < 0.2) return 0.0f;
    return static_cast<float>(std::exp(u(rng) * 20.0 - 10.0));
  };
  for (int trial = 0; trial < 2000; ++trial) {
    TeamPacket p;
    p.teamNumber = static_cast<std::uint8_t>(rng() % 256);
    p.playerNumber = player();
    p.sequence = static_cast<std::uint16_t>(rng() % 65536);
    for (;;) {
      TeamMessage m;
      switch (rng() % 7) {
        case 0: {
          RobotStateMessage s;
          s.x = u(rng) * 14 - 7;
          s.y = u(rng) * 10 - 5;
          s.theta = u(rng) * 20 - 10;
          s.poseConfidence = u(rng);
          s.ballKnown = rng() % 2;
          s.ballX = u(rng) * 12 - 6;
          s.ballY = u(rng) * 9 - 4.5;
          s.ballAge = u(rng) * 30;
          s.fallen = rng() % 2;
          s.role = static_cast<Role>(rng() % 7);
          if (rng() % 2) s.task = task();
          m = s;
          break;
        }
        case 1: {
          TaskAnnouncement a;
          a.task = task();
          a.round = static_cast<std::uint8_t>(rng() % 16);
          a.taskType = static_cast<std::uint8_t>(rng() % 64);
          a.criteria = static_cast<std::uint8_t>(1 + rng() % 7);
          a.hasTarget = rng() % 2;
          a.targetX = u(rng) * 12 - 6;
          a.targetY = u(rng) * 9 - 4.5;
          a.biddingSeconds = u(rng) * 6;
          m = a;
          break;
        }
        case 2: {
          Bid b;
          b.task = task();
          b.round = static_cast<std::uint8_t>(rng() % 16);
          b.auctioneer = player();
          b.costs.count = static_cast<std::uint8_t>(1 + rng() % 7);
          for (std::size_t i = 0; i < b.costs.count; ++i)
            b.costs.value[i] = cost();
          m = b;
          break;
        }
        case 3:
          m = Award{task(), static_cast<std::uint8_t>(rng() % 16), player()};
          break;
        case 4:
          m = Acknowledgement{task(), static_cast<std::uint8_t>(rng() % 16), u(rng)};
          break;
        case 5:
          m = Completion{task(), static_cast<std::uint8_t>(rng() % 16), rng() % 2 == 0};
          break;
        default: {
          Heartbeat h;
          h.task = task();
          h.progress = u(rng);
          h.remainingCost = cost();
          m = h;
        }
      }
      if (!p.add(m)) {
        // Refused: either the count is full or the message really would not fit the 128 bytes.
        TeamPacket over = p;
        if (over.count < kMaxMessagesPerPacket) {
          over.messages[over.count++] = m;
          EXPECT_GT(over.encodedBytes(), kTeamPacketMaxBytes);
          EXPECT_EQ(encode(over).size(), 0u) << "the encoder refuses what add refused";
        }
        break;
      }
    }
    const std::vector<std::uint8_t> bytes = encode(p);
    ASSERT_FALSE(bytes.empty()) << trial;
    ASSERT_EQ(bytes.size(), p.encodedBytes()) << trial;
    ASSERT_LE(bytes.size(), kTeamPacketMaxBytes);
    const TeamPacketResult r = decodeTeamPacket(bytes);
    ASSERT_TRUE(r.ok()) << trial << ": " << r.detail;
    ASSERT_EQ(r.packet.count, p.count);
    ASSERT_EQ(encode(r.packet), bytes) << trial;
    // Decoding twice gives equal packets, message by message.
    const TeamPacketResult again = decodeTeamPacket(encode(r.packet));
    for (std::size_t i = 0; i < p.count; ++i)
      ASSERT_EQ(again.packet.messages[i], r.packet.messages[i]) << trial << " message " << i;
  }
}

// ---------------------------------------------------------------------------------------------
// Size limits

TEST(TeamMessage, TheLargestPacketIsExactly128BytesAndAddRefusesMore) {
  // 6 bids of 7 costs (140 bits each), a state with the ball and no task (97 bits) and a completion (21
  // bits) fill 49 + 958 = 1007 bits: 126 bytes and the CRC.
  TeamPacket p = packetOf({});
  for (int i = 0; i < 6; ++i)
    ASSERT_TRUE(p.add(bidWith({1, 2, 3, 4, 5, 6, 7})));
  RobotStateMessage noTask = fullState();
  noTask.task = {};
  ASSERT_TRUE(p.add(noTask));
  ASSERT_TRUE(p.add(Completion{{1, 1}, 1, true}));
  EXPECT_EQ(messageBits(bidWith({1, 2, 3, 4, 5, 6, 7})), 140u);
  EXPECT_EQ(messageBits(fullState()), 110u);  // with its task: 13 bits more
  EXPECT_EQ(messageBits(noTask), 97u);
  EXPECT_EQ(messageBits(Acknowledgement{}), 27u);
  EXPECT_EQ(p.encodedBytes(), 128u);
  EXPECT_EQ(encode(p).size(), 128u);
  // Even the smallest message (a completion, 21 bits) no longer fits.
  EXPECT_EQ(messageBits(Completion{}), 21u);
  EXPECT_FALSE(p.add(Completion{{1, 1}, 0, true}));
  EXPECT_FALSE(p.add(Award{{1, 1}, 0, 1}));
  EXPECT_EQ(p.count, 8);
  EXPECT_EQ(p.encodedBytes(), 128u);
  const TeamPacket back = roundTrip(p);
  EXPECT_EQ(back.count, 8);

  // A packet forced past the limit is refused by the encoder.
  TeamPacket over = p;
  over.messages[over.count++] = Completion{{1, 1}, 0, true};
  EXPECT_EQ(over.encodedBytes(), 131u);  // 1028 bits: 129 bytes and the CRC
  EXPECT_EQ(encode(over).size(), 0u);
}

TEST(TeamMessage, AddRefusesTheSixteenthMessage) {
  TeamPacket p = packetOf({});
  for (std::size_t i = 0; i < kMaxMessagesPerPacket; ++i)
    ASSERT_TRUE(p.add(Completion{{1, static_cast<std::uint8_t>(i)}, 0, true})) << i;
  EXPECT_LT(p.encodedBytes(), kTeamPacketMaxBytes);
  EXPECT_FALSE(p.add(Completion{{1, 99}, 0, true}));
  EXPECT_EQ(p.count, 15);
  const TeamPacket back = roundTrip(p);
  ASSERT_EQ(back.count, 15);
  EXPECT_EQ(std::get<Completion>(back.messages[14]).task.serial, 14);
}

TEST(TeamMessage, AnEmptyPacketIsTheHeaderAndTheChecksum) {
  const TeamPacket p = packetOf({});
  EXPECT_EQ(p.encodedBytes(), 9u);  // 49 bits -> 7 bytes, and 2 of CRC
  const TeamPacket back = roundTrip(p);
  EXPECT_EQ(back.count, 0);
}

// ---------------------------------------------------------------------------------------------
// The encoder refuses invalid fields

TEST(TeamMessage, EncoderRefusesInvalidFields) {
  const double inf = std::numeric_limits<double>::infinity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(encode(packetOf({fullState()})).empty()) << "the baseline is valid";

  for (std::uint8_t player : {0, 21, 31, 255}) {
    TeamPacket p = packetOf({fullState()});
    p.playerNumber = player;
    EXPECT_TRUE(encode(p).empty()) << "player " << int(player);
  }
  auto refusedState = [&](auto change, const char* what) {
    RobotStateMessage s = fullState();
    change(s);
    EXPECT_TRUE(encode(packetOf({s})).empty()) << what;
  };
  refusedState([&](RobotStateMessage& s) { s.x = nan; }, "x NaN");
  refusedState([&](RobotStateMessage& s) { s.y = inf; }, "y inf");
  refusedState([&](RobotStateMessage& s) { s.theta = -inf; }, "theta -inf");
  refusedState([&](RobotStateMessage& s) { s.theta = nan; }, "theta NaN");
  refusedState([&](RobotStateMessage& s) { s.poseConfidence = nan; }, "confidence NaN");
  refusedState([&](RobotStateMessage& s) { s.ballX = nan; }, "ball x NaN");
  refusedState([&](RobotStateMessage& s) { s.ballY = inf; }, "ball y inf");
  refusedState([&](RobotStateMessage& s) { s.task.origin = 21; }, "task origin 21");
  refusedState([&](RobotStateMessage& s) { s.role = static_cast<Role>(7); }, "role 7");
  {
    RobotStateMessage s = fullState();
    s.ballKnown = false;
    s.ballX = nan;  // not sent, so not checked
    EXPECT_FALSE(encode(packetOf({s})).empty());
  }

  EXPECT_TRUE(encode(packetOf({bidWith({})})).empty()) << "bid with no cost";
  Bid eight = bidWith({1, 2, 3, 4, 5, 6, 7});
  eight.costs.count = 8;
  {
    TeamPacket p = packetOf({});
    p.messages[0] = eight;  // add() cannot size it honestly: force it in
    p.count = 1;
    EXPECT_TRUE(encode(p).empty()) << "bid with 8 costs";
  }
  Bid noAuctioneer = bidWith({1});
  noAuctioneer.auctioneer = 0;
  EXPECT_TRUE(encode(packetOf({noAuctioneer})).empty());
  Bid badTask = bidWith({1});
  badTask.task.origin = 0;
  EXPECT_TRUE(encode(packetOf({badTask})).empty());

  EXPECT_TRUE(encode(packetOf({Award{{1, 1}, 0, 0}})).empty()) << "award winner 0";
  EXPECT_TRUE(encode(packetOf({Award{{1, 1}, 0, 21}})).empty()) << "award winner 21";
  EXPECT_TRUE(encode(packetOf({Award{{1, 1}, 16, 3}})).empty()) << "round 16";
  EXPECT_TRUE(encode(packetOf({Award{{0, 1}, 0, 3}})).empty()) << "task from player 0";
  EXPECT_TRUE(encode(packetOf({Acknowledgement{{0, 1}, 0, 0.5}})).empty());
  EXPECT_TRUE(encode(packetOf({Completion{{21, 1}, 0, true}})).empty());
  Heartbeat hb;
  EXPECT_TRUE(encode(packetOf({hb})).empty()) << "heartbeat without a task";

  TaskAnnouncement a;
  a.task = {1, 1};
  a.criteria = 0;
  EXPECT_TRUE(encode(packetOf({a})).empty()) << "0 criteria";
  a.criteria = 8;
  EXPECT_TRUE(encode(packetOf({a})).empty()) << "8 criteria";
  a.criteria = 1;
  a.taskType = 64;
  EXPECT_TRUE(encode(packetOf({a})).empty()) << "task type 64";
  a.taskType = 0;
  a.hasTarget = true;
  a.targetY = nan;
  EXPECT_TRUE(encode(packetOf({a})).empty()) << "target NaN";
  a.targetY = 0;
  EXPECT_FALSE(encode(packetOf({a})).empty());

  // One bad message spoils the packet, wherever it is.
  TeamPacket mixed = packetOf({fullState(), Award{{1, 1}, 0, 2}});
  mixed.messages[mixed.count++] = Award{{1, 1}, 0, 0};
  EXPECT_TRUE(encode(mixed).empty());
}

// ---------------------------------------------------------------------------------------------
// The decoder

TEST(TeamMessage, HeaderBitsAreWhereTheLayoutCommentSays) {
  // team 0xA5, player 19 (10011), sequence 0xBEEF, one completion {origin 1, serial 2}, round 3.
  const std::vector<std::uint8_t> bytes = encode(packetOf({Completion{{1, 2}, 3, true}}, 0xA5, 19, 0xBEEF));
  // magic 0101 1011 0001 | version 0011 | team 1010 0101 | player 10011 | sequence 1011 1110 1110 1111 |
  // count 0001 | kind 101 | origin 00001 | serial 0000 0010 | round 0011 | success 1 | pad 00 | crc
  // 0101 1011  0001 0011  1010 0101  1001 1101  1111 0111  0111 1000  1101 0000  1000 0001  0001 1100
  ASSERT_EQ(bytes.size(), 11u);
  const std::vector<std::uint8_t> expected{0x5B, 0x13, 0xA5, 0x9D, 0xF7, 0x78, 0xD0, 0x81, 0x1C};
  EXPECT_EQ(std::vector<std::uint8_t>(bytes.begin(), bytes.begin() + 9), expected);
  const std::uint16_t crc = crc16(std::span<const std::uint8_t>(bytes.data(), 9));
  EXPECT_EQ(bytes[9], crc >> 8) << "the CRC is big-endian, over everything before it";
  EXPECT_EQ(bytes[10], crc & 0xFF);

  // And the decoder reads the same positions.
  BitReader r(bytes);
  EXPECT_EQ(r.read(12), 0x5B1u);
  EXPECT_EQ(r.read(4), 3u);
  EXPECT_EQ(r.read(8), 0xA5u);
  EXPECT_EQ(r.read(5), 19u);
  EXPECT_EQ(r.read(16), 0xBEEFu);
  EXPECT_EQ(r.read(4), 1u);
  EXPECT_EQ(r.read(3), 5u) << "completion is kind 5 (its index in TeamMessage)";
}

TEST(TeamMessage, DecoderRejectsTooShortAndTooLong) {
  const std::vector<std::uint8_t> valid = encode(packetOf({fullState()}));
  for (std::size_t n = 0; n < 9; ++n) {
    const TeamPacketResult r = decodeTeamPacket(std::span<const std::uint8_t>(valid.data(), n));
    EXPECT_EQ(r.error, TeamPacketError::TooShort) << n;
    EXPECT_FALSE(r.detail.empty());
    EXPECT_EQ(r.packet.count, 0);
  }
  std::vector<std::uint8_t> big(129, 0);
  big[0] = 0x5B;
  big[1] = 0x11;
  TeamPacketResult r = decodeTeamPacket(big);
  EXPECT_EQ(r.error, TeamPacketError::TooLong);
  EXPECT_FALSE(r.detail.empty());
  big.resize(4000);
  EXPECT_EQ(decodeTeamPacket(big).error, TeamPacketError::TooLong);
  // A truncated valid packet (at least 9 bytes) is not too short but fails its checksum.
  r = decodeTeamPacket(std::span<const std::uint8_t>(valid.data(), valid.size() - 1));
  EXPECT_EQ(r.error, TeamPacketError::BadChecksum);
}

TEST(TeamMessage, DecoderRejectsBadMagicAndVersionEvenWithAValidChecksum) {
  const std::vector<std::uint8_t> valid = encode(packetOf({fullState()}));
  std::vector<std::uint8_t> b = valid;
  b[0] = 0x5C;  // magic 0x5C1
  TeamPacketResult r = decodeTeamPacket(recrc(b));
  EXPECT_EQ(r.error, TeamPacketError::BadMagic);
  EXPECT_NE(r.detail.find("0x5C1"), std::string::npos) << r.detail;
  b = valid;
  b[1] = 0x14;  // version 4
  r = decodeTeamPacket(recrc(b));
  EXPECT_EQ(r.error, TeamPacketError::BadVersion);
  EXPECT_NE(r.detail.find('4'), std::string::npos) << r.detail;
  b = valid;
  b[1] = 0x12;  // version 2: robot states without the ball's velocity
  r = decodeTeamPacket(recrc(b));
  EXPECT_EQ(r.error, TeamPacketError::BadVersion);
  EXPECT_NE(r.detail.find("format version 2, expected 3"), std::string::npos) << r.detail;
  b = valid;
  b[1] = 0x11;  // version 1: heartbeats without a round
  EXPECT_EQ(decodeTeamPacket(recrc(b)).error, TeamPacketError::BadVersion);
  b = valid;
  b[1] = 0x10;  // version 0
  EXPECT_EQ(decodeTeamPacket(recrc(b)).error, TeamPacketError::BadVersion);
  b = valid;
  b.back() ^= 0x01;
  r = decodeTeamPacket(b);
  EXPECT_EQ(r.error, TeamPacketError::BadChecksum);
  EXPECT_FALSE(r.detail.empty());
}

TEST(TeamMessage, EverySingleBitFlipIsRejected) {
  for (const TeamPacket& p : {packetOf({fullState()}), packetOf({}),
                              packetOf({fullState(), bidWith({1, kMissing, 3}), Award{{1, 2}, 3, 4}})}) {
    const std::vector<std::uint8_t> valid = encode(p);
    ASSERT_TRUE(decodeTeamPacket(valid).ok());
    for (std::size_t bit = 0; bit < valid.size() * 8; ++bit) {
      std::vector<std::uint8_t> b = valid;
      b[bit / 8] = static_cast<std::uint8_t>(b[bit / 8] ^ (0x80u >> (bit % 8)));
      const TeamPacketResult r = decodeTeamPacket(b);
      ASSERT_FALSE(r.ok()) << "bit " << bit << " of " << valid.size() << " bytes";
      ASSERT_FALSE(r.detail.empty());
      if (bit < 12) {
        EXPECT_EQ(r.error, TeamPacketError::BadMagic) << bit;
      } else if (bit < 16) {
        EXPECT_EQ(r.error, TeamPacketError::BadVersion) << bit;
      } else {
        EXPECT_EQ(r.error, TeamPacketError::BadChecksum) << bit;
      }
    }
  }
}

TEST(TeamMessage, DecoderRejectsMalformedPacketsWithAValidChecksum) {
  struct Case {
    const char* what;
    std::vector<std::uint8_t> bytes;
  };
  std::vector<Case> cases;
  // The reference: a completion {1, 2} round 3, which these variations spoil one field at a time.
  const std::vector<std::uint8_t> reference =
      RawPacket().header(5, 3, 10, 1).bits(5, 3).task(1, 2).bits(3, 4).bits(1, 1).finish();
  ASSERT_TRUE(decodeTeamPacket(reference).ok()) << decodeTeamPacket(reference).detail;

  cases.push_back({"unknown kind 7",
                   RawPacket().header(5, 3, 10, 1).bits(7, 3).task(1, 2).bits(3, 4).bits(1, 1).finish()});
  cases.push_back({"player number 0",
                   RawPacket().header(5, 0, 10, 1).bits(5, 3).task(1, 2).bits(3, 4).bits(1, 1).finish()});
  cases.push_back({"player number 21",
                   RawPacket().header(5, 21, 10, 1).bits(5, 3).task(1, 2).bits(3, 4).bits(1, 1).finish()});
  cases.push_back({"player number 31", RawPacket().header(5, 31, 10, 0).finish()});
  cases.push_back({"task origin 0",
                   RawPacket().header(5, 3, 10, 1).bits(5, 3).task(0, 2).bits(3, 4).bits(1, 1).finish()});
  cases.push_back({"task origin 21",
                   RawPacket().header(5, 3, 10, 1).bits(5, 3).task(21, 2).bits(3, 4).bits(1, 1).finish()});
  cases.push_back({"trailing non-zero pad bits",
                   RawPacket().header(5, 3, 10, 1).bits(5, 3).task(1, 2).bits(3, 4).bits(1, 1).finish(0b01)});
  cases.push_back(
      {"a trailing zero byte",
       RawPacket().header(5, 3, 10, 1).bits(5, 3).task(1, 2).bits(3, 4).bits(1, 1).bits(0, 8).finish()});
  cases.push_back({"a second message not announced by the count", RawPacket()
                                                                      .header(5, 3, 10, 1)
                                                                      .bits(5, 3)
                                                                      .task(1, 2)
                                                                      .bits(3, 4)
                                                                      .bits(1, 1)
                                                                      .bits(5, 3)
                                                                      .task(1, 3)
                                                                      .bits(3, 4)
                                                                      .bits(1, 1)
                                                                      .finish()});
  cases.push_back({"count 2, one message",
                   RawPacket().header(5, 3, 10, 2).bits(5, 3).task(1, 2).bits(3, 4).bits(1, 1).finish()});
  cases.push_back({"count 15, one message",
                   RawPacket().header(5, 3, 10, 15).bits(5, 3).task(1, 2).bits(3, 4).bits(1, 1).finish()});
  cases.push_back({"count 1, no message", RawPacket().header(5, 3, 10, 1).finish()});
  cases.push_back({"award winner 0",
                   RawPacket().header(5, 3, 10, 1).bits(3, 3).task(1, 2).bits(3, 4).bits(0, 5).finish()});
  cases.push_back({"award winner 21",
                   RawPacket().header(5, 3, 10, 1).bits(3, 3).task(1, 2).bits(3, 4).bits(21, 5).finish()});
  cases.push_back({"bid auctioneer 0", RawPacket()
                                           .header(5, 3, 10, 1)
                                           .bits(2, 3)
                                           .task(1, 2)
                                           .bits(3, 4)
                                           .bits(0, 5)
                                           .bits(1, 3)
                                           .bits(0x3C00, 16)
                                           .finish()});
  cases.push_back(
      {"bid with 0 costs",
       RawPacket().header(5, 3, 10, 1).bits(2, 3).task(1, 2).bits(3, 4).bits(4, 5).bits(0, 3).finish()});
  cases.push_back({"bid with 3 costs, 2 present", RawPacket()
                                                      .header(5, 3, 10, 1)
                                                      .bits(2, 3)
                                                      .task(1, 2)
                                                      .bits(3, 4)
                                                      .bits(4, 5)
                                                      .bits(3, 3)
                                                      .bits(0x3C00, 16)
                                                      .bits(0x3C00, 16)
                                                      .finish()});
  cases.push_back({"announcement with 0 criteria", RawPacket()
                                                       .header(5, 3, 10, 1)
                                                       .bits(1, 3)
                                                       .task(1, 2)
                                                       .bits(0, 4)
                                                       .bits(0, 6)
                                                       .bits(0, 3)
                                                       .bits(0, 1)
                                                       .bits(10, 8)
                                                       .finish()});
  {
    // A robot state with role 7 (no such role): x, y, theta, confidence, ball unknown, not fallen, role 7, no
    // task.
    RawPacket raw;
    raw.header(5, 3, 10, 1).bits(0, 3).bits(2048, 12).bits(1024, 11).bits(512, 10).bits(63, 6).bits(0, 1);
    raw.bits(0, 1).bits(7, 3).bits(0, 1);
    cases.push_back({"robot state role 7", raw.finish()});
    RawPacket ok;
    ok.header(5, 3, 10, 1).bits(0, 3).bits(2048, 12).bits(1024, 11).bits(512, 10).bits(63, 6).bits(0, 1);
    ok.bits(0, 1).bits(6, 3).bits(0, 1);
    const std::vector<std::uint8_t> okBytes = ok.finish();
    EXPECT_TRUE(decodeTeamPacket(okBytes).ok()) << "role 6 is valid: " << decodeTeamPacket(okBytes).detail;
  }
  {
    RawPacket raw;  // a robot state with the task flag set and task origin 0
    raw.header(5, 3, 10, 1).bits(0, 3).bits(2048, 12).bits(1024, 11).bits(512, 10).bits(63, 6).bits(0, 1);
    raw.bits(0, 1).bits(1, 3).bits(1, 1).task(0, 9);
    cases.push_back({"robot state task origin 0", raw.finish()});
  }
  for (const Case& c : cases) {
    const TeamPacketResult r = decodeTeamPacket(c.bytes);
    EXPECT_EQ(r.error, TeamPacketError::Malformed) << c.what << " (" << teamPacketErrorName(r.error) << ")";
    EXPECT_FALSE(r.detail.empty()) << c.what;
    EXPECT_EQ(r.packet.count, 0) << c.what << ": a rejected packet carries no messages";
  }
}

// A NaN is a missing cost whatever its payload: the decoder accepts it, and because the accepted
// bytes are the packet, encoding what was decoded must give them back.
TEST(TeamMessage, AnyNaNCostReencodesToTheBytesItCameIn) {
  for (std::uint16_t half : {0x7E00, 0x7C01, 0x7D55, 0xFFFF, 0xFC01, 0x7FFF}) {
    const std::vector<std::uint8_t> bytes = RawPacket()
                                                .header(5, 3, 10, 1)
                                                .bits(2, 3)
                                                .task(1, 2)
                                                .bits(3, 4)
                                                .bits(4, 5)
                                                .bits(1, 3)
                                                .bits(half, 16)
                                                .finish();
    const TeamPacketResult r = decodeTeamPacket(bytes);
    ASSERT_TRUE(r.ok()) << r.detail;
    EXPECT_TRUE(std::isnan(std::get<Bid>(r.packet.messages[0]).costs.value[0]));
    EXPECT_EQ(encode(r.packet), bytes) << std::hex << half;
  }
}

TEST(TeamMessage, EveryHalfFloatIncludingNaNsSurvivesFloatAndBack) {
  for (std::uint32_t h = 0; h < 0x10000; ++h)
    ASSERT_EQ(floatToHalf(halfToFloat(static_cast<std::uint16_t>(h))), h) << std::hex << h;
  // A float NaN whose payload is only in the low bits is still a NaN, not an infinity.
  const float lowPayload = std::bit_cast<float>(0x7F800001u);
  ASSERT_TRUE(std::isnan(lowPayload));
  EXPECT_TRUE(std::isnan(halfToFloat(floatToHalf(lowPayload))));
  EXPECT_EQ(floatToHalf(std::numeric_limits<float>::quiet_NaN()), 0x7E00);
  EXPECT_EQ(floatToHalf(-std::numeric_limits<float>::infinity()), 0xFC00);
}

TEST(TeamMessage, NamesOfKindsRolesAndErrors) {
  std::set<std::string> kinds;
  for (const TeamMessage& m : oneOfEach())
    kinds.insert(messageKindName(m));
  EXPECT_EQ(kinds.size(), 7u);
  EXPECT_STREQ(messageKindName(TeamMessage{Award{}}), "award");
  EXPECT_FALSE(isAllocationMessage(TeamMessage{RobotStateMessage{}}));
  for (const TeamMessage& m : oneOfEach()) {
    EXPECT_EQ(isAllocationMessage(m), !std::holds_alternative<RobotStateMessage>(m)) << messageKindName(m);
  }
  std::set<std::string> errors;
  for (int e = 0; e < static_cast<int>(TeamPacketError::kCount); ++e) {
    const std::string name = teamPacketErrorName(static_cast<TeamPacketError>(e));
    EXPECT_NE(name, "?") << e;
    errors.insert(name);
  }
  EXPECT_EQ(errors.size(), static_cast<std::size_t>(TeamPacketError::kCount));
  std::set<std::string> roles;
  for (int r = 0; r <= static_cast<int>(Role::Other); ++r)
    roles.insert(roleName(static_cast<Role>(r)));
  EXPECT_EQ(roles.size(), 7u);
  EXPECT_EQ(roles.count("?"), 0u);
}

// The fuzzer's seeds (tests/fuzz/corpus/team_message) in the current format, each what its name says: a
// format change that left them behind would start the fuzzer from packets refused at the version field.
std::map<std::string, std::vector<std::uint8_t>> teamMessageFuzzSeeds() {
  std::map<std::string, std::vector<std::uint8_t>> seeds;
  TeamPacket every = packetOf({});
  for (const TeamMessage& m : oneOfEach())
    EXPECT_TRUE(every.add(m));
  TeamPacket fifteen = packetOf({});
  for (std::size_t i = 0; i < kMaxMessagesPerPacket; ++i)
    EXPECT_TRUE(fifteen.add(Completion{{4, static_cast<std::uint8_t>(i)}, 1, i % 2 == 0}));
  TeamPacket largest = packetOf({});
  while (largest.add(bidWith({1, 2, 3, 4, 5, 6, 7}))) {
  }
  seeds["empty"] = encode(packetOf({}));
  seeds["state"] = encode(packetOf({fullState()}));
  seeds["every_kind"] = encode(every);
  seeds["fifteen"] = encode(fifteen);
  seeds["largest"] = encode(largest);
  std::vector<std::uint8_t> body = seeds["every_kind"];
  body.resize(body.size() - 2);
  body.push_back(0x80);  // a byte after the padding, under a valid checksum
  seeds["trailing"] = RawPacket::withCrc(body);
  seeds["bad_crc"] = seeds["every_kind"];
  seeds["bad_crc"].back() ^= 0xFF;
  seeds["bad_magic"] = seeds["state"];
  seeds["bad_magic"][0] = 0x5C;
  seeds["bad_version"] = seeds["state"];
  seeds["bad_version"][1] = 0x1F;  // the magic's last nibble, then version 15
  seeds["bad_version"] = recrc(seeds["bad_version"]);
  seeds["short"].assign(seeds["state"].begin(), seeds["state"].begin() + 8);
  return seeds;
}

TEST(TeamMessage, TheFuzzSeedsAreTheCurrentFormat) {
  const auto seeds = teamMessageFuzzSeeds();
  const std::map<std::string, TeamPacketError> expected = {{"empty", TeamPacketError::None},
                                                           {"state", TeamPacketError::None},
                                                           {"every_kind", TeamPacketError::None},
                                                           {"fifteen", TeamPacketError::None},
                                                           {"largest", TeamPacketError::None},
                                                           {"trailing", TeamPacketError::Malformed},
                                                           {"bad_crc", TeamPacketError::BadChecksum},
                                                           {"bad_magic", TeamPacketError::BadMagic},
                                                           {"bad_version", TeamPacketError::BadVersion},
                                                           {"short", TeamPacketError::TooShort}};
  const std::filesystem::path dir =
      std::filesystem::path(SPLKIT_TEST_DATA_DIR) / ".." / "fuzz" / "corpus" / "team_message";
  // SPLKIT_WRITE_FUZZ_SEEDS=1 writes them anew (after a format change).
  const bool write = std::getenv("SPLKIT_WRITE_FUZZ_SEEDS") != nullptr;
  for (const auto& [name, bytes] : seeds) {
    EXPECT_EQ(decodeTeamPacket(bytes).error, expected.at(name)) << name;
    const auto file = dir / (name + ".bin");
    if (write)
      std::ofstream(file, std::ios::binary)
          .write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
    std::ifstream in(file, std::ios::binary);
    const std::vector<std::uint8_t> stored((std::istreambuf_iterator<char>(in)),
                                           std::istreambuf_iterator<char>());
    EXPECT_EQ(stored, bytes) << file << " is not the current format: SPLKIT_WRITE_FUZZ_SEEDS=1 writes it";
  }
  EXPECT_EQ(seeds.size(), expected.size());
}

}  // namespace
}  // namespace splkit
