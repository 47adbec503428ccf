#pragma once

// A module in the NAOqi sense: a named unit with a description and methods callable by name, and in the
// B-Human/HULKs sense: it declares the memory keys it reads (Input) and writes (Output) and its
// parameters, and the controller wires and orders it from those declarations.
//
//   class BallFilter : public Module {
//   public:
//     static constexpr const char* kName = "BallFilter";          // ModuleFactory::add<BallFilter>()
//     static constexpr const char* kDescription = "Tracks the ball on the field";
//     BallFilter() : Module(kName, kDescription) {
//       bindMethod("reset", "Forgets the ball", {}, &BallFilter::reset);
//     }
//     void cycle() override { if (auto p = percept()) ball.set(filter(*p)); }
//   private:
//     Input<BallPercept> percept{this, keys::ballPercept};   // declared keys (framework/KeyName.h)
//     Output<BallState> ball{this, keys::worldBall};
//     Parameter<double> gain{this, "gain", 0.5, "Measurement weight", 0.0, 1.0};
//   };
//
// How bound methods are called by name, and the controller's hold on a module, are in
// framework/detail/ModuleMethods.h.

#include <atomic>
#include <functional>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "framework/Config.h"
#include "framework/JsonConvert.h"
#include "framework/Memory.h"
#include "framework/Services.h"
#include "framework/detail/ModuleMethods.h"
#include "framework/detail/ParameterFields.h"

namespace splkit {

class Module;
class Broker;
class Body;

// What a module may reach besides its ports, set by the controller before init().
struct ModuleEnvironment {
  Memory* memory = nullptr;
  Broker* broker = nullptr;
  Body* body = nullptr;                // null when the run has no body
  const Config* config = nullptr;      // the run's layered configuration (robot, scenario, ...), if any
  const Services* services = nullptr;  // the network and other things the run lends, if any
};

// Required: a provider must exist, and in the same thread it runs first. Optional: no provider is
// fine. Previous: optional, and it does not order the provider first, so where another input orders
// the provider after the reader, the reader sees the provider's last cycle; this is how two modules of
// one thread talk both ways without a dependency cycle (the allocator reads TeamComm's inbox, so it
// runs after TeamComm, which sends what the allocator queued in the cycle before).
enum class Need : std::uint8_t { Required, Optional, Previous };

class PortBase {
 public:
  PortBase(Module* owner, std::string key, bool isOutput, Need need);
  virtual ~PortBase() = default;
  PortBase(const PortBase&) = delete;
  PortBase& operator=(const PortBase&) = delete;
  const std::string& key() const { return key_; }
  bool isOutput() const { return isOutput_; }
  bool optional() const { return need_ != Need::Required; }
  bool ordersProvider() const { return need_ != Need::Previous; }
  KeyId id() const { return id_; }
  virtual std::string typeName() const = 0;
  // Registers the key (a type mismatch with another module's port is a MemoryError here).
  virtual void registerKey(Memory& memory) = 0;
  void attach(MemoryView& view) { view_ = &view; }

 protected:
  std::string key_;
  bool isOutput_;
  Need need_;
  KeyId id_ = 0;
  MemoryView* view_ = nullptr;
};

// The typed half of a port: the key it binds to, registered with its C++ type.
template <class T>
class TypedPort : public PortBase {
 public:
  std::string typeName() const override { return splkit::typeName<T>(); }
  void registerKey(Memory& memory) override {
    memoryKey_ = memory.key<T>(key_);
    id_ = memoryKey_.id();
  }

 protected:
  using PortBase::PortBase;
  Key<T> memoryKey_;
};

template <class T>
class Input final : public TypedPort<T> {
 public:
  Input(Module* owner, KeyName<T> key, Need need = Need::Required)
      : TypedPort<T>(owner, key.name, false, need) {}
  // By name alone, for tests and tools; modules use their domain's declared keys.
  Input(Module* owner, std::string key, Need need = Need::Required)
      : TypedPort<T>(owner, std::move(key), false, need) {}
  Ref<T> operator()() const { return get(); }
  Ref<T> get() const { return this->view_->read(this->memoryKey_); }
};

template <class T>
class Output final : public TypedPort<T> {
 public:
  Output(Module* owner, KeyName<T> key) : TypedPort<T>(owner, key.name, true, Need::Required) {}
  // By name alone, for tests and tools; modules use their domain's declared keys.
  Output(Module* owner, std::string key) : TypedPort<T>(owner, std::move(key), true, Need::Required) {}
  void set(T value) { this->view_->write(this->memoryKey_, std::move(value)); }
  // In-place change of a large value; counts as a write.
  T& edit() { return this->view_->edit(this->memoryKey_); }
  // What this module (or its thread) wrote last.
  Ref<T> get() const { return this->view_->read(this->memoryKey_); }
};

class ParameterBase {
 public:
  ParameterBase(Module* owner, std::string name, std::string description);
  virtual ~ParameterBase() = default;
  ParameterBase(const ParameterBase&) = delete;
  ParameterBase& operator=(const ParameterBase&) = delete;
  const std::string& name() const { return name_; }
  const std::string& description() const { return description_; }
  virtual void configure(const ConfigNode& node) = 0;
  virtual nlohmann::json valueJson() const = 0;
  virtual std::string typeName() const = 0;
  virtual std::string rangeText() const = 0;
  // Module::describe's rows for this parameter: one, or one per field of a parameter struct.
  virtual void describeInto(nlohmann::json& rows) const;

 private:
  std::string name_;
  std::string description_;
};

// A configured value. Set from configuration before the module's thread starts; read-only afterwards,
// so reading it needs no synchronisation. A parameter struct (framework/Fields.h) is a section of its own,
// read field by field with the ranges its visit() declares:
//   Parameter<motion::WalkParameters> walk{this, "walk", {}, "The walk"};   // walk: {step_height: 0.02}
template <class T>
class Parameter final : public ParameterBase {
 public:
  Parameter(Module* owner, std::string name, T defaultValue, std::string description)
      : ParameterBase(owner, std::move(name), std::move(description)), value_(std::move(defaultValue)) {
    if constexpr (ParameterStruct<T>) {
      const std::string problem = outOfRange(value_);
      if (!problem.empty()) throw std::logic_error("default of parameter '" + this->name() + "': " + problem);
    }
  }
  Parameter(Module* owner, std::string name, T defaultValue, std::string description, T lo, T hi)
      : ParameterBase(owner, std::move(name), std::move(description)),
        value_(std::move(defaultValue)),
        range_(std::make_pair(std::move(lo), std::move(hi))) {
    if (value_ < range_->first || range_->second < value_) {
      throw std::logic_error("default of parameter '" + this->name() + "' lies outside its range " +
                             rangeText());
    }
  }
  const T& operator()() const { return value_; }
  const T& value() const { return value_; }
  void configure(const ConfigNode& node) override {
    if constexpr (ParameterStruct<T>) {
      detail::configureFields(node, value_);
    } else if constexpr (std::is_arithmetic_v<T>) {
      value_ = range_ ? node.asInRange<T>(range_->first, range_->second) : node.as<T>();
    } else {
      T v = node.as<T>();
      if (range_ && (v < range_->first || range_->second < v)) node.fail("value out of range " + rangeText());
      value_ = std::move(v);
    }
  }
  nlohmann::json valueJson() const override { return valueToJson(value_); }
  std::string typeName() const override { return splkit::typeName<T>(); }
  std::string rangeText() const override {
    if (!range_) return "";
    if constexpr (std::is_arithmetic_v<T>)  // as the struct parameters' ranges: %g, so 0.1f reads 0.1
      return "[" + fields::number(static_cast<double>(range_->first)) + ", " +
             fields::number(static_cast<double>(range_->second)) + "]";
    return "[" + valueToJson(range_->first).dump() + ", " + valueToJson(range_->second).dump() + "]";
  }
  void describeInto(nlohmann::json& rows) const override {
    if constexpr (ParameterStruct<T>)
      detail::describeFields(value_, name(), rows);
    else
      ParameterBase::describeInto(rows);
  }

 private:
  T value_;
  std::optional<std::pair<T, T>> range_;
};

class Module {
 public:
  Module(std::string name, std::string description);
  virtual ~Module();
  Module(const Module&) = delete;
  Module& operator=(const Module&) = delete;

  const std::string& name() const { return name_; }
  const std::string& description() const { return description_; }

  // Lifecycle. init: after parameters and memory are set up, before any thread runs (declare events,
  // allocate). start/stop: around the run. cycle: once per cycle of the module's thread.
  virtual void init() {}
  virtual void start() {}
  virtual void cycle() = 0;
  virtual void stop() {}

  // Sets parameters from a configuration section (absent: defaults). Unknown keys, wrong types and
  // out-of-range values are ConfigErrors with file and line.
  void configure(const ConfigNode& section);

  const std::vector<PortBase*>& ports() const { return ports_; }
  const std::vector<ParameterBase*>& parameters() const { return parameters_; }
  const std::vector<MethodInfo>& methods() const { return methods_; }
  const MethodInfo* findMethod(std::string_view name) const;
  nlohmann::json describe() const;

  // Calls a bound method: arguments are a JSON array, checked against the method's signature. Holds
  // the module's lock, so a call never runs inside the module's cycle.
  nlohmann::json callMethod(std::string_view method, const nlohmann::json& arguments);
  std::recursive_mutex& lock() { return lock_; }

  const ModuleEnvironment& environment() const { return env_; }

 protected:
  // The current cycle's time (run clock).
  Time now() const;
  Memory& memory() const;

  // Subscribes to an event with delivery in this module's own thread, at the start of its next cycle,
  // under the module's lock (so callbacks never race the cycle or a call by name). Call from init().
  template <class T>
  SubscriptionId subscribe(const EventKey<T>& key, std::function<void(const EventRecord<T>&)> callback) {
    if (placement_ == nullptr)
      throw std::logic_error("module '" + name_ + "' subscribes before it is placed");
    const SubscriptionId id = memory().events().subscribeToEvent<T>(
        key,
        [this, cb = std::move(callback)](const EventRecord<T>& r) {
          std::lock_guard guard(lock_);
          cb(r);
        },
        Delivery::queuedTo(*placement_->mailbox));
    subscriptions_.push_back(id);
    return id;
  }

  // Extra configuration keys a module reads itself in configureExtra (lists, tables).
  virtual std::vector<std::string> extraConfigKeys() const { return {}; }
  virtual void configureExtra(const ConfigNode& /*section*/) {}

  // Makes `method` callable by name (Broker, Proxy): its arguments, documented one by one, and its result
  // travel as JSON; a call with the wrong count or types is a CallError naming the argument.
  template <class C, class R, class... A>
  void bindMethod(std::string name, std::string description, std::vector<ArgumentDoc> arguments,
                  R (C::*method)(A...)) {
    addMethod(detail::methodInfo<R, A...>(
        name_, std::move(name), std::move(description), std::move(arguments),
        [self = static_cast<C*>(this), method](A... a) -> R { return (self->*method)(std::move(a)...); }));
  }
  template <class C, class R, class... A>
  void bindMethod(std::string name, std::string description, std::vector<ArgumentDoc> arguments,
                  R (C::*method)(A...) const) {
    addMethod(detail::methodInfo<R, A...>(name_, std::move(name), std::move(description),
                                          std::move(arguments),
                                          [self = static_cast<const C*>(this), method](A... a) -> R {
                                            return (self->*method)(std::move(a)...);
                                          }));
  }

 private:
  friend class PortBase;
  friend class ParameterBase;
  friend class detail::ModuleControl;

  void addMethod(MethodInfo info);

  std::string name_;
  std::string description_;
  std::vector<PortBase*> ports_;
  std::vector<ParameterBase*> parameters_;
  std::vector<MethodInfo> methods_;
  std::recursive_mutex lock_;
  ModuleEnvironment env_;
  const Placement* placement_ = nullptr;
  std::vector<SubscriptionId> subscriptions_;
};

}  // namespace splkit
