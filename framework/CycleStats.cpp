#include "framework/CycleStats.h"

#include <algorithm>
#include <bit>

namespace splkit {

int LatencyHistogram::bucketOf(std::uint64_t v) {
  if (v < kSub) return static_cast<int>(v);
  const int octave = 63 - std::countl_zero(v);  // v in [2^octave, 2^(octave+1))
  const auto sub = static_cast<int>((v >> (octave - 3)) & (kSub - 1));
  return (octave - 2) * kSub + sub;
}

std::uint64_t LatencyHistogram::upperEdge(int bucket) {
  if (bucket < kSub) return static_cast<std::uint64_t>(bucket);
  const int octave = bucket / kSub + 2;
  const int sub = bucket % kSub;
  return (std::uint64_t{1} << octave) + (static_cast<std::uint64_t>(sub + 1) << (octave - 3)) - 1;
}

void LatencyHistogram::record(Time nanoseconds) {
  const std::uint64_t v = nanoseconds < 0 ? 0 : static_cast<std::uint64_t>(nanoseconds);
  buckets_[static_cast<std::size_t>(bucketOf(v))].fetch_add(1, std::memory_order_relaxed);
  count_.fetch_add(1, std::memory_order_relaxed);
  sum_.fetch_add(v, std::memory_order_relaxed);
  std::uint64_t m = max_.load(std::memory_order_relaxed);
  while (v > m && !max_.compare_exchange_weak(m, v, std::memory_order_relaxed)) {
  }
}

double LatencyHistogram::meanMicros() const {
  const auto n = count();
  return n == 0 ? 0.0
                : static_cast<double>(sum_.load(std::memory_order_relaxed)) / static_cast<double>(n) * 1e-3;
}

double LatencyHistogram::percentileMicros(double p) const {
  const auto n = count();
  if (n == 0) return 0.0;
  const auto rank = static_cast<std::uint64_t>(p * static_cast<double>(n - 1)) + 1;
  std::uint64_t seen = 0;
  for (int b = 0; b < kBuckets; ++b) {
    seen += buckets_[static_cast<std::size_t>(b)].load(std::memory_order_relaxed);
    if (seen >= rank) {
      const auto edge = static_cast<double>(upperEdge(b));
      return std::min(edge, static_cast<double>(max_.load(std::memory_order_relaxed))) * 1e-3;
    }
  }
  return maxMicros();
}

}  // namespace splkit
