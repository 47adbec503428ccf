#include "teamcomm/TeamChannel.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

#include "teamcomm/SimNetwork.h"

namespace splkit {
namespace {

constexpr std::uint8_t kTeam = 5;
constexpr std::uint16_t kTeamPort = kTeamPortBase + kTeam;
constexpr std::uint32_t kGameControllerAddress = 0x0A000064u;  // 10.0.0.100
constexpr double kCycle = 0.012;                               // the body cycle: one exchange per cycle

std::uint32_t robotAddress(int player) {
  return 0x0A000000u + 10u + static_cast<std::uint32_t>(player);
}
std::int64_t ns(double seconds) {
  return std::llround(seconds * 1e9);
}

RobotStateMessage stateOf(int player, double t) {
  RobotStateMessage s;
  s.x = -4.0 + player + 0.5 * std::sin(0.1 * t);
  s.y = 0.3 * player - 1.0;
  s.theta = 0.01 * t;
  s.poseConfidence = 0.8;
  s.ballKnown = player % 2 == 0;
  s.ballX = 1.0;
  s.ballY = -0.5;
  s.ballAge = 0.2;
  s.role = player == 1 ? Role::Goalkeeper : Role::Supporter;
  return s;
}

// ---------------------------------------------------------------------------------------------
// One channel at a time

struct Pair {
  explicit Pair(TeamChannelOptions o1 = {}, TeamChannelOptions o2 = {}) {
    o1.teamNumber = o2.teamNumber = kTeam;
    if (o1.playerNumber == 0) o1.playerNumber = 1;
    if (o2.playerNumber == 0) o2.playerNumber = 2;
    h1 = net.host(robotAddress(1));
    h2 = net.host(robotAddress(2));
    s1 = h1->open(kTeamPort);
    s2 = h2->open(kTeamPort);
    const Endpoint broadcast{net.broadcastAddress(), kTeamPort};
    c1 = std::make_unique<TeamChannel>(o1, *s1, broadcast);
    c2 = std::make_unique<TeamChannel>(o2, *s2, broadcast);
  }
  // Both cycle (without a GameController), then the network moves one cycle on.
  void step(double t) {
    in1 = c1->cycle(t, stateOf(1, t), nullptr, false);
    in2 = c2->cycle(t, stateOf(2, t), nullptr, false);
    net.exchange(ns(t + kCycle));
  }
  SimNetwork net;
  std::unique_ptr<DatagramNetwork> h1, h2;
  std::unique_ptr<DatagramSocket> s1, s2;
  std::unique_ptr<TeamChannel> c1, c2;
  std::vector<ReceivedMessage> in1, in2;
};

TEST(TeamChannel, OptionsValidateRejectsBadValues) {
  SimNetwork net;
  auto host = net.host(robotAddress(1));
  auto socket = host->open(kTeamPort);
  const Endpoint broadcast{net.broadcastAddress(), kTeamPort};
  TeamChannelOptions good;
  good.teamNumber = kTeam;
  good.playerNumber = 1;
  EXPECT_NO_THROW(good.validate());
  EXPECT_NO_THROW(TeamChannel(good, *socket, broadcast));
  auto expectThrow = [&](TeamChannelOptions o, const char* what) {
    try {
      o.validate();
      ADD_FAILURE() << what << " accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
    EXPECT_THROW(TeamChannel(o, *socket, broadcast), std::invalid_argument) << what;
  };
  TeamChannelOptions o = good;
  o.playerNumber = 0;
  expectThrow(o, "player number");
  o.playerNumber = 21;
  expectThrow(o, "player number");
  o = good;
  o.maxPending = 0;
  expectThrow(o, "max_pending");
  o.maxPending = 1025;
  expectThrow(o, "max_pending");
  o = good;
  o.budget.floor = -1;
  expectThrow(o, "floor");
  o = good;
  o.budget.teamSize = 0;
  expectThrow(o, "team_size");
}

TEST(TeamChannel, InboxHoldsTeammatesMessagesWithTheSendersNumber) {
  Pair p;
  p.c1->post(Award{{1, 7}, 2, 2}, 0.0, 5.0);
  p.step(0.0);  // channel 1 sends state + award at once (credit 1, allocation)
  EXPECT_EQ(p.c1->stats().packetsSent, 1u);
  EXPECT_EQ(p.c1->pending(), 0u);
  p.step(kCycle);
  ASSERT_EQ(p.in2.size(), 2u);
  EXPECT_EQ(p.in2[0].player, 1);
  EXPECT_EQ(p.in2[1].player, 1);
  EXPECT_DOUBLE_EQ(p.in2[0].time, kCycle);
  ASSERT_TRUE(std::holds_alternative<RobotStateMessage>(p.in2[0].message)) << "the state comes first";
  ASSERT_TRUE(std::holds_alternative<Award>(p.in2[1].message));
  EXPECT_EQ(std::get<Award>(p.in2[1].message), (Award{{1, 7}, 2, 2}));
  EXPECT_TRUE(p.in1.empty()) << "our own broadcast does not come back as a message";
  EXPECT_EQ(p.c1->receiver().rejected(TeamPacketError::Own), 1u);
  EXPECT_EQ(p.c2->stats().packetsReceived, 1u);
  EXPECT_EQ(p.c2->stats().messagesReceived[3], 1u);  // Award
  EXPECT_EQ(p.c2->stats().messagesReceived[0], 1u);  // RobotState
  EXPECT_EQ(p.c1->stats().messagesSent[3], 1u);

  const TeammateInfo& t = p.c2->teammates()[1];
  EXPECT_TRUE(t.heard);
  EXPECT_EQ(t.packets, 1u);
  EXPECT_DOUBLE_EQ(t.lastHeard, kCycle);
  ASSERT_TRUE(t.hasState);
  EXPECT_NEAR(t.state.x, stateOf(1, 0.0).x, 0.002);
  EXPECT_NEAR(t.state.y, stateOf(1, 0.0).y, 0.003);
  EXPECT_EQ(t.state.role, Role::Goalkeeper);
  EXPECT_DOUBLE_EQ(t.stateTime, kCycle);
  EXPECT_FALSE(p.c2->teammates()[3].heard);
  EXPECT_FALSE(p.c2->teammates()[2].heard) << "not ourselves";
  // The message was heard: both robots count it against the team's budget, once.
  EXPECT_EQ(p.c1->governor().budgetLeft(), 1199);
  EXPECT_EQ(p.c2->governor().budgetLeft(), 1199);
}

TEST(TeamChannel, TeammatesTableFollowsEveryPacket) {
  Pair p;
  double t = 0.0;
  for (int k = 0; k < 3; ++k) {
    p.c1->post(Completion{{1, static_cast<std::uint8_t>(k)}, 0, true}, t, t + 5.0);
    p.step(t);
    t += kCycle;
    for (int i = 0; i < 20; ++i, t += kCycle)
      p.step(t);  // 0.24 s: more than the 0.1 s between two packets
  }
  const TeammateInfo& info = p.c2->teammates()[1];
  EXPECT_EQ(info.packets, 3u);
  EXPECT_EQ(p.c1->stats().packetsSent, 3u);
  EXPECT_EQ(p.c2->receiver().last(1)->sequence, 2) << "sequence numbers count the packets from 0";
  EXPECT_NEAR(info.lastHeard, 2 * 21 * kCycle + kCycle, 1e-9);
  EXPECT_NEAR(info.stateTime, info.lastHeard, 1e-12);
}

TEST(TeamChannel, ExpiredMessagesAreDroppedUnsentAndCounted) {
  Pair p;
  p.c1->post(Award{{1, 1}, 0, 2}, 10.0, 1.0);  // due after it expires: never goes
  p.c1->post(Award{{1, 2}, 0, 2}, 5.0, 100.0);
  double t = 0.0;
  for (; t < 2.0; t += kCycle)
    p.step(t);
  EXPECT_EQ(p.c1->stats().pendingExpired, 1u);
  EXPECT_EQ(p.c1->pending(), 1u);
  EXPECT_EQ(p.c1->stats().packetsSent, 0u) << "nothing was due and routine waits for its credit";
  for (; t < 5.0 - 1e-9; t += kCycle)
    p.step(t);
  EXPECT_EQ(p.c1->stats().packetsSent, 0u) << "not before it is due";
  for (; t < 5.2; t += kCycle)
    p.step(t);
  EXPECT_EQ(p.c1->stats().packetsSent, 1u);
  EXPECT_EQ(p.c1->stats().messagesSent[3], 1u);
  EXPECT_EQ(p.c1->pending(), 0u);
  EXPECT_EQ(p.c1->stats().pendingExpired, 1u);
  // The award went alone (the one that expired never did): the teammate's last packet shows it.
  const auto& last = p.c2->receiver().last(1);
  ASSERT_TRUE(last.has_value());
  ASSERT_EQ(last->count, 2);
  EXPECT_EQ(std::get<Award>(last->messages[1]).task.serial, 2);
}

TEST(TeamChannel, MaxPendingDropsTheOldest) {
  TeamChannelOptions o;
  o.maxPending = 3;
  Pair p(o);
  for (std::uint8_t i = 0; i < 5; ++i)
    p.c1->post(Award{{1, i}, 0, 2}, 0.0, 10.0);
  EXPECT_EQ(p.c1->pending(), 3u);
  EXPECT_EQ(p.c1->stats().pendingDropped, 2u);
  p.step(0.0);
  p.step(kCycle);
  std::vector<int> serials;
  for (const ReceivedMessage& m : p.in2)
    if (const auto* a = std::get_if<Award>(&m.message)) serials.push_back(a->task.serial);
  EXPECT_EQ(serials, (std::vector<int>{2, 3, 4}));
}

TEST(TeamChannel, QueuedMessagesGoMostUrgentFirstAndWaitWhenTheyDoNotFit) {
  Pair p;
  Bid big;
  big.task = {1, 0};
  big.auctioneer = 3;
  big.costs.count = 7;
  for (std::uint8_t i = 0; i < 10; ++i) {
    big.task.serial = i;
    big.costs.value[0] = static_cast<float>(i);
    p.c1->post(big, 0.5 - 0.01 * i, 100.0);  // the later posted are more urgent
  }
  std::vector<int> order;
  for (double t = 0.0; t < 1.0; t += kCycle) {
    p.step(t);
    for (const ReceivedMessage& m : p.in2)
      if (const auto* b = std::get_if<Bid>(&m.message)) order.push_back(b->task.serial);
  }
  // State (48 or 79 bits) and six 7-cost bids fill a packet; the other four wait for the next one.
  EXPECT_EQ(order, (std::vector<int>{9, 8, 7, 6, 5, 4, 3, 2, 1, 0}));
  EXPECT_EQ(p.c1->stats().packetsSent, 2u);
  EXPECT_LE(p.c1->stats().maxPacketBytes, kTeamPacketMaxBytes);
  EXPECT_GT(p.c1->stats().maxPacketBytes, 110u);
  EXPECT_EQ(p.c1->stats().messagesSent[2], 10u);
}

TEST(TeamChannel, AMessageWithInvalidFieldsIsRefusedAtPostAndTheValidOnesStillGo) {
  Pair p;
  EXPECT_TRUE(p.c1->post(Award{{1, 1}, 0, 2}, 0.0, 10.0));
  EXPECT_FALSE(p.c1->post(Award{{1, 2}, 0, 0}, 0.0, 10.0));                       // winner 0: not a player
  EXPECT_FALSE(p.c1->post(Acknowledgement{{1, 2}, 0, std::nan("")}, 0.0, 10.0));  // NaN progress
  EXPECT_EQ(p.c1->stats().invalidDropped, 2u);
  EXPECT_EQ(p.c1->pending(), 1u);
  p.step(0.0);
  EXPECT_EQ(p.c1->stats().sendFailures, 0u);
  EXPECT_EQ(p.c1->pending(), 0u);
  EXPECT_EQ(p.c1->stats().packetsSent, 1u);
  EXPECT_EQ(p.c1->stats().messagesSent[3], 1u);  // the valid award
}

TEST(TeamChannel, AStateThatCannotBeEncodedIsLeftOutAndTheAllocationMessagesStillGo) {
  Pair p;
  EXPECT_TRUE(p.c1->post(Award{{1, 1}, 0, 2}, 0.0, 10.0));
  RobotStateMessage broken;
  broken.x = std::nan("");
  p.c1->cycle(0.0, broken, nullptr, false);
  EXPECT_EQ(p.c1->stats().packetsSent, 1u);
  EXPECT_EQ(p.c1->stats().invalidState, 1u);
  EXPECT_EQ(p.c1->stats().messagesSent[0], 0u);  // no state
  EXPECT_EQ(p.c1->stats().messagesSent[3], 1u);  // the award
  EXPECT_EQ(p.c1->stats().sendFailures, 0u);
}

// The GameController counts what teammates sent; a robot learns of packets it missed (lost or damaged
// on the way) from the gaps in a teammate's sequence numbers. Its own echo, duplicates and other teams'
// packets are not the team's to pay.
TEST(TeamChannel, TeammatesPacketsAreCountedBySequenceNumberIncludingThoseThatDidNotArrive) {
  Pair p;
  auto gc = p.net.host(kGameControllerAddress);
  auto injector = gc->open(kTeamPort);
  const Endpoint to{p.net.broadcastAddress(), kTeamPort};
  double t = 0.0;
  auto deliver = [&] {
    p.step(t);
    t += kCycle;
    p.step(t);
    t += kCycle;
  };
  auto send = [&](std::uint16_t sequence, std::uint8_t team = kTeam, bool damage = false) {
    TeamPacket packet;
    packet.teamNumber = team;
    packet.playerNumber = 4;
    packet.sequence = sequence;
    packet.add(stateOf(4, 0));
    std::array<std::uint8_t, kTeamPacketMaxBytes> bytes{};
    const std::size_t n = encodeTeamPacket(packet, bytes);
    std::vector<std::uint8_t> b(bytes.begin(), bytes.begin() + static_cast<std::ptrdiff_t>(n));
    if (damage) b[6] ^= 0x04;
    injector->send(b, to);
  };
  deliver();
  ASSERT_EQ(p.c2->governor().budgetLeft(), 1200);
  send(100);
  deliver();
  EXPECT_EQ(p.c2->governor().budgetLeft(), 1199) << "the first packet heard from a teammate counts one";
  send(101, kTeam, true);  // damaged on the air
  deliver();
  EXPECT_EQ(p.c2->receiver().rejected(TeamPacketError::BadChecksum), 1u);
  EXPECT_EQ(p.c2->governor().budgetLeft(), 1199) << "not known to be a teammate's yet";
  send(102);
  deliver();
  EXPECT_EQ(p.c2->governor().budgetLeft(), 1197) << "102 after 100: 101 was sent too";
  send(102, kTeam + 1);  // another team
  send(102);             // a duplicate
  deliver();
  EXPECT_EQ(p.c2->receiver().rejected(TeamPacketError::ForeignTeam), 1u);
  EXPECT_EQ(p.c2->receiver().rejected(TeamPacketError::Duplicate), 1u);
  EXPECT_EQ(p.c2->governor().budgetLeft(), 1197);
  send(110);  // 103..109 lost
  deliver();
  EXPECT_EQ(p.c2->governor().budgetLeft(), 1189);
  send(105);  // one of them, late: already paid
  deliver();
  EXPECT_EQ(p.c2->stats().packetsReceived, 4u);
  EXPECT_EQ(p.c2->governor().budgetLeft(), 1189);
  send(3);  // the teammate restarted: its sequence began again
  deliver();
  EXPECT_EQ(p.c2->governor().budgetLeft(), 1188);
  send(4);
  deliver();
  EXPECT_EQ(p.c2->governor().budgetLeft(), 1187);
  EXPECT_TRUE(p.c2->teammates()[4].heard);
  EXPECT_EQ(p.c2->teammates()[4].packets, 6u);
  // Our own echo costs nothing beyond our own packet.
  EXPECT_EQ(p.c1->governor().budgetLeft(), p.c2->governor().budgetLeft());
  EXPECT_EQ(p.c2->receiver().rejected(TeamPacketError::Own), 0u);
}

// ---------------------------------------------------------------------------------------------
// A whole game: 7 robots, a GameController that counts what it hears on the team port and reports
// the budget left at 2 Hz, and auctions during PLAYING. Simulated time only.

struct Phase {
  GameState state;
  bool firstHalf;
  double seconds;
};

const std::vector<Phase>& fullGame() {
  static const std::vector<Phase> phases{
      {GameState::Initial, true, 30},  {GameState::Standby, true, 20},   {GameState::Ready, true, 45},
      {GameState::Set, true, 10},      {GameState::Playing, true, 300},  {GameState::Ready, true, 30},
      {GameState::Set, true, 5},       {GameState::Playing, true, 300},  {GameState::Finished, true, 60},
      {GameState::Initial, false, 30}, {GameState::Standby, false, 10},  {GameState::Ready, false, 45},
      {GameState::Set, false, 10},     {GameState::Playing, false, 600}, {GameState::Finished, false, 60},
  };
  return phases;
}

struct GameOptions {
  bool gameController = true;
  LinkOptions link;
  std::uint64_t seed = 1;
  int startBudget = 1200;
  double auctionPeriod = 20.0;  // s of PLAYING between two auctions (0: none)
  // The controller counts every packet sent (as one wired to the access point does) instead of those
  // that reach its socket over the link.
  bool controllerHearsAll = false;
  // The bidder nearest the target wins (one robot wins most tasks) instead of winners in turn.
  bool nearestWins = false;
  double expiry = 1.0;  // s an award, acknowledgement or completion may wait before it is dropped
};

class TeamGame {
 public:
  explicit TeamGame(GameOptions o) : o_(o), net_(o.link, o.seed) {
    const Endpoint broadcast{net_.broadcastAddress(), kTeamPort};
    for (int p = 1; p <= 7; ++p) {
      Robot r;
      r.host = net_.host(robotAddress(p));
      r.socket = r.host->open(kTeamPort);
      TeamChannelOptions co;
      co.teamNumber = kTeam;
      co.playerNumber = static_cast<std::uint8_t>(p);
      r.channel = std::make_unique<TeamChannel>(co, *r.socket, broadcast);
      robots_.push_back(std::move(r));
    }
    gcHost_ = net_.host(kGameControllerAddress);
    gcSocket_ = gcHost_->open(kTeamPort);
    gc_.teams[0].teamNumber = kTeam;
    gc_.teams[1].teamNumber = 9;
    budget_ = o.startBudget;
    gc_.teams[0].messageBudget = static_cast<std::uint16_t>(budget_);
  }

  void run(const std::vector<Phase>& phases) {
    for (const Phase& ph : phases) {
      if (ph.firstHalf != (gc_.firstHalf != 0)) clock_ = 600.0;  // a new half
      gc_.firstHalf = ph.firstHalf ? 1 : 0;
      gc_.state = ph.state;
      const double end = now_ + ph.seconds;
      if (ph.state == GameState::Standby && budgetAtFirstStandby < 0) budgetAtFirstStandby = budget_;
      while (now_ < end - 1e-9) {
        step(ph.state == GameState::Playing);
        now_ += kCycle;
      }
    }
    // What is still in flight arrives (the controller is in the last state).
    for (int i = 0; i < 5; ++i) {
      net_.exchange(ns(now_));
      drainController();
      now_ += kCycle;
    }
  }

  // Measurements
  int counted = 0, uncounted = 0, budgetAtFirstStandby = -1;
  std::array<int, 10> windows{};  // packets counted in each 2-minute window of PLAYING clock
  std::array<int, 8> uncountedByPlayer{};
  std::vector<double> allocationDelays;  // post -> first teammate's receipt, s
  int auctions = 0, awards = 0, acknowledged = 0, completed = 0;
  int minimumBudget = 1200;
  std::array<int, 7> postedByKind{}, arrivedByKind{};  // allocation messages, and those a teammate got
  std::string kinds() const {
    std::string text;
    for (std::size_t k = 1; k < 7; ++k)
      text += std::to_string(arrivedByKind[k]) + "/" + std::to_string(postedByKind[k]) + " ";
    return text;
  }

  std::uint64_t robotsCounted() const {
    std::uint64_t n = 0;
    for (const Robot& r : robots_)
      n += r.channel->stats().packetsSentCounted;
    return n;
  }
  std::uint64_t robotsSent() const {
    std::uint64_t n = 0;
    for (const Robot& r : robots_)
      n += r.channel->stats().packetsSent;
    return n;
  }
  std::uint64_t expired() const {
    std::uint64_t n = 0;
    for (const Robot& r : robots_)
      n += r.channel->stats().pendingExpired + r.channel->stats().pendingDropped;
    return n;
  }
  const TeamChannel& channel(int player) const {
    return *robots_[static_cast<std::size_t>(player - 1)].channel;
  }
  double median() const { return quantile(0.5); }
  double quantile(double q) const {
    if (allocationDelays.empty()) return 1e9;
    std::vector<double> d = allocationDelays;
    std::sort(d.begin(), d.end());
    return d[static_cast<std::size_t>(q * static_cast<double>(d.size() - 1))];
  }

 private:
  struct Robot {
    std::unique_ptr<DatagramNetwork> host;
    std::unique_ptr<DatagramSocket> socket;
    std::unique_ptr<TeamChannel> channel;
    // The robot's own auction, if it runs one.
    bool auctioning = false;
    TaskId task;
    double bidsUntil = 0;
    std::vector<std::pair<int, float>> bids;
    std::uint8_t serial = 0;
    double completeAt = -1;
    TaskId held;
  };
  using Key = std::tuple<std::size_t, int, int, int>;  // kind, sender, task origin, task serial

  static TaskId taskOf(const TeamMessage& m) {
    return std::visit(
        [](const auto& x) -> TaskId {
          if constexpr (requires { x.task; }) {
            return x.task;
          } else {
            return TaskId{};
          }
        },
        m);
  }

  void post(int player, const TeamMessage& m, double expiresIn) {
    const TaskId t = taskOf(m);
    posted_[Key{m.index(), player, t.origin, t.serial}] = now_;
    ++postedByKind[m.index()];
    robots_[static_cast<std::size_t>(player - 1)].channel->post(m, now_, now_ + expiresIn);
  }

  void heard(int player) {
    if (budgetCounts(gc_.state)) {
      ++counted;
      --budget_;
      minimumBudget = std::min(minimumBudget, budget_);
      if (gc_.state == GameState::Playing) {
        const int w = std::clamp(static_cast<int>((600.0 - clock_) / 120.0), 0, 4);
        ++windows[static_cast<std::size_t>((gc_.firstHalf ? 0 : 5) + w)];
      }
    } else {
      ++uncounted;
      if (gc_.state == GameState::Initial && gc_.firstHalf)
        ++uncountedByPlayer[static_cast<std::size_t>(player % 8)];
    }
  }

  void drainController() {
    while (auto d = gcSocket_->receive()) {
      if (o_.controllerHearsAll) continue;
      const TeamPacketResult r = decodeTeamPacket(d->bytes);
      heard(r.ok() ? r.packet.playerNumber : 0);
    }
    if (!o_.controllerHearsAll) return;
    for (int p = 1; p <= 7; ++p) {
      const std::uint64_t sent = robots_[static_cast<std::size_t>(p - 1)].channel->stats().packetsSent;
      for (auto& seen = sentSeen_[static_cast<std::size_t>(p)]; seen < sent; ++seen)
        heard(p);
    }
  }

  void step(bool playing) {
    net_.exchange(ns(now_));
    drainController();
    bool fresh = false;
    if (now_ >= nextPublish_ - 1e-9) {
      gc_.teams[0].messageBudget = static_cast<std::uint16_t>(std::max(0, budget_));
      gc_.secsRemaining = static_cast<std::int16_t>(std::ceil(clock_));
      ++gc_.packetNumber;
      nextPublish_ += 0.5;
      fresh = true;
    }
    if (playing && o_.auctionPeriod > 0 && now_ >= nextAuction_) {
      Robot& a = robots_[static_cast<std::size_t>(auctions % 7)];
      const int player = auctions % 7 + 1;
      a.task = {static_cast<std::uint8_t>(player), a.serial++};
      a.auctioning = true;
      a.bidsUntil = now_ + 1.5;
      a.bids.clear();
      TaskAnnouncement ann;
      ann.task = a.task;
      ann.taskType = 1;
      ann.criteria = 3;
      ann.hasTarget = true;
      ann.targetX = 2.0;
      ann.targetY = 1.0;
      ann.biddingSeconds = 1.0;
      post(player, ann, 1.0);
      ++auctions;
      nextAuction_ = now_ + o_.auctionPeriod;
    }
    for (int p = 1; p <= 7; ++p) {
      Robot& r = robots_[static_cast<std::size_t>(p - 1)];
      const auto& inbox = r.channel->cycle(now_, stateOf(p, now_), o_.gameController ? &gc_ : nullptr, fresh);
      for (const ReceivedMessage& m : inbox) {
        if (isAllocationMessage(m.message)) {
          const TaskId t = taskOf(m.message);
          const auto it = posted_.find(Key{m.message.index(), m.player, t.origin, t.serial});
          if (it != posted_.end()) {
            allocationDelays.push_back(now_ - it->second);
            ++arrivedByKind[m.message.index()];
            posted_.erase(it);
          }
        }
        if (const auto* ann = std::get_if<TaskAnnouncement>(&m.message)) {
          Bid b;
          b.task = ann->task;
          b.round = ann->round;
          b.auctioneer = m.player;
          b.costs.count = 3;
          // Winners in turn: the bidder (p - origin + serial) mod 7 = 0 (or 1) wins; or the one nearest.
          const float turn = static_cast<float>((p - ann->task.origin + 7 + ann->task.serial) % 7);
          const float distance =
              static_cast<float>(std::hypot(stateOf(p, now_).x - 2.0, stateOf(p, now_).y - 1.0));
          b.costs.value = {o_.nearestWins ? distance : turn,
                           p == 3 ? std::numeric_limits<float>::quiet_NaN() : 0.5f * p, 1.0f};
          post(p, b, ann->biddingSeconds);
        } else if (const auto* bid = std::get_if<Bid>(&m.message)) {
          if (bid->auctioneer == p && r.auctioning && bid->task == r.task)
            r.bids.emplace_back(m.player, bid->costs.value[0]);
        } else if (const auto* aw = std::get_if<Award>(&m.message)) {
          if (aw->winner == p) {
            post(p, Acknowledgement{aw->task, aw->round, 0.0}, o_.expiry);
            r.held = aw->task;
            r.completeAt = now_ + 5.0;
            ++acknowledged;
          }
        } else if (std::holds_alternative<Completion>(m.message)) {
          ++completed;
        }
      }
      if (r.auctioning && now_ >= r.bidsUntil) {
        r.auctioning = false;
        if (!r.bids.empty()) {
          const auto best = std::min_element(
              r.bids.begin(), r.bids.end(), [](const auto& x, const auto& y) { return x.second < y.second; });
          post(p, Award{r.task, 0, static_cast<std::uint8_t>(best->first)}, o_.expiry);
          ++awards;
        }
      }
      if (r.completeAt >= 0 && now_ >= r.completeAt) {
        post(p, Completion{r.held, 0, true}, o_.expiry);
        r.completeAt = -1;
      }
    }
    if (gc_.state == GameState::Playing) clock_ = std::max(0.0, clock_ - kCycle);
  }

  GameOptions o_;
  SimNetwork net_;
  std::vector<Robot> robots_;
  std::unique_ptr<DatagramNetwork> gcHost_;
  std::unique_ptr<DatagramSocket> gcSocket_;
  GameControlData gc_;
  int budget_ = 1200;
  double now_ = 0.0, clock_ = 600.0, nextPublish_ = 0.0, nextAuction_ = 0.0;
  std::map<Key, double> posted_;
  std::array<std::uint64_t, 8> sentSeen_{};
};

TEST(TeamChannel, AWholeGameSpendsTheBudgetEvenlyAndNeverExceedsIt) {
  TeamGame game(GameOptions{});
  game.run(fullGame());

  EXPECT_LE(game.counted, 1200) << "over the budget: the team's score would be 0";
  EXPECT_GT(game.counted, 1000) << "the budget is used, not wasted";
  EXPECT_GE(game.minimumBudget, 0);
  EXPECT_NEAR(static_cast<double>(game.robotsCounted()), game.counted, 14.0)
      << "the robots' count of counted packets is the controller's (up to packets in flight at a state "
         "change)";

  // Spread over the game: every 2-minute window of PLAYING clock has packets, none far more than its share.
  int playing = 0;
  for (int w : game.windows)
    playing += w;
  const double share = playing / 10.0;
  for (std::size_t w = 0; w < game.windows.size(); ++w) {
    EXPECT_GT(game.windows[w], share / 3.0) << "window " << w;
    EXPECT_LT(game.windows[w], 3.0 * share) << "window " << w;
  }

  // INITIAL is not counted: the budget is untouched when STANDBY begins, and each robot talked at
  // the uncounted pace (one packet a second for 30 s).
  EXPECT_EQ(game.budgetAtFirstStandby, 1200);
  for (int p = 1; p <= 7; ++p) {
    EXPECT_GE(game.uncountedByPlayer[static_cast<std::size_t>(p)], 28) << p;
    EXPECT_LE(game.uncountedByPlayer[static_cast<std::size_t>(p)], 31) << p;
  }
  EXPECT_GT(game.uncounted, 7 * (30 + 60 + 30 + 60) * 9 / 10);

  // Allocation traffic goes at once although routine state is paced.
  EXPECT_GT(game.auctions, 40);
  EXPECT_EQ(game.awards, game.auctions) << "every auction got its bids";
  EXPECT_EQ(game.acknowledged, game.awards);
  EXPECT_GE(game.completed, 6 * (game.awards - 1)) << "every completion reached the other six";
  EXPECT_LT(game.median(), 1.0);
  EXPECT_LT(game.quantile(0.95), 1.0);
  EXPECT_EQ(game.expired(), 0u) << "no allocation message waited until it expired: " << game.kinds();

  RecordProperty("counted", game.counted);
  RecordProperty("robots_counted", static_cast<int>(game.robotsCounted()));
  RecordProperty("uncounted", game.uncounted);
  std::string windows;
  for (int w : game.windows)
    windows += std::to_string(w) + " ";
  RecordProperty("windows", windows);
  RecordProperty("auctions", game.auctions);
  RecordProperty("allocation_messages", static_cast<int>(game.allocationDelays.size()));
  RecordProperty("delay_median_ms", static_cast<int>(std::lround(game.median() * 1000)));
  RecordProperty("delay_p95_ms", static_cast<int>(std::lround(game.quantile(0.95) * 1000)));
  RecordProperty("delay_max_ms", static_cast<int>(std::lround(game.quantile(1.0) * 1000)));
}

TEST(TeamChannel, NothingCountedIsSentOnceTheBudgetIsAtTheFloor) {
  GameOptions o;
  o.startBudget = 14;  // = BudgetOptions::floor
  o.auctionPeriod = 10.0;
  TeamGame game(o);
  game.run({{GameState::Standby, true, 20}, {GameState::Playing, true, 120}});
  EXPECT_EQ(game.counted, 0);
  EXPECT_EQ(game.robotsCounted(), 0u);
  EXPECT_EQ(game.robotsSent(), 0u);
  EXPECT_GT(game.auctions, 10);
  EXPECT_GE(game.expired(), static_cast<std::uint64_t>(game.auctions)) << "the announcements expired unsent";
  // FINISHED is not counted: the robots talk again, at the uncounted pace.
  game.run({{GameState::Finished, true, 20}});
  EXPECT_EQ(game.counted, 0);
  EXPECT_GE(game.uncounted, 7 * 19);
  EXPECT_LE(game.uncounted, 7 * 21);
  EXPECT_EQ(game.channel(1).governor().sentCounted(), 0u);
  EXPECT_EQ(game.channel(1).governor().budgetLeft(), 14);
}

TEST(TeamChannel, AWholeGameWithoutAGameControllerStaysWithinTheGameBudget) {
  GameOptions o;
  o.gameController = false;
  TeamGame game(o);
  game.run(fullGame());
  // Without a controller every state counts for the robots; the controller socket counts all.
  const int all = game.counted + game.uncounted;
  EXPECT_LE(all, 1200);
  EXPECT_GT(all, 1000);
  EXPECT_EQ(static_cast<int>(game.robotsSent()), all);
  EXPECT_LT(game.median(), 1.0);
  RecordProperty("sent", all);
  RecordProperty("delay_median_ms", static_cast<int>(std::lround(game.median() * 1000)));
}

// Without a controller the robots only have their own count: a teammate's packets that were lost on
// the way must be counted too (from its sequence numbers), or the team overspends by the loss rate.
TEST(TeamChannel, AWholeGameWithoutAGameControllerOnALossyLinkStaysWithinTheGameBudget) {
  GameOptions o;
  o.gameController = false;
  o.controllerHearsAll = true;
  o.link.loss = 0.2;
  o.link.duplicate = 0.05;
  o.link.reorder = 0.05;
  o.link.corrupt = 0.05;
  o.link.jitter = 0.02;
  o.seed = 7;
  TeamGame game(o);
  game.run(fullGame());
  const int all = game.counted + game.uncounted;
  EXPECT_LE(all, 1200);
  EXPECT_GT(all, 1000);
  RecordProperty("sent", all);
}

// One robot wins nearly every task, so its allocation traffic alone is more than its share of the
// budget (bid, acknowledgement and completion for 6 auctions in 7). The governor holds every robot to
// its share plus a borrow of 2 credits, so some of that robot's messages wait past their expiry.
TEST(TeamChannel, ARobotThatWinsMostTasksIsHeldToItsShare) {
  GameOptions o;
  o.nearestWins = true;
  TeamGame game(o);
  game.run(fullGame());
  EXPECT_LE(game.counted, 1200);
  EXPECT_EQ(game.arrivedByKind[1], game.postedByKind[1]) << "announcements: " << game.kinds();
  EXPECT_EQ(game.arrivedByKind[2], game.postedByKind[2]) << "bids: " << game.kinds();
  // The winner's acknowledgements and completions: most, but not all, go out in time.
  EXPECT_GE(game.arrivedByKind[4] + game.arrivedByKind[5],
            (game.postedByKind[4] + game.postedByKind[5]) * 3 / 4)
      << game.kinds();
  RecordProperty("kinds_arrived_over_posted", game.kinds());
  RecordProperty("expired", static_cast<int>(game.expired()));
  RecordProperty("delay_max_ms", static_cast<int>(std::lround(game.quantile(1.0) * 1000)));
}

TEST(TeamChannel, AWholeGameOnALossyLinkStaysWithinTheBudgetTheControllerCounts) {
  GameOptions o;
  o.controllerHearsAll = true;
  o.link.loss = 0.2;
  o.link.jitter = 0.02;
  o.link.duplicate = 0.05;
  o.link.reorder = 0.05;
  o.link.corrupt = 0.02;
  o.seed = 99;
  TeamGame game(o);
  game.run(fullGame());
  EXPECT_LE(game.counted, 1200);
  EXPECT_GT(game.counted, 900);
  EXPECT_LT(game.median(), 1.0);
  RecordProperty("counted", game.counted);
  RecordProperty("robots_counted", static_cast<int>(game.robotsCounted()));
  RecordProperty("delay_median_ms", static_cast<int>(std::lround(game.median() * 1000)));
}

}  // namespace

TEST(TeamChannel, ARestartedTeammateIsHeardAtOnceAndItsNewSequenceCostsOnePacket) {
  TeamChannelOptions first;
  first.playerNumber = 1;
  first.firstSequence = 100;
  Pair p(first);
  double t = 0.0;
  for (; t < 30.0; t += kCycle)
    p.step(t);
  const std::uint64_t heardBefore = p.c2->teammates()[1].packets;
  ASSERT_GT(heardBefore, 0u);
  const int budgetBefore = p.c2->governor().budgetLeft();
  // Robot 1 reboots: a new channel on the same socket, with a new first sequence number.
  TeamChannelOptions again = first;
  again.teamNumber = kTeam;
  again.firstSequence = 5000;  // ahead of the old numbers: it must not count as 4900 lost packets
  p.c1 = std::make_unique<TeamChannel>(again, *p.s1, Endpoint{p.net.broadcastAddress(), kTeamPort});
  const std::uint64_t sentBefore = p.c1->stats().packetsSent;
  for (; t < 60.0; t += kCycle)
    p.step(t);
  const std::uint64_t sentAfter = p.c1->stats().packetsSent - sentBefore;
  ASSERT_GT(sentAfter, 0u);
  EXPECT_EQ(p.c2->teammates()[1].packets - heardBefore, sentAfter) << "every packet after the restart heard";
  EXPECT_EQ(p.c2->receiver().rejected(TeamPacketError::Duplicate), 0u);
  // The jump of the sequence number is paid as one packet.
  const int spent = budgetBefore - p.c2->governor().budgetLeft();
  EXPECT_LE(spent, static_cast<int>(sentAfter + p.c2->stats().packetsSentCounted + 2));
}

TEST(TeamChannel, WithNothingToSayNoPacketGoesOut) {
  Pair p;
  RobotStateMessage broken;
  broken.theta = std::nan("");
  for (double t = 0.0; t < 20.0; t += kCycle)
    p.c1->cycle(t, broken, nullptr, false);
  EXPECT_EQ(p.c1->stats().packetsSent, 0u);
  EXPECT_EQ(p.c1->governor().budgetLeft(), 1200);
}

}  // namespace splkit
