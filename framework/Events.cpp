#include "framework/Events.h"

#include <algorithm>

namespace splkit {

detail::EventInfo* EventBus::declare(std::string_view name, std::type_index type, std::string typeName,
                                     EventKind kind, std::size_t history) {
  std::lock_guard lock(mutex_);
  auto it = events_.find(std::string(name));
  if (it != events_.end()) {
    if (it->second->type != type || it->second->kind != kind) {
      throw MemoryError("event '" + std::string(name) + "' is declared as " + it->second->typeName +
                        (it->second->kind == EventKind::MicroEvent ? " (micro-event)" : "") + ", not as " +
                        typeName + (kind == EventKind::MicroEvent ? " (micro-event)" : ""));
    }
    return it->second.get();
  }
  auto info =
      std::make_unique<detail::EventInfo>(std::string(name), type, std::move(typeName), kind, history);
  auto* raw = info.get();
  events_.emplace(raw->name, std::move(info));
  order_.push_back(raw);
  return raw;
}

detail::EventInfo* EventBus::find(std::string_view name, std::type_index type,
                                  const std::string& typeName) const {
  std::lock_guard lock(mutex_);
  auto it = events_.find(std::string(name));
  if (it == events_.end()) throw MemoryError("no event named '" + std::string(name) + "' was declared");
  if (it->second->type != type) {
    throw MemoryError("event '" + std::string(name) + "' carries " + it->second->typeName + ", not " +
                      typeName);
  }
  return it->second.get();
}

void EventBus::raise(detail::EventInfo& info, std::shared_ptr<const void> record, Time& time,
                     std::uint64_t& sequence) {
  std::shared_ptr<const std::vector<detail::EventSubscriber>> subscribers;
  {
    std::lock_guard lock(info.mutex);
    time = now_();
    sequence = ++info.raised;
    info.lastRaised = time;
    if (info.historyCapacity > 0) {
      info.history.push_back(record);
      while (info.history.size() > info.historyCapacity)
        info.history.pop_front();
    }
    subscribers = info.subscribers;
  }
  // Callbacks run without the lock so that they may raise, subscribe or unsubscribe themselves.
  for (const auto& s : *subscribers) {
    if (s.mailbox != nullptr) {
      s.mailbox->post([call = s.call, record, time] { call(record, time); });
    } else {
      s.call(record, time);
    }
  }
}

SubscriptionId EventBus::subscribe(detail::EventInfo& info,
                                   std::function<void(const std::shared_ptr<const void>&, Time)> call,
                                   Mailbox* mailbox) {
  SubscriptionId id;
  {
    std::lock_guard lock(mutex_);
    id = nextSubscription_++;
  }
  std::lock_guard lock(info.mutex);
  auto next = std::make_shared<std::vector<detail::EventSubscriber>>(*info.subscribers);
  next->push_back({id, std::move(call), mailbox});
  info.subscribers = std::move(next);
  return id;
}

SubscriptionId EventBus::subscribeToEvent(std::string_view name, std::function<void(Time)> callback,
                                          Delivery delivery) {
  detail::EventInfo* info;
  {
    std::lock_guard lock(mutex_);
    auto it = events_.find(std::string(name));
    if (it == events_.end()) throw MemoryError("no event named '" + std::string(name) + "' was declared");
    info = it->second.get();
  }
  return subscribe(
      *info, [cb = std::move(callback)](const std::shared_ptr<const void>&, Time time) { cb(time); },
      delivery.mailbox);
}

void EventBus::unsubscribe(SubscriptionId id) {
  std::lock_guard outer(mutex_);
  for (auto* info : order_) {
    std::lock_guard lock(info->mutex);
    const auto& subs = *info->subscribers;
    if (std::none_of(subs.begin(), subs.end(), [id](const auto& s) { return s.id == id; })) continue;
    auto next = std::make_shared<std::vector<detail::EventSubscriber>>();
    for (const auto& s : subs) {
      if (s.id != id) next->push_back(s);
    }
    info->subscribers = std::move(next);
    return;
  }
}

std::vector<EventDescription> EventBus::listEvents() const {
  std::lock_guard outer(mutex_);
  std::vector<EventDescription> out;
  for (const auto* info : order_) {
    std::lock_guard lock(info->mutex);
    out.push_back(
        {info->name, info->typeName, info->kind, info->raised, info->lastRaised, info->subscribers->size()});
  }
  return out;
}

}  // namespace splkit
