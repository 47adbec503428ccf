#pragma once

// The controller creates the modules named in config/threads.yaml, orders each thread's modules by their
// declared inputs and outputs, freezes the memory layout, and runs the threads:
//
// - Lockstep: time moves only in stepTo(). Each due cycle runs at its exact due time. All threads due at
//   one instant first take their snapshots (and their mailboxes), then run (in parallel on their own OS
//   threads, or one after another), then publish; nobody sees a publish of the same instant. So results
//   are bit-identical for the same inputs, whatever the OS scheduler does.
// - Real time: each thread sleeps until its next due time on the wall clock (absolute deadlines, so no
//   drift), or waits for its trigger event. The action thread asks for SCHED_FIFO where permitted.
//
// A watchdog writes controller.watchdog into one thread (normally action) each cycle: which watched
// threads have missed more than N cycles, so that thread can bring the body to a safe stance.

#include <atomic>
#include <memory>
#include <string>
#include <vector>

#include "framework/Broker.h"
#include "framework/Clocks.h"
#include "framework/ControllerSpec.h"
#include "framework/CycleStats.h"
#include "framework/Memory.h"
#include "framework/ModuleFactory.h"

namespace splkit {

// A wiring error: unknown module, missing or duplicate provider, dependency cycle.
class ControllerError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct WatchdogStatus {
  bool stalled = false;
  std::uint32_t stalledThreads = 0;  // bit i: the i-th thread of threads.yaml (0-based)
  std::int64_t worstMissedCycles = 0;

  template <class V>
  void visit(V&& v) const {
    v("stalled", stalled), v("stalledThreads", stalledThreads), v("worstMissedCycles", worstMissedCycles);
  }
};
inline constexpr const char* kWatchdogKey = "controller.watchdog";

enum class ClockMode { Lockstep, RealTime };

struct ControllerOptions {
  ClockMode mode = ClockMode::Lockstep;
  bool parallel = true;         // lockstep: run the threads due at one instant on their own OS threads
  bool recordJitter = false;    // real time: keep every cycle's start jitter (benchmarks)
  bool requestRealtime = true;  // real time: ask for SCHED_FIFO on threads marked realtime
};

class Controller {
 public:
  Controller(Memory& memory, Broker& broker, const ModuleFactory& factory,
             ModuleEnvironment environment = {});
  ~Controller();
  Controller(const Controller&) = delete;
  Controller& operator=(const Controller&) = delete;

  // threads: the threads.yaml root; parameters: a map from module name to its parameter section.
  void configure(const ConfigNode& threads, const ConfigNode& parameters = {});
  void configure(const ControllerSpec& spec, const ConfigNode& parameters = {});

  void start(const ControllerOptions& options = {});
  void stepTo(Time t);  // lockstep only
  void stop();
  bool running() const { return running_; }

  Time now() const;
  const Clock& clock() const;
  std::vector<std::string> threadNames() const;
  std::vector<std::string> order(const std::string& thread) const;  // modules in run order
  std::vector<ThreadStats> stats() const;
  // Start jitter of every real-time cycle of a thread (with recordJitter), in nanoseconds.
  std::vector<Time> jitterSamples(const std::string& thread) const;
  std::uint64_t digest() const;  // call between steps or after stop
  std::uint64_t ticks() const { return tick_; }

  // Fault injection: a paused thread skips its cycles (the watchdog then trips), as a crashed or hung
  // thread would. Lockstep: takes effect at the next tick.
  void setPaused(const std::string& thread, bool paused);

  struct Runtime;
  struct Wiring;  // while configure() runs: who provides which key

 private:
  void createModules(const ConfigNode& parameters);
  void checkParameterNames(const ConfigNode& parameters) const;
  Wiring collectProviders();
  void setUpWatchdog(const Wiring& wiring);
  void checkInputsProvided(const Wiring& wiring) const;
  void orderModules(Runtime& rt, const Wiring& wiring);
  void freezeMemory(const Wiring& wiring);
  void attachAndInit();
  void subscribeTriggers();
  Runtime& runtime(const std::string& thread) const;
  void runCycle(Runtime& rt, Time t, std::uint64_t tick);
  void runTick(Time t);
  void lockstepWorker(Runtime& rt);
  void realtimeWorker(Runtime& rt);
  void writeWatchdog(Runtime& rt, Time t);
  void finishCycle(Runtime& rt, Time t);

  Memory& memory_;
  Broker& broker_;
  const ModuleFactory& factory_;
  ModuleEnvironment environment_;
  ControllerSpec spec_;
  std::vector<std::unique_ptr<Runtime>> threads_;
  ControllerOptions options_;
  LockstepClock lockstepClock_;
  RealTimeClock realClock_;
  const Clock* clock_ = &lockstepClock_;
  bool configured_ = false;
  bool configureAttempted_ = false;
  bool started_ = false;
  bool running_ = false;
  std::atomic<bool> stopping_{false};
  std::uint64_t tick_ = 0;
  Time startTime_ = 0;
  int watchdogReporter_ = -1;
  std::vector<int> watched_;
  Key<WatchdogStatus> watchdogKey_;
};

}  // namespace splkit
