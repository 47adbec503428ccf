#include "modules/nao/SafeStateHandler.h"

#include <poll.h>
#include <signal.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <cstring>

#include "modules/nao/LolaBody.h"
#include "modules/nao/LolaCodec.h"

namespace splkit {

namespace {

constexpr int kFatalSignals[] = {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT};

struct HandlerState {
  std::atomic<int> fd{-1};
  std::array<std::atomic<float>, kJointCount> measured{};
  SafeStateOptions options;
  float cycleSeconds = 0.012f;
  std::atomic<bool> running{false};
};

HandlerState& handlerState() {
  static HandlerState state;
  return state;
}

void writeAllFd(int fd, const std::uint8_t* bytes, std::size_t n) {
  while (n > 0) {
    const ssize_t w = ::send(fd, bytes, n, MSG_NOSIGNAL);
    if (w <= 0) {
      pollfd p{fd, POLLOUT, 0};
      if (w < 0 && errno != EAGAIN && errno != EINTR) return;
      if (::poll(&p, 1, 20) <= 0) return;
      continue;
    }
    bytes += w;
    n -= static_cast<std::size_t>(w);
  }
}

// The first command at once (the I/O thread may have taken a packet and left it unanswered: LoLA must
// not wait for that answer), then one answer per packet: wait for LoLA's next packet (its bytes are read
// and dropped: the plan needs only the time, which the packets give), then send the command for then.
void runSafeState(HandlerState& s, int fd) {
  JointArray<float> start{};
  for (std::size_t j = 0; j < kJointCount; ++j)
    start[j] = s.measured[j].load(std::memory_order_relaxed);
  SafeState plan(s.options);
  plan.begin(start);
  JointArray<float> position{}, stiffness{};
  std::array<std::uint8_t, lola::kJointCommandBytes> out{};
  std::array<std::uint8_t, 4096> sink{};
  const int cycles = static_cast<int>(plan.duration() / s.cycleSeconds) + 1;
  for (int k = 0; k < cycles; ++k) {
    if (k > 0) {
      pollfd p{fd, POLLIN, 0};
      // LoLA sends every 12 ms; a simulator in lockstep may wait for another robot's answers.
      if (::poll(&p, 1, 3000) <= 0) return;  // LoLA gone (or stopped talking)
      if (::recv(fd, sink.data(), sink.size(), MSG_DONTWAIT) == 0) return;
    }
    plan.command(static_cast<float>(k) * s.cycleSeconds, position.data(), stiffness.data());
    const std::size_t n = lola::encodeJointCommand(position.data(), stiffness.data(), out);
    writeAllFd(fd, out.data(), n);
  }
}

void onFatalSignal(int signal) {
  HandlerState& s = handlerState();
  // Only the first fatal signal runs the plan (another thread may crash meanwhile).
  if (!s.running.exchange(true)) {
    LolaBody::socketTakenOver().store(true);
    const char note[] = "splkit-robot: fatal signal: taking the safe state before ending\n";
    (void)!::write(STDERR_FILENO, note, sizeof note - 1);
    const int fd = s.fd.load();
    if (fd >= 0) runSafeState(s, fd);
  }
  // End as the signal would have: the default action, raised again.
  ::signal(signal, SIG_DFL);
  ::raise(signal);
}

}  // namespace

void installSafeStateHandler(int socketFd, const SafeStateOptions& options, Time cycle) {
  HandlerState& s = handlerState();
  s.options = options;
  s.cycleSeconds = static_cast<float>(toSeconds(cycle));
  s.fd.store(socketFd);
  struct sigaction a {};
  a.sa_handler = onFatalSignal;
  sigemptyset(&a.sa_mask);
  a.sa_flags = 0;  // the handler restores the default action itself, after the plan
  for (int sig : kFatalSignals)
    ::sigaction(sig, &a, nullptr);
}

void safeStateMeasured(const JointArray<float>& position) noexcept {
  HandlerState& s = handlerState();
  for (std::size_t j = 0; j < kJointCount; ++j)
    s.measured[j].store(position[j], std::memory_order_relaxed);
}

void removeSafeStateHandler() {
  handlerState().fd.store(-1);
  for (int sig : kFatalSignals)
    ::signal(sig, SIG_DFL);
}

}  // namespace splkit
