#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <thread>

#include "framework/Broker.h"
#include "framework/Controller.h"
#include "framework/Logging.h"
#include "modules/app/bench/Benchmarks.h"

namespace splkit {

namespace {

// Spins the CPU for a configured time each cycle: stands in for vision or planning load.
class LoadModule final : public Module {
 public:
  explicit LoadModule(std::string name, std::string output)
      : Module(std::move(name), "Busy load"), out_(this, std::move(output)) {}
  void cycle() override {
    const auto until = std::chrono::steady_clock::now() + std::chrono::microseconds(busyMicros_());
    double x = 1.0;
    while (std::chrono::steady_clock::now() < until)
      x = std::sqrt(x + 1.0);
    out_.set(x);
  }

 private:
  Output<double> out_;
  Parameter<int> busyMicros_{this, "busy_us", 0, "Busy time per cycle", 0, 1'000'000};
};

// A light action-thread module: reads the other threads' results, does a little arithmetic.
class ActionModule final : public Module {
 public:
  ActionModule() : Module("Action", "Light action load") {}
  void cycle() override {
    double x = a_().valueOr(0.0) + b_().valueOr(0.0);
    for (int i = 0; i < 2000; ++i)
      x = x * 0.999 + 1.0;
    out_.set(x);
  }

 private:
  Input<double> a_{this, "bench.perception", Need::Optional};
  Input<double> b_{this, "bench.planning", Need::Optional};
  Output<double> out_{this, "bench.action"};
};

struct Phase {
  std::string name;
  bool load;
  bool fifo;
};

struct PhaseResult {
  double p50 = 0, p99 = 0, max = 0;
  std::size_t cycles = 0;
  bool fifoGranted = false;
  std::uint64_t perceptionCycles = 0, planningCycles = 0;
};

PhaseResult runPhase(const Phase& phase, double seconds) {
  ModuleFactory factory;
  factory.add<ActionModule>("Action", "light");
  factory.add("Perception", "load",
              [] { return std::make_shared<LoadModule>("Perception", "bench.perception"); });
  factory.add("Planning", "load", [] { return std::make_shared<LoadModule>("Planning", "bench.planning"); });
  Memory memory;
  Broker broker;
  Controller controller(memory, broker, factory);
  // Perception busy 25 ms of each 33 ms, planning 20 ms of each 33 ms: together about 1.4 of the 2 cores.
  const std::string params = phase.load ? "Perception: {busy_us: 25000}\nPlanning: {busy_us: 20000}\n" : "{}";
  const Config threads = Config::fromString(
      "threads:\n"
      "  - {name: action, period_ms: 12, realtime: true, priority: 50, modules: [Action]}\n"
      "  - {name: perception, rate_hz: 30, modules: [Perception]}\n"
      "  - {name: planning, rate_hz: 30, modules: [Planning]}\n",
      "bench-threads.yaml");
  const Config parameters = Config::fromString(params, "bench-parameters.yaml");
  controller.configure(threads.root(), parameters.root());
  ControllerOptions options;
  options.mode = ClockMode::RealTime;
  options.recordJitter = true;
  options.requestRealtime = phase.fifo;
  controller.start(options);
  std::this_thread::sleep_for(std::chrono::duration<double>(seconds));
  controller.stop();
  auto samples = controller.jitterSamples("action");
  // The first cycles include thread start-up; they are not the steady state being measured.
  if (samples.size() > 10) samples.erase(samples.begin(), samples.begin() + 5);
  std::sort(samples.begin(), samples.end());
  PhaseResult r;
  r.cycles = samples.size();
  auto pct = [&](double p) {
    if (samples.empty()) return 0.0;
    return static_cast<double>(samples[std::min(
               samples.size() - 1, static_cast<std::size_t>(p * static_cast<double>(samples.size())))]) *
           1e-3;
  };
  r.p50 = pct(0.5);
  r.p99 = pct(0.99);
  r.max = samples.empty() ? 0.0 : static_cast<double>(samples.back()) * 1e-3;
  for (const auto& s : controller.stats()) {
    if (s.name == "action") r.fifoGranted = s.realtimeScheduling;
    if (s.name == "perception") r.perceptionCycles = s.cycles;
    if (s.name == "planning") r.planningCycles = s.cycles;
  }
  return r;
}

}  // namespace

nlohmann::json benchController(const BenchOptions& options) {
  const double seconds = options.quick ? 1.0 : options.seconds;
  const std::vector<Phase> phases = {
      {"idle", false, true},
      {"loaded", true, true},
      {"loaded_no_fifo", true, false},
  };
  nlohmann::json out;
  std::printf("controller benchmark: action thread at 83.3 Hz (12 ms), real time, %.0f s per phase\n",
              seconds);
  std::printf("  perception and planning threads at 30 Hz busy 25 ms and 20 ms per cycle when loaded\n");
  std::printf("  %-16s %8s %10s %10s %10s %6s\n", "phase", "cycles", "p50 us", "p99 us", "max us", "fifo");
  std::vector<PhaseResult> results;
  for (const auto& p : phases) {
    const PhaseResult r = runPhase(p, seconds);
    results.push_back(r);
    std::printf("  %-16s %8zu %10.1f %10.1f %10.1f %6s\n", p.name.c_str(), r.cycles, r.p50, r.p99, r.max,
                r.fifoGranted ? "yes" : "no");
    out["phases"][p.name] = {{"cycles", r.cycles},
                             {"jitter_p50_us", r.p50},
                             {"jitter_p99_us", r.p99},
                             {"jitter_max_us", r.max},
                             {"sched_fifo", r.fifoGranted},
                             {"perception_cycles", r.perceptionCycles},
                             {"planning_cycles", r.planningCycles}};
  }
  out["action_jitter_p99_us"] = results[1].p99;
  out["action_jitter_max_us"] = results[1].max;
  out["baseline_idle_jitter_p99_us"] = results[0].p99;
  out["loaded_over_idle_p99"] = results[0].p99 > 0 ? results[1].p99 / results[0].p99 : 0.0;
  out["no_fifo_over_fifo_p99"] = results[1].p99 > 0 ? results[2].p99 / results[1].p99 : 0.0;
  out["sched_fifo"] = results[1].fifoGranted;
  out["seconds_per_phase"] = seconds;
  return out;
}

}  // namespace splkit
