#include "framework/Mailbox.h"

#include <algorithm>

#include "framework/ExecutionContext.h"

namespace splkit {

void Mailbox::post(std::function<void()> work) {
  ExecutionContext& ctx = currentContext();
  Item item{ctx.tick, ctx.threadIndex, ctx.postSequence++, std::move(work)};
  std::lock_guard lock(mutex_);
  items_.push_back(std::move(item));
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

void Mailbox::run(std::vector<Item>& items) {
  for (auto& item : items)
    item.work();
  items.clear();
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
