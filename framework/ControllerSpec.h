#pragma once

// What config/threads.yaml says: the threads, how each is paced (a period, or an event that triggers
// it), their modules, the watchdog, and keys that come from outside the controller's modules.
//
//   threads:
//     - name: action
//       period_ms: 12           # or rate_hz: 83.3, or trigger: <event> (optionally with a period for the
//       watchdog) realtime: true          # ask for SCHED_FIFO in real-time runs (logged fallback where not
//       permitted) priority: 50 modules: [BodySensors, MotionEngine, BodyActuators]
//   watchdog: {watch: [planning], missed_cycles: 10, report_to: action}
//   external_keys: [tool.request]

#include <cstdint>
#include <string>
#include <vector>

#include "framework/Config.h"
#include "framework/Time.h"

namespace splkit {

struct ThreadSpec {
  std::string name;
  // Period as an exact fraction of nanoseconds (1/30 s is 1e9/30): due(k) = k * periodNs / periodDen.
  std::int64_t periodNs = 0;  // 0: no period (trigger only)
  std::int64_t periodDen = 1;
  std::string trigger;  // event name, empty for periodic threads
  bool realtime = false;
  int priority = 50;
  std::vector<std::string> modules;
  std::vector<SourceLocation> moduleLocations;
  SourceLocation where;

  bool periodic() const { return trigger.empty(); }
  Time due(std::int64_t k) const {
    // 128-bit product: k * periodNs overflows 64 bits on long runs at high rates.
    __extension__ typedef __int128 Wide;
    return static_cast<Time>(static_cast<Wide>(k) * periodNs / periodDen);
  }
};

struct WatchdogSpec {
  std::vector<std::string> watch;
  int missedCycles = 5;
  std::string reportTo;  // thread that receives controller.watchdog; empty: no watchdog
};

struct ControllerSpec {
  std::vector<ThreadSpec> threads;
  WatchdogSpec watchdog;
  std::vector<std::string> externalKeys;
  SourceLocation where;
};

// Parses and checks the spec (names, pacing, references between threads); errors carry file:line.
ControllerSpec parseControllerSpec(const ConfigNode& root);

}  // namespace splkit
