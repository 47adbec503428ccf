#include "framework/Memory.h"

#include <cxxabi.h>

#include <cstdlib>

namespace splkit {

namespace {
std::uint64_t memoryKeyNameHash(const std::string& name) {
  Hasher h;
  h.bytes(name.data(), name.size());
  return h.digest();
}
}  // namespace

std::string demangle(const char* mangled) {
  int status = 0;
  char* out = abi::__cxa_demangle(mangled, nullptr, nullptr, &status);
  std::string result = (status == 0 && out != nullptr) ? out : mangled;
  std::free(out);
  return result;
}

void throwNotWritten(const KeyInfo& info) {
  throw NotWrittenError(info.name, info.typeName);
}

ExecutionContext& currentContext() {
  thread_local ExecutionContext context;
  return context;
}

Frame::Frame(const Frame& other) {
  slots.reserve(other.slots.size());
  for (const auto& s : other.slots)
    slots.push_back(s->makeEmpty());
}

// ---------------------------------------------------------------- MemoryView

const std::string& MemoryView::name() const {
  return memory_->producerName(index_);
}

void MemoryView::throwNotOwner(const KeyInfo& info, int producer) const {
  throw MemoryError("'" + name() + "' may not write memory key '" + info.name + "': it belongs to '" +
                    memory_->producerName(producer) + "' (each key has one producer)");
}

int MemoryView::acquire() {
  int fresh = 0;
  const int n = memory_->producerCount();
  for (int p = 0; p < n; ++p) {
    if (p == index_) continue;
    auto& exchange = memory_->exchange(p, index_);
    if (!exchange.acquire()) continue;
    ++fresh;
    frames_[static_cast<std::size_t>(p)] = &exchange.front();
    refreshSlots(p);
  }
  return fresh;
}

void MemoryView::refreshSlots(int producer) {
  const Frame& frame = *frames_[static_cast<std::size_t>(producer)];
  const auto& keys = memory_->views_[static_cast<std::size_t>(producer)]->ownKeys_;
  for (std::size_t i = 0; i < keys.size(); ++i)
    slots_[keys[i]] = frame.slots[i].get();
}

void MemoryView::publish() {
  const std::size_t own = ownKeys_.size();
  const int n = memory_->producerCount();
  for (int c = 0; c < n; ++c) {
    if (c == index_) continue;
    auto& exchange = memory_->exchange(index_, c);
    Frame& back = exchange.back();
    for (std::size_t i = 0; i < own; ++i) {
      const SlotBase& mine = *local_.slots[i];
      if (back.slots[i]->sequence != mine.sequence) back.slots[i]->assignFrom(mine);
    }
    exchange.publish();
  }
  // The digest sees each key's final value of the cycle with its sequence number, in key order: the same
  // writes in the same cycles give the same digest whatever the scheduler did.
  for (std::size_t i = 0; i < own; ++i) {
    const SlotBase& mine = *local_.slots[i];
    if (hashedSequence_[i] == mine.sequence) continue;
    hashedSequence_[i] = mine.sequence;
    digest_.u64(ownKeyNames_[i]);
    digest_.u64(mine.sequence);
    digest_.u64(static_cast<std::uint64_t>(mine.writeTime));
    mine.hashValue(digest_);
    ++writesPublished_;
  }
}

// ---------------------------------------------------------------- Memory

Memory::Memory() : events_([this] { return now(); }) {
  buildViews();
}

Memory::~Memory() = default;

Time Memory::now() const {
  const ExecutionContext& ctx = currentContext();
  if (ctx.memory == this) return ctx.now;
  return clock_ != nullptr ? clock_->now() : 0;
}

void Memory::buildViews() {
  // Before freezing there is one producer, the external side, holding every key.
  auto view = std::make_unique<MemoryView>();
  view->memory_ = this;
  view->index_ = 0;
  view->frames_.assign(1, &view->local_);
  views_.clear();
  views_.push_back(std::move(view));
}

const KeyInfo* Memory::registerKey(std::string_view name, std::type_index type, std::string (*makeTypeName)(),
                                   std::unique_ptr<SlotBase> (*makeSlot)()) {
  std::lock_guard lock(registryMutex_);
  auto it = keys_.find(std::string(name));
  if (it != keys_.end()) {
    if (it->second->type != type) {
      throw MemoryError("memory key '" + std::string(name) + "' is registered as " + it->second->typeName +
                        ", not as " + makeTypeName());
    }
    return it->second.get();
  }
  if (name.empty()) throw MemoryError("memory keys need a name");
  if (frozen_) {
    throw MemoryError("memory key '" + std::string(name) +
                      "' registered after the controller froze the memory layout; declare it before start");
  }
  const auto id = static_cast<KeyId>(keyOrder_.size());
  auto info = std::unique_ptr<KeyInfo>(new KeyInfo{std::string(name), type, makeTypeName(), id, makeSlot()});
  const KeyInfo* raw = info.get();
  keys_.emplace(raw->name, std::move(info));
  keyOrder_.push_back(raw);
  std::lock_guard ext(externalMutex_);
  MemoryView& e = external();
  routes_.push_back({0, static_cast<std::uint32_t>(e.local_.slots.size())});
  e.local_.slots.push_back(raw->prototype->makeEmpty());
  e.ownKeys_.push_back(id);
  e.ownKeyNames_.push_back(memoryKeyNameHash(raw->name));
  e.hashedSequence_.push_back(0);
  e.routes_ = routes_.data();
  e.slots_.push_back(e.local_.slots.back().get());
  return raw;
}

const KeyInfo* Memory::findKey(std::string_view name, std::type_index type, const std::string& wanted) const {
  std::lock_guard lock(registryMutex_);
  auto it = keys_.find(std::string(name));
  if (it == keys_.end()) throw MemoryError("no memory key named '" + std::string(name) + "'");
  if (it->second->type != type) {
    throw MemoryError("memory key '" + std::string(name) + "' holds " + it->second->typeName + ", not " +
                      wanted);
  }
  return it->second.get();
}

bool Memory::hasKey(std::string_view name) const {
  std::lock_guard lock(registryMutex_);
  return keys_.count(std::string(name)) != 0;
}

void Memory::freeze(const std::vector<std::string>& threadNames,
                    const std::unordered_map<KeyId, int>& owners) {
  std::lock_guard lock(registryMutex_);
  std::lock_guard ext(externalMutex_);
  if (frozen_) throw MemoryError("memory layout is already frozen");
  const int n = static_cast<int>(threadNames.size()) + 1;
  for (const auto& [id, owner] : owners) {
    if (id >= keyOrder_.size() || owner < 0 || owner >= n) throw MemoryError("memory freeze: bad key owner");
  }
  // The external view keeps its address (references to view(0) stay valid); its old contents move out.
  auto before = std::make_unique<MemoryView>(std::move(*views_[0]));
  *views_[0] = MemoryView();
  views_[0]->memory_ = this;
  producerNames_.assign(1, "external");
  producerNames_.insert(producerNames_.end(), threadNames.begin(), threadNames.end());
  views_.resize(1);
  for (int p = 1; p < n; ++p) {
    auto v = std::make_unique<MemoryView>();
    v->memory_ = this;
    v->index_ = p;
    views_.push_back(std::move(v));
  }
  for (const KeyInfo* info : keyOrder_) {
    auto it = owners.find(info->id);
    const int owner = it == owners.end() ? 0 : it->second;
    MemoryView& v = *views_[static_cast<std::size_t>(owner)];
    routes_[info->id] = {owner, static_cast<std::uint32_t>(v.local_.slots.size())};
    auto slot = info->prototype->makeEmpty();
    // Values written before the threads existed become their owner's initial values.
    const SlotBase& old = *before->local_.slots[info->id];
    if (old.written()) slot->assignFrom(old);
    v.local_.slots.push_back(std::move(slot));
    v.ownKeys_.push_back(info->id);
    v.ownKeyNames_.push_back(memoryKeyNameHash(info->name));
    v.hashedSequence_.push_back(0);
  }
  exchange_.clear();
  exchange_.resize(static_cast<std::size_t>(n * n));
  for (int p = 0; p < n; ++p) {
    for (int c = 0; c < n; ++c) {
      if (p != c) {
        exchange_[static_cast<std::size_t>(p * n + c)] =
            std::make_unique<TripleBuffer<Frame>>(views_[static_cast<std::size_t>(p)]->local_);
      }
    }
  }
  for (int c = 0; c < n; ++c) {
    MemoryView& v = *views_[static_cast<std::size_t>(c)];
    v.routes_ = routes_.data();
    v.frames_.resize(static_cast<std::size_t>(n));
    for (int p = 0; p < n; ++p) {
      v.frames_[static_cast<std::size_t>(p)] = p == c ? &v.local_ : &exchange(p, c).front();
    }
    v.slots_.assign(keyOrder_.size(), nullptr);
    for (int p = 0; p < n; ++p)
      v.refreshSlots(p);
  }
  // The publish below hashes every value written before the freeze once, as its owner's initial value.
  frozen_ = true;
  for (auto& v : views_)
    v->publish();
  for (auto& v : views_)
    v->acquire();
}

std::string Memory::ownerOf(std::string_view key) const {
  std::lock_guard lock(registryMutex_);
  auto it = keys_.find(std::string(key));
  if (it == keys_.end()) throw MemoryError("no memory key named '" + std::string(key) + "'");
  return producerNames_.at(static_cast<std::size_t>(routes_[it->second->id].producer));
}

std::uint64_t Memory::digest() const {
  Hasher h;
  for (const auto& v : views_)
    h.u64(v->digest());
  return h.digest();
}

std::vector<KeyDescription> Memory::listKeys() const {
  std::lock_guard lock(registryMutex_);
  std::lock_guard ext(externalMutex_);
  external().acquire();
  std::vector<KeyDescription> out;
  for (const KeyInfo* info : keyOrder_) {
    const SlotBase& s = external().slot(info->id);
    out.push_back({info->name, info->typeName,
                   producerNames_.at(static_cast<std::size_t>(routes_[info->id].producer)), s.written(),
                   s.writeTime, s.sequence});
  }
  return out;
}

nlohmann::json Memory::dump() const {
  nlohmann::json out = nlohmann::json::object();
  std::lock_guard lock(registryMutex_);
  std::lock_guard ext(externalMutex_);
  external().acquire();
  for (const KeyInfo* info : keyOrder_) {
    const SlotBase& s = external().slot(info->id);
    out[info->name] = {{"type", info->typeName},
                       {"owner", producerNames_.at(static_cast<std::size_t>(routes_[info->id].producer))},
                       {"written", s.written()},
                       {"time", toSeconds(s.writeTime)},
                       {"sequence", s.sequence},
                       {"value", s.written() ? s.valueJson() : nlohmann::json()}};
  }
  return out;
}

nlohmann::json Memory::getDataJson(std::string_view name) const {
  const KeyInfo* info;
  {
    std::lock_guard lock(registryMutex_);
    auto it = keys_.find(std::string(name));
    if (it == keys_.end()) throw MemoryError("no memory key named '" + std::string(name) + "'");
    info = it->second.get();
  }
  std::lock_guard ext(externalMutex_);
  external().acquire();
  const SlotBase& s = external().slot(info->id);
  if (!s.written()) throwNotWritten(*info);
  return s.valueJson();
}

}  // namespace splkit
