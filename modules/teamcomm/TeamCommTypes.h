#pragma once

// Memory values of team communication: what the TeamComm and GameController modules read and write.
//
//   teamcomm.self       RobotStateMessage  what this robot tells its team (world model, or the truth in sim)
//   teamcomm.outbox     TeamOutbox         allocation messages to send, written by the allocator each
//                                          cycle it has something to say (same thread as TeamComm)
//   teamcomm.inbox      TeamInbox          messages received in this cycle, with sender and time
//   teamcomm.teammates  Teammates          the last state of every teammate heard from
//   teamcomm.status     TeamCommStatus     counters and the budget as this robot sees it
//   gamecontroller.data GameControlData    the last valid GameController packet
//   gamecontroller.status GameControllerStatus

#include <string>
#include <vector>

#include "teamcomm/TeamChannel.h"
#include "teamcomm/TeamMessage.h"

namespace splkit {

struct OutgoingMessage {
  TeamMessage message;
  double dueIn = 0.0;      // s from now; 0: send as soon as the budget allows
  double expiresIn = 5.0;  // s from now; dropped unsent after that
  template <class V>
  void visit(V&& v) const {
    v("message", message), v("dueIn", dueIn), v("expiresIn", expiresIn);
  }
};

struct TeamOutbox {
  std::vector<OutgoingMessage> messages;
  template <class V>
  void visit(V&& v) const {
    v("messages", messages);
  }
};

struct InboxEntry {
  int player = 0;
  double time = 0.0;  // s, run clock
  TeamMessage message;
  template <class V>
  void visit(V&& v) const {
    v("player", player), v("time", time), v("message", message);
  }
};

struct TeamInbox {
  std::vector<InboxEntry> messages;
  template <class V>
  void visit(V&& v) const {
    v("messages", messages);
  }
};

struct TeammateEntry {
  int player = 0;
  double lastHeard = 0.0;  // s, run clock
  std::uint64_t packets = 0;
  bool hasState = false;
  RobotStateMessage state;
  template <class V>
  void visit(V&& v) const {
    v("player", player), v("lastHeard", lastHeard), v("packets", packets), v("hasState", hasState);
    v("state", state);
  }
};

struct Teammates {
  std::vector<TeammateEntry> robots;  // by player number, only those heard from
  template <class V>
  void visit(V&& v) const {
    v("robots", robots);
  }
};

struct TeamCommStatus {
  std::uint64_t packetsSent = 0, packetsSentCounted = 0, sendFailures = 0;
  std::uint64_t packetsReceived = 0, packetsRejected = 0;
  std::uint64_t maxPacketBytes = 0;
  std::uint64_t allocationMessagesSent = 0, pendingDropped = 0, pendingExpired = 0, pending = 0;
  std::uint64_t invalidDropped = 0, invalidState = 0;
  // From when a queued allocation message was due to the packet that carried it (s).
  double allocationDelayMean = 0.0, allocationDelayMax = 0.0;
  std::uint64_t allocationDelayedOver1s = 0;
  int budgetLeft = 0;
  double credit = 0.0, ratePerSecond = 0.0;
  bool counting = false;
  std::string lastRejection;
  template <class V>
  void visit(V&& v) const {
    v("packetsSent", packetsSent), v("packetsSentCounted", packetsSentCounted),
        v("sendFailures", sendFailures);
    v("packetsReceived", packetsReceived), v("packetsRejected", packetsRejected),
        v("maxPacketBytes", maxPacketBytes);
    v("allocationMessagesSent", allocationMessagesSent), v("pendingDropped", pendingDropped);
    v("pendingExpired", pendingExpired), v("pending", pending), v("budgetLeft", budgetLeft),
        v("credit", credit);
    v("ratePerSecond", ratePerSecond), v("counting", counting), v("lastRejection", lastRejection);
    v("invalidDropped", invalidDropped), v("invalidState", invalidState);
    v("allocationDelayMean", allocationDelayMean), v("allocationDelayMax", allocationDelayMax);
    v("allocationDelayedOver1s", allocationDelayedOver1s);
  }
};

struct GameControllerStatus {
  std::uint64_t accepted = 0, rejected = 0, returnsSent = 0, returnFailures = 0;
  double lastPacketTime = -1.0;  // s, run clock; -1: never
  std::string lastRejection;
  template <class V>
  void visit(V&& v) const {
    v("accepted", accepted), v("rejected", rejected), v("returnsSent", returnsSent);
    v("returnFailures", returnFailures), v("lastPacketTime", lastPacketTime),
        v("lastRejection", lastRejection);
  }
};

}  // namespace splkit
