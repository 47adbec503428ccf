#pragma once

#include <atomic>
#include <chrono>

#include "framework/Time.h"

namespace splkit {

// Wall clock, counted from construction (steady: never jumps).
class RealTimeClock final : public Clock {
 public:
  RealTimeClock() : origin_(std::chrono::steady_clock::now()) {}
  Time now() const override {
    return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now() - origin_)
        .count();
  }
  std::chrono::steady_clock::time_point origin() const { return origin_; }

 private:
  std::chrono::steady_clock::time_point origin_;
};

// Time that moves only when the simulator (or a test) says so.
class LockstepClock final : public Clock {
 public:
  Time now() const override { return now_.load(std::memory_order_acquire); }
  void set(Time t) { now_.store(t, std::memory_order_release); }

 private:
  std::atomic<Time> now_{0};
};

}  // namespace splkit
