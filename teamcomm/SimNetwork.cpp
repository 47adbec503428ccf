#include "teamcomm/SimNetwork.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace splkit {

void LinkOptions::validate() const {
  auto probability = [](double p, const char* name) {
    if (!(p >= 0.0 && p <= 1.0))
      throw std::invalid_argument(std::string("network: ") + name + " must be a probability in [0, 1]");
  };
  auto seconds = [](double s, const char* name) {
    if (!(s >= 0.0 && s <= 60.0))
      throw std::invalid_argument(std::string("network: ") + name + " must be 0..60 s");
  };
  probability(loss, "loss");
  probability(duplicate, "duplicate");
  probability(reorder, "reorder");
  probability(corrupt, "corrupt");
  seconds(delay, "delay");
  seconds(jitter, "jitter");
  seconds(reorderDelay, "reorder_delay");
}

class SimNetwork::Socket final : public DatagramSocket {
 public:
  Socket(SimNetwork& net, Endpoint local) : net_(net), local_(local) {}
  ~Socket() override {
    auto& s = net_.sockets_;
    s.erase(std::remove(s.begin(), s.end(), this), s.end());
    auto& f = net_.inFlight_;
    f.erase(std::remove_if(f.begin(), f.end(), [this](const InFlight& d) { return d.to == this; }), f.end());
  }
  bool send(std::span<const std::uint8_t> bytes, const Endpoint& to) override {
    if (bytes.size() > 65507) {
      error_ = "datagram of " + std::to_string(bytes.size()) + " bytes is larger than UDP allows";
      return false;
    }
    outbox_.push_back({to, std::vector<std::uint8_t>(bytes.begin(), bytes.end())});
    return true;
  }
  std::optional<Datagram> receive() override {
    if (inbox_.empty()) return std::nullopt;
    Datagram d = std::move(inbox_.front());
    inbox_.pop_front();
    return d;
  }
  const std::string& lastError() const override { return error_; }

  SimNetwork& net_;
  Endpoint local_;
  struct Outgoing {
    Endpoint to;
    std::vector<std::uint8_t> bytes;
  };
  std::vector<Outgoing> outbox_;
  std::deque<Datagram> inbox_;
  std::string error_;
};

class SimNetwork::Host final : public DatagramNetwork {
 public:
  Host(SimNetwork& net, std::uint32_t address) : net_(net), address_(address) {}
  std::unique_ptr<DatagramSocket> open(std::uint16_t port) override {
    for (const Socket* s : net_.sockets_)
      if (s->local_.address == address_ && s->local_.port == port)
        throw std::runtime_error("simulated host " + formatIpv4(address_) + ": port " + std::to_string(port) +
                                 " is already open");
    auto s = std::make_unique<Socket>(net_, Endpoint{address_, port});
    net_.sockets_.push_back(s.get());
    return s;
  }
  std::uint32_t broadcastAddress() const override { return net_.broadcast_; }

 private:
  SimNetwork& net_;
  std::uint32_t address_;
};

SimNetwork::SimNetwork(LinkOptions link, std::uint64_t seed) : link_(link), rng_(seed) {
  link_.validate();
}

SimNetwork::~SimNetwork() = default;

std::unique_ptr<DatagramNetwork> SimNetwork::host(std::uint32_t address) {
  return std::make_unique<Host>(*this, address);
}

void SimNetwork::setLink(std::uint16_t port, const LinkOptions& link) {
  link.validate();
  portLinks_[port] = link;
}

void SimNetwork::setSilent(std::uint32_t address, bool silent) {
  silent_.erase(std::remove(silent_.begin(), silent_.end(), address), silent_.end());
  if (silent) silent_.push_back(address);
}

const LinkOptions& SimNetwork::linkFor(std::uint16_t port) const {
  const auto it = portLinks_.find(port);
  return it == portLinks_.end() ? link_ : it->second;
}

// Fixed by this code alone (framework/Random.h), so a seed gives the same losses on every platform.
double SimNetwork::uniform() {
  return rng_.uniform();
}

void SimNetwork::route(Socket& from, const Endpoint& to, std::vector<std::uint8_t> bytes,
                       std::int64_t sentNs) {
  if (std::find(silent_.begin(), silent_.end(), from.local_.address) != silent_.end()) {
    ++stats_.silenced;
    return;
  }
  ++stats_.sent;
  if (tap_) tap_(from.local_, to, bytes.size());
  const LinkOptions& link = linkFor(to.port);
  const bool broadcast = to.address == broadcast_ || to.address == kBroadcastAddress;
  for (Socket* s : sockets_) {
    if (s->local_.port != to.port) continue;
    if (!broadcast && s->local_.address != to.address) continue;
    const int copies = uniform() < link.duplicate ? 2 : 1;
    if (copies == 2) ++stats_.duplicated;
    for (int c = 0; c < copies; ++c) {
      if (uniform() < link.loss) {
        ++stats_.lost;
        continue;
      }
      double delay = link.delay + link.jitter * uniform();
      if (uniform() < link.reorder) {
        delay += link.reorderDelay;
        ++stats_.reordered;
      }
      Datagram d{bytes, from.local_};
      if (uniform() < link.corrupt && !d.bytes.empty()) {
        ++stats_.corrupted;
        if (uniform() < 0.25) {
          d.bytes.resize(static_cast<std::size_t>(uniform() * static_cast<double>(d.bytes.size())));
        } else {
          // Distinct bits: flipping one bit twice would undo it and deliver a "corrupted" datagram intact.
          const std::size_t bits = d.bytes.size() * 8;
          const int flips =
              static_cast<int>(std::min<std::size_t>(1 + static_cast<std::size_t>(uniform() * 4.0), bits));
          std::size_t chosen[4];
          for (int k = 0; k < flips; ++k) {
            std::size_t bit = static_cast<std::size_t>(uniform() * static_cast<double>(bits));
            while (std::find(chosen, chosen + k, bit) != chosen + k)
              bit = (bit + 1) % bits;
            chosen[k] = bit;
            d.bytes[bit / 8] = static_cast<std::uint8_t>(d.bytes[bit / 8] ^ (1u << (bit % 8)));
          }
        }
      }
      const auto arrival = sentNs + static_cast<std::int64_t>(std::llround(delay * 1e9));
      inFlight_.push_back({arrival, order_++, s, std::move(d)});
    }
  }
}

void SimNetwork::exchange(std::int64_t nowNs) {
  // A datagram was queued some time in (last exchange, now]; it leaves at the start of that window,
  // so a short delay delivers it at this exchange rather than one window late.
  const std::int64_t sentNs = std::min(lastExchange_, nowNs);
  lastExchange_ = nowNs;
  // Copy the list: routing never opens or closes sockets, but keep the order fixed regardless.
  const std::vector<Socket*> senders = sockets_;
  for (Socket* s : senders) {
    for (auto& o : s->outbox_)
      route(*s, o.to, std::move(o.bytes), sentNs);
    s->outbox_.clear();
  }
  std::stable_sort(inFlight_.begin(), inFlight_.end(), [](const InFlight& a, const InFlight& b) {
    return a.arrival != b.arrival ? a.arrival < b.arrival : a.order < b.order;
  });
  std::size_t due = 0;
  while (due < inFlight_.size() && inFlight_[due].arrival <= nowNs) {
    auto& inbox = inFlight_[due].to->inbox_;
    if (inbox.size() >= kInboxLimit) {
      ++stats_.overflowed;
    } else {
      inbox.push_back(std::move(inFlight_[due].datagram));
      ++stats_.delivered;
    }
    ++due;
  }
  inFlight_.erase(inFlight_.begin(), inFlight_.begin() + static_cast<std::ptrdiff_t>(due));
}

}  // namespace splkit
