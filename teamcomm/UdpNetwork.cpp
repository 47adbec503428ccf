#include "teamcomm/UdpNetwork.h"

#include <arpa/inet.h>
#include <ifaddrs.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <sys/uio.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <stdexcept>
#include <system_error>
#include <utility>

namespace splkit {

namespace {

// UDP's own limit (a 16-bit length); anything above it would only make the receive buffer absurd.
constexpr std::size_t kMaxUdpPayload = 65535;
constexpr int kMaxDiscardsPerReceive = 64;

// std::strerror may share a static buffer between threads; the error category does not.
std::string reason(int error) {
  return std::generic_category().message(error);
}

std::string describe(const Endpoint& e) {
  return formatIpv4(e.address) + ":" + std::to_string(e.port);
}

[[noreturn]] void fail(std::uint16_t port, const std::string& what, int error) {
  throw std::runtime_error("UDP port " + std::to_string(port) + ": " + what + ": " + reason(error));
}

class FdGuard {
 public:
  explicit FdGuard(int fd) : fd_(fd) {}
  ~FdGuard() {
    if (fd_ >= 0) ::close(fd_);
  }
  FdGuard(const FdGuard&) = delete;
  FdGuard& operator=(const FdGuard&) = delete;
  int get() const { return fd_; }
  int release() { return std::exchange(fd_, -1); }

 private:
  int fd_;
};

void setFlag(int fd, std::uint16_t port, int level, int option, const char* name) {
  const int on = 1;
  if (::setsockopt(fd, level, option, &on, sizeof on) != 0)
    fail(port, std::string("setsockopt ") + name, errno);
}

std::vector<std::uint32_t> hostAddresses(std::uint16_t port) {
  ifaddrs* list = nullptr;
  if (::getifaddrs(&list) != 0) fail(port, "getifaddrs", errno);
  std::vector<std::uint32_t> addresses;
  for (const ifaddrs* i = list; i != nullptr; i = i->ifa_next) {
    if (i->ifa_addr != nullptr && i->ifa_addr->sa_family == AF_INET) {
      sockaddr_in in{};
      std::copy_n(reinterpret_cast<const unsigned char*>(i->ifa_addr), sizeof in,
                  reinterpret_cast<unsigned char*>(&in));
      addresses.push_back(ntohl(in.sin_addr.s_addr));
    }
  }
  ::freeifaddrs(list);
  return addresses;
}

}  // namespace

UdpSocket::UdpSocket(std::uint16_t port, const UdpOptions& options)
    : maxDatagramBytes_(options.maxDatagramBytes), loopback_(options.loopback) {
  if (options.maxDatagramBytes > kMaxUdpPayload) {
    throw std::runtime_error("UDP port " + std::to_string(port) + ": maxDatagramBytes " +
                             std::to_string(options.maxDatagramBytes) + " exceeds " +
                             std::to_string(kMaxUdpPayload));
  }
  if (options.receiveBufferBytes < 0) {
    throw std::runtime_error("UDP port " + std::to_string(port) + ": receiveBufferBytes " +
                             std::to_string(options.receiveBufferBytes) + " is negative");
  }

  FdGuard fd(::socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0));
  if (fd.get() < 0) fail(port, "socket", errno);

  // Sharing only makes sense for a port others know in advance. For port 0 it would even be harmful: the
  // kernel's ephemeral search treats a port held only by reusing sockets as free, so a reusing socket bound
  // to port 0 can land on a port another process is listening on (3000 such binds once gave 139 ports twice).
  if (port != 0) {
    setFlag(fd.get(), port, SOL_SOCKET, SO_REUSEADDR, "SO_REUSEADDR");
    // For broadcasts every socket in the group gets a copy; a unicast datagram goes to only one of them
    // (Linux picks by a hash of the sender), so unicast to a shared port reaches one process.
    setFlag(fd.get(), port, SOL_SOCKET, SO_REUSEPORT, "SO_REUSEPORT");
  }
  setFlag(fd.get(), port, SOL_SOCKET, SO_BROADCAST, "SO_BROADCAST");
  if (options.receiveBufferBytes > 0 &&
      ::setsockopt(fd.get(), SOL_SOCKET, SO_RCVBUF, &options.receiveBufferBytes,
                   sizeof options.receiveBufferBytes) != 0) {
    fail(port, "setsockopt SO_RCVBUF", errno);
  }

  sockaddr_in local{};
  local.sin_family = AF_INET;
  local.sin_addr.s_addr = htonl(options.bindAddress);
  local.sin_port = htons(port);
  if (::bind(fd.get(), reinterpret_cast<const sockaddr*>(&local), sizeof local) != 0)
    fail(port, "bind", errno);

  socklen_t length = sizeof local;
  if (::getsockname(fd.get(), reinterpret_cast<sockaddr*>(&local), &length) != 0) {
    fail(port, "getsockname", errno);
  }
  localPort_ = ntohs(local.sin_port);

  if (!loopback_) ownAddresses_ = hostAddresses(port);
  buffer_.resize(maxDatagramBytes_ +
                 1);  // the extra byte tells a datagram of exactly the limit from a longer one
  fd_ = fd.release();
}

UdpSocket::~UdpSocket() {
  close();
}

UdpSocket::UdpSocket(UdpSocket&& other) noexcept
    : fd_(std::exchange(other.fd_, -1)),
      localPort_(other.localPort_),
      maxDatagramBytes_(other.maxDatagramBytes_),
      loopback_(other.loopback_),
      ownAddresses_(std::move(other.ownAddresses_)),
      buffer_(std::move(other.buffer_)),
      lastError_(std::move(other.lastError_)),
      sent_(other.sent_),
      sendFailed_(other.sendFailed_),
      received_(other.received_),
      droppedOversize_(other.droppedOversize_),
      droppedOwn_(other.droppedOwn_),
      receiveErrors_(other.receiveErrors_) {}

UdpSocket& UdpSocket::operator=(UdpSocket&& other) noexcept {
  if (this != &other) {
    close();
    fd_ = std::exchange(other.fd_, -1);
    localPort_ = other.localPort_;
    maxDatagramBytes_ = other.maxDatagramBytes_;
    loopback_ = other.loopback_;
    ownAddresses_ = std::move(other.ownAddresses_);
    buffer_ = std::move(other.buffer_);
    lastError_ = std::move(other.lastError_);
    sent_ = other.sent_;
    sendFailed_ = other.sendFailed_;
    received_ = other.received_;
    droppedOversize_ = other.droppedOversize_;
    droppedOwn_ = other.droppedOwn_;
    receiveErrors_ = other.receiveErrors_;
  }
  return *this;
}

void UdpSocket::close() noexcept {
  // No retry on EINTR: Linux releases the descriptor even then, and a retry could close a reused number.
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

bool UdpSocket::send(std::span<const std::uint8_t> bytes, const Endpoint& to) {
  if (fd_ < 0) {
    lastError_ = "send to " + describe(to) + ": socket is closed";
    ++sendFailed_;
    return false;
  }
  if (bytes.size() > maxDatagramBytes_) {
    lastError_ = "send to " + describe(to) + ": " + std::to_string(bytes.size()) +
                 " bytes exceed the limit of " + std::to_string(maxDatagramBytes_);
    ++sendFailed_;
    return false;
  }
  sockaddr_in remote{};
  remote.sin_family = AF_INET;
  remote.sin_addr.s_addr = htonl(to.address);
  remote.sin_port = htons(to.port);
  for (;;) {
    // MSG_DONTWAIT as well as O_NONBLOCK: whoever polls nativeHandle() must not be able to make us block.
    const ssize_t n = ::sendto(fd_, bytes.data(), bytes.size(), MSG_DONTWAIT,
                               reinterpret_cast<const sockaddr*>(&remote), sizeof remote);
    if (n >= 0) {
      if (static_cast<std::size_t>(n) == bytes.size()) {
        ++sent_;
        return true;
      }
      lastError_ = "send to " + describe(to) + ": only " + std::to_string(n) + " of " +
                   std::to_string(bytes.size()) + " bytes sent";
      ++sendFailed_;
      return false;
    }
    if (errno == EINTR) continue;
    lastError_ = "send to " + describe(to) + ": " + reason(errno);
    ++sendFailed_;
    return false;
  }
}

bool UdpSocket::isOwn(const Endpoint& from) const {
  if (from.port != localPort_) return false;
  if ((from.address >> 24) == 127) return true;
  return std::find(ownAddresses_.begin(), ownAddresses_.end(), from.address) != ownAddresses_.end();
}

std::optional<Datagram> UdpSocket::receive() {
  if (fd_ < 0) {
    lastError_ = "receive: socket is closed";
    ++receiveErrors_;
    return std::nullopt;
  }
  int discarded = 0;
  while (discarded < kMaxDiscardsPerReceive) {
    sockaddr_in remote{};
    iovec part{buffer_.data(), buffer_.size()};
    msghdr message{};
    message.msg_name = &remote;
    message.msg_namelen = sizeof remote;
    message.msg_iov = &part;
    message.msg_iovlen = 1;
    const ssize_t n = ::recvmsg(fd_, &message, MSG_DONTWAIT);
    if (n < 0) {
      if (errno == EINTR) continue;
      if (errno == EAGAIN || errno == EWOULDBLOCK) return std::nullopt;
      lastError_ = "receive: " + reason(errno);
      ++receiveErrors_;
      return std::nullopt;
    }
    const Endpoint from{ntohl(remote.sin_addr.s_addr), ntohs(remote.sin_port)};
    const auto size = static_cast<std::size_t>(n);
    if ((message.msg_flags & MSG_TRUNC) != 0 || size > maxDatagramBytes_) {
      lastError_ = "receive: dropped a datagram of more than " + std::to_string(maxDatagramBytes_) +
                   " bytes from " + describe(from);
      ++droppedOversize_;
      ++discarded;
      continue;
    }
    if (!loopback_ && isOwn(from)) {
      ++droppedOwn_;
      ++discarded;
      continue;
    }
    ++received_;
    return Datagram{
        std::vector<std::uint8_t>(buffer_.begin(), buffer_.begin() + static_cast<std::ptrdiff_t>(size)),
        from};
  }
  return std::nullopt;
}

bool UdpSocket::waitReadable(int timeoutMs) {
  if (fd_ < 0) {
    lastError_ = "wait: socket is closed";
    return false;
  }
  using Clock = std::chrono::steady_clock;
  const auto deadline = Clock::now() + std::chrono::milliseconds(std::max(timeoutMs, 0));
  int remainingMs = timeoutMs;
  for (;;) {
    pollfd entry{fd_, POLLIN, 0};
    const int ready = ::poll(&entry, 1, remainingMs);
    if (ready > 0) return (entry.revents & (POLLIN | POLLERR)) != 0;
    if (ready == 0) return false;
    if (errno != EINTR) {
      lastError_ = "wait: " + reason(errno);
      return false;
    }
    if (timeoutMs >= 0) {
      const auto left = std::chrono::ceil<std::chrono::milliseconds>(deadline - Clock::now()).count();
      remainingMs = static_cast<int>(std::max<decltype(left)>(left, 0));
    }
  }
}

UdpNetwork::UdpNetwork(UdpOptions options) : options_(options) {}

std::unique_ptr<DatagramSocket> UdpNetwork::open(std::uint16_t port) {
  return std::make_unique<UdpSocket>(port, options_);
}

}  // namespace splkit
