#pragma once

// What Module.h needs but a module author does not: the machinery that turns a bound member function into
// a method callable by name with JSON arguments, and the controller's and broker's access to a module's
// placement, environment and subscriptions (ModuleControl).

#include <atomic>
#include <cstdint>
#include <functional>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "framework/JsonConvert.h"
#include "framework/Memory.h"

namespace splkit {

class Module;
struct ModuleEnvironment;

// Wrong method name, argument count or argument type in a call by name.
class CallError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct ArgumentDoc {
  std::string name;
  std::string description;
};

struct MethodInfo {
  std::string name;
  std::string description;
  std::vector<ArgumentDoc> arguments;
  std::vector<std::string> argumentTypes;
  std::string returnType;
  std::function<nlohmann::json(const nlohmann::json&)> invoke;
  std::string signature() const;  // "setGain(gain: double) -> void"
};

// Where a module runs, as the broker needs to know it to route calls: set by the controller, which owns
// it (one per thread) and flips its flags at start and stop.
struct Placement {
  Mailbox* mailbox = nullptr;
  int threadIndex = 0;
  const Memory* memory = nullptr;
  std::string threadName;
  std::atomic<bool> running{false};
  std::atomic<bool> lockstep{true};
};

namespace detail {

// A call's arguments, counted against the method's documentation; a CallError otherwise.
void checkArity(const std::string& qualified, const std::vector<ArgumentDoc>& docs,
                const nlohmann::json& args, std::size_t expected);

template <class T>
T convertArgument(const std::string& qualified, const std::vector<ArgumentDoc>& docs,
                  const nlohmann::json& args, std::size_t i) {
  try {
    return fromJson<T>(args[i]);
  } catch (const ConversionError& e) {
    throw CallError(qualified + ": argument " + std::to_string(i + 1) + " '" + docs[i].name +
                    "': " + e.what());
  }
}

template <class R, class... A, class F, std::size_t... I>
nlohmann::json invokeWith(const F& fn, const std::string& qualified, const std::vector<ArgumentDoc>& docs,
                          const nlohmann::json& args, std::index_sequence<I...>) {
  checkArity(qualified, docs, args, sizeof...(A));
  if constexpr (std::is_void_v<R>) {
    fn(convertArgument<std::remove_cvref_t<A>>(qualified, docs, args, I)...);
    return nullptr;
  } else {
    return resultToJson(fn(convertArgument<std::remove_cvref_t<A>>(qualified, docs, args, I)...));
  }
}

// The MethodInfo of a function taking A... and returning R, bound as module.name.
template <class R, class... A, class F>
MethodInfo methodInfo(const std::string& module, std::string name, std::string description,
                      std::vector<ArgumentDoc> arguments, F fn) {
  if (arguments.size() != sizeof...(A)) {
    throw std::logic_error("method " + module + "." + name + " documents " +
                           std::to_string(arguments.size()) + " arguments but takes " +
                           std::to_string(sizeof...(A)));
  }
  MethodInfo info;
  info.name = std::move(name);
  info.description = std::move(description);
  info.arguments = std::move(arguments);
  info.argumentTypes = {jsonTypeName<A>()...};
  if constexpr (std::is_void_v<R>) {
    info.returnType = "void";
  } else {
    info.returnType = typeName<std::remove_cvref_t<R>>();
  }
  const std::string qualified = module + "." + info.name;
  const auto docs = info.arguments;
  info.invoke = [fn, qualified, docs](const nlohmann::json& args) -> nlohmann::json {
    return invokeWith<R, A...>(fn, qualified, docs, args, std::index_sequence_for<A...>{});
  };
  return info;
}

// The controller's and the broker's hold on a module: where it runs, what it may reach, and the
// subscriptions to drop before the threads go away.
class ModuleControl {
 public:
  static void setEnvironment(Module& m, const ModuleEnvironment& env);
  static void setPlacement(Module& m, const Placement* placement);
  static const Placement* placement(const Module& m);
  static std::vector<SubscriptionId> takeSubscriptions(Module& m);
};

}  // namespace detail
}  // namespace splkit
