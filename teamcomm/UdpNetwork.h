#pragma once

// DatagramNetwork over real UDP sockets: the robot's wifi, and several splkit processes on one machine
// (each robot its own process, all on the team port, broadcasting to 127.255.255.255).

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "teamcomm/Datagram.h"

namespace splkit {

struct UdpOptions {
  // 255.255.255.255 on a robot; 127.255.255.255 when all robots are processes on one machine (lo has no
  // BROADCAST flag, but Linux's local routing table has a broadcast route for 127.255.255.255).
  std::uint32_t broadcastAddress = kBroadcastAddress;
  // 0 is INADDR_ANY. On Linux a socket bound to a unicast address does not receive broadcasts.
  std::uint32_t bindAddress = 0;
  // Linux always hands a host its own broadcasts (IP_MULTICAST_LOOP does not apply to broadcast), so false
  // is a filter in receive(): it drops datagrams from one of this host's addresses (read when the socket
  // opens) at the socket's own port. With several processes sharing a port on one machine that drops
  // their messages too; it is meant for one process per host.
  bool loopback = true;
  int receiveBufferBytes = 0;  // SO_RCVBUF; 0 keeps the OS default
  std::size_t maxDatagramBytes = 2048;
};

class UdpSocket final : public DatagramSocket {
 public:
  // Binds options.bindAddress:port; port 0 is an ephemeral port of its own (not shared). Throws
  // std::runtime_error ("UDP port N: bind: <reason>") on failure.
  UdpSocket(std::uint16_t port, const UdpOptions& options);
  ~UdpSocket() override;
  UdpSocket(UdpSocket&& other) noexcept;
  UdpSocket& operator=(UdpSocket&& other) noexcept;
  UdpSocket(const UdpSocket&) = delete;
  UdpSocket& operator=(const UdpSocket&) = delete;

  // False, with lastError(), when the payload exceeds maxDatagramBytes or the kernel refused it (a full
  // send buffer included: the caller's cycle must not wait for the network).
  bool send(std::span<const std::uint8_t> bytes, const Endpoint& to) override;
  // Datagrams larger than maxDatagramBytes are dropped and counted, never returned cut short. Also
  // nullopt after discarding 64 unusable datagrams in one call, so a flood cannot stall the caller.
  std::optional<Datagram> receive() override;
  // The most recent failure; successes do not clear it.
  const std::string& lastError() const override { return lastError_; }

  // True when receive() has something to look at (a datagram, possibly one it will drop, or an error);
  // false on timeout. timeoutMs < 0 waits indefinitely.
  bool waitReadable(int timeoutMs);

  std::uint16_t localPort() const { return localPort_; }
  // For polling several sockets at once; -1 after a move. Reading from or closing it is the socket's job.
  int nativeHandle() const { return fd_; }

  std::uint64_t sent() const { return sent_; }
  std::uint64_t sendFailed() const { return sendFailed_; }
  std::uint64_t received() const { return received_; }
  std::uint64_t droppedOversize() const { return droppedOversize_; }
  std::uint64_t droppedOwn() const { return droppedOwn_; }  // only with loopback = false
  std::uint64_t receiveErrors() const { return receiveErrors_; }

 private:
  bool isOwn(const Endpoint& from) const;
  void close() noexcept;

  int fd_ = -1;
  std::uint16_t localPort_ = 0;
  std::size_t maxDatagramBytes_ = 0;
  bool loopback_ = true;
  std::vector<std::uint32_t> ownAddresses_;
  std::vector<std::uint8_t> buffer_;
  std::string lastError_;
  std::uint64_t sent_ = 0;
  std::uint64_t sendFailed_ = 0;
  std::uint64_t received_ = 0;
  std::uint64_t droppedOversize_ = 0;
  std::uint64_t droppedOwn_ = 0;
  std::uint64_t receiveErrors_ = 0;
};

class UdpNetwork final : public DatagramNetwork {
 public:
  explicit UdpNetwork(UdpOptions options = {});

  // A UdpSocket. A non-zero port is shared (SO_REUSEADDR, SO_REUSEPORT) so several robot processes on one
  // machine can all listen on the team port.
  std::unique_ptr<DatagramSocket> open(std::uint16_t port) override;
  std::uint32_t broadcastAddress() const override { return options_.broadcastAddress; }
  const UdpOptions& options() const { return options_; }

 private:
  UdpOptions options_;
};

}  // namespace splkit
