#pragma once

// Runs the splkit program on one bad input and records how it ended: exit status or signal, what it
// printed, its wall time and its peak memory (the figures the bad-input suite reports).

#include <cstddef>
#include <string>
#include <vector>

namespace splkit::badinput {

struct ChildLimits {
  // Address-space limit (RLIMIT_AS) in bytes; 0 for none (sanitizer builds reserve terabytes of shadow
  // memory). With it, an unbounded reader fails fast as an allocation failure the suite then flags.
  std::size_t addressSpaceBytes = 0;
  // A hang guard, not a performance check: a child still running after this is killed and reported.
  double killAfterSeconds = 60.0;
};

struct ChildResult {
  int exitCode = -1;  // -1 when killed by a signal
  int signal = 0;
  bool killedByGuard = false;
  std::string out, err;
  double wallSeconds = 0.0;
  std::size_t peakRssBytes = 0;
};

// `argv[0]` is the executable's path; runs in `workDir` with `environment` added to the current one.
ChildResult runChild(const std::vector<std::string>& argv, const std::string& workDir,
                     const std::vector<std::string>& environment, const ChildLimits& limits);

}  // namespace splkit::badinput
