#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <string>
#include <vector>

#include "framework/Time.h"

namespace splkit {

// A lock-free latency histogram: written by one thread each cycle, read by anyone. Buckets are powers of
// two split in 8, so a percentile is within 1/8 of an octave (about 9 %) of the true value.
class LatencyHistogram {
 public:
  void record(Time nanoseconds);
  std::uint64_t count() const { return count_.load(std::memory_order_relaxed); }
  double meanMicros() const;
  double maxMicros() const { return static_cast<double>(max_.load(std::memory_order_relaxed)) * 1e-3; }
  double percentileMicros(double p) const;  // upper edge of the bucket holding the p-quantile

 private:
  static constexpr int kSub = 8;
  static constexpr int kBuckets = 64 * kSub;
  static int bucketOf(std::uint64_t v);
  static std::uint64_t upperEdge(int bucket);
  std::array<std::atomic<std::uint64_t>, kBuckets> buckets_{};
  std::atomic<std::uint64_t> count_{0};
  std::atomic<std::uint64_t> sum_{0};
  std::atomic<std::uint64_t> max_{0};
};

struct ThreadStats {
  std::string name;
  std::uint64_t cycles = 0;
  std::uint64_t overruns = 0;  // cycles that took longer than the period
  std::uint64_t skipped = 0;   // due cycles that did not run (late, or paused)
  std::uint64_t errors = 0;    // exceptions thrown by modules, caught and reported
  double durationMeanUs = 0, durationP99Us = 0, durationMaxUs = 0;
  double jitterP99Us = 0, jitterMaxUs = 0;  // real time only: start - due
  bool realtimeScheduling = false;          // SCHED_FIFO granted
};

}  // namespace splkit
