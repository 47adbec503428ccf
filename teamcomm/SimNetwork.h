#pragma once

// The in-process network of lockstep runs: every robot (and the simulated GameController) is a host
// with an address; sockets bound to a port receive what is sent to their address or broadcast to
// that port, after the link has had its way with it: loss, delay with jitter, duplication,
// reordering and corruption, all drawn from one seeded generator so that a run reproduces bit for
// bit.
//
// Time is the caller's: sockets only queue what they send, and exchange(now) (called by the run
// between lockstep windows, when no robot thread is running) routes the queued datagrams in a fixed
// order (socket opening order, then send order) and moves those due by `now` into the receivers'
// inboxes. A datagram queued between two exchanges leaves at the first of them and is delivered at
// the first exchange at or after its arrival, so delays are resolved to the exchange period (the
// body cycle, 12 ms): with the default 2 ms it arrives at the next exchange.

#include <cstdint>
#include <deque>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "framework/Random.h"
#include "teamcomm/Datagram.h"

namespace splkit {

struct LinkOptions {
  double loss = 0.0;          // probability a datagram is lost (per receiver)
  double delay = 0.002;       // s, mean one-way delay
  double jitter = 0.0;        // s, uniform in [0, jitter) added
  double duplicate = 0.0;     // probability a second copy arrives
  double reorder = 0.0;       // probability a datagram is held back by reorderDelay
  double reorderDelay = 0.1;  // s
  double corrupt = 0.0;       // probability 1-4 random bits are flipped (or, one time in four, the
                              // datagram is cut short)
  void validate() const;      // throws std::invalid_argument naming the option
};

struct SimNetworkStats {
  std::uint64_t sent = 0, delivered = 0, lost = 0, duplicated = 0, reordered = 0, corrupted = 0;
  std::uint64_t overflowed = 0;  // dropped because the receiver's queue was full (it does not read)
  std::uint64_t silenced = 0;    // sent by a silent host
};

class SimNetwork {
 public:
  // A socket holds at most this many unread datagrams, like a real socket's receive buffer.
  static constexpr std::size_t kInboxLimit = 512;

  explicit SimNetwork(LinkOptions link = {}, std::uint64_t seed = 1);
  ~SimNetwork();
  SimNetwork(const SimNetwork&) = delete;
  SimNetwork& operator=(const SimNetwork&) = delete;

  // A host's view of the network (what a module gets as its DatagramNetwork). The network must
  // outlive it. Opening the same port twice on one host is an error, as on a real socket without
  // SO_REUSEPORT.
  std::unique_ptr<DatagramNetwork> host(std::uint32_t address);

  // A link that differs for datagrams to one port (e.g. the GameController's 3838).
  void setLink(std::uint16_t port, const LinkOptions& link);

  // Sees every datagram as it is sent, before the link acts on it (the simulated GameController counts
  // team packets this way, as a controller wired to the access point would).
  using Tap = std::function<void(const Endpoint& from, const Endpoint& to, std::size_t bytes)>;
  void setTap(Tap tap) { tap_ = std::move(tap); }

  // A silent host's radio is off: what it sends is dropped (counted), it still receives.
  void setSilent(std::uint32_t address, bool silent);

  // Routes what was sent since the last call and delivers what is due (times in nanoseconds).
  void exchange(std::int64_t nowNs);

  const SimNetworkStats& stats() const { return stats_; }
  std::uint32_t broadcastAddress() const { return broadcast_; }

 private:
  class Host;
  class Socket;
  friend class Socket;
  friend class Host;
  struct InFlight {
    std::int64_t arrival;
    std::uint64_t order;
    Socket* to;
    Datagram datagram;
  };
  double uniform();
  const LinkOptions& linkFor(std::uint16_t port) const;
  void route(Socket& from, const Endpoint& to, std::vector<std::uint8_t> bytes, std::int64_t sentNs);

  LinkOptions link_;
  std::map<std::uint16_t, LinkOptions> portLinks_;
  std::vector<std::uint32_t> silent_;
  Tap tap_;
  Random rng_;
  std::uint32_t broadcast_ = 0x0AFFFFFFu;  // 10.255.255.255
  std::vector<Socket*> sockets_;           // in opening order, for a fixed routing order
  std::vector<InFlight> inFlight_;
  std::uint64_t order_ = 0;
  std::int64_t lastExchange_ = 0;
  SimNetworkStats stats_;
};

}  // namespace splkit
