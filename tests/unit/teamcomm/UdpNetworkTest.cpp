#include "teamcomm/UdpNetwork.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <cerrno>
#include <stdexcept>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

using namespace splkit;

namespace {

constexpr std::uint32_t kLocalhost = 0x7F000001u;          // 127.0.0.1
constexpr std::uint32_t kLoopbackBroadcast = 0x7FFFFFFFu;  // 127.255.255.255
// Generous: it only bounds how long a broken test hangs; a passing one never waits for it.
constexpr int kWaitMs = 2000;

std::vector<std::uint8_t> bytesOf(const std::string& text) {
  return {text.begin(), text.end()};
}

// A plain socket (no SO_REUSEADDR/SO_REUSEPORT), closed on destruction.
class RawSocket {
 public:
  RawSocket() : fd_(::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0)) {
    if (fd_ < 0) throw std::runtime_error("socket failed");
    sockaddr_in local{};
    local.sin_family = AF_INET;
    if (::bind(fd_, reinterpret_cast<const sockaddr*>(&local), sizeof local) != 0) {
      ::close(fd_);
      throw std::runtime_error("bind failed");
    }
  }
  ~RawSocket() { ::close(fd_); }
  RawSocket(const RawSocket&) = delete;
  RawSocket& operator=(const RawSocket&) = delete;

  std::uint16_t port() const {
    sockaddr_in local{};
    socklen_t length = sizeof local;
    ::getsockname(fd_, reinterpret_cast<sockaddr*>(&local), &length);
    return ntohs(local.sin_port);
  }
  bool sendTo(const std::vector<std::uint8_t>& bytes, std::uint16_t port) const {
    sockaddr_in remote{};
    remote.sin_family = AF_INET;
    remote.sin_addr.s_addr = htonl(kLocalhost);
    remote.sin_port = htons(port);
    return ::sendto(fd_, bytes.data(), bytes.size(), 0, reinterpret_cast<const sockaddr*>(&remote),
                    sizeof remote) == static_cast<ssize_t>(bytes.size());
  }

 private:
  int fd_;
};

// A port nobody else on this machine is using, for tests that share one between sockets. Not "bind 0
// with SO_REUSEPORT": the kernel's ephemeral search ignores ports held only by reusing sockets, so two
// test processes could be handed the same one. Nor a fixed port with "try the next on EADDRINUSE": between
// reusing sockets of one user there is no EADDRINUSE. A plain socket bound to port 0 gets a port with no
// socket at all on it; we release it just before the reusing sockets take it.
std::uint16_t unusedPort() {
  return RawSocket().port();
}

// Waits for datagrams and skips those receive() drops, so a test asserts on what arrives, not on when.
std::optional<Datagram> receiveWithin(UdpSocket& socket) {
  for (int attempt = 0; attempt < 100; ++attempt) {
    if (!socket.waitReadable(kWaitMs)) return std::nullopt;
    if (auto datagram = socket.receive()) return datagram;
  }
  return std::nullopt;
}

}  // namespace

TEST(Ipv4, ParsesDottedQuadsIncludingTheBoundaries) {
  EXPECT_EQ(parseIpv4("127.0.0.1"), kLocalhost);
  EXPECT_EQ(parseIpv4("0.0.0.0"), 0u);
  EXPECT_EQ(parseIpv4("255.255.255.255"), kBroadcastAddress);
  EXPECT_EQ(parseIpv4("10.0.19.255"), 0x0A0013FFu);
  EXPECT_EQ(parseIpv4("192.168.100.1"), 0xC0A86401u);
}

TEST(Ipv4, RejectsAnythingButFourDecimalParts) {
  for (const std::string text :
       {"256.1.1.1", "1.2.3.256", "1.2.3", "1.2.3.4.5", "a.b.c.d", "", " 1.2.3.4", "1.2.3.4 ", "+1.2.3.4",
        "1.-2.3.4", "1..3.4", "1.2.3.", ".1.2.3", "1.2.3.1000", "0x1.2.3.4", "01.2.3.4", "1.2.3.4\n",
        "1,2,3,4", "4294967295"}) {
    EXPECT_EQ(parseIpv4(text), std::nullopt) << '"' << text << '"';
  }
  EXPECT_EQ(parseIpv4(std::string("1.2.3.4\0", 8)), std::nullopt);
}

TEST(Ipv4, FormatsWhatItParses) {
  EXPECT_EQ(formatIpv4(kLocalhost), "127.0.0.1");
  EXPECT_EQ(formatIpv4(0), "0.0.0.0");
  EXPECT_EQ(formatIpv4(kBroadcastAddress), "255.255.255.255");
  for (const std::uint32_t address : {0x0A000105u, 0xC0A800FFu, 0x7FFFFFFFu, 0x01020304u}) {
    EXPECT_EQ(parseIpv4(formatIpv4(address)), address) << formatIpv4(address);
  }
}

TEST(UdpSocket, SendsAndReceivesOnLoopback) {
  UdpSocket receiver(0, {});
  UdpSocket sender(0, {});
  ASSERT_NE(receiver.localPort(), 0);
  ASSERT_NE(receiver.localPort(), sender.localPort());

  ASSERT_TRUE(sender.send(bytesOf("hello team"), {kLocalhost, receiver.localPort()})) << sender.lastError();
  const auto datagram = receiveWithin(receiver);
  ASSERT_TRUE(datagram.has_value());
  EXPECT_EQ(datagram->bytes, bytesOf("hello team"));
  EXPECT_EQ(datagram->from, (Endpoint{kLocalhost, sender.localPort()}));
  EXPECT_EQ(sender.sent(), 1u);
  EXPECT_EQ(receiver.received(), 1u);
  EXPECT_EQ(receiver.receive(), std::nullopt);
}

TEST(UdpSocket, KeepsSeveralDatagramsInOrder) {
  UdpSocket receiver(0, {});
  UdpSocket sender(0, {});
  constexpr int kCount = 20;
  for (int i = 0; i < kCount; ++i) {
    ASSERT_TRUE(sender.send(bytesOf("message " + std::to_string(i)), {kLocalhost, receiver.localPort()}));
  }
  for (int i = 0; i < kCount; ++i) {
    const auto datagram = receiveWithin(receiver);
    ASSERT_TRUE(datagram.has_value()) << "datagram " << i;
    EXPECT_EQ(datagram->bytes, bytesOf("message " + std::to_string(i)));
  }
  EXPECT_EQ(sender.sent(), static_cast<std::uint64_t>(kCount));
  EXPECT_EQ(receiver.received(), static_cast<std::uint64_t>(kCount));
}

TEST(UdpSocket, CarriesAZeroLengthDatagram) {
  UdpSocket receiver(0, {});
  UdpSocket sender(0, {});
  ASSERT_TRUE(sender.send({}, {kLocalhost, receiver.localPort()})) << sender.lastError();
  const auto datagram = receiveWithin(receiver);
  ASSERT_TRUE(datagram.has_value());
  EXPECT_TRUE(datagram->bytes.empty());
  EXPECT_EQ(datagram->from, (Endpoint{kLocalhost, sender.localPort()}));
}

TEST(UdpSocket, RefusesToSendMoreThanTheLimit) {
  UdpOptions options;
  options.maxDatagramBytes = 100;
  UdpSocket receiver(0, options);
  UdpSocket sender(0, options);

  EXPECT_FALSE(sender.send(std::vector<std::uint8_t>(101, 7), {kLocalhost, receiver.localPort()}));
  EXPECT_NE(sender.lastError().find("101 bytes exceed the limit of 100"), std::string::npos)
      << sender.lastError();
  EXPECT_EQ(sender.sendFailed(), 1u);
  EXPECT_EQ(sender.sent(), 0u);

  // The limit itself is allowed, and what arrives first is it, so the refused one never left.
  ASSERT_TRUE(sender.send(std::vector<std::uint8_t>(100, 9), {kLocalhost, receiver.localPort()}));
  const auto datagram = receiveWithin(receiver);
  ASSERT_TRUE(datagram.has_value());
  EXPECT_EQ(datagram->bytes, std::vector<std::uint8_t>(100, 9));
}

TEST(UdpSocket, DropsAndCountsDatagramsLargerThanTheLimit) {
  UdpOptions options;
  options.maxDatagramBytes = 100;
  UdpSocket receiver(0, options);
  RawSocket sender;
  ASSERT_TRUE(sender.sendTo(std::vector<std::uint8_t>(101, 1), receiver.localPort()));
  ASSERT_TRUE(sender.sendTo(std::vector<std::uint8_t>(5000, 2), receiver.localPort()));
  ASSERT_TRUE(sender.sendTo(bytesOf("fits"), receiver.localPort()));

  const auto datagram = receiveWithin(receiver);
  ASSERT_TRUE(datagram.has_value());
  EXPECT_EQ(datagram->bytes, bytesOf("fits"));
  EXPECT_EQ(datagram->from, (Endpoint{kLocalhost, sender.port()}));
  EXPECT_EQ(receiver.droppedOversize(), 2u);
  EXPECT_EQ(receiver.received(), 1u);
  EXPECT_EQ(receiver.receiveErrors(), 0u);
  EXPECT_NE(receiver.lastError().find("more than 100 bytes"), std::string::npos) << receiver.lastError();
}

TEST(UdpSocket, ReceiveOnAnEmptySocketReturnsNothing) {
  UdpSocket socket(0, {});
  // A blocking receive would hang here until ctest's timeout rather than fail on a clock.
  EXPECT_EQ(socket.receive(), std::nullopt);
  EXPECT_FALSE(socket.waitReadable(0));
  EXPECT_EQ(socket.received(), 0u);
  EXPECT_EQ(socket.receiveErrors(), 0u);
  EXPECT_TRUE(socket.lastError().empty()) << socket.lastError();
}

TEST(UdpSocket, ReportsASendTheKernelRefuses) {
  UdpSocket socket(0, {});
  // Linux refuses UDP to port 0 with EINVAL.
  EXPECT_FALSE(socket.send(bytesOf("x"), {kLocalhost, 0}));
  EXPECT_EQ(socket.sendFailed(), 1u);
  EXPECT_NE(socket.lastError().find("send to 127.0.0.1:0: "), std::string::npos) << socket.lastError();
}

TEST(UdpSocket, IsNonBlockingAndCloseOnExecAndClosesItsDescriptor) {
  auto socket = std::make_unique<UdpSocket>(0, UdpOptions{});
  const int fd = socket->nativeHandle();
  ASSERT_GE(fd, 0);
  EXPECT_NE(::fcntl(fd, F_GETFL) & O_NONBLOCK, 0);
  EXPECT_NE(::fcntl(fd, F_GETFD) & FD_CLOEXEC, 0);
  int broadcast = 0;
  socklen_t length = sizeof broadcast;
  ASSERT_EQ(::getsockopt(fd, SOL_SOCKET, SO_BROADCAST, &broadcast, &length), 0);
  EXPECT_NE(broadcast, 0);

  const std::uint16_t port = socket->localPort();
  UdpSocket moved(std::move(*socket));
  EXPECT_EQ(moved.nativeHandle(), fd);
  EXPECT_EQ(moved.localPort(), port);
  EXPECT_EQ(socket->nativeHandle(), -1);
  EXPECT_FALSE(socket->send(bytesOf("x"), {kLocalhost, port}));
  EXPECT_EQ(socket->receive(), std::nullopt);
  socket.reset();  // the moved-from socket must not close the descriptor it gave away
  EXPECT_EQ(::fcntl(fd, F_GETFD) & FD_CLOEXEC, FD_CLOEXEC);

  moved = UdpSocket(0, {});
  errno = 0;
  EXPECT_EQ(::fcntl(fd, F_GETFD), -1);
  EXPECT_EQ(errno, EBADF);
}

TEST(UdpSocket, AppliesTheReceiveBufferSize) {
  UdpOptions options;
  options.receiveBufferBytes = 65536;
  UdpSocket socket(0, options);
  int size = 0;
  socklen_t length = sizeof size;
  ASSERT_EQ(::getsockopt(socket.nativeHandle(), SOL_SOCKET, SO_RCVBUF, &size, &length), 0);
  EXPECT_GE(size, 65536);  // Linux doubles the request for its bookkeeping
}

TEST(UdpNetwork, RejectsImpossibleOptions) {
  UdpOptions tooLarge;
  tooLarge.maxDatagramBytes = 70000;
  EXPECT_THROW(UdpNetwork(tooLarge).open(0), std::runtime_error);
  UdpOptions negative;
  negative.receiveBufferBytes = -1;
  EXPECT_THROW(UdpNetwork(negative).open(0), std::runtime_error);
}

TEST(UdpNetwork, SaysWhichPortAndWhyWhenItCannotBind) {
  // A plain socket does not share its port, so binding next to it fails even with SO_REUSEPORT.
  RawSocket holder;
  UdpNetwork network;
  try {
    network.open(holder.port());
    FAIL() << "bound a port that is in use";
  } catch (const std::runtime_error& e) {
    const std::string expected = "UDP port " + std::to_string(holder.port()) +
                                 ": bind: " + std::generic_category().message(EADDRINUSE);
    EXPECT_EQ(e.what(), expected);
  }
}

TEST(UdpNetwork, LetsTwoSocketsShareATeamPort) {
  UdpNetwork network;
  const std::uint16_t port = unusedPort();
  auto first = network.open(port);
  auto second = network.open(port);
  ASSERT_NE(first, nullptr);
  ASSERT_NE(second, nullptr);
  EXPECT_EQ(dynamic_cast<UdpSocket&>(*first).localPort(), port);
  EXPECT_EQ(dynamic_cast<UdpSocket&>(*second).localPort(), port);
}

// Broadcast on loopback works on Linux although lo has no BROADCAST flag (`ip link`: LOOPBACK,UP only):
// the local routing table holds "broadcast 127.255.255.255 dev lo", so a datagram to that address is
// routed as a broadcast and handed to every socket bound to the port, all of a SO_REUSEPORT group
// included. Sending it needs SO_BROADCAST (EACCES without). 255.255.255.255 is not used here: it follows
// the default route out of a real interface (and is looped back from there), which a CI machine may lack.
TEST(UdpNetwork, BroadcastReachesEveryListenerOnThePortAndTheSender) {
  UdpOptions options;
  options.broadcastAddress = kLoopbackBroadcast;
  UdpNetwork network(options);
  EXPECT_EQ(network.broadcastAddress(), kLoopbackBroadcast);

  const std::uint16_t port = unusedPort();
  auto first = network.open(port);
  auto second = network.open(port);
  auto& robot1 = dynamic_cast<UdpSocket&>(*first);
  auto& robot2 = dynamic_cast<UdpSocket&>(*second);

  // Like robots on one machine: each sends from the socket it listens on.
  ASSERT_TRUE(robot1.send(bytesOf("from robot 1"), {network.broadcastAddress(), port})) << robot1.lastError();
  for (UdpSocket* listener : {&robot1, &robot2}) {
    const auto datagram = receiveWithin(*listener);
    ASSERT_TRUE(datagram.has_value());
    EXPECT_EQ(datagram->bytes, bytesOf("from robot 1"));
    EXPECT_EQ(datagram->from, (Endpoint{kLocalhost, port}));
  }
}

TEST(UdpNetwork, WithoutLoopbackDropsItsOwnBroadcasts) {
  UdpOptions options;
  options.broadcastAddress = kLoopbackBroadcast;
  options.loopback = false;
  const std::uint16_t port = unusedPort();
  UdpSocket robot(port, options);
  UdpSocket other(0, {});

  ASSERT_TRUE(robot.send(bytesOf("own"), {kLoopbackBroadcast, port})) << robot.lastError();
  // It did arrive (Linux loops broadcasts back whatever the options) but receive() does not hand it out.
  ASSERT_TRUE(robot.waitReadable(kWaitMs));
  EXPECT_EQ(robot.receive(), std::nullopt);
  EXPECT_EQ(robot.droppedOwn(), 1u);

  ASSERT_TRUE(other.send(bytesOf("other"), {kLoopbackBroadcast, port}));
  const auto datagram = receiveWithin(robot);
  ASSERT_TRUE(datagram.has_value());
  EXPECT_EQ(datagram->bytes, bytesOf("other"));
  EXPECT_EQ(robot.droppedOwn(), 1u);
}
