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
  // False (and nothing queued) once the mailbox is closed: its consumer has stopped.
  bool post(std::function<void()> work);
  void close();
  void open();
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
  // Runs and clears the items; an item that throws is reported through onError and the rest still run.
  static std::size_t run(std::vector<Item>& items, const std::function<void(const char*)>& onError = {});

 private:
  mutable std::mutex mutex_;
  std::vector<Item> items_;
  bool closed_ = false;
};

}  // namespace splkit
