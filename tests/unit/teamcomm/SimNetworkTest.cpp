#include "teamcomm/SimNetwork.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

#include "teamcomm/TeamMessage.h"

namespace splkit {
namespace {

constexpr std::int64_t kMs = 1'000'000;
constexpr std::uint16_t kPort = 10005;
constexpr std::uint32_t kA = 0x0A000001u;  // 10.0.0.1
constexpr std::uint32_t kB = 0x0A000002u;
constexpr std::uint32_t kC = 0x0A000003u;

std::vector<std::uint8_t> numbered(std::uint32_t n, std::size_t size = 20) {
  std::vector<std::uint8_t> b(size, 0xA5);
  std::memcpy(b.data(), &n, sizeof n);
  return b;
}
std::uint32_t numberOf(const Datagram& d) {
  std::uint32_t n = 0;
  std::memcpy(&n, d.bytes.data(), sizeof n);
  return n;
}

std::vector<Datagram> drain(DatagramSocket& s) {
  std::vector<Datagram> out;
  while (auto d = s.receive())
    out.push_back(std::move(*d));
  return out;
}

// A valid team packet, for the corruption test.
std::vector<std::uint8_t> teamPacket(std::uint16_t sequence) {
  TeamPacket p;
  p.teamNumber = 5;
  p.playerNumber = 1;
  p.sequence = sequence;
  RobotStateMessage s;
  s.x = 1.0;
  s.ballKnown = true;
  p.add(s);
  p.add(Award{{1, 2}, 3, 4});
  std::array<std::uint8_t, kTeamPacketMaxBytes> out{};
  const std::size_t n = encodeTeamPacket(p, out);
  return {out.begin(), out.begin() + static_cast<std::ptrdiff_t>(n)};
}

TEST(SimNetwork, BroadcastReachesEverySocketOnThePortIncludingTheSender) {
  SimNetwork net;
  auto a = net.host(kA), b = net.host(kB), c = net.host(kC);
  EXPECT_EQ(a->broadcastAddress(), net.broadcastAddress());
  auto sa = a->open(kPort), sb = b->open(kPort), sc = c->open(kPort);
  auto other = c->open(kPort + 1);  // another port: hears nothing
  ASSERT_TRUE(sa->send(numbered(7), {net.broadcastAddress(), kPort}));
  net.exchange(0);
  net.exchange(12 * kMs);
  for (DatagramSocket* s : {sa.get(), sb.get(), sc.get()}) {
    const auto got = drain(*s);
    ASSERT_EQ(got.size(), 1u);
    EXPECT_EQ(numberOf(got[0]), 7u);
    EXPECT_EQ(got[0].from, (Endpoint{kA, kPort}));
    EXPECT_EQ(got[0].bytes, numbered(7));
  }
  EXPECT_TRUE(drain(*other).empty());
  // 255.255.255.255 is a broadcast too.
  ASSERT_TRUE(sb->send(numbered(8), {kBroadcastAddress, kPort}));
  net.exchange(24 * kMs);
  net.exchange(36 * kMs);
  EXPECT_EQ(drain(*sa).size(), 1u);
  EXPECT_EQ(drain(*sb).size(), 1u);
  EXPECT_EQ(drain(*sc).size(), 1u);
  EXPECT_EQ(net.stats().sent, 2u);
  EXPECT_EQ(net.stats().delivered, 6u);
}

TEST(SimNetwork, UnicastReachesOnlyTheAddressedHost) {
  SimNetwork net;
  auto a = net.host(kA), b = net.host(kB), c = net.host(kC);
  auto sa = a->open(kPort), sb = b->open(kPort), sc = c->open(kPort);
  auto sb2 = b->open(3939);
  ASSERT_TRUE(sa->send(numbered(1), {kB, kPort}));
  ASSERT_TRUE(sa->send(numbered(2), {kB, 3939}));
  ASSERT_TRUE(sa->send(numbered(3), {0x0A000063u, kPort}));  // nobody there
  net.exchange(0);
  net.exchange(12 * kMs);
  const auto got = drain(*sb);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(numberOf(got[0]), 1u);
  const auto got2 = drain(*sb2);
  ASSERT_EQ(got2.size(), 1u);
  EXPECT_EQ(numberOf(got2[0]), 2u);
  EXPECT_TRUE(drain(*sa).empty());
  EXPECT_TRUE(drain(*sc).empty());
  EXPECT_EQ(net.stats().sent, 3u);
  EXPECT_EQ(net.stats().delivered, 2u);
}

TEST(SimNetwork, NothingArrivesBeforeExchangeNorBeforeItsDelay) {
  LinkOptions link;
  link.delay = 0.05;
  SimNetwork net(link);
  auto a = net.host(kA), b = net.host(kB);
  auto sa = a->open(kPort), sb = b->open(kPort);
  net.exchange(100 * kMs);
  ASSERT_TRUE(sa->send(numbered(1), {kB, kPort}));
  EXPECT_FALSE(sb->receive()) << "sending only queues";
  // Routed at the next exchange, as if it left at the previous one (100 ms): it arrives at 150 ms.
  net.exchange(112 * kMs);
  EXPECT_FALSE(sb->receive());
  net.exchange(149 * kMs);
  EXPECT_FALSE(sb->receive()) << "1 ms early";
  net.exchange(150 * kMs);
  const auto d = sb->receive();
  ASSERT_TRUE(d);
  EXPECT_EQ(numberOf(*d), 1u);
  EXPECT_FALSE(sb->receive());

  // With the default 2 ms it still waits for the exchange that routes it, and arrives there.
  SimNetwork fast;
  auto fa = fast.host(kA), fb = fast.host(kB);
  auto fsa = fa->open(kPort), fsb = fb->open(kPort);
  fast.exchange(0);
  ASSERT_TRUE(fsa->send(numbered(2), {kB, kPort}));
  EXPECT_FALSE(fsb->receive());
  fast.exchange(12 * kMs);
  EXPECT_TRUE(fsb->receive());
}

TEST(SimNetwork, JitterSpreadsArrivalsWithinItsRange) {
  LinkOptions link;
  link.delay = 0.010;
  link.jitter = 0.040;
  SimNetwork net(link, 3);
  auto a = net.host(kA), b = net.host(kB);
  auto sa = a->open(kPort), sb = b->open(kPort);
  for (std::uint32_t i = 0; i < 200; ++i)
    sa->send(numbered(i), {kB, kPort});
  net.exchange(0);
  std::vector<int> arrivalMs;
  for (std::int64_t t = 0; t <= 60; ++t) {
    net.exchange(t * kMs);
    for (std::size_t n = drain(*sb).size(); n > 0; --n)
      arrivalMs.push_back(static_cast<int>(t));
  }
  ASSERT_EQ(arrivalMs.size(), 200u);
  EXPECT_GE(*std::min_element(arrivalMs.begin(), arrivalMs.end()), 10);
  EXPECT_LE(*std::max_element(arrivalMs.begin(), arrivalMs.end()), 50);
  EXPECT_GT(std::count_if(arrivalMs.begin(), arrivalMs.end(), [](int t) { return t > 30; }), 50)
      << "jitter is spread, not a constant";
}

TEST(SimNetwork, LossRemovesAboutTheConfiguredFraction) {
  LinkOptions link;
  link.loss = 0.3;
  SimNetwork net(link, 42);
  auto a = net.host(kA), b = net.host(kB), c = net.host(kC);
  auto sa = a->open(kPort), sb = b->open(kPort), sc = c->open(kPort);
  constexpr int kCount = 10000;
  std::size_t atB = 0, atC = 0;
  for (int i = 0; i < kCount; ++i) {
    sa->send(numbered(static_cast<std::uint32_t>(i)), {net.broadcastAddress(), kPort});
    net.exchange(i * 12 * kMs);
    atB += drain(*sb).size();
    atC += drain(*sc).size();
    drain(*sa);
  }
  net.exchange(kCount * 12 * kMs);
  atB += drain(*sb).size();
  atC += drain(*sc).size();
  const double lostB = 1.0 - static_cast<double>(atB) / kCount;
  const double lostC = 1.0 - static_cast<double>(atC) / kCount;
  // The standard deviation is 0.0046: these bounds are 6 of them wide.
  EXPECT_NEAR(lostB, 0.3, 0.03);
  EXPECT_NEAR(lostC, 0.3, 0.03);
  EXPECT_NE(atB, atC) << "loss is per receiver";
  EXPECT_EQ(net.stats().sent, static_cast<std::uint64_t>(kCount));
  EXPECT_EQ(net.stats().lost + net.stats().delivered, 3u * kCount);
}

TEST(SimNetwork, DuplicatesArriveTwice) {
  LinkOptions link;
  link.duplicate = 1.0;
  SimNetwork net(link);
  auto a = net.host(kA), b = net.host(kB);
  auto sa = a->open(kPort), sb = b->open(kPort);
  for (std::uint32_t i = 0; i < 10; ++i)
    sa->send(numbered(i), {kB, kPort});
  net.exchange(0);
  net.exchange(10 * kMs);
  const auto got = drain(*sb);
  ASSERT_EQ(got.size(), 20u);
  for (std::uint32_t i = 0; i < 10; ++i)
    EXPECT_EQ(std::count_if(got.begin(), got.end(), [&](const Datagram& d) { return numberOf(d) == i; }), 2)
        << i;
  EXPECT_EQ(net.stats().duplicated, 10u);

  link.duplicate = 0.25;
  SimNetwork some(link, 9);
  auto ha = some.host(kA), hb = some.host(kB);
  auto ta = ha->open(kPort), tb = hb->open(kPort);
  std::size_t received = 0;
  for (std::uint32_t i = 0; i < 4000; ++i) {
    ta->send(numbered(i), {kB, kPort});
    some.exchange(static_cast<std::int64_t>(i) * 12 * kMs);
    received += drain(*tb).size();
  }
  some.exchange(4000 * 12 * kMs);
  received += drain(*tb).size();
  const double extra = static_cast<double>(received) / 4000.0 - 1.0;
  EXPECT_NEAR(extra, 0.25, 0.04);
}

TEST(SimNetwork, ReorderChangesTheOrderOfArrival) {
  LinkOptions link;
  link.reorder = 0.3;
  link.reorderDelay = 0.1;
  SimNetwork net(link, 5);
  auto a = net.host(kA), b = net.host(kB);
  auto sa = a->open(kPort), sb = b->open(kPort);
  std::vector<std::uint32_t> order;
  constexpr std::uint32_t kCount = 300;
  for (std::uint32_t i = 0; i < kCount + 20; ++i) {
    if (i < kCount) sa->send(numbered(i), {kB, kPort});
    net.exchange(static_cast<std::int64_t>(i) * 12 * kMs);
    for (const Datagram& d : drain(*sb))
      order.push_back(numberOf(d));
  }
  ASSERT_EQ(order.size(), kCount) << "reordered, not lost";
  std::vector<std::uint32_t> sorted = order;
  std::sort(sorted.begin(), sorted.end());
  for (std::uint32_t i = 0; i < kCount; ++i)
    ASSERT_EQ(sorted[i], i) << "each exactly once";
  std::size_t inversions = 0;
  for (std::size_t i = 1; i < order.size(); ++i)
    inversions += order[i] < order[i - 1];
  EXPECT_GT(inversions, 20u);
  EXPECT_GT(net.stats().reordered, 60u);
  EXPECT_LT(net.stats().reordered, 120u);

  // Without reordering the order of arrival is the order of sending.
  SimNetwork straight(LinkOptions{}, 5);
  auto c = straight.host(kA), d = straight.host(kB);
  auto sc = c->open(kPort), sd = d->open(kPort);
  std::vector<std::uint32_t> same;
  for (std::uint32_t i = 0; i < 50; ++i) {
    sc->send(numbered(i), {kB, kPort});
    straight.exchange(static_cast<std::int64_t>(i) * 12 * kMs);
    for (const Datagram& g : drain(*sd))
      same.push_back(numberOf(g));
  }
  EXPECT_TRUE(std::is_sorted(same.begin(), same.end()));
}

TEST(SimNetwork, CorruptionChangesEveryCorruptedDatagramAndTheDecoderCatchesIt) {
  LinkOptions link;
  link.corrupt = 1.0;
  SimNetwork net(link, 77);
  auto a = net.host(kA), b = net.host(kB);
  auto sa = a->open(kPort), sb = b->open(kPort);
  constexpr int kCount = 5000;
  int changed = 0, shorter = 0, accepted = 0;
  for (int i = 0; i < kCount; ++i) {
    const std::vector<std::uint8_t> sent = teamPacket(static_cast<std::uint16_t>(i));
    sa->send(sent, {kB, kPort});
    net.exchange(static_cast<std::int64_t>(i) * 12 * kMs);
    net.exchange(static_cast<std::int64_t>(i) * 12 * kMs + 6 * kMs);
    const auto got = drain(*sb);
    ASSERT_EQ(got.size(), 1u);
    const std::vector<std::uint8_t>& bytes = got[0].bytes;
    if (bytes.size() < sent.size()) {
      ++shorter;
    } else {
      ASSERT_EQ(bytes.size(), sent.size()) << "corruption never makes a datagram longer";
      ASSERT_NE(bytes, sent) << "datagram " << i << " was counted corrupted but arrived intact";
      ++changed;
    }
    accepted += decodeTeamPacket(bytes).ok();
  }
  EXPECT_EQ(net.stats().corrupted, static_cast<std::uint64_t>(kCount));
  EXPECT_NEAR(static_cast<double>(shorter) / kCount, 0.25, 0.03);
  EXPECT_EQ(changed + shorter, kCount);
  // CRC-16 catches every error of up to 3 bits and nearly every cut: at most a handful pass.
  EXPECT_LE(accepted, kCount / 1000) << accepted << " corrupted packets decoded as valid";
  RecordProperty("corrupted_accepted", accepted);

  LinkOptions clean;
  SimNetwork none(clean, 77);
  auto c = none.host(kA), d = none.host(kB);
  auto sc = c->open(kPort), sd = d->open(kPort);
  for (int i = 0; i < 100; ++i)
    sc->send(teamPacket(static_cast<std::uint16_t>(i)), {kB, kPort});
  none.exchange(0);
  none.exchange(10 * kMs);
  const auto got = drain(*sd);
  ASSERT_EQ(got.size(), 100u);
  for (int i = 0; i < 100; ++i)
    EXPECT_EQ(got[static_cast<std::size_t>(i)].bytes, teamPacket(static_cast<std::uint16_t>(i)));
  EXPECT_EQ(none.stats().corrupted, 0u);
}

TEST(SimNetwork, SetLinkAppliesToOnePort) {
  LinkOptions lossy;
  lossy.loss = 1.0;
  SimNetwork net;
  net.setLink(3838, lossy);
  auto a = net.host(kA), b = net.host(kB);
  auto sa = a->open(kPort);
  auto gc = b->open(3838), team = b->open(kPort);
  for (std::uint32_t i = 0; i < 20; ++i) {
    sa->send(numbered(i), {kB, 3838});
    sa->send(numbered(i), {kB, kPort});
  }
  net.exchange(0);
  net.exchange(10 * kMs);
  EXPECT_TRUE(drain(*gc).empty());
  EXPECT_EQ(drain(*team).size(), 20u);
  EXPECT_EQ(net.stats().lost, 20u);

  LinkOptions slow;
  slow.delay = 1.0;
  net.setLink(kPort, slow);  // replaces the default for this port only
  sa->send(numbered(1), {kB, kPort});
  net.exchange(20 * kMs);
  net.exchange(500 * kMs);
  EXPECT_TRUE(drain(*team).empty());
  net.exchange(1020 * kMs);
  EXPECT_EQ(drain(*team).size(), 1u);
}

// Every delivery, in order: which socket got what, when.
std::vector<std::string> runLossyScenario(std::uint64_t seed) {
  LinkOptions link;
  link.loss = 0.2;
  link.delay = 0.003;
  link.jitter = 0.02;
  link.duplicate = 0.1;
  link.reorder = 0.1;
  link.corrupt = 0.1;
  SimNetwork net(link, seed);
  std::vector<std::unique_ptr<DatagramNetwork>> hosts;
  std::vector<std::unique_ptr<DatagramSocket>> sockets;
  for (std::uint32_t h = 0; h < 4; ++h) {
    hosts.push_back(net.host(kA + h));
    sockets.push_back(hosts.back()->open(kPort));
  }
  std::vector<std::string> log;
  for (std::uint32_t step = 0; step < 300; ++step) {
    sockets[step % 4]->send(teamPacket(static_cast<std::uint16_t>(step)), {net.broadcastAddress(), kPort});
    if (step % 7 == 0) sockets[(step + 1) % 4]->send(numbered(step), {kA + (step % 4), kPort});
    net.exchange(static_cast<std::int64_t>(step) * 12 * kMs);
    for (std::size_t s = 0; s < sockets.size(); ++s) {
      for (const Datagram& d : drain(*sockets[s])) {
        std::string line =
            std::to_string(step) + " " + std::to_string(s) + " " + formatIpv4(d.from.address) + " ";
        for (std::uint8_t byte : d.bytes)
          line += std::to_string(byte) + ",";
        log.push_back(std::move(line));
      }
    }
  }
  return log;
}

TEST(SimNetwork, TheSameSeedGivesTheSameDeliveriesBitForBit) {
  const auto first = runLossyScenario(1234);
  const auto second = runLossyScenario(1234);
  const auto other = runLossyScenario(1235);
  ASSERT_GT(first.size(), 500u);
  EXPECT_EQ(first, second);
  EXPECT_NE(first, other);
}

TEST(SimNetwork, OpeningAPortTwiceOnOneHostThrows) {
  SimNetwork net;
  auto a = net.host(kA), b = net.host(kB);
  auto s = a->open(kPort);
  try {
    auto again = a->open(kPort);
    ADD_FAILURE() << "opened twice";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(std::to_string(kPort)), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("10.0.0.1"), std::string::npos) << e.what();
  }
  // Another view of the same host is the same host.
  auto a2 = net.host(kA);
  EXPECT_THROW(a2->open(kPort), std::runtime_error);
  EXPECT_NO_THROW(b->open(kPort)) << "another host may";
  EXPECT_NO_THROW(a->open(kPort + 1)) << "another port may";
  s.reset();
  EXPECT_NO_THROW(a->open(kPort)) << "closed, so free again";
}

TEST(SimNetwork, AnUnreadInboxIsCappedAndTheOverflowCounted) {
  SimNetwork net;
  auto a = net.host(kA), b = net.host(kB);
  auto sa = a->open(kPort), sb = b->open(kPort);
  const std::size_t n = SimNetwork::kInboxLimit + 100;
  for (std::uint32_t i = 0; i < n; ++i)
    sa->send(numbered(i), {kB, kPort});
  net.exchange(0);
  net.exchange(10 * kMs);
  EXPECT_EQ(net.stats().overflowed, 100u);
  EXPECT_EQ(net.stats().delivered, SimNetwork::kInboxLimit);
  const auto got = drain(*sb);
  ASSERT_EQ(got.size(), SimNetwork::kInboxLimit);
  EXPECT_EQ(numberOf(got.front()), 0u) << "the oldest are kept, the newest dropped";
  EXPECT_EQ(numberOf(got.back()), SimNetwork::kInboxLimit - 1);
  // Once read, there is room again.
  sa->send(numbered(9999), {kB, kPort});
  net.exchange(20 * kMs);
  net.exchange(30 * kMs);
  ASSERT_EQ(drain(*sb).size(), 1u);
  EXPECT_EQ(net.stats().overflowed, 100u);
}

TEST(SimNetwork, ClosingSocketsWithDatagramsInFlightIsSafe) {
  LinkOptions link;
  link.delay = 0.1;
  SimNetwork net(link);
  auto a = net.host(kA), b = net.host(kB), c = net.host(kC);
  auto sa = a->open(kPort), sb = b->open(kPort), sc = c->open(kPort);
  for (std::uint32_t i = 0; i < 10; ++i)
    sa->send(numbered(i), {net.broadcastAddress(), kPort});
  net.exchange(0);  // now in flight to a, b and c
  sb.reset();       // the receiver goes away
  sc->send(numbered(100), {kB, kPort});
  net.exchange(50 * kMs);
  sa->send(numbered(200), {net.broadcastAddress(), kPort});
  sa.reset();  // the sender goes away with a queued datagram and some in flight to itself
  net.exchange(200 * kMs);
  net.exchange(400 * kMs);
  const auto got = drain(*sc);
  ASSERT_EQ(got.size(), 10u) << "c still gets what was in flight to it, not what a never routed";
  for (const Datagram& d : got)
    EXPECT_LT(numberOf(d), 10u);
  // A socket closed with unread datagrams in its inbox.
  {
    auto sd = b->open(kPort);
    sc->send(numbered(300), {kB, kPort});
    net.exchange(500 * kMs);
    net.exchange(700 * kMs);
  }
  net.exchange(800 * kMs);
  EXPECT_TRUE(drain(*sc).empty());
}

TEST(SimNetwork, LinkOptionsValidateNamesTheBadOption) {
  struct Case {
    const char* name;
    void (*change)(LinkOptions&);
  };
  const Case cases[] = {
      {"loss", [](LinkOptions& l) { l.loss = -0.1; }},
      {"loss", [](LinkOptions& l) { l.loss = 1.5; }},
      {"loss", [](LinkOptions& l) { l.loss = std::nan(""); }},
      {"duplicate", [](LinkOptions& l) { l.duplicate = 2.0; }},
      {"reorder", [](LinkOptions& l) { l.reorder = -1.0; }},
      {"corrupt", [](LinkOptions& l) { l.corrupt = 1.01; }},
      {"delay", [](LinkOptions& l) { l.delay = -0.001; }},
      {"delay", [](LinkOptions& l) { l.delay = 61.0; }},
      {"jitter", [](LinkOptions& l) { l.jitter = std::nan(""); }},
      {"reorder_delay", [](LinkOptions& l) { l.reorderDelay = -1.0; }},
  };
  EXPECT_NO_THROW(LinkOptions{}.validate());
  LinkOptions edge;
  edge.loss = 1.0;
  edge.duplicate = 0.0;
  edge.delay = 60.0;
  EXPECT_NO_THROW(edge.validate());
  for (const Case& c : cases) {
    LinkOptions l;
    c.change(l);
    try {
      l.validate();
      ADD_FAILURE() << c.name << " accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(c.name), std::string::npos) << e.what();
    }
    EXPECT_THROW(SimNetwork{l}, std::invalid_argument) << c.name;
    SimNetwork net;
    EXPECT_THROW(net.setLink(kPort, l), std::invalid_argument) << c.name;
  }
}

TEST(SimNetwork, RefusesADatagramLargerThanUdpAllows) {
  SimNetwork net;
  auto a = net.host(kA);
  auto s = a->open(kPort);
  const std::vector<std::uint8_t> huge(65508, 0);
  EXPECT_FALSE(s->send(huge, {kB, kPort}));
  EXPECT_FALSE(s->lastError().empty());
  EXPECT_TRUE(s->send(std::vector<std::uint8_t>(65507, 0), {kB, kPort}));
}

}  // namespace
}  // namespace splkit
