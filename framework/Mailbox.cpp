#include "framework/Mailbox.h"

#include <algorithm>

#include "framework/ExecutionContext.h"

namespace splkit {

bool Mailbox::post(std::function<void()> work) {
  ExecutionContext& ctx = currentContext();
  std::lock_guard lock(mutex_);
  if (closed_) return false;
  items_.push_back(Item{ctx.tick, ctx.threadIndex, ctx.postSequence++, std::move(work)});
  return true;
}

void Mailbox::close() {
  std::lock_guard lock(mutex_);
  closed_ = true;
}

void Mailbox::open() {
  std::lock_guard lock(mutex_);
  closed_ = false;
}

std::vector<Mailbox::Item> Mailbox::take() {
  std::vector<Item> out;
  {
    std::lock_guard lock(mutex_);
    out.swap(items_);
  }
  std::stable_sort(out.begin(), out.end(), [](const Item& a, const Item& b) {
    if (a.tick != b.tick) return a.tick < b.tick;
    if (a.poster != b.poster) return a.poster < b.poster;
    return a.sequence < b.sequence;
  });
  return out;
}

std::size_t Mailbox::run(std::vector<Item>& items, const std::function<void(const char*)>& onError) {
  std::size_t failed = 0;
  for (auto& item : items) {
    try {
      item.work();
    } catch (const std::exception& e) {
      ++failed;
      if (onError) onError(e.what());
    } catch (...) {
      ++failed;
      if (onError) onError("unknown exception");
    }
  }
  items.clear();
  return failed;
}

std::size_t Mailbox::deliver() {
  auto items = take();
  const std::size_t n = items.size();
  run(items);
  return n;
}

std::size_t Mailbox::pending() const {
  std::lock_guard lock(mutex_);
  return items_.size();
}

}  // namespace splkit
