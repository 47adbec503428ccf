#include <benchmark/benchmark.h>
#include <pthread.h>
#include <sched.h>

#include <algorithm>
#include <any>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <mutex>
#include <string>
#include <thread>
#include <unordered_map>
#include <vector>

#include "framework/Memory.h"
#include "modules/app/bench/Benchmarks.h"

namespace splkit {

namespace {

using SteadyClock = std::chrono::steady_clock;

// The design splkit replaces: NAOqi's ALMemory keeps values by string name behind a lock.
class StringKeyedMemory {
 public:
  void insertData(const std::string& name, std::any value) {
    std::lock_guard lock(mutex_);
    values_[name] = std::move(value);
  }
  std::any getData(const std::string& name) {
    std::lock_guard lock(mutex_);
    return values_.at(name);
  }

 private:
  std::mutex mutex_;
  std::unordered_map<std::string, std::any> values_;
};

template <class F>
double nanosPerOp(std::size_t iterations, F&& body) {
  // Best of five rounds: the figure is what the code costs, not what a preempted round cost.
  double best = 1e30;
  for (int round = 0; round < 5; ++round) {
    const auto start = SteadyClock::now();
    for (std::size_t i = 0; i < iterations; ++i)
      body(i);
    const auto ns = std::chrono::duration<double, std::nano>(SteadyClock::now() - start).count();
    best = std::min(best, ns / static_cast<double>(iterations));
  }
  return best;
}

void pinTo(int cpu) {
  if (std::thread::hardware_concurrency() < 2) return;
  cpu_set_t set;
  CPU_ZERO(&set);
  CPU_SET(static_cast<unsigned>(cpu), &set);
  pthread_setaffinity_np(pthread_self(), sizeof(set), &set);
}

std::vector<std::string> keyNames(int n) {
  std::vector<std::string> names;
  for (int i = 0; i < n; ++i)
    names.push_back("Device/SubDeviceList/Joint" + std::to_string(i) + "/Position/Sensor/Value");
  return names;
}

constexpr int kKeys = 100;

struct AccessTimes {
  double typedWrite = 0, typedRead = 0, baselineWrite = 0, baselineRead = 0;  // ns per operation
};

AccessTimes timeAccess(std::size_t iterations, const std::vector<std::string>& names) {
  AccessTimes t;
  // splkit: typed keys, one thread's view (what a module's Input/Output does).
  Memory memory;
  std::vector<Key<double>> keys;
  for (const auto& n : names)
    keys.push_back(memory.key<double>(n));
  std::unordered_map<KeyId, int> owners;
  for (const auto& k : keys)
    owners[k.id()] = 1;
  memory.freeze({"bench"}, owners);
  MemoryView& view = memory.view(1);
  for (const auto& k : keys)
    view.write(k, 1.0);
  t.typedWrite = nanosPerOp(iterations, [&](std::size_t i) {
    view.write(keys[i % kKeys], static_cast<double>(i));
    benchmark::ClobberMemory();
  });
  // Each read's value is forced into a register (DoNotOptimize), with no dependency between reads.
  t.typedRead = nanosPerOp(
      iterations, [&](std::size_t i) { benchmark::DoNotOptimize(view.read(keys[i % kKeys]).value()); });

  StringKeyedMemory baseline;
  for (const auto& n : names)
    baseline.insertData(n, 1.0);
  t.baselineWrite = nanosPerOp(
      iterations, [&](std::size_t i) { baseline.insertData(names[i % kKeys], static_cast<double>(i)); });
  t.baselineRead = nanosPerOp(iterations, [&](std::size_t i) {
    benchmark::DoNotOptimize(std::any_cast<double>(baseline.getData(names[i % kKeys])));
  });
  return t;
}

// Returns the latencies seen (us), sorted.
std::vector<double> exchangeLatencies(int messages) {
  // Cross-thread exchange: a writer on one core publishes its cycle (stamped with the wall clock), a
  // reader on the other core polls with acquire() and measures how late it saw each publish.
  Memory exchangeMemory;
  auto stamp = exchangeMemory.key<std::int64_t>("bench.stamp");
  auto payload = exchangeMemory.key<std::array<double, 16>>("bench.payload");
  exchangeMemory.freeze({"writer", "reader"}, {{stamp.id(), 1}, {payload.id(), 1}});
  MemoryView& writer = exchangeMemory.view(1);
  MemoryView& reader = exchangeMemory.view(2);
  std::vector<double> latencies;
  latencies.reserve(static_cast<std::size_t>(messages));
  std::atomic<bool> readerReady{false};
  std::atomic<bool> done{false};
  std::thread readerThread([&] {
    pinTo(1);
    std::uint64_t seen = 0;
    readerReady = true;
    while (!done.load(std::memory_order_relaxed)) {
      reader.acquire();
      const Ref<std::int64_t> r = reader.read(stamp);
      if (r.sequence() != seen && r.written()) {
        const auto now =
            std::chrono::duration_cast<std::chrono::nanoseconds>(SteadyClock::now().time_since_epoch())
                .count();
        latencies.push_back(static_cast<double>(now - r.value()) * 1e-3);
        seen = r.sequence();
      }
    }
  });
  pinTo(0);
  while (!readerReady)
    std::this_thread::yield();
  for (int m = 0; m < messages; ++m) {
    const auto t0 = SteadyClock::now();
    while (SteadyClock::now() - t0 < std::chrono::microseconds(20)) {
    }
    writer.write(payload, std::array<double, 16>{static_cast<double>(m)});
    writer.write(
        stamp,
        std::chrono::duration_cast<std::chrono::nanoseconds>(SteadyClock::now().time_since_epoch()).count());
    writer.publish();
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(5));
  done = true;
  readerThread.join();
  std::sort(latencies.begin(), latencies.end());
  return latencies;
}

}  // namespace

nlohmann::json benchMemory(const BenchOptions& options) {
  const std::size_t iterations = options.quick ? 200'000 : 5'000'000;
  const auto names = keyNames(kKeys);
  const AccessTimes t = timeAccess(iterations, names);
  const double typedWrite = t.typedWrite, typedRead = t.typedRead, baselineWrite = t.baselineWrite,
               baselineRead = t.baselineRead;
  const int messages = options.quick ? 20'000 : 200'000;
  const std::vector<double> latencies = exchangeLatencies(messages);
  auto pct = [&](double p) {
    if (latencies.empty()) return 0.0;
    return latencies[std::min(latencies.size() - 1,
                              static_cast<std::size_t>(p * static_cast<double>(latencies.size())))];
  };

  nlohmann::json out = {
      {"typed_write_ns", typedWrite},
      {"typed_read_ns", typedRead},
      {"baseline_write_ns", baselineWrite},
      {"baseline_read_ns", baselineRead},
      {"read_speedup", baselineRead / typedRead},
      {"write_speedup", baselineWrite / typedWrite},
      {"exchange_latency_p50_us", pct(0.50)},
      {"exchange_latency_p99_us", pct(0.99)},
      {"exchange_latency_max_us", latencies.empty() ? 0.0 : latencies.back()},
      {"exchange_messages_seen", latencies.size()},
      {"exchange_messages_sent", messages},
      {"keys", kKeys},
      {"iterations", iterations},
      {"baseline", "std::mutex + std::unordered_map<std::string, std::any> (ALMemory-like), same keys"},
  };
  std::printf("memory benchmark (%d double keys, best of 5 rounds of %zu ops)\n", kKeys, iterations);
  std::printf("  %-34s %10s %10s %8s\n", "", "splkit", "baseline", "ratio");
  std::printf("  %-34s %10.2f %10.2f %8.1fx\n", "write ns", typedWrite, baselineWrite,
              baselineWrite / typedWrite);
  std::printf("  %-34s %10.2f %10.2f %8.1fx\n", "read ns", typedRead, baselineRead, baselineRead / typedRead);
  std::printf("  cross-thread exchange: p50 %.2f us, p99 %.2f us, max %.1f us (%zu of %d publishes seen)\n",
              pct(0.5), pct(0.99), latencies.empty() ? 0.0 : latencies.back(), latencies.size(), messages);
  return out;
}

}  // namespace splkit
