#include "tests/bad_input/ChildProcess.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

namespace splkit::badinput {

namespace {

// In the child between fork and exec: only async-signal-safe calls.
[[noreturn]] void execChild(char* const* argv, char* const* envp, const std::string& workDir,
                            const ChildLimits& limits, int outFd, int errFd) {
  ::dup2(outFd, STDOUT_FILENO);
  ::dup2(errFd, STDERR_FILENO);
  const int devNull = ::open("/dev/null", O_RDONLY);
  if (devNull >= 0) ::dup2(devNull, STDIN_FILENO);
  if (::chdir(workDir.c_str()) != 0) ::_exit(126);
  if (limits.addressSpaceBytes > 0) {
    const rlimit as{limits.addressSpaceBytes, limits.addressSpaceBytes};
    ::setrlimit(RLIMIT_AS, &as);
  }
  ::execve(argv[0], argv, envp);
  ::_exit(127);
}

// A null-terminated array of pointers into `strings` (which must outlive it).
std::vector<char*> pointers(std::vector<std::string>& strings) {
  std::vector<char*> out;
  for (std::string& s : strings)
    out.push_back(s.data());
  out.push_back(nullptr);
  return out;
}

// Reads both pipes until they close or the guard fires; true when the guard fired.
bool drain(int outFd, int errFd, std::string& out, std::string& err, double killAfterSeconds,
           std::chrono::steady_clock::time_point start) {
  pollfd fds[2] = {{outFd, POLLIN, 0}, {errFd, POLLIN, 0}};
  std::string* sinks[2] = {&out, &err};
  int open = 2;
  char buffer[65536];
  while (open > 0) {
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (elapsed > killAfterSeconds) return true;
    if (::poll(fds, 2, 100) < 0 && errno != EINTR) return false;
    for (int i = 0; i < 2; ++i) {
      if (fds[i].fd < 0 || fds[i].revents == 0) continue;
      const ssize_t n = ::read(fds[i].fd, buffer, sizeof buffer);
      if (n > 0) {
        // Keep a bounded amount: a child that floods its output is itself a finding, shown cut short.
        if (sinks[i]->size() < (1u << 20)) sinks[i]->append(buffer, static_cast<std::size_t>(n));
      } else if (n == 0 || errno != EINTR) {
        fds[i].fd = -1;
        --open;
      }
    }
  }
  return false;
}

}  // namespace

ChildResult runChild(const std::vector<std::string>& argv, const std::string& workDir,
                     const std::vector<std::string>& environment, const ChildLimits& limits) {
  int outPipe[2], errPipe[2];
  if (::pipe2(outPipe, O_CLOEXEC) != 0 || ::pipe2(errPipe, O_CLOEXEC) != 0)
    throw std::runtime_error(std::string("pipe: ") + std::strerror(errno));
  // Everything the child needs is built before fork(): after it, only async-signal-safe calls.
  // The additions come first: getenv() finds the first of two entries with one name.
  std::vector<std::string> args = argv, env = environment;
  for (char** e = environ; *e != nullptr; ++e)
    env.emplace_back(*e);
  const std::vector<char*> argp = pointers(args), envp = pointers(env);
  const auto start = std::chrono::steady_clock::now();
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error(std::string("fork: ") + std::strerror(errno));
  if (pid == 0) execChild(argp.data(), envp.data(), workDir, limits, outPipe[1], errPipe[1]);
  ::close(outPipe[1]);
  ::close(errPipe[1]);
  ChildResult r;
  r.killedByGuard = drain(outPipe[0], errPipe[0], r.out, r.err, limits.killAfterSeconds, start);
  if (r.killedByGuard) ::kill(pid, SIGKILL);
  ::close(outPipe[0]);
  ::close(errPipe[0]);
  int status = 0;
  rusage usage{};
  while (::wait4(pid, &status, 0, &usage) < 0 && errno == EINTR) {
  }
  r.wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  r.peakRssBytes = static_cast<std::size_t>(usage.ru_maxrss) * 1024;  // Linux reports KiB
  if (WIFEXITED(status)) r.exitCode = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) r.signal = WTERMSIG(status);
  return r;
}

}  // namespace splkit::badinput
