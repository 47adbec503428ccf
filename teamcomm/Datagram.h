#pragma once

// The one interface both transports implement: UDP on the robot and in multi-process runs
// (UdpNetwork), and the in-process simulated network of lockstep runs (SimNetwork). A module opens
// sockets through a DatagramNetwork and never knows which one it has.

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace splkit {

// IPv4 address in host byte order and a port.
struct Endpoint {
  std::uint32_t address = 0;
  std::uint16_t port = 0;
  bool operator==(const Endpoint&) const = default;
};

// "a.b.c.d" -> host-order address; nullopt for anything else.
std::optional<std::uint32_t> parseIpv4(const std::string& text);
std::string formatIpv4(std::uint32_t address);

inline constexpr std::uint32_t kBroadcastAddress = 0xFFFFFFFFu;  // 255.255.255.255

struct Datagram {
  std::vector<std::uint8_t> bytes;
  Endpoint from;
};

class DatagramSocket {
 public:
  virtual ~DatagramSocket() = default;
  // Queues one datagram; false (with lastError()) when the transport refused it. Never blocks.
  virtual bool send(std::span<const std::uint8_t> bytes, const Endpoint& to) = 0;
  // The next datagram that has arrived, or nullopt. Never blocks.
  virtual std::optional<Datagram> receive() = 0;
  virtual const std::string& lastError() const = 0;
};

class DatagramNetwork {
 public:
  virtual ~DatagramNetwork() = default;
  // A socket bound to port (broadcasts to it are received too). Throws std::runtime_error saying which
  // port and why when it cannot be opened.
  virtual std::unique_ptr<DatagramSocket> open(std::uint16_t port) = 0;
  // Where "broadcast to the team" goes on this network (255.255.255.255 on a robot's wifi; configurable
  // for multi-process runs on one machine).
  virtual std::uint32_t broadcastAddress() const = 0;
};

}  // namespace splkit
