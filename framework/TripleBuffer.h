#pragma once

#include <atomic>
#include <cstdint>

namespace splkit {

// Single-producer single-consumer triple buffer. The writer fills back(), publish() swaps it with the
// middle slot; the reader's acquire() swaps the middle slot with its front() if something new arrived.
// Neither side ever waits for the other, and the reader keeps a whole, consistent front() for as long as
// it likes (a thread's cycle). The exchange uses acq_rel so that everything the writer wrote into the
// buffer before publish() is visible to the reader after the acquire() that takes it.
template <class T>
class TripleBuffer {
 public:
  TripleBuffer() = default;
  template <class Init>
  explicit TripleBuffer(const Init& init) : buffers_{T(init), T(init), T(init)} {}

  T& back() { return buffers_[back_]; }
  void publish() {
    const std::uint8_t previous =
        middle_.exchange(static_cast<std::uint8_t>(back_ | kFresh), std::memory_order_acq_rel);
    back_ = previous & kIndexMask;
  }

  // Returns true when a newer buffer was taken.
  bool acquire() {
    if ((middle_.load(std::memory_order_relaxed) & kFresh) == 0) return false;
    const std::uint8_t previous = middle_.exchange(front_, std::memory_order_acq_rel);
    front_ = previous & kIndexMask;
    return true;
  }
  const T& front() const { return buffers_[front_]; }

  // Setup only (no concurrent access): all three buffers, e.g. to size them.
  T& buffer(int i) { return buffers_[i]; }

 private:
  static constexpr std::uint8_t kFresh = 4;
  static constexpr std::uint8_t kIndexMask = 3;
  T buffers_[3];
  std::uint8_t back_ = 0;   // writer-owned
  std::uint8_t front_ = 1;  // reader-owned
  std::atomic<std::uint8_t> middle_{2};
};

}  // namespace splkit
