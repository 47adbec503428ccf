#pragma once

// The registry of modules by name, and calls to their bound methods by name: blocking (call) or
// asynchronous (post, which returns a future).
//
// Where a call runs, so that it never races the module's cycle and lockstep runs stay deterministic:
// - The module is not running in a controller thread (no controller, or stopped): in the caller's
//   thread (call) or on the broker's worker thread (post), under the module's lock.
// - The caller is the module's own thread: at once.
// - post() to a running module: queued to the module's thread, run at the start of its next cycle
//   (in lockstep, in an order fixed by tick, posting thread and post order).
// - call() from outside the controller's threads: real time, queued like post() and waited for;
//   lockstep, at once (between steps nothing else runs).
// - call() from inside another controller thread's cycle is a CallError: a cycle must never wait for
//   another thread (that is how deadlocks and lockstep stalls start). Use post().

#include <condition_variable>
#include <deque>
#include <functional>
#include <future>
#include <memory>
#include <mutex>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#include "framework/Module.h"

namespace splkit {

class Broker {
 public:
  explicit Broker(std::string name = "splkit");
  ~Broker();
  Broker(const Broker&) = delete;
  Broker& operator=(const Broker&) = delete;

  const std::string& name() const { return name_; }
  void registerModule(std::shared_ptr<Module> module);  // a second module of the same name is a CallError
  std::shared_ptr<Module> find(std::string_view name) const;  // null if unknown
  Module& module(std::string_view name) const;                // CallError if unknown, listing the known ones
  std::vector<std::string> moduleNames() const;

  nlohmann::json call(std::string_view module, std::string_view method, const nlohmann::json& arguments);
  std::future<nlohmann::json> post(std::string_view module, std::string_view method,
                                   nlohmann::json arguments);

 private:
  void work();

  std::string name_;
  mutable std::mutex mutex_;
  std::vector<std::shared_ptr<Module>> modules_;
  std::mutex queueMutex_;
  std::condition_variable queueReady_;
  std::deque<std::function<void()>> queue_;
  bool stopping_ = false;
  std::thread worker_;  // started on the first post
};

// A handle to one module's methods, NAOqi style: Proxy motion(broker, "MotionEngine");
// motion.call<void>("play", "stand", 1.5); auto f = motion.post("play", "sit", 2.0);
class Proxy {
 public:
  Proxy(Broker& broker, std::string module);  // CallError if there is no such module
  const std::string& moduleName() const { return module_; }

  template <class R = nlohmann::json, class... A>
  R call(std::string_view method, A&&... arguments) {
    nlohmann::json result = broker_->call(module_, method, pack(std::forward<A>(arguments)...));
    if constexpr (std::is_void_v<R>) {
      return;
    } else {
      try {
        return fromJson<R>(result);
      } catch (const ConversionError& e) {
        throw CallError(module_ + "." + std::string(method) +
                        " returned a value the caller cannot take: " + e.what());
      }
    }
  }
  template <class... A>
  std::future<nlohmann::json> post(std::string_view method, A&&... arguments) {
    return broker_->post(module_, method, pack(std::forward<A>(arguments)...));
  }

 private:
  template <class... A>
  static nlohmann::json pack(A&&... arguments) {
    nlohmann::json args = nlohmann::json::array();
    (args.push_back(argumentToJson(std::forward<A>(arguments))), ...);
    return args;
  }
  template <class T>
  static nlohmann::json argumentToJson(const T& value) {
    if constexpr (std::is_convertible_v<const T&, std::string_view>) {
      return std::string(std::string_view(value));  // string literals and std::string alike
    } else {
      return resultToJson(value);
    }
  }
  Broker* broker_;
  std::string module_;
};

}  // namespace splkit
