#pragma once

// The typed vocabulary of memory: keys, slots that hold a value with its write time and sequence number,
// and the two ways a reader gets a value back (Ref: no copy, valid for a cycle; Sample: an owning copy).

#include <cstdint>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <typeindex>

#include "framework/Time.h"
#include "framework/ValueTraits.h"

namespace splkit {

using KeyId = std::uint32_t;

// Misuse of memory that is a programming or configuration error (type mismatch on a name, writing a key
// another thread owns, registering keys after the layout is frozen).
class MemoryError : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

// value() on a key that was never written. Typed and catchable: the controller reports it with the module
// that read, instead of the crash Team-NUST's address-based shared memory gave.
class NotWrittenError : public std::logic_error {
 public:
  NotWrittenError(const std::string& key, const std::string& type)
      : std::logic_error("read of memory key '" + key + "' (" + type + ") before anything wrote it"),
        key_(key) {}
  const std::string& key() const { return key_; }

 private:
  std::string key_;
};

enum class ReadStatus : std::uint8_t { Ok, NotWrittenYet };

class SlotBase {
 public:
  virtual ~SlotBase() = default;
  bool written() const { return sequence != 0; }
  virtual std::unique_ptr<SlotBase> makeEmpty() const = 0;
  // Copies value and stamps; `other` has the same type (frames are built from one prototype per key).
  virtual void assignFrom(const SlotBase& other) = 0;
  virtual nlohmann::json valueJson() const = 0;
  virtual void hashValue(Hasher& h) const = 0;

  Time writeTime = 0;
  std::uint64_t sequence = 0;  // writes so far; 0 means never written
};

template <class T>
class Slot final : public SlotBase {
 public:
  std::unique_ptr<SlotBase> makeEmpty() const override { return std::make_unique<Slot<T>>(); }
  void assignFrom(const SlotBase& other) override {
    const auto& o = static_cast<const Slot<T>&>(other);
    value = o.value;
    writeTime = o.writeTime;
    sequence = o.sequence;
  }
  nlohmann::json valueJson() const override { return valueToJson(value); }
  void hashValue(Hasher& h) const override { splkit::hashValue(h, value); }

  T value{};
};

struct KeyInfo {
  std::string name;
  std::type_index type;
  std::string typeName;
  KeyId id;
  std::unique_ptr<SlotBase> prototype;
};

std::string demangle(const char* mangled);
template <class T>
std::string typeName() {
  return demangle(typeid(T).name());
}

[[noreturn]] void throwNotWritten(const KeyInfo& info);

template <class T>
class Key {
 public:
  Key() = default;
  bool valid() const { return info_ != nullptr; }
  KeyId id() const { return info_->id; }
  const std::string& name() const { return info_->name; }
  const KeyInfo& info() const { return *info_; }

 private:
  friend class Memory;
  explicit Key(const KeyInfo* info) : info_(info) {}
  const KeyInfo* info_ = nullptr;
};

// A read without a copy: points into the reader's snapshot, which stays put for the whole cycle.
template <class T>
class Ref {
 public:
  Ref(const Slot<T>* slot, const KeyInfo* info) : slot_(slot), info_(info) {}
  ReadStatus status() const { return written() ? ReadStatus::Ok : ReadStatus::NotWrittenYet; }
  bool written() const { return slot_ != nullptr && slot_->written(); }
  explicit operator bool() const { return written(); }
  const T* get() const { return written() ? &slot_->value : nullptr; }
  const T& value() const {
    if (!written()) throwNotWritten(*info_);
    return slot_->value;
  }
  const T& operator*() const { return value(); }
  const T* operator->() const { return &value(); }
  const T& valueOr(const T& fallback) const { return written() ? slot_->value : fallback; }
  Time writeTime() const { return written() ? slot_->writeTime : 0; }
  std::uint64_t sequence() const { return written() ? slot_->sequence : 0; }

 private:
  const Slot<T>* slot_;
  const KeyInfo* info_;
};

// An owning copy, for reads from outside a controller thread (tools, tests, proxies).
template <class T>
class Sample {
 public:
  explicit Sample(const KeyInfo* info) : info_(info) {}
  Sample(const Slot<T>& slot, const KeyInfo* info) : info_(info) {
    if (slot.written()) {
      value_ = slot.value;
      writeTime_ = slot.writeTime;
      sequence_ = slot.sequence;
    }
  }
  ReadStatus status() const { return value_ ? ReadStatus::Ok : ReadStatus::NotWrittenYet; }
  bool written() const { return value_.has_value(); }
  explicit operator bool() const { return written(); }
  const T& value() const {
    if (!value_) throwNotWritten(*info_);
    return *value_;
  }
  const T& operator*() const { return value(); }
  const T* operator->() const { return &value(); }
  const T& valueOr(const T& fallback) const { return value_ ? *value_ : fallback; }
  Time writeTime() const { return writeTime_; }
  std::uint64_t sequence() const { return sequence_; }

 private:
  const KeyInfo* info_;
  std::optional<T> value_;
  Time writeTime_ = 0;
  std::uint64_t sequence_ = 0;
};

}  // namespace splkit
