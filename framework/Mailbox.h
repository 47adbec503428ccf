#pragma once

#include <cstdint>
#include <functional>
#include <mutex>
#include <vector>

namespace splkit {

// Work posted to one consumer (a controller thread, or any thread that calls deliver()). Posts from many
// threads are delivered in an order that does not depend on the OS scheduler: by lockstep tick, then by
// the posting controller thread, then by that thread's own post order. In lockstep the controller takes
// the mailbox between ticks, so a run with the same inputs delivers the same calls in the same order.
class Mailbox {
 public:
  void post(std::function<void()> work);
  // Runs everything posted so far, in the deterministic order; returns how many ran.
  std::size_t deliver();
  std::size_t pending() const;

  struct Item {
    std::uint64_t tick;
    int poster;
    std::uint64_t sequence;
    std::function<void()> work;
  };
  std::vector<Item> take();
  static void run(std::vector<Item>& items);

 private:
  mutable std::mutex mutex_;
  std::vector<Item> items_;
};

}  // namespace splkit
