#include "teamcomm/GameControllerCodec.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <stdexcept>
#include <vector>

using namespace splkit;

namespace {

// Bytes put at the offsets FACTS.md 5 gives, written out here on purpose instead of derived from the
// codec, so that a layout mistake in the codec cannot hide in the test as well.
struct Bytes {
  std::vector<std::uint8_t> b;
  explicit Bytes(std::size_t n) : b(n, 0) {}
  void u8(std::size_t at, std::uint8_t v) { b.at(at) = v; }
  void u16(std::size_t at, std::uint16_t v) {
    b.at(at) = static_cast<std::uint8_t>(v & 0xFF);
    b.at(at + 1) = static_cast<std::uint8_t>(v >> 8);
  }
  void chars(std::size_t at, const char* s) {
    for (std::size_t i = 0; s[i] != '\0'; ++i)
      b.at(at + i) = static_cast<std::uint8_t>(s[i]);
  }
  void raw(std::size_t at, std::initializer_list<std::uint8_t> v) {
    for (std::uint8_t x : v)
      b.at(at++) = x;
  }
  std::span<const std::uint8_t> span() const { return b; }
};

// RoboCupGameControlData v18: 0 header[4], 4 version, 5 packetNumber, 6 playersPerTeam,
// 7 competitionPhase, 8 competitionType, 9 gamePhase, 10 state, 11 setPlay, 12 firstHalf,
// 13 kickingTeam, 14 secsRemaining (int16), 16 secondaryTime (int16), 18 teams[0], 68 teams[1].
// TeamInfo: +0 teamNumber, +1 fieldPlayerColour, +2 goalkeeperColour, +3 goalkeeper, +4 score,
// +5 penaltyShot, +6 singleShots (uint16), +8 messageBudget (uint16), +10 players[20] x {penalty, secs}.
constexpr std::size_t kTeam0 = 18, kTeam1 = 68;

Bytes playingPacket() {
  Bytes p(118);
  p.chars(0, "RGme");
  p.u8(4, 18);
  p.u8(5, 42);  // packetNumber
  p.u8(6, 7);   // playersPerTeam
  p.u8(7, 1);   // competitionPhase: playoff
  p.u8(8, 0);   // competitionType
  p.u8(9, 0);   // gamePhase: normal
  p.u8(10, 3);  // state: PLAYING
  p.u8(11, 4);  // setPlay: kick-in
  p.u8(12, 0);  // second half
  p.u8(13, 12);
  p.raw(14, {0xFB, 0xFF});  // secsRemaining -5
  p.raw(16, {0x1B, 0x00});  // secondaryTime 27
  p.u8(kTeam0 + 0, 5);
  p.u8(kTeam0 + 1, 1);  // red
  p.u8(kTeam0 + 2, 3);  // black
  p.u8(kTeam0 + 3, 1);
  p.u8(kTeam0 + 4, 2);
  p.u8(kTeam0 + 5, 0);
  p.raw(kTeam0 + 6, {0x01, 0x02});  // singleShots 0x0201
  p.raw(kTeam0 + 8, {0x7E, 0x04});  // messageBudget 1150
  p.u8(kTeam0 + 10 + 2 * 2, 2);     // players[2]: pushing, 33 s
  p.u8(kTeam0 + 10 + 2 * 2 + 1, 33);
  p.u8(kTeam1 + 0, 12);
  p.u8(kTeam1 + 1, 0);   // blue
  p.u8(kTeam1 + 2, 7);   // purple
  p.u8(kTeam1 + 3, 20);  // goalkeeper number 20
  p.u8(kTeam1 + 4, 3);
  p.u8(kTeam1 + 5, 4);
  p.raw(kTeam1 + 6, {0xA5, 0x00});
  p.raw(kTeam1 + 8, {0x34, 0x12});  // messageBudget 0x1234
  p.u8(kTeam1 + 10 + 3 * 2, 14);    // players[3]: substitute
  p.u8(kTeam1 + 10 + 19 * 2, 15);   // players[19]: manual, 255 s
  p.u8(kTeam1 + 10 + 19 * 2 + 1, 255);
  return p;
}

// The same packet as content, filled by hand.
GameControlData playingData() {
  GameControlData d;
  d.version = 18;
  d.packetNumber = 42;
  d.playersPerTeam = 7;
  d.competitionPhase = 1;
  d.competitionType = 0;
  d.gamePhase = GamePhase::Normal;
  d.state = GameState::Playing;
  d.setPlay = SetPlay::KickIn;
  d.firstHalf = 0;
  d.kickingTeam = 12;
  d.secsRemaining = -5;
  d.secondaryTime = 27;
  TeamInfo& a = d.teams[0];
  a.teamNumber = 5, a.fieldPlayerColour = 1, a.goalkeeperColour = 3, a.goalkeeper = 1, a.score = 2;
  a.penaltyShot = 0, a.singleShots = 0x0201, a.messageBudget = 1150;
  a.players[2] = {Penalty::PlayerPushing, 33};
  TeamInfo& b = d.teams[1];
  b.teamNumber = 12, b.fieldPlayerColour = 0, b.goalkeeperColour = 7, b.goalkeeper = 20, b.score = 3;
  b.penaltyShot = 4, b.singleShots = 0xA5, b.messageBudget = 0x1234;
  b.players[3] = {Penalty::Substitute, 0};
  b.players[19] = {Penalty::Manual, 255};
  return d;
}

const GameControllerProtocol kSpl = GameControllerProtocol::make("spl", 18, 4);

void expectSameContent(const GameControlData& x, const GameControlData& y) {
  EXPECT_EQ(encodeGameControlData(x), encodeGameControlData(y));
}

// A valid packet with every field drawn from its legal range.
GameControlData randomValid(std::mt19937& rng) {
  auto pick = [&rng](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
  static constexpr std::uint8_t kPenalties[] = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 14, 15};
  GameControlData d;
  d.packetNumber = static_cast<std::uint8_t>(pick(0, 255));
  d.playersPerTeam = static_cast<std::uint8_t>(pick(0, 20));
  d.competitionPhase = static_cast<std::uint8_t>(pick(0, 1));
  d.competitionType = static_cast<std::uint8_t>(pick(0, 1));
  d.gamePhase = static_cast<GamePhase>(pick(0, 3));
  d.state = static_cast<GameState>(pick(0, 5));
  d.setPlay = static_cast<SetPlay>(pick(0, 5));
  d.firstHalf = static_cast<std::uint8_t>(pick(0, 1));
  d.secsRemaining = static_cast<std::int16_t>(pick(-32768, 32767));
  d.secondaryTime = static_cast<std::int16_t>(pick(-32768, 32767));
  // Two different team numbers; 255 is kickingTeam's "no team", never a team's.
  d.teams[0].teamNumber = static_cast<std::uint8_t>(pick(0, 254));
  d.teams[1].teamNumber = static_cast<std::uint8_t>((d.teams[0].teamNumber + pick(1, 254)) % 255);
  for (TeamInfo& t : d.teams) {
    t.fieldPlayerColour = static_cast<std::uint8_t>(pick(0, 9));
    t.goalkeeperColour = static_cast<std::uint8_t>(pick(0, 9));
    t.goalkeeper = static_cast<std::uint8_t>(pick(0, 20));
    t.score = static_cast<std::uint8_t>(pick(0, 255));
    t.penaltyShot = static_cast<std::uint8_t>(pick(0, 255));
    t.singleShots = static_cast<std::uint16_t>(pick(0, 65535));
    t.messageBudget = static_cast<std::uint16_t>(pick(0, 65535));
    for (RobotInfo& r : t.players) {
      r.penalty = static_cast<Penalty>(kPenalties[pick(0, 13)]);
      r.secsTillUnpenalised = static_cast<std::uint8_t>(pick(0, 255));
    }
  }
  const int k = pick(0, 2);
  d.kickingTeam = k == 2 ? kNoKickingTeam : d.teams[static_cast<std::size_t>(k)].teamNumber;
  return d;
}

}  // namespace

TEST(GameControllerCodec, ConstantsMatchTheProtocol) {
  EXPECT_EQ(kGameControlDataSize, 118u);
  EXPECT_EQ(kReturnDataSize, 32u);
  EXPECT_EQ(kGameControllerPort, 3838);
  EXPECT_EQ(kGameControllerReturnPort, 3939);
  EXPECT_EQ(playingPacket().b.size(), 118u);
}

TEST(GameControllerCodec, DecodesHandBuiltPacketFieldByField) {
  const Bytes p = playingPacket();
  const GcDecodeResult r = decodeGameControlData(p.span(), kSpl);
  ASSERT_TRUE(r.ok()) << r.detail;
  EXPECT_EQ(r.error, GcError::None);
  EXPECT_TRUE(r.detail.empty());
  const GameControlData& d = r.data;
  EXPECT_EQ(d.version, 18);
  EXPECT_EQ(d.packetNumber, 42);
  EXPECT_EQ(d.playersPerTeam, 7);
  EXPECT_EQ(d.competitionPhase, 1);
  EXPECT_EQ(d.competitionType, 0);
  EXPECT_EQ(d.gamePhase, GamePhase::Normal);
  EXPECT_EQ(d.state, GameState::Playing);
  EXPECT_EQ(d.setPlay, SetPlay::KickIn);
  EXPECT_EQ(d.firstHalf, 0);
  EXPECT_EQ(d.kickingTeam, 12);
  EXPECT_EQ(d.secsRemaining, -5);
  EXPECT_EQ(d.secondaryTime, 27);

  const TeamInfo& a = d.teams[0];
  EXPECT_EQ(a.teamNumber, 5);
  EXPECT_EQ(a.fieldPlayerColour, 1);
  EXPECT_EQ(a.goalkeeperColour, 3);
  EXPECT_EQ(a.goalkeeper, 1);
  EXPECT_EQ(a.score, 2);
  EXPECT_EQ(a.penaltyShot, 0);
  EXPECT_EQ(a.singleShots, 0x0201);
  EXPECT_EQ(a.messageBudget, 1150);
  for (std::size_t i = 0; i < kMaxPlayers; ++i) {
    EXPECT_EQ(a.players[i].penalty, i == 2 ? Penalty::PlayerPushing : Penalty::None) << i;
    EXPECT_EQ(a.players[i].secsTillUnpenalised, i == 2 ? 33 : 0) << i;
  }

  const TeamInfo& b = d.teams[1];
  EXPECT_EQ(b.teamNumber, 12);
  EXPECT_EQ(b.fieldPlayerColour, 0);
  EXPECT_EQ(b.goalkeeperColour, 7);
  EXPECT_EQ(b.goalkeeper, 20);
  EXPECT_EQ(b.score, 3);
  EXPECT_EQ(b.penaltyShot, 4);
  EXPECT_EQ(b.singleShots, 0xA5);
  EXPECT_EQ(b.messageBudget, 0x1234);
  EXPECT_EQ(b.players[3].penalty, Penalty::Substitute);
  EXPECT_EQ(b.players[19].penalty, Penalty::Manual);
  EXPECT_EQ(b.players[19].secsTillUnpenalised, 255);
  EXPECT_EQ(b.players[18].penalty, Penalty::None);
}

TEST(GameControllerCodec, SignedAndUnsignedWordsAreLittleEndian) {
  Bytes p = playingPacket();
  p.raw(14, {0x00, 0x80});          // secsRemaining INT16_MIN
  p.raw(16, {0xFF, 0x7F});          // secondaryTime INT16_MAX
  p.raw(kTeam0 + 8, {0xFF, 0xFF});  // messageBudget 65535
  p.raw(kTeam1 + 8, {0x00, 0x01});  // messageBudget 256, not 1
  const GcDecodeResult r = decodeGameControlData(p.span(), kSpl);
  ASSERT_TRUE(r.ok()) << r.detail;
  EXPECT_EQ(r.data.secsRemaining, -32768);
  EXPECT_EQ(r.data.secondaryTime, 32767);
  EXPECT_EQ(r.data.teams[0].messageBudget, 65535);
  EXPECT_EQ(r.data.teams[1].messageBudget, 256);
}

TEST(GameControllerCodec, EncoderWritesTheHandBuiltBytes) {
  const auto encoded = encodeGameControlData(playingData());
  const Bytes p = playingPacket();
  ASSERT_EQ(encoded.size(), p.b.size());
  for (std::size_t i = 0; i < encoded.size(); ++i)
    EXPECT_EQ(encoded[i], p.b[i]) << "byte " << i;
}

TEST(GameControllerCodec, EncoderWritesDefaultsAsVersion18) {
  const auto bytes = encodeGameControlData(GameControlData{});
  EXPECT_EQ(std::memcmp(bytes.data(), "RGme", 4), 0);
  EXPECT_EQ(bytes[4], 18);
  EXPECT_EQ(bytes[13], 255);   // no kicking team
  EXPECT_EQ(bytes[14], 0x58);  // 600 s
  EXPECT_EQ(bytes[15], 0x02);
  // The defaults leave both team numbers 0, which is no game; with two teams the defaults decode.
  const GcDecodeResult unnamed = decodeGameControlData(bytes, kSpl);
  EXPECT_EQ(unnamed.error, GcError::BadValue);
  GameControlData d;
  d.teams[0].teamNumber = 5;
  d.teams[1].teamNumber = 12;
  EXPECT_TRUE(decodeGameControlData(encodeGameControlData(d), kSpl).ok());
}

TEST(GameControllerCodec, RoundTripsRandomValidPackets) {
  std::mt19937 rng(18);
  for (int i = 0; i < 2000; ++i) {
    const GameControlData d = randomValid(rng);
    const auto bytes = encodeGameControlData(d);
    const GcDecodeResult r = decodeGameControlData(bytes, kSpl);
    ASSERT_TRUE(r.ok()) << "packet " << i << ": " << r.detail;
    ASSERT_EQ(encodeGameControlData(r.data), bytes) << "packet " << i;
    EXPECT_EQ(r.data.secsRemaining, d.secsRemaining);
    EXPECT_EQ(r.data.teams[1].players[19].penalty, d.teams[1].players[19].penalty);
  }
}

TEST(GameControllerCodec, RejectsWrongLengths) {
  const Bytes p = playingPacket();
  const GcDecodeResult shortByOne = decodeGameControlData(p.span().first(117), kSpl);
  EXPECT_EQ(shortByOne.error, GcError::TooShort);
  EXPECT_EQ(shortByOne.detail, "length 117 bytes, expected 118");
  EXPECT_FALSE(shortByOne.ok());

  std::vector<std::uint8_t> longer = p.b;
  longer.push_back(0);
  const GcDecodeResult longByOne = decodeGameControlData(longer, kSpl);
  EXPECT_EQ(longByOne.error, GcError::TooLong);
  EXPECT_EQ(longByOne.detail, "length 119 bytes, expected 118");

  const GcDecodeResult empty = decodeGameControlData({}, kSpl);
  EXPECT_EQ(empty.error, GcError::TooShort);
  EXPECT_EQ(empty.detail, "length 0 bytes, expected 118");

  // Every prefix, including the ones too short to hold a header, is rejected without reading past it.
  for (std::size_t n = 0; n < 118; ++n)
    EXPECT_EQ(decodeGameControlData(p.span().first(n), kSpl).error, GcError::TooShort) << n;
}

TEST(GameControllerCodec, LengthErrorsSayWhatTheBytesLookLike) {
  Bytes older(100);
  older.chars(0, "RGme");
  older.u8(4, 15);
  EXPECT_EQ(decodeGameControlData(older.span(), kSpl).detail,
            "length 100 bytes, expected 118 (a version 15 packet; only version 18 is decoded)");
  Bytes ret(32);
  ret.chars(0, "RGrt");
  ret.u8(4, 4);
  const GcDecodeResult r = decodeGameControlData(ret.span(), kSpl);
  EXPECT_EQ(r.error, GcError::TooShort);
  EXPECT_NE(r.detail.find("a return packet"), std::string::npos) << r.detail;
}

TEST(GameControllerCodec, RejectsWrongHeader) {
  Bytes p = playingPacket();
  p.chars(0, "RGmf");
  GcDecodeResult r = decodeGameControlData(p.span(), kSpl);
  EXPECT_EQ(r.error, GcError::BadHeader);
  EXPECT_EQ(r.detail, "header 'RGmf', expected 'RGme'");

  p.chars(0, "RGTD");  // GameController3's monitor header
  EXPECT_EQ(decodeGameControlData(p.span(), kSpl).error, GcError::BadHeader);

  p.raw(0, {0x00, 0xFF, 'm', '\''});
  r = decodeGameControlData(p.span(), kSpl);
  EXPECT_EQ(r.error, GcError::BadHeader);
  EXPECT_EQ(r.detail, "header '\\x00\\xffm\\x27', expected 'RGme'");
}

TEST(GameControllerCodec, RejectsOtherVersions) {
  for (std::uint8_t v : {17, 19, 0, 255}) {
    Bytes p = playingPacket();
    p.u8(4, v);
    const GcDecodeResult r = decodeGameControlData(p.span(), kSpl);
    EXPECT_EQ(r.error, GcError::BadVersion) << int(v);
    EXPECT_EQ(r.detail, "version " + std::to_string(v) + ", expected 18");
  }
}

TEST(GameControllerCodec, RejectsEveryKindOfBadValue) {
  struct Case {
    std::size_t offset;
    std::uint8_t value;
    const char* detail;
  };
  const Case cases[] = {
      {6, 21, "playersPerTeam = 21 is not a player count (0..20), byte 6"},
      {7, 2, "competitionPhase = 2 is not a competition phase (0..1), byte 7"},
      {8, 2, "competitionType = 2 is not a competition type (0..1), byte 8"},
      {9, 4, "gamePhase = 4 is not a game phase (0..3), byte 9"},
      {10, 6, "state = 6 is not a game state (0..5), byte 10"},
      {10, 255, "state = 255 is not a game state (0..5), byte 10"},
      {11, 6, "setPlay = 6 is not a set play (0..5), byte 11"},
      {12, 2, "firstHalf = 2 is not a flag (0..1), byte 12"},
      {13, 9, "kickingTeam = 9 is neither team (5, 12) nor 255, byte 13"},
      {kTeam0, 255, "teams[0].teamNumber = 255 is not a team number (0..254; 255 means no team), byte 18"},
      {kTeam0 + 1, 10, "teams[0].fieldPlayerColour = 10 is not a colour (0..9), byte 19"},
      {kTeam0 + 2, 200, "teams[0].goalkeeperColour = 200 is not a colour (0..9), byte 20"},
      {kTeam1 + 1, 10, "teams[1].fieldPlayerColour = 10 is not a colour (0..9), byte 69"},
      {kTeam1 + 2, 10, "teams[1].goalkeeperColour = 10 is not a colour (0..9), byte 70"},
      {kTeam0 + 3, 21, "teams[0].goalkeeper = 21 is not a player number or 0 (0..20), byte 21"},
      {kTeam1 + 3, 255, "teams[1].goalkeeper = 255 is not a player number or 0 (0..20), byte 71"},
      {kTeam1 + 10 + 3 * 2, 12,
       "teams[1].players[3].penalty = 12 is not a penalty (0..11, 14 or 15), byte 84"},
      {kTeam1 + 10 + 3 * 2, 13,
       "teams[1].players[3].penalty = 13 is not a penalty (0..11, 14 or 15), byte 84"},
      {kTeam0 + 10, 16, "teams[0].players[0].penalty = 16 is not a penalty (0..11, 14 or 15), byte 28"},
      {kTeam1 + 10 + 19 * 2, 255,
       "teams[1].players[19].penalty = 255 is not a penalty (0..11, 14 or 15), byte 116"},
  };
  for (const Case& c : cases) {
    Bytes p = playingPacket();
    p.u8(c.offset, c.value);
    const GcDecodeResult r = decodeGameControlData(p.span(), kSpl);
    EXPECT_EQ(r.error, GcError::BadValue) << c.detail;
    EXPECT_EQ(r.detail, c.detail);
    // A rejected packet yields no values: nothing of the bad packet leaks out.
    expectSameContent(r.data, GameControlData{});
  }
}

// Two teams with one number are not a game, and a robot of that team could not tell which side is its
// own; the packet is malformed whichever team kicks.
TEST(GameControllerCodec, RejectsTwoTeamsWithTheSameNumber) {
  for (const std::uint8_t kicking : {std::uint8_t{255}, std::uint8_t{5}}) {
    Bytes p = playingPacket();
    p.u8(13, kicking);
    p.u8(kTeam1, 5);
    const GcDecodeResult r = decodeGameControlData(p.span(), kSpl);
    EXPECT_EQ(r.error, GcError::BadValue);
    EXPECT_EQ(r.detail,
              "teams[1].teamNumber = 5 is also teams[0].teamNumber; the two teams need different numbers, "
              "byte 68");
  }
  Bytes zero = playingPacket();  // 0 is a team number (GameController3's test team), but once only
  zero.u8(13, 255);
  zero.u8(kTeam0, 0);
  zero.u8(kTeam1, 0);
  EXPECT_EQ(decodeGameControlData(zero.span(), kSpl).error, GcError::BadValue);
  zero.u8(kTeam1, 254);
  EXPECT_TRUE(decodeGameControlData(zero.span(), kSpl).ok());
}

TEST(GameControllerCodec, AcceptsTheEdgesOfEveryRange) {
  struct Case {
    std::size_t offset;
    std::uint8_t value;
  };
  const Case cases[] = {
      {6, 20},
      {6, 0},
      {9, 3},
      {10, 5},
      {11, 5},
      {13, 255},
      {13, 5},
      {kTeam0 + 1, 9},
      {kTeam1 + 2, 9},
      {kTeam0 + 3, 0},
      {kTeam0 + 3, 20},
      {kTeam0 + 10, 11},
      {kTeam0 + 10, 14},
      {kTeam0 + 10, 15},
      {kTeam1 + 10 + 19 * 2 + 1, 0},
  };
  for (const Case& c : cases) {
    Bytes p = playingPacket();
    p.u8(c.offset, c.value);
    const GcDecodeResult r = decodeGameControlData(p.span(), kSpl);
    EXPECT_TRUE(r.ok()) << "byte " << c.offset << " = " << int(c.value) << ": " << r.detail;
  }
}

TEST(GameControllerCodec, NamesTheFirstBadFieldAndCountsTheRest) {
  Bytes p = playingPacket();
  p.u8(10, 9);
  p.u8(kTeam0 + 1, 11);
  p.u8(kTeam1 + 10, 13);
  GcDecodeResult r = decodeGameControlData(p.span(), kSpl);
  EXPECT_EQ(r.error, GcError::BadValue);
  EXPECT_EQ(r.detail, "state = 9 is not a game state (0..5), byte 10 (and 2 more bad fields)");
  p = playingPacket();
  p.u8(kTeam0 + 3, 30);
  p.u8(kTeam1 + 3, 30);
  r = decodeGameControlData(p.span(), kSpl);
  EXPECT_EQ(r.detail,
            "teams[0].goalkeeper = 30 is not a player number or 0 (0..20), byte 21 (and 1 more bad field)");
}

// A corrupted packet has no checksum to give it away, so every single bit flip must be either a valid
// packet that re-encodes to exactly the flipped bytes, or a rejection with a reason; never a crash.
TEST(GameControllerCodec, EverySingleBitFlipIsDecodedFaithfullyOrRejected) {
  const Bytes good = playingPacket();
  int accepted = 0, rejected = 0;
  for (std::size_t byte = 0; byte < 118; ++byte) {
    for (int bit = 0; bit < 8; ++bit) {
      std::vector<std::uint8_t> p = good.b;
      p[byte] = static_cast<std::uint8_t>(p[byte] ^ (1u << bit));
      const GcDecodeResult r = decodeGameControlData(p, kSpl);
      if (r.ok()) {
        ++accepted;
        const auto again = encodeGameControlData(r.data);
        ASSERT_TRUE(std::equal(again.begin(), again.end(), p.begin())) << "byte " << byte << " bit " << bit;
      } else {
        ++rejected;
        EXPECT_FALSE(r.detail.empty());
      }
      // Where the flip lands decides the verdict.
      if (byte < 4) {
        EXPECT_EQ(r.error, GcError::BadHeader) << byte;
      } else if (byte == 4) {
        EXPECT_EQ(r.error, GcError::BadVersion) << bit;
      } else if (byte == 5 || (byte >= 14 && byte < 18)) {
        EXPECT_TRUE(r.ok()) << byte;  // packetNumber and the clocks take any value
      } else if (byte == 10 && bit >= 3) {
        EXPECT_EQ(r.error, GcError::BadValue) << "state bit " << bit;
      } else if (byte == 13) {
        EXPECT_EQ(r.error, GcError::BadValue) << "kickingTeam bit " << bit;
      }
    }
  }
  EXPECT_GT(accepted, 300);
  EXPECT_GT(rejected, 100);
}

TEST(GameControllerCodec, RandomCorruptionNeverCrashes) {
  std::mt19937 rng(3838);
  const Bytes good = playingPacket();
  std::uniform_int_distribution<int> byteDist(0, 255), lenDist(0, 140), posDist(0, 117), countDist(1, 8);
  int ok = 0;
  for (int i = 0; i < 20000; ++i) {
    std::vector<std::uint8_t> p = good.b;
    if (i % 10 == 0)
      p.resize(static_cast<std::size_t>(lenDist(rng)), static_cast<std::uint8_t>(byteDist(rng)));
    for (int k = countDist(rng); k > 0 && !p.empty(); --k)
      p[static_cast<std::size_t>(posDist(rng)) % p.size()] = static_cast<std::uint8_t>(byteDist(rng));
    const GcDecodeResult r = decodeGameControlData(p, kSpl);
    if (r.ok()) {
      ++ok;
      ASSERT_EQ(p.size(), 118u);
      const auto again = encodeGameControlData(r.data);
      ASSERT_TRUE(std::equal(again.begin(), again.end(), p.begin()));
    } else {
      ASSERT_FALSE(r.detail.empty());
      ASSERT_NE(r.error, GcError::None);
      ASSERT_NE(r.error, GcError::ForeignTeam);
    }
  }
  EXPECT_GT(ok, 0);
}

TEST(GameControllerCodec, ProtocolMakeAcceptsOnlySpl18) {
  const GameControllerProtocol p = GameControllerProtocol::make("spl", 18, 4);
  EXPECT_EQ(p.league, "spl");
  EXPECT_EQ(p.version, 18);
  EXPECT_EQ(p.returnVersion, 4);

  auto message = [](const std::string& league, int version, int returnVersion) -> std::string {
    try {
      GameControllerProtocol::make(league, version, returnVersion);
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "";
  };
  const std::string hsl = message("hsl", 18, 4);
  EXPECT_NE(hsl.find("league 'hsl' is not supported"), std::string::npos) << hsl;
  EXPECT_NE(hsl.find("'spl'"), std::string::npos) << hsl;
  EXPECT_NE(hsl.find("2026 Humanoid Soccer League"), std::string::npos) << hsl;
  EXPECT_NE(hsl.find("not guessed"), std::string::npos) << hsl;
  const std::string v17 = message("spl", 17, 4);
  EXPECT_NE(v17.find("version 17 is not supported"), std::string::npos) << v17;
  EXPECT_NE(v17.find("version 18"), std::string::npos) << v17;
  const std::string r3 = message("spl", 18, 3);
  EXPECT_NE(r3.find("return version 3 is not supported"), std::string::npos) << r3;
  EXPECT_FALSE(message("SPL", 18, 4).empty());
}

TEST(GameControllerCodec, AHandEditedProtocolIsRefusedNotMisread) {
  GameControllerProtocol p;
  p.version = 17;
  Bytes packet = playingPacket();
  packet.u8(4, 17);
  const GcDecodeResult r = decodeGameControlData(packet.span(), p);
  EXPECT_EQ(r.error, GcError::BadVersion);
  EXPECT_NE(r.detail.find("not supported"), std::string::npos) << r.detail;
  EXPECT_EQ(decodeReturnData(std::vector<std::uint8_t>(32), p).error, GcError::BadVersion);
}

TEST(GameControllerCodec, ErrorNamesAreStable) {
  EXPECT_STREQ(gcErrorName(GcError::None), "none");
  EXPECT_STREQ(gcErrorName(GcError::TooShort), "too_short");
  EXPECT_STREQ(gcErrorName(GcError::TooLong), "too_long");
  EXPECT_STREQ(gcErrorName(GcError::BadHeader), "bad_header");
  EXPECT_STREQ(gcErrorName(GcError::BadVersion), "bad_version");
  EXPECT_STREQ(gcErrorName(GcError::ForeignTeam), "foreign_team");
  EXPECT_STREQ(gcErrorName(GcError::BadValue), "bad_value");
  EXPECT_STREQ(gcErrorName(GcError::kCount), "unknown");
}

TEST(GameControllerCodec, NameHelpers) {
  EXPECT_STREQ(gamePhaseName(GamePhase::PenaltyShootout), "PENALTYSHOOT");
  EXPECT_STREQ(penaltyName(Penalty::IllegalMotionInStandby), "ILLEGAL_MOTION_IN_STANDBY");
  EXPECT_STREQ(penaltyName(static_cast<Penalty>(12)), "?");
  EXPECT_STREQ(teamColourName(9), "gray");
  EXPECT_STREQ(teamColourName(10), "?");
  EXPECT_STREQ(competitionPhaseName(1), "PLAYOFF");
  EXPECT_STREQ(competitionTypeName(2), "?");
}

TEST(GameControllerReceiver, KeepsTheLastValidPacketAndCountsReasons) {
  GameControllerReceiver rx(12, kSpl);
  EXPECT_FALSE(rx.last().has_value());
  EXPECT_EQ(rx.ownTeamIndex(), -1);
  EXPECT_TRUE(rx.lastRejection().empty());

  const Bytes good = playingPacket();
  ASSERT_TRUE(rx.accept(good.span()));
  ASSERT_TRUE(rx.last().has_value());
  EXPECT_EQ(rx.last()->packetNumber, 42);
  EXPECT_EQ(rx.ownTeamIndex(), 1);
  EXPECT_EQ(rx.accepted(), 1u);

  Bytes bad = playingPacket();
  bad.u8(5, 43);
  bad.u8(10, 7);
  EXPECT_FALSE(rx.accept(bad.span()));
  EXPECT_FALSE(rx.accept(bad.span().first(117)));
  Bytes header = playingPacket();
  header.chars(0, "XGme");
  EXPECT_FALSE(rx.accept(header.span()));
  Bytes version = playingPacket();
  version.u8(4, 17);
  EXPECT_FALSE(rx.accept(version.span()));
  std::vector<std::uint8_t> longer = good.b;
  longer.push_back(1);
  EXPECT_FALSE(rx.accept(longer));
  Bytes foreign = playingPacket();
  foreign.u8(kTeam1, 13);
  foreign.u8(13, 255);
  EXPECT_FALSE(rx.accept(foreign.span()));
  EXPECT_EQ(rx.lastRejection(), "foreign_team: teams 5 and 13, not our team 12");

  // None of the rejected packets changed the state.
  ASSERT_TRUE(rx.last().has_value());
  EXPECT_EQ(rx.last()->packetNumber, 42);
  EXPECT_EQ(rx.last()->state, GameState::Playing);
  EXPECT_EQ(rx.ownTeamIndex(), 1);
  EXPECT_EQ(rx.accepted(), 1u);
  EXPECT_EQ(rx.rejected(GcError::BadValue), 1u);
  EXPECT_EQ(rx.rejected(GcError::TooShort), 1u);
  EXPECT_EQ(rx.rejected(GcError::TooLong), 1u);
  EXPECT_EQ(rx.rejected(GcError::BadHeader), 1u);
  EXPECT_EQ(rx.rejected(GcError::BadVersion), 1u);
  EXPECT_EQ(rx.rejected(GcError::ForeignTeam), 1u);
  EXPECT_EQ(rx.rejected(GcError::None), 0u);
  EXPECT_EQ(rx.rejected(GcError::kCount), 0u);
  EXPECT_EQ(rx.rejectedTotal(), 6u);

  EXPECT_FALSE(rx.accept(bad.span()));
  EXPECT_EQ(rx.lastRejection(), "bad_value: state = 7 is not a game state (0..5), byte 10");

  // A later valid packet replaces the state; our team may be on the other side after half time.
  Bytes swapped = playingPacket();
  swapped.u8(5, 44);
  swapped.u8(kTeam0, 12);
  swapped.u8(kTeam1, 5);
  ASSERT_TRUE(rx.accept(swapped.span()));
  EXPECT_EQ(rx.last()->packetNumber, 44);
  EXPECT_EQ(rx.ownTeamIndex(), 0);
  EXPECT_EQ(rx.accepted(), 2u);
}

TEST(GameControllerReceiver, DropsAndCountsAPacketWhoseTeamsShareOurNumber) {
  GameControllerReceiver rx(5, kSpl);
  ASSERT_TRUE(rx.accept(playingPacket().span()));
  Bytes same = playingPacket();
  same.u8(5, 43);
  same.u8(13, 255);
  same.u8(kTeam1, 5);
  EXPECT_FALSE(rx.accept(same.span()));
  EXPECT_EQ(rx.rejected(GcError::BadValue), 1u);
  EXPECT_EQ(rx.lastRejection(),
            "bad_value: teams[1].teamNumber = 5 is also teams[0].teamNumber; the two teams need different "
            "numbers, byte 68");
  EXPECT_EQ(rx.last()->packetNumber, 42);
  EXPECT_EQ(rx.ownTeamIndex(), 0);
}

TEST(GameControllerReceiver, TeamZeroAcceptsAnyTeams) {
  GameControllerReceiver rx(0, kSpl);
  Bytes p = playingPacket();
  p.u8(kTeam0, 77);
  p.u8(kTeam1, 78);
  p.u8(13, 78);
  EXPECT_TRUE(rx.accept(p.span()));
  EXPECT_EQ(rx.last()->teams[0].teamNumber, 77);
  EXPECT_EQ(rx.ownTeamIndex(), -1);
  EXPECT_EQ(rx.rejected(GcError::ForeignTeam), 0u);
}

TEST(GameControllerReceiver, ForeignTeamFirstPacketLeavesNoState) {
  GameControllerReceiver rx(99, kSpl);
  EXPECT_FALSE(rx.accept(playingPacket().span()));
  EXPECT_FALSE(rx.last().has_value());
  EXPECT_EQ(rx.ownTeamIndex(), -1);
  EXPECT_EQ(rx.rejected(GcError::ForeignTeam), 1u);
}

namespace {

// RoboCupGameControlReturnData v4: 0 header[4], 4 version, 5 playerNum, 6 teamNum, 7 fallen,
// 8 pose[3] (float), 20 ballAge (float), 24 ball[2] (float).
Bytes returnPacket() {
  Bytes p(32);
  p.chars(0, "RGrt");
  p.u8(4, 4);
  p.u8(5, 3);
  p.u8(6, 12);
  p.u8(7, 1);
  p.raw(8, {0x00, 0x90, 0xbb, 0x44});   // 1500.5 mm
  p.raw(12, {0x00, 0x40, 0x7a, 0xc3});  // -250.25 mm
  p.raw(16, {0x00, 0x00, 0xc0, 0x3f});  // 1.5 rad
  p.raw(20, {0x00, 0x00, 0x20, 0x40});  // 2.5 s
  p.raw(24, {0x00, 0x00, 0x96, 0x43});  // 300 mm
  p.raw(28, {0x00, 0x00, 0xf1, 0xc2});  // -120.5 mm
  return p;
}

GameControlReturnData returnData() {
  GameControlReturnData d;
  d.playerNum = 3;
  d.teamNum = 12;
  d.fallen = true;
  d.pose = {1500.5f, -250.25f, 1.5f};
  d.ballAge = 2.5f;
  d.ball = {300.0f, -120.5f};
  return d;
}

}  // namespace

TEST(GameControllerReturnData, DecodesHandBuiltPacket) {
  const GcReturnDecodeResult r = decodeReturnData(returnPacket().span(), kSpl);
  ASSERT_TRUE(r.ok()) << r.detail;
  EXPECT_EQ(r.data.playerNum, 3);
  EXPECT_EQ(r.data.teamNum, 12);
  EXPECT_TRUE(r.data.fallen);
  EXPECT_EQ(r.data.pose[0], 1500.5f);
  EXPECT_EQ(r.data.pose[1], -250.25f);
  EXPECT_EQ(r.data.pose[2], 1.5f);
  EXPECT_EQ(r.data.ballAge, 2.5f);
  EXPECT_EQ(r.data.ball[0], 300.0f);
  EXPECT_EQ(r.data.ball[1], -120.5f);
}

TEST(GameControllerReturnData, EncoderWritesTheHandBuiltBytes) {
  const auto bytes = encodeReturnData(returnData(), kSpl);
  const Bytes p = returnPacket();
  for (std::size_t i = 0; i < bytes.size(); ++i)
    EXPECT_EQ(bytes[i], p.b[i]) << "byte " << i;
  GameControlReturnData standing;
  standing.playerNum = 1;
  const auto s = encodeReturnData(standing, kSpl);
  EXPECT_EQ(s[7], 0);
  const std::uint8_t minusOne[] = {0x00, 0x00, 0x80, 0xbf};
  EXPECT_TRUE(std::equal(std::begin(minusOne), std::end(minusOne), s.begin() + 20));  // never seen
}

TEST(GameControllerReturnData, RoundTripsBitExactly) {
  std::mt19937 rng(3939);
  std::uniform_real_distribution<float> mm(-6000.0f, 6000.0f), rad(-3.2f, 3.2f), age(-1.0f, 600.0f);
  for (int i = 0; i < 1000; ++i) {
    GameControlReturnData d;
    d.playerNum = static_cast<std::uint8_t>(1 + i % 20);
    d.teamNum = static_cast<std::uint8_t>(i % 256);
    d.fallen = i % 3 == 0;
    d.pose = {mm(rng), mm(rng), rad(rng)};
    d.ballAge = age(rng);
    d.ball = {mm(rng), mm(rng)};
    if (i == 0) d.pose[0] = -0.0f;
    if (i == 1) d.ball[1] = std::numeric_limits<float>::denorm_min();
    if (i == 2) d.ballAge = std::numeric_limits<float>::max();
    const auto bytes = encodeReturnData(d, kSpl);
    const GcReturnDecodeResult r = decodeReturnData(bytes, kSpl);
    ASSERT_TRUE(r.ok()) << r.detail;
    ASSERT_EQ(encodeReturnData(r.data, kSpl), bytes);
    EXPECT_EQ(r.data.pose[2], d.pose[2]);
    EXPECT_EQ(std::signbit(r.data.pose[0]), std::signbit(d.pose[0]));
  }
}

TEST(GameControllerReturnData, RejectsBadPackets) {
  const Bytes good = returnPacket();
  EXPECT_EQ(decodeReturnData(good.span().first(31), kSpl).detail, "length 31 bytes, expected 32");
  EXPECT_EQ(decodeReturnData(good.span().first(31), kSpl).error, GcError::TooShort);
  std::vector<std::uint8_t> longer = good.b;
  longer.push_back(0);
  EXPECT_EQ(decodeReturnData(longer, kSpl).error, GcError::TooLong);
  EXPECT_EQ(decodeReturnData({}, kSpl).error, GcError::TooShort);

  auto withByte = [&good](std::size_t at, std::uint8_t v) {
    Bytes p = good;
    p.u8(at, v);
    return decodeReturnData(p.span(), kSpl);
  };
  GcReturnDecodeResult r = withByte(0, 'X');
  EXPECT_EQ(r.error, GcError::BadHeader);
  EXPECT_EQ(r.detail, "header 'XGrt', expected 'RGrt'");
  r = withByte(4, 3);
  EXPECT_EQ(r.error, GcError::BadVersion);
  EXPECT_EQ(r.detail, "version 3, expected 4");
  EXPECT_EQ(withByte(4, 5).error, GcError::BadVersion);
  r = withByte(5, 0);
  EXPECT_EQ(r.error, GcError::BadValue);
  EXPECT_EQ(r.detail, "playerNum = 0 is not a player number (1..20), byte 5");
  EXPECT_EQ(withByte(5, 21).error, GcError::BadValue);
  EXPECT_TRUE(withByte(5, 20).ok());
  r = withByte(7, 255);
  EXPECT_EQ(r.error, GcError::BadValue);
  EXPECT_EQ(r.detail, "fallen = 255 is not a flag (0..1), byte 7");
  EXPECT_TRUE(withByte(6, 0).ok());  // any team number

  Bytes nan = good;
  nan.raw(16, {0x00, 0x00, 0xc0, 0x7f});  // quiet NaN in pose[2]
  r = decodeReturnData(nan.span(), kSpl);
  EXPECT_EQ(r.error, GcError::BadValue);
  EXPECT_EQ(r.detail, "pose[2] = nan is not finite, byte 16");
  EXPECT_FALSE(r.data.fallen);  // a rejected packet yields no values
  Bytes inf = good;
  inf.raw(20, {0x00, 0x00, 0x80, 0xff});  // -inf ballAge
  inf.raw(28, {0x00, 0x00, 0x80, 0x7f});  // +inf ball[1]
  r = decodeReturnData(inf.span(), kSpl);
  EXPECT_EQ(r.detail, "ballAge = -inf is not finite, byte 20 (and 1 more non-finite float)");
  inf.u8(5, 0);
  r = decodeReturnData(inf.span(), kSpl);
  EXPECT_EQ(r.detail, "playerNum = 0 is not a player number (1..20), byte 5 (and 2 non-finite floats)");

  // A GameController data packet sent to the return port is not a return packet.
  r = decodeReturnData(playingPacket().span(), kSpl);
  EXPECT_EQ(r.error, GcError::TooLong);
  EXPECT_EQ(r.detail,
            "length 118 bytes, expected 32 (header 'RGme': GameController data, not a return packet)");
}

TEST(GameControllerReturnData, EverySingleBitFlipIsDecodedFaithfullyOrRejected) {
  const Bytes good = returnPacket();
  for (std::size_t byte = 0; byte < 32; ++byte) {
    for (int bit = 0; bit < 8; ++bit) {
      std::vector<std::uint8_t> p = good.b;
      p[byte] = static_cast<std::uint8_t>(p[byte] ^ (1u << bit));
      const GcReturnDecodeResult r = decodeReturnData(p, kSpl);
      if (r.ok()) {
        const auto again = encodeReturnData(r.data, kSpl);
        ASSERT_TRUE(std::equal(again.begin(), again.end(), p.begin())) << byte << " " << bit;
      } else {
        EXPECT_FALSE(r.detail.empty());
      }
      if (byte < 4) {
        EXPECT_EQ(r.error, GcError::BadHeader);
      } else if (byte == 4) {
        EXPECT_EQ(r.error, GcError::BadVersion);
      } else if (byte == 6) {
        EXPECT_TRUE(r.ok());  // any team number
      } else if (byte == 7 && bit == 0) {
        EXPECT_TRUE(r.ok() && !r.data.fallen);  // fallen 1 -> 0
      } else if (byte == 7) {
        EXPECT_EQ(r.error, GcError::BadValue);
      }
    }
  }
}

TEST(GameControllerReceiver, ADuplicatedOrLatePacketDoesNotOverwriteTheNewerOne) {
  GameControllerReceiver rx(12, kSpl);
  Bytes p42 = playingPacket();  // packet number 42
  ASSERT_TRUE(rx.accept(p42.span()));
  Bytes p43 = playingPacket();
  p43.u8(5, 43);
  p43.u16(kTeam1 + 8, 900);  // teams[1].messageBudget: the newer, lower budget
  ASSERT_TRUE(rx.accept(p43.span()));
  EXPECT_FALSE(rx.accept(p43.span())) << "the same packet again (a duplicate of the air)";
  EXPECT_FALSE(rx.accept(p42.span())) << "an older packet arriving late";
  EXPECT_EQ(rx.rejected(GcError::Stale), 2u);
  EXPECT_EQ(rx.last()->packetNumber, 43);
  EXPECT_EQ(rx.last()->teams[1].messageBudget, 900);
  EXPECT_NE(rx.lastRejection().find("stale"), std::string::npos);
  // The number wraps at 256; a controller that restarts at 0 is accepted.
  Bytes restarted = playingPacket();
  restarted.u8(5, 0);
  EXPECT_TRUE(rx.accept(restarted.span()));
}
