#pragma once

// A scripted stand-in for the task allocator's traffic (SPEC.md 7.2), so that team communication can
// be loaded and measured before the allocator exists: robots announce tasks at random, teammates bid
// a cost vector, the auctioneer awards the cheapest bid at the end of the bidding time, the winner
// acknowledges periodically with a heartbeat and reports completion; a task whose acknowledgements
// stop is announced again. Costs are random, the winner the cheapest by sum: it is a workload, not an
// allocator (the hybrid allocator of the allocation issue replaces it). Counters go to
// traffic.status for the bench.

#include <map>
#include <vector>

#include "framework/Module.h"
#include "framework/Random.h"
#include "modules/behaviour/BehaviourKeys.h"
#include "modules/teamcomm/Identity.h"
#include "modules/teamcomm/TeamCommKeys.h"
#include "modules/teamcomm/TeamCommTypes.h"

namespace splkit {

class AuctionTraffic final : public Module {
 public:
  static constexpr const char* kName = "AuctionTraffic";
  static constexpr const char* kDescription =
      "Scripted auction traffic (announce, bid, award, ack, complete) over TeamComm, for benchmarks";

  AuctionTraffic();
  void init() override;
  void cycle() override;

 private:
  struct Auction {
    TaskAnnouncement announcement;
    double closes = 0.0;
    std::vector<std::pair<std::uint8_t, float>> bids;  // bidder, summed cost
    bool awarded = false;
    double lastAck = 0.0;
    std::uint8_t winner = 0;
  };
  struct Held {
    TaskId task;
    std::uint8_t round = 0;
    double started = 0.0, duration = 0.0, lastAck = -1e9;
  };
  // dueIn 0: at once (announcements, bids, awards); later: it rides along with any packet sent before
  // then and goes by itself only when due (acknowledgements, heartbeats, completions).
  void post(const TeamMessage& m, double expiresIn, double dueIn = 0.0);
  CostVector costsFor(const TaskAnnouncement& a);
  static float summedCost(const CostVector& costs);
  // cycle's stages: a received message, a new announcement, an auction of ours (closing it or
  // re-announcing it when its winner went silent), and the tasks held (acknowledged, completed).
  void receive(const InboxEntry& e, double t, bool fallen);
  void announce(double t);
  void runAuction(Auction& au, double t);
  void progressHeld(double t);

  Input<TeamInbox> inbox_{this, keys::teamInbox, Need::Optional};
  Input<RobotStateMessage> self_{this, keys::teamSelf, Need::Optional};
  Input<GameControlData> game_{this, keys::gameControllerData, Need::Optional};
  Output<TeamOutbox> outbox_{this, keys::teamOutbox};
  Output<AuctionTrafficStatus> status_{this, keys::trafficStatus};

  Parameter<double> announceInterval_{this, "announce_interval",
                                      20.0, "Mean seconds between task announcements by the whole team",
                                      1.0,  3600.0};
  Parameter<int> teamSize_{this, "team_size", 7, "Robots announcing (the rate is split among them)", 1, 20};
  Parameter<double> bidding_{this, "bidding_seconds", 1.0, "Bidding time of an auction", 0.1, 5.0};
  Parameter<double> ackInterval_{this, "ack_interval", 6.0, "Seconds between a holder's acknowledgements",
                                 0.5,  120.0};
  Parameter<double> ackTimeout_{this, "ack_timeout", 20.0, "Re-auction after this long without one",
                                1.0,  600.0};
  Parameter<double> taskMin_{this, "task_min_seconds", 10.0, "Shortest task", 0.5, 3600.0};
  Parameter<double> taskMax_{this, "task_max_seconds", 60.0, "Longest task", 0.5, 3600.0};
  Parameter<int> seed_{this, "seed", 1, "Random seed (mixed with team and player number)", 0, 1 << 30};

  RobotIdentity identity_;
  Random random_;
  std::uint8_t serial_ = 0;
  std::map<std::uint16_t, Auction> auctions_;  // ours, by serial
  std::vector<Held> held_;
  TeamOutbox pending_;
  AuctionTrafficStatus counts_;
  double lastCycle_ = 0.0;
};

}  // namespace splkit
