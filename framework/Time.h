#pragma once

#include <cstdint>

namespace splkit {

// Time on the run's clock in nanoseconds since the run started. An integer, so that lockstep schedules
// (12 ms, 1/30 s) are exact and every run with the same inputs lands on the same instants.
using Time = std::int64_t;

inline constexpr Time kNanosPerSecond = 1'000'000'000;

constexpr double toSeconds(Time t) {
  return static_cast<double>(t) * 1e-9;
}
constexpr Time fromSeconds(double seconds) {
  return static_cast<Time>(seconds * 1e9 + (seconds >= 0 ? 0.5 : -0.5));
}
constexpr Time fromMilliseconds(std::int64_t ms) {
  return ms * 1'000'000;
}
constexpr Time fromMicroseconds(std::int64_t us) {
  return us * 1'000;
}

// Source of "now" for a run: the wall clock (real time) or the lockstep clock the simulator advances.
class Clock {
 public:
  virtual ~Clock() = default;
  virtual Time now() const = 0;
};

}  // namespace splkit
