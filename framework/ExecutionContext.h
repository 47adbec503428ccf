#pragma once

#include <cstdint>

#include "framework/Time.h"

namespace splkit {

class Memory;
class MemoryView;

// What the current OS thread is doing for the framework: which controller thread's cycle it runs (if
// any), at which time and lockstep tick, and which module. Set by the controller around each cycle;
// read by memory (to route reads and writes and stamp times), mailboxes (to order posts
// deterministically) and logging (thread and module in each line).
struct ExecutionContext {
  Memory* memory = nullptr;
  MemoryView* view = nullptr;
  int threadIndex = 0;  // 0: outside any controller thread
  const char* threadName = "main";
  const char* moduleName = "";
  std::uint64_t tick = 0;
  Time now = 0;
  std::uint64_t postSequence = 0;
  class Mailbox* mailbox = nullptr;  // the current controller thread's mailbox (replies to posts go there)
};

ExecutionContext& currentContext();

// Sets the context for a scope and restores the previous one.
class ScopedContext {
 public:
  explicit ScopedContext(const ExecutionContext& context) : saved_(currentContext()) {
    currentContext() = context;
  }
  ~ScopedContext() { currentContext() = saved_; }
  ScopedContext(const ScopedContext&) = delete;
  ScopedContext& operator=(const ScopedContext&) = delete;

 private:
  ExecutionContext saved_;
};

}  // namespace splkit
