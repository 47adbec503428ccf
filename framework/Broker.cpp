#include "framework/Broker.h"

#include "framework/ExecutionContext.h"

namespace splkit {

Broker::Broker(std::string name) : name_(std::move(name)) {}

Broker::~Broker() {
  {
    std::lock_guard lock(queueMutex_);
    stopping_ = true;
  }
  queueReady_.notify_all();
  if (worker_.joinable()) worker_.join();
}

void Broker::registerModule(std::shared_ptr<Module> module) {
  std::lock_guard lock(mutex_);
  for (const auto& m : modules_) {
    if (m->name() == module->name())
      throw CallError("broker already has a module named '" + module->name() + "'");
  }
  modules_.push_back(std::move(module));
}

std::shared_ptr<Module> Broker::find(std::string_view name) const {
  std::lock_guard lock(mutex_);
  for (const auto& m : modules_) {
    if (m->name() == name) return m;
  }
  return nullptr;
}

Module& Broker::module(std::string_view name) const {
  auto m = find(name);
  if (!m) {
    std::string known;
    for (const auto& n : moduleNames())
      known += (known.empty() ? "" : ", ") + n;
    throw CallError("no module named '" + std::string(name) + "'" +
                    (known.empty() ? " (no modules are registered)" : " (modules: " + known + ")"));
  }
  return *m;
}

std::vector<std::string> Broker::moduleNames() const {
  std::lock_guard lock(mutex_);
  std::vector<std::string> out;
  for (const auto& m : modules_)
    out.push_back(m->name());
  return out;
}

namespace {
// Queues a call into the module's thread; false if that thread no longer takes work.
// A post from inside a controller thread gets its answer through that thread's mailbox, so the future
// becomes ready at the start of the poster's next cycle after the call ran, never halfway through a
// cycle that runs in parallel (which would make lockstep runs depend on the scheduler).
bool postToThread(const std::shared_ptr<Module>& target, const std::string& method, nlohmann::json arguments,
                  const std::shared_ptr<std::promise<nlohmann::json>>& promise) {
  Mailbox* replyTo = currentContext().mailbox;
  return detail::ModuleControl::placement(*target)->mailbox->post(
      [target, method, args = std::move(arguments), promise, replyTo] {
        std::exception_ptr error;
        nlohmann::json result;
        try {
          result = target->callMethod(method, args);
        } catch (...) {
          error = std::current_exception();
        }
        auto deliver = [promise, result, error] {
          if (error) {
            promise->set_exception(error);
          } else {
            promise->set_value(result);
          }
        };
        if (replyTo == nullptr || !replyTo->post(deliver)) deliver();
      });
}
bool runningIn(const Placement* p) {
  return p != nullptr && p->running.load(std::memory_order_acquire);
}
}  // namespace

nlohmann::json Broker::call(std::string_view module, std::string_view method,
                            const nlohmann::json& arguments) {
  Module& target = this->module(module);
  const Placement* p = detail::ModuleControl::placement(target);
  const ExecutionContext& ctx = currentContext();
  if (!runningIn(p) || (ctx.memory == p->memory && ctx.threadIndex == p->threadIndex)) {
    return target.callMethod(method, arguments);
  }
  if (ctx.threadIndex != 0) {
    throw CallError(std::string("blocking call of ") + target.name() + "." + std::string(method) +
                    " (thread '" + p->threadName + "') from a cycle of thread '" + ctx.threadName +
                    "': a cycle never waits for another thread; use post()");
  }
  if (p->lockstep.load()) return target.callMethod(method, arguments);
  auto promise = std::make_shared<std::promise<nlohmann::json>>();
  auto future = promise->get_future();
  if (!postToThread(find(module), std::string(method), arguments, promise))
    return target.callMethod(method, arguments);
  return future.get();
}

std::future<nlohmann::json> Broker::post(std::string_view module, std::string_view method,
                                         nlohmann::json arguments) {
  auto promise = std::make_shared<std::promise<nlohmann::json>>();
  auto future = promise->get_future();
  std::shared_ptr<Module> target = find(module);
  if (!target) {
    // Same message as a blocking call, delivered through the future.
    try {
      this->module(module);
    } catch (...) {
      promise->set_exception(std::current_exception());
    }
    return future;
  }
  if (runningIn(detail::ModuleControl::placement(*target)) &&
      postToThread(target, std::string(method), arguments, promise))
    return future;
  auto job = [target, m = std::string(method), args = std::move(arguments), promise] {
    try {
      promise->set_value(target->callMethod(m, args));
    } catch (...) {
      promise->set_exception(std::current_exception());
    }
  };
  {
    std::lock_guard lock(queueMutex_);
    queue_.push_back(std::move(job));
    if (!worker_.joinable()) worker_ = std::thread([this] { work(); });
  }
  queueReady_.notify_one();
  return future;
}

void Broker::work() {
  for (;;) {
    std::function<void()> job;
    {
      std::unique_lock lock(queueMutex_);
      queueReady_.wait(lock, [this] { return stopping_ || !queue_.empty(); });
      if (queue_.empty()) return;  // stopping, and everything posted has run
      job = std::move(queue_.front());
      queue_.pop_front();
    }
    job();
  }
}

Proxy::Proxy(Broker& broker, std::string module) : broker_(&broker), module_(std::move(module)) {
  broker_->module(module_);
}

}  // namespace splkit
