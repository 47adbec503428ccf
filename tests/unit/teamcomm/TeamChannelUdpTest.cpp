// Two robots' team channels over real UDP on loopback: the same code path as on the NAO's wifi, with
// the team port shared (SO_REUSEPORT) and broadcasts to 127.255.255.255.

#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include "teamcomm/TeamChannel.h"
#include "teamcomm/UdpNetwork.h"

using namespace splkit;

namespace {

// A team number whose port (10000 + number) no socket holds right now.
std::uint8_t freeTeamNumber() {
  for (int team = 200; team < 255; ++team) {
    const int fd = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(static_cast<std::uint16_t>(kTeamPortBase + team));
    const bool ok = ::bind(fd, reinterpret_cast<const sockaddr*>(&a), sizeof a) == 0;
    ::close(fd);
    if (ok) return static_cast<std::uint8_t>(team);
  }
  return 0;
}

}  // namespace

TEST(TeamChannelOverUdp, TwoRobotsExchangeStateAndAllocationMessagesOnLoopback) {
  const std::uint8_t team = freeTeamNumber();
  ASSERT_NE(team, 0) << "no free team port in 10200..10254";
  UdpOptions udp;
  udp.broadcastAddress = 0x7FFFFFFFu;  // 127.255.255.255
  UdpNetwork network(udp);
  const auto port = static_cast<std::uint16_t>(kTeamPortBase + team);
  auto socketA = network.open(port);
  auto socketB = network.open(port);
  TeamChannelOptions oa, ob;
  oa.teamNumber = ob.teamNumber = team;
  oa.playerNumber = 1;
  ob.playerNumber = 2;
  TeamChannel a(oa, *socketA, {network.broadcastAddress(), port});
  TeamChannel b(ob, *socketB, {network.broadcastAddress(), port});

  // INITIAL: not counted, one packet a second each.
  GameControlData game;
  game.state = GameState::Initial;
  game.teams[0].teamNumber = team;
  RobotStateMessage sa, sb;
  sa.x = 1.5;
  sb.x = -2.0;
  sa.ballKnown = sb.ballKnown = true;
  Award award;
  award.task = {1, 7};
  award.winner = 2;
  a.post(award, 0.0, 100.0);

  bool awardArrived = false;
  double t = 0.0;
  auto& ua = static_cast<UdpSocket&>(*socketA);
  auto& ub = static_cast<UdpSocket&>(*socketB);
  // Simulated time advances 0.25 s a step; the wall clock only bounds a broken test.
  for (int step = 0; step < 400 && !(awardArrived && a.teammates()[2].hasState && b.teammates()[1].hasState);
       ++step) {
    a.cycle(t, sa, &game, step == 0);
    for (const ReceivedMessage& m : b.cycle(t, sb, &game, step == 0)) {
      if (const auto* w = std::get_if<Award>(&m.message)) {
        EXPECT_EQ(m.player, 1);
        EXPECT_EQ(w->winner, 2);
        EXPECT_EQ(w->task, award.task);
        awardArrived = true;
      }
    }
    ua.waitReadable(20);
    ub.waitReadable(20);
    t += 0.25;
  }
  EXPECT_TRUE(awardArrived);
  ASSERT_TRUE(b.teammates()[1].hasState);
  ASSERT_TRUE(a.teammates()[2].hasState);
  EXPECT_NEAR(b.teammates()[1].state.x, 1.5, 0.003);
  EXPECT_NEAR(a.teammates()[2].state.x, -2.0, 0.003);
  // Each hears its own broadcast too (Linux loops it back) and drops it as its own.
  EXPECT_GT(a.receiver().rejected(TeamPacketError::Own), 0u);
  EXPECT_EQ(a.stats().sendFailures, 0u);
  EXPECT_EQ(a.governor().sentCounted(), 0u);  // INITIAL does not count
}
