#pragma once

// The memory keys behaviour's modules publish, with their types: what the allocator and the scripted
// auction traffic say they did, for the scenarios' plots, event logs and summaries.

#include <cstdint>
#include <string>
#include <vector>

#include "framework/KeyName.h"

namespace splkit {

struct AllocationEventRecord {
  double time = 0;
  std::string kind;
  int origin = 0, serial = 0, round = 0, robot = 0;
  std::string detail;
  template <class V>
  void visit(V&& v) const {
    v("time", time), v("kind", kind), v("origin", origin), v("serial", serial), v("round", round);
    v("robot", robot), v("detail", detail);
  }
};

struct AllocationDecisionRecord {
  double time = 0;
  int origin = 0, serial = 0, round = 0, winner = 0;
  std::vector<int> bidders;
  std::vector<double> fitness;
  template <class V>
  void visit(V&& v) const {
    v("time", time), v("origin", origin), v("serial", serial), v("round", round), v("winner", winner);
    v("bidders", bidders), v("fitness", fitness);
  }
};

struct AllocationStatus {
  int player = 0;
  bool active = false;
  int origin = 0, serial = 0;  // the active task
  double targetX = 0, targetY = 0;
  double distanceToGo = 0;  // m, to the active task's target (0 when idle)
  double timeLeft = 0;      // s, distanceToGo / speed
  double energySpent = 0;   // energy-loss factor x metres walked / battery
  double subsumption = 0;   // the behaviour layer's S of the active task
  bool canBid = true;       // the capability matrix's verdict for the first nature
  std::string cannotBidBecause;
  std::uint64_t messagesSent = 0;
  std::vector<AllocationEventRecord> events;        // everything so far (bounded)
  std::vector<AllocationDecisionRecord> decisions;  // auctions this robot closed
  template <class V>
  void visit(V&& v) const {
    v("player", player), v("active", active), v("origin", origin), v("serial", serial), v("targetX", targetX);
    v("targetY", targetY), v("distanceToGo", distanceToGo), v("timeLeft", timeLeft),
        v("energySpent", energySpent);
    v("subsumption", subsumption), v("canBid", canBid), v("cannotBidBecause", cannotBidBecause);
    v("messagesSent", messagesSent), v("events", events), v("decisions", decisions);
  }
};

struct AuctionTrafficStatus {
  std::uint64_t announced = 0, bids = 0, awards = 0, acks = 0, completions = 0, reauctions = 0;
  std::uint64_t awardsReceived = 0, tasksHeld = 0;
  template <class V>
  void visit(V&& v) const {
    v("announced", announced), v("bids", bids), v("awards", awards), v("acks", acks);
    v("completions", completions), v("reauctions", reauctions), v("awardsReceived", awardsReceived);
    v("tasksHeld", tasksHeld);
  }
};

namespace keys {
inline constexpr KeyName<AllocationStatus> allocationStatus{"behaviour.allocation"};
inline constexpr KeyName<AuctionTrafficStatus> trafficStatus{"traffic.status"};
}  // namespace keys

}  // namespace splkit
