#pragma once

// One robot's end of the team channel, the logic the TeamComm module runs each cycle: receive and
// filter teammates' packets, keep the budget, and when the governor allows, send one packet with the
// robot's state and as many queued allocation messages as fit (most urgent first). Plain and
// single-threaded; the transport is any DatagramSocket (UDP or the simulated network).

#include <array>
#include <cstdint>
#include <deque>
#include <optional>
#include <vector>

#include "teamcomm/BudgetGovernor.h"
#include "teamcomm/Datagram.h"
#include "teamcomm/TeamReceiver.h"

namespace splkit {

struct TeamChannelOptions {
  std::uint8_t teamNumber = 0;
  std::uint8_t playerNumber = 0;  // 1..20
  BudgetOptions budget;
  std::size_t maxPending = 32;  // queued allocation messages; the oldest goes when full
  // The first sequence number. Draw it anew at every start (TeamComm: from the clock on the robot,
  // from the identity in lockstep runs), so that teammates do not take a restarted robot's packets
  // for duplicates of its old ones.
  std::uint16_t firstSequence = 0;
  void validate() const;  // throws std::invalid_argument
};

struct ReceivedMessage {
  std::uint8_t player = 0;
  double time = 0.0;  // when it was received (our clock)
  TeamMessage message;
};

struct TeammateInfo {
  bool heard = false;
  double lastHeard = 0.0;
  std::uint64_t packets = 0;
  bool hasState = false;
  RobotStateMessage state;
  double stateTime = 0.0;  // when the state arrived
};

struct TeamChannelStats {
  std::uint64_t packetsSent = 0, packetsSentCounted = 0, sendFailures = 0;
  std::size_t maxPacketBytes = 0;
  std::uint64_t packetsReceived = 0, packetsRejected = 0;
  std::array<std::uint64_t, std::variant_size_v<TeamMessage>> messagesSent{}, messagesReceived{};
  std::uint64_t pendingDropped = 0, pendingExpired = 0;
  std::uint64_t invalidDropped = 0;  // allocation messages the encoder would refuse, refused at post()
  std::uint64_t invalidState = 0;    // packets sent without the robot's state, which was not encodable
  // From the time a queued message was due to the packet that carried it.
  std::uint64_t allocationSent = 0;
  double allocationDelaySum = 0.0, allocationDelayMax = 0.0;
  std::uint64_t allocationDelayedOver1s = 0;
};

class TeamChannel {
 public:
  TeamChannel(TeamChannelOptions options, DatagramSocket& socket, Endpoint broadcast);

  // Queues an allocation message: it goes in the next packet, which is sent as soon as the budget
  // allows once `due` has come (due <= now: at once). It is dropped unsent after `expires`.
  // False (counted in invalidDropped) for a message the encoder would refuse.
  bool post(const TeamMessage& message, double due, double expires);

  // One cycle. game: the last valid GameController packet, or nullptr; newGamePacket: it arrived
  // since the last cycle. Returns the messages received in this cycle.
  const std::vector<ReceivedMessage>& cycle(double now, const RobotStateMessage& self,
                                            const GameControlData* game, bool newGamePacket);

  const std::array<TeammateInfo, 21>& teammates() const { return teammates_; }
  const TeamChannelStats& stats() const { return stats_; }
  const BudgetGovernor& governor() const { return governor_; }
  const TeamReceiver& receiver() const { return receiver_; }
  std::size_t pending() const { return pending_.size(); }
  const std::string& lastSendError() const { return lastSendError_; }

 private:
  struct Pending {
    TeamMessage message;
    double due, expires;
    std::uint64_t order;
  };
  void receiveAll(double now);
  std::uint64_t sentSinceLastHeard(std::uint8_t player, std::uint16_t sequence);
  bool sendPacket(double now, const RobotStateMessage& self);

  TeamChannelOptions o_;
  DatagramSocket& socket_;
  Endpoint broadcast_;
  TeamReceiver receiver_;
  BudgetGovernor governor_;
  std::deque<Pending> pending_;
  std::uint64_t order_ = 0;
  std::uint16_t sequence_ = 0;
  std::vector<ReceivedMessage> inbox_;
  std::array<TeammateInfo, 21> teammates_{};
  // Each teammate's newest sequence number, to count the packets it sent that we did not hear.
  std::array<std::optional<std::uint16_t>, 21> newestSequence_{};
  TeamChannelStats stats_;
  std::string lastSendError_;
};

}  // namespace splkit
