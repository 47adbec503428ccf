#pragma once

// NAOqi-style events: declared by name and type, raised with a value, delivered to subscribers either at
// once in the raiser's thread or queued to a subscriber's mailbox (a controller thread delivers its
// mailbox at the start of its next cycle). Events keep a short history; micro-events keep none.
// An event's sequence numbers and history follow the order of raises; if two threads raise the same
// event at one lockstep instant, that order is the scheduler's. Give each event a single raiser.
// Subscribers must unsubscribe before whatever their callback touches is destroyed (Module::subscribe
// and the controller do this for modules).

#include <any>
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <string_view>
#include <typeindex>
#include <unordered_map>
#include <vector>

#include "framework/Mailbox.h"
#include "framework/MemoryTypes.h"
#include "framework/Time.h"

namespace splkit {

enum class EventKind : std::uint8_t { Event, MicroEvent };

template <class T>
struct EventRecord {
  T value;
  Time time = 0;
  std::uint64_t sequence = 0;  // 1 for the first raise
};

using SubscriptionId = std::uint64_t;

// Where a subscriber's callback runs.
struct Delivery {
  static Delivery inRaiserThread() { return {}; }
  static Delivery queuedTo(Mailbox& mailbox) { return Delivery{&mailbox}; }
  Mailbox* mailbox = nullptr;
};

struct EventDescription {
  std::string name;
  std::string type;
  EventKind kind;
  std::uint64_t raised;
  Time lastRaised;
  std::size_t subscribers;
};

class EventBus;

namespace detail {
struct EventSubscriber {
  SubscriptionId id;
  std::function<void(const std::shared_ptr<const void>&, Time)> call;
  Mailbox* mailbox;
};
struct EventInfo {
  EventInfo(std::string n, std::type_index t, std::string tn, EventKind k, std::size_t h)
      : name(std::move(n)), type(t), typeName(std::move(tn)), kind(k), historyCapacity(h) {}
  std::string name;
  std::type_index type;
  std::string typeName;
  EventKind kind;
  std::size_t historyCapacity;
  mutable std::mutex mutex;
  std::uint64_t raised = 0;
  Time lastRaised = 0;
  std::deque<std::shared_ptr<const void>> history;  // EventRecord<T>, newest last
  std::shared_ptr<const std::vector<EventSubscriber>> subscribers =
      std::make_shared<std::vector<EventSubscriber>>();
};
}  // namespace detail

template <class T>
class EventKey {
 public:
  EventKey() = default;
  bool valid() const { return info_ != nullptr; }
  const std::string& name() const { return info_->name; }

 private:
  friend class EventBus;
  explicit EventKey(detail::EventInfo* info) : info_(info) {}
  detail::EventInfo* info_ = nullptr;
};

class EventBus {
 public:
  explicit EventBus(std::function<Time()> now) : now_(std::move(now)) {}

  // Declares (or finds, when name and type match) an event. A type mismatch on a name is a MemoryError.
  template <class T>
  EventKey<T> declareEvent(std::string_view name, EventKind kind = EventKind::Event,
                           std::size_t history = 16) {
    return EventKey<T>(
        declare(name, typeid(T), typeName<T>(), kind, kind == EventKind::MicroEvent ? 0 : history));
  }
  // Finds a declared event; unknown name or other type is a MemoryError.
  template <class T>
  EventKey<T> event(std::string_view name) const {
    return EventKey<T>(find(name, typeid(T), typeName<T>()));
  }

  template <class T>
  void raiseEvent(const EventKey<T>& key, T value) {
    auto record = std::make_shared<EventRecord<T>>();
    record->value = std::move(value);
    raise(*key.info_, record, record->time, record->sequence);
  }

  template <class T>
  SubscriptionId subscribeToEvent(const EventKey<T>& key, std::function<void(const EventRecord<T>&)> callback,
                                  Delivery delivery = Delivery::inRaiserThread()) {
    return subscribe(
        *key.info_,
        [cb = std::move(callback)](const std::shared_ptr<const void>& r, Time) {
          cb(*static_cast<const EventRecord<T>*>(r.get()));
        },
        delivery.mailbox);
  }
  // Type-agnostic subscription by name (e.g. a controller thread triggered by an event): the callback
  // gets the raise time only.
  SubscriptionId subscribeToEvent(std::string_view name, std::function<void(Time)> callback,
                                  Delivery delivery = Delivery::inRaiserThread());
  void unsubscribe(SubscriptionId id);

  // Oldest first; empty for micro-events.
  template <class T>
  std::vector<EventRecord<T>> history(const EventKey<T>& key) const {
    std::vector<EventRecord<T>> out;
    std::lock_guard lock(key.info_->mutex);
    for (const auto& r : key.info_->history)
      out.push_back(*static_cast<const EventRecord<T>*>(r.get()));
    return out;
  }

  std::vector<EventDescription> listEvents() const;

 private:
  detail::EventInfo* declare(std::string_view name, std::type_index type, std::string typeName,
                             EventKind kind, std::size_t history);
  detail::EventInfo* find(std::string_view name, std::type_index type, const std::string& typeName) const;
  // Fills in time and sequence (through the references into the record) before anyone sees it.
  void raise(detail::EventInfo& info, std::shared_ptr<const void> record, Time& time,
             std::uint64_t& sequence);
  SubscriptionId subscribe(detail::EventInfo& info,
                           std::function<void(const std::shared_ptr<const void>&, Time)> call,
                           Mailbox* mailbox);

  std::function<Time()> now_;
  mutable std::mutex mutex_;
  std::unordered_map<std::string, std::unique_ptr<detail::EventInfo>> events_;
  std::vector<detail::EventInfo*> order_;
  std::uint64_t nextSubscription_ = 1;
};

}  // namespace splkit
