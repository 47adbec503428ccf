#pragma once

// Shared memory in the NAOqi style (insertData / getData by key, events), built for threads:
//
// - Keys are typed: a name and a C++ type, fixed at registration. Asking for the same name with another
//   type is a MemoryError at registration, never a wrong read later.
// - Every key has one producer: the controller thread whose module declares it as an output, or
//   "external" (tools, tests, anything outside the controller's threads).
// - Each producer writes into its own frame. At the end of a cycle it publishes: the keys that changed
//   are copied into a triple buffer per consumer (lock-free, acquire/release). At the start of a cycle a
//   consumer takes the newest publish of every producer and reads from it for the whole cycle: one
//   consistent snapshot, and no copy on read. Large values go in as std::shared_ptr<const T>, so a
//   publish copies a reference count, not an image.
// - Reading a key nobody wrote yields ReadStatus::NotWrittenYet (and value() throws NotWrittenError).

#include <memory>
#include <mutex>
#include <string>
#include <string_view>
#include <typeindex>
#include <unordered_map>
#include <vector>

#include "framework/Events.h"
#include "framework/ExecutionContext.h"
#include "framework/KeyName.h"
#include "framework/MemoryTypes.h"
#include "framework/TripleBuffer.h"

namespace splkit {

struct Frame {
  std::vector<std::unique_ptr<SlotBase>> slots;
  Frame() = default;
  Frame(const Frame& other);  // same layout, empty slots
  Frame& operator=(const Frame&) = delete;
  Frame(Frame&&) = default;
  Frame& operator=(Frame&&) = default;
};

struct KeyDescription {
  std::string name;
  std::string type;
  std::string owner;  // producer: a controller thread's name or "external"
  bool written;
  Time writeTime;
  std::uint64_t sequence;
};

class Memory;

// One producer/consumer's side of memory: a controller thread's (or the external side's) own frame and
// its snapshot of everyone else's.
class MemoryView {
 public:
  template <class T>
  Ref<T> read(const Key<T>& key) const {
    return Ref<T>(static_cast<const Slot<T>*>(slots_[key.id()]), &key.info());
  }
  template <class T>
  void write(const Key<T>& key, T value) {
    edit(key) = std::move(value);
  }
  // Stamps a write and returns the value to change in place (no copy of a large value).
  template <class T>
  T& edit(const Key<T>& key) {
    const Route r = routes_[key.id()];
    if (r.producer != index_) throwNotOwner(key.info(), r.producer);
    auto* slot = static_cast<Slot<T>*>(local_.slots[r.index].get());
    slot->writeTime = time_;
    ++slot->sequence;
    return slot->value;
  }
  bool owns(KeyId id) const { return routes_[id].producer == index_; }

  // Start of a cycle: take the newest publish of every other producer. Returns how many were new.
  int acquire();
  // End of a cycle: make this view's writes visible to every other consumer and fold them into the digest.
  void publish();

  void setTime(Time t) { time_ = t; }
  Time time() const { return time_; }
  int index() const { return index_; }
  const std::string& name() const;
  std::uint64_t digest() const { return digest_.digest(); }
  std::uint64_t writesPublished() const { return writesPublished_; }

 private:
  friend class Memory;
  struct Route {
    int producer;
    std::uint32_t index;
  };
  [[noreturn]] void throwNotOwner(const KeyInfo& info, int producer) const;
  const SlotBase& slot(KeyId id) const { return *slots_[id]; }
  // Points slots_ at producer p's current frame (own frame or acquired snapshot).
  void refreshSlots(int producer);

  Memory* memory_ = nullptr;
  int index_ = 0;
  const Route* routes_ = nullptr;
  Frame local_;
  std::vector<KeyId> ownKeys_;  // local_.slots[i] holds ownKeys_[i]
  // The digest names a key by a hash of its name, not by its id (the order of registration), so that a
  // key added to the run changes the digest only where it is written.
  std::vector<std::uint64_t> ownKeyNames_;
  std::vector<const Frame*> frames_;
  // By key id: where this view reads each key now. One load per read instead of a route, a frame and a
  // slot table; refreshed for a producer whenever a newer snapshot of it is acquired.
  std::vector<const SlotBase*> slots_;
  std::vector<std::uint64_t> hashedSequence_;
  Hasher digest_;
  std::uint64_t writesPublished_ = 0;
  Time time_ = 0;
};

class Memory {
 public:
  Memory();
  ~Memory();
  Memory(const Memory&) = delete;
  Memory& operator=(const Memory&) = delete;

  // ---- keys
  template <class T>
  Key<T> key(std::string_view name) {
    static_assert(HasValueTraits<T>, "memory values need ValueTraits (see framework/ValueTraits.h)");
    return Key<T>(registerKey(
        name, typeid(T), [] { return typeName<T>(); },
        []() -> std::unique_ptr<SlotBase> { return std::make_unique<Slot<T>>(); }));
  }
  // Finds a registered key; unknown name or other type is a MemoryError.
  template <class T>
  Key<T> existingKey(std::string_view name) const {
    return Key<T>(findKey(name, typeid(T), typeName<T>()));
  }
  bool hasKey(std::string_view name) const;
  // The same by a declared key (framework/KeyName.h): the type comes with the name.
  template <class T>
  Key<T> key(KeyName<T> name) {
    return key<T>(std::string_view(name.name));
  }
  template <class T>
  Key<T> existingKey(KeyName<T> name) const {
    return existingKey<T>(std::string_view(name.name));
  }
  template <class T>
  bool hasKey(KeyName<T> name) const {
    return hasKey(std::string_view(name.name));
  }
  std::vector<KeyDescription> listKeys() const;
  // name -> {type, owner, written, time, sequence, value}; values as JSON (ValueTraits).
  nlohmann::json dump() const;
  nlohmann::json getDataJson(std::string_view name) const;

  // ---- data, NAOqi style. Inside a controller thread's cycle these go to that thread's view; elsewhere
  // to the external view (under a lock, copied out).
  template <class T>
  void insertData(const Key<T>& key, T value) {
    if (MemoryView* v = cycleView()) {
      v->write(key, std::move(value));
      return;
    }
    std::lock_guard lock(externalMutex_);
    external().setTime(now());
    external().write(key, std::move(value));
    external().publish();
  }
  template <class T>
  void insertData(std::string_view name, T value) {
    insertData(key<T>(name), std::move(value));
  }
  template <class T>
  Sample<T> getData(const Key<T>& key) const {
    if (MemoryView* v = cycleView()) {
      return Sample<T>(static_cast<const Slot<T>&>(v->slot(key.id())), &key.info());
    }
    std::lock_guard lock(externalMutex_);
    external().acquire();
    return Sample<T>(static_cast<const Slot<T>&>(external().slot(key.id())), &key.info());
  }
  template <class T>
  Sample<T> getData(KeyName<T> name) const {
    return getData(existingKey<T>(std::string_view(name.name)));
  }
  template <class T>
  Sample<T> getData(std::string_view name) const {
    return getData(existingKey<T>(name));
  }

  // ---- events (NAOqi: declareEvent / raiseEvent / subscribeToEvent)
  EventBus& events() { return events_; }
  template <class T>
  EventKey<T> declareEvent(std::string_view name, std::size_t history = 16) {
    return events_.declareEvent<T>(name, EventKind::Event, history);
  }
  template <class T>
  EventKey<T> declareMicroEvent(std::string_view name) {
    return events_.declareEvent<T>(name, EventKind::MicroEvent, 0);
  }
  template <class T>
  void raiseEvent(const EventKey<T>& key, T value) {
    events_.raiseEvent(key, std::move(value));
  }
  template <class T>
  SubscriptionId subscribeToEvent(const EventKey<T>& key, std::function<void(const EventRecord<T>&)> cb,
                                  Delivery delivery = Delivery::inRaiserThread()) {
    return events_.subscribeToEvent(key, std::move(cb), delivery);
  }

  // ---- layout, set by the controller before its threads start
  // producers[0] is "external"; owners maps key -> producer index (unlisted keys stay external). Values
  // written before freezing are carried over to their owner as initial values. After freezing, new keys
  // cannot be registered (the frames are sized once, so threads never reallocate under each other).
  void freeze(const std::vector<std::string>& threadNames, const std::unordered_map<KeyId, int>& owners);
  bool frozen() const { return frozen_; }
  MemoryView& view(int producer) { return *views_.at(static_cast<std::size_t>(producer)); }
  int producerCount() const { return static_cast<int>(views_.size()); }
  const std::string& producerName(int producer) const {
    return producerNames_.at(static_cast<std::size_t>(producer));
  }
  std::string ownerOf(std::string_view key) const;
  std::uint64_t digest() const;  // over every producer's published writes, in producer order

  void setClock(const Clock* clock) { clock_ = clock; }
  // Inside a cycle: the cycle's time; elsewhere the run's clock (0 without one).
  Time now() const;

 private:
  friend class MemoryView;
  const KeyInfo* registerKey(std::string_view name, std::type_index type, std::string (*typeName)(),
                             std::unique_ptr<SlotBase> (*makeSlot)());
  const KeyInfo* findKey(std::string_view name, std::type_index type, const std::string& typeName) const;
  MemoryView* cycleView() const {
    const ExecutionContext& ctx = currentContext();
    return ctx.memory == this ? ctx.view : nullptr;
  }
  MemoryView& external() const { return *views_[0]; }
  void buildViews();
  TripleBuffer<Frame>& exchange(int producer, int consumer) {
    return *exchange_[static_cast<std::size_t>(producer * producerCount() + consumer)];
  }

  mutable std::mutex registryMutex_;
  std::unordered_map<std::string, std::unique_ptr<KeyInfo>> keys_;
  std::vector<const KeyInfo*> keyOrder_;  // by id
  std::vector<MemoryView::Route> routes_;
  std::vector<std::string> producerNames_{"external"};
  std::vector<std::unique_ptr<MemoryView>> views_;
  std::vector<std::unique_ptr<TripleBuffer<Frame>>> exchange_;
  bool frozen_ = false;
  mutable std::mutex externalMutex_;
  const Clock* clock_ = nullptr;
  EventBus events_;
};

}  // namespace splkit
