#include "teamcomm/TeamReceiver.h"

#include <gtest/gtest.h>

#include <array>
#include <vector>

namespace splkit {
namespace {

constexpr std::uint8_t kReceiverTeam = 12;
constexpr std::uint8_t kSelf = 2;

std::vector<std::uint8_t> packet(std::uint8_t player, std::uint16_t sequence,
                                 std::uint8_t team = kReceiverTeam, double x = 0.0) {
  TeamPacket p;
  p.teamNumber = team;
  p.playerNumber = player;
  p.sequence = sequence;
  RobotStateMessage s;
  s.x = x;
  p.add(s);
  std::array<std::uint8_t, kTeamPacketMaxBytes> out{};
  const std::size_t n = encodeTeamPacket(p, out);
  EXPECT_GT(n, 0u);
  return {out.begin(), out.begin() + static_cast<std::ptrdiff_t>(n)};
}

TEST(TeamReceiver, AcceptsTeammatesAndKeepsTheirLastPacket) {
  TeamReceiver rx(kReceiverTeam, kSelf);
  EXPECT_FALSE(rx.last(5).has_value());
  const auto p = rx.accept(packet(5, 100, kReceiverTeam, 1.5));
  ASSERT_TRUE(p.has_value());
  EXPECT_EQ(p->playerNumber, 5);
  EXPECT_EQ(p->sequence, 100);
  EXPECT_EQ(rx.accepted(), 1u);
  EXPECT_EQ(rx.rejectedTotal(), 0u);
  ASSERT_TRUE(rx.last(5).has_value());
  EXPECT_EQ(rx.last(5)->sequence, 100);
  EXPECT_NEAR(std::get<RobotStateMessage>(rx.last(5)->messages[0]).x, 1.5, 0.002);
  EXPECT_FALSE(rx.last(4).has_value());
  EXPECT_TRUE(rx.lastRejection().empty());
}

TEST(TeamReceiver, DropsItsOwnPacketsAndOtherTeams) {
  TeamReceiver rx(kReceiverTeam, kSelf);
  EXPECT_FALSE(rx.accept(packet(kSelf, 1)));
  EXPECT_EQ(rx.rejected(TeamPacketError::Own), 1u);
  EXPECT_NE(rx.lastRejection().find("own"), std::string::npos) << rx.lastRejection();
  EXPECT_FALSE(rx.last(kSelf).has_value());

  EXPECT_FALSE(rx.accept(packet(5, 1, kReceiverTeam + 1)));
  EXPECT_EQ(rx.rejected(TeamPacketError::ForeignTeam), 1u);
  EXPECT_NE(rx.lastRejection().find("foreign_team"), std::string::npos) << rx.lastRejection();
  EXPECT_NE(rx.lastRejection().find("13"), std::string::npos) << "names the foreign team";
  EXPECT_FALSE(rx.last(5).has_value());
  // The other team's sequence numbers did not touch our teammate's window.
  EXPECT_TRUE(rx.accept(packet(5, 1)));
  EXPECT_EQ(rx.accepted(), 1u);
  EXPECT_EQ(rx.rejectedTotal(), 2u);
}

TEST(TeamReceiver, RejectsDuplicatesInTheWindowAndAcceptsOutOfOrderOnce) {
  TeamReceiver rx(kReceiverTeam, kSelf);
  ASSERT_TRUE(rx.accept(packet(5, 100)));
  EXPECT_FALSE(rx.accept(packet(5, 100)));
  EXPECT_EQ(rx.rejected(TeamPacketError::Duplicate), 1u);
  EXPECT_NE(rx.lastRejection().find("duplicate"), std::string::npos);
  EXPECT_NE(rx.lastRejection().find("100"), std::string::npos);

  // Late arrivals inside the window are new once.
  for (std::uint16_t s : {99, 97, 37, 70}) {
    EXPECT_TRUE(rx.accept(packet(5, s))) << s;
    EXPECT_FALSE(rx.accept(packet(5, s))) << s;
  }
  // Newer ones move the window; the old ones stay remembered as long as they are in it.
  EXPECT_TRUE(rx.accept(packet(5, 103)));
  EXPECT_FALSE(rx.accept(packet(5, 100)));
  EXPECT_FALSE(rx.accept(packet(5, 99)));
  EXPECT_TRUE(rx.accept(packet(5, 101)));
  EXPECT_TRUE(rx.accept(packet(5, 102)));
  EXPECT_FALSE(rx.accept(packet(5, 102)));
  EXPECT_FALSE(rx.accept(packet(5, 103)));
  EXPECT_EQ(rx.accepted(), 8u);
  EXPECT_EQ(rx.rejected(TeamPacketError::Duplicate), 9u);

  // Windows are per sender: player 6 may use the same numbers.
  EXPECT_TRUE(rx.accept(packet(6, 100)));
  EXPECT_TRUE(rx.accept(packet(6, 103)));
}

TEST(TeamReceiver, EverySequenceOfAFullWindowIsAcceptedOnceInAnyOrder) {
  TeamReceiver rx(kReceiverTeam, kSelf);
  // 64 packets 1000..1063 arriving in a shuffled order (a fixed permutation: 37 is coprime to 64).
  ASSERT_TRUE(rx.accept(packet(9, 1063)));
  for (int k = 0; k < 64; ++k) {
    const auto s = static_cast<std::uint16_t>(1000 + (k * 37) % 64);
    const bool first = s != 1063;
    EXPECT_EQ(rx.accept(packet(9, s)).has_value(), first) << s;
  }
  for (std::uint16_t s = 1000; s < 1064; ++s)
    EXPECT_FALSE(rx.accept(packet(9, s))) << s;
  EXPECT_EQ(rx.accepted(), 64u);
  EXPECT_EQ(rx.rejected(TeamPacketError::Duplicate), 65u);
}

TEST(TeamReceiver, SequenceWrapsFrom65535To0) {
  TeamReceiver rx(kReceiverTeam, kSelf);
  ASSERT_TRUE(rx.accept(packet(4, 65534)));
  ASSERT_TRUE(rx.accept(packet(4, 65535)));
  EXPECT_TRUE(rx.accept(packet(4, 0))) << "0 follows 65535";
  EXPECT_TRUE(rx.accept(packet(4, 1)));
  EXPECT_FALSE(rx.accept(packet(4, 65535))) << "still in the window across the wrap";
  EXPECT_FALSE(rx.accept(packet(4, 0)));
  EXPECT_TRUE(rx.accept(packet(4, 65533))) << "late, but not seen before";
  EXPECT_EQ(rx.last(4)->sequence, 1) << "a late packet does not replace the newest";
  EXPECT_EQ(rx.rejected(TeamPacketError::Duplicate), 2u);
}

TEST(TeamReceiver, AcceptsASenderThatRestarted) {
  TeamReceiver rx(kReceiverTeam, kSelf);
  for (std::uint16_t s = 5000; s < 5010; ++s)
    ASSERT_TRUE(rx.accept(packet(7, s)));
  // The robot rebooted: its sequence began again at 0, far behind the window.
  EXPECT_TRUE(rx.accept(packet(7, 0)));
  EXPECT_TRUE(rx.accept(packet(7, 1)));
  EXPECT_FALSE(rx.accept(packet(7, 1)));
  EXPECT_TRUE(rx.accept(packet(7, 2)));
  EXPECT_EQ(rx.last(7)->sequence, 2);
  // Exactly 64 behind is outside the window (a restart); 63 behind is inside it.
  TeamReceiver edge(kReceiverTeam, kSelf);
  ASSERT_TRUE(edge.accept(packet(7, 200)));
  ASSERT_TRUE(edge.accept(packet(7, 137)));  // 63 behind: new, remembered
  EXPECT_FALSE(edge.accept(packet(7, 137)));
  EXPECT_TRUE(edge.accept(packet(7, 136)));  // 64 behind: taken as a restart
}

TEST(TeamReceiver, CountsEveryRejectionByReasonAndKeepsTheLastValidPacket) {
  TeamReceiver rx(kReceiverTeam, kSelf);
  ASSERT_TRUE(rx.accept(packet(3, 50, kReceiverTeam, 2.25)));
  std::vector<std::uint8_t> corrupt = packet(3, 51, kReceiverTeam, -4.0);
  corrupt[5] ^= 0x10;
  std::vector<std::uint8_t> badMagic = packet(3, 52);
  badMagic[0] = 0;
  std::vector<std::uint8_t> badVersion = packet(3, 53);
  badVersion[1] = 0x14;
  const std::vector<std::uint8_t> shortOne(4, 0x5B);
  const std::vector<std::uint8_t> longOne(200, 0);

  EXPECT_FALSE(rx.accept(corrupt));
  EXPECT_NE(rx.lastRejection().find("bad_checksum"), std::string::npos) << rx.lastRejection();
  EXPECT_FALSE(rx.accept(badMagic));
  EXPECT_NE(rx.lastRejection().find("bad_magic"), std::string::npos) << rx.lastRejection();
  EXPECT_FALSE(rx.accept(badVersion));
  EXPECT_FALSE(rx.accept(shortOne));
  EXPECT_NE(rx.lastRejection().find("too_short"), std::string::npos) << rx.lastRejection();
  EXPECT_FALSE(rx.accept(longOne));
  EXPECT_FALSE(rx.accept(packet(3, 50)));                     // duplicate
  EXPECT_FALSE(rx.accept(packet(3, 54, kReceiverTeam + 1)));  // foreign
  EXPECT_FALSE(rx.accept(packet(kSelf, 54)));                 // own
  EXPECT_FALSE(rx.accept({}));

  EXPECT_EQ(rx.rejected(TeamPacketError::BadChecksum), 1u);
  EXPECT_EQ(rx.rejected(TeamPacketError::BadMagic), 1u);
  EXPECT_EQ(rx.rejected(TeamPacketError::BadVersion), 1u);
  EXPECT_EQ(rx.rejected(TeamPacketError::TooShort), 2u);
  EXPECT_EQ(rx.rejected(TeamPacketError::TooLong), 1u);
  EXPECT_EQ(rx.rejected(TeamPacketError::Duplicate), 1u);
  EXPECT_EQ(rx.rejected(TeamPacketError::ForeignTeam), 1u);
  EXPECT_EQ(rx.rejected(TeamPacketError::Own), 1u);
  EXPECT_EQ(rx.rejected(TeamPacketError::Malformed), 0u);
  EXPECT_EQ(rx.rejectedTotal(), 9u);
  EXPECT_EQ(rx.accepted(), 1u);

  ASSERT_TRUE(rx.last(3).has_value());
  EXPECT_EQ(rx.last(3)->sequence, 50);
  EXPECT_NEAR(std::get<RobotStateMessage>(rx.last(3)->messages[0]).x, 2.25, 0.002);

  // The damaged sequence 51 was not remembered: the real one is accepted.
  EXPECT_TRUE(rx.accept(packet(3, 51)));
  EXPECT_EQ(rx.last(3)->sequence, 51);
}

TEST(TeamReceiver, LastIsSafeForEveryPlayerNumber) {
  TeamReceiver rx(kReceiverTeam, kSelf);
  ASSERT_TRUE(rx.accept(packet(20, 1)));
  ASSERT_TRUE(rx.accept(packet(1, 1)));
  EXPECT_FALSE(rx.last(0).has_value());
  EXPECT_FALSE(rx.last(21).has_value());
  EXPECT_FALSE(rx.last(255).has_value());
  EXPECT_TRUE(rx.last(20).has_value());
  EXPECT_TRUE(rx.last(1).has_value());
  for (int p = 2; p <= 19; ++p)
    EXPECT_FALSE(rx.last(static_cast<std::uint8_t>(p)).has_value()) << p;
}

}  // namespace
}  // namespace splkit
