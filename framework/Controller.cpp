#include "framework/Controller.h"

#include <pthread.h>
#include <sched.h>

#include <algorithm>
#include <condition_variable>
#include <cstring>
#include <ctime>
#include <latch>
#include <map>
#include <semaphore>
#include <set>
#include <thread>
#include <unordered_map>

#include "framework/Logging.h"

namespace splkit {

struct Controller::Runtime {
  ThreadSpec spec;
  int index = 0;  // memory producer index (1-based; 0 is external)
  std::vector<std::shared_ptr<Module>> modules;
  MemoryView* view = nullptr;
  Mailbox mailbox;
  std::vector<Mailbox::Item> delivered;
  std::int64_t nextCycle = 0;
  std::uint64_t postSequence = 0;
  std::atomic<int> pendingTriggers{0};
  std::atomic<bool> paused{false};
  std::atomic<Time> lastCompleted{0};
  std::atomic<std::uint64_t> cycles{0}, overruns{0}, skipped{0}, errors{0};
  std::atomic<bool> realtimeGranted{false};
  LatencyHistogram duration, jitter;
  std::vector<Time> jitterSamples;
  SubscriptionId triggerSubscription = 0;
  // lockstep hand-off
  std::thread worker;
  std::binary_semaphore go{0};
  Time goTime = 0;
  std::uint64_t goTick = 0;
  std::latch* done = nullptr;
  bool quit = false;
  std::vector<std::int64_t> watchedMissed;  // watchdog reporter, lockstep: taken before the instant ran
  std::atomic<std::int64_t> consecutiveMissed{0};  // lockstep: due cycles skipped since the last one ran
  Placement placement;
  // real-time trigger wait
  std::mutex triggerMutex;
  std::condition_variable triggerReady;
};

namespace {

std::string join(const std::vector<std::string>& items, const char* sep = ", ") {
  std::string out;
  for (const auto& s : items)
    out += (out.empty() ? "" : sep) + s;
  return out;
}

Time wallNow() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<Time>(ts.tv_sec) * kNanosPerSecond + ts.tv_nsec;
}

void sleepUntilWall(Time deadline) {
  timespec ts{};
  ts.tv_sec = deadline / kNanosPerSecond;
  ts.tv_nsec = deadline % kNanosPerSecond;
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) == EINTR) {
  }
}

void nameThisThread(const std::string& name) {
  const std::string shortName = ("spl-" + name).substr(0, 15);
  pthread_setname_np(pthread_self(), shortName.c_str());
}

}  // namespace

// The keys the modules provide (and where), and the keys that come from outside: what configure()'s
// wiring checks and the ordering of each thread need.
struct Controller::Wiring {
  struct Provider {
    Module* module;
    int thread;
  };
  std::unordered_map<KeyId, Provider> providers;
  std::set<std::string> external;
};

namespace {

// Which modules of one thread must run before which, and through which keys.
struct DependencyGraph {
  std::size_t n = 0;
  std::vector<std::vector<std::size_t>> after;   // after[p]: the consumers waiting for p
  std::vector<std::vector<std::string>> viaKey;  // viaKey[p * n + c]: the keys c reads from p
  std::vector<int> indegree;
};

DependencyGraph dependencyGraph(const Controller::Runtime& rt, const Controller::Wiring& wiring) {
  DependencyGraph g;
  const std::size_t n = g.n = rt.modules.size();
  g.after.resize(n);
  g.viaKey.resize(n * n);
  g.indegree.assign(n, 0);
  std::unordered_map<const Module*, std::size_t> position;
  for (std::size_t i = 0; i < n; ++i)
    position[rt.modules[i].get()] = i;
  for (std::size_t c = 0; c < n; ++c) {
    for (auto* port : rt.modules[c]->ports()) {
      if (port->isOutput() || !port->ordersProvider()) continue;
      auto it = wiring.providers.find(port->id());
      if (it == wiring.providers.end() || it->second.thread != rt.index) continue;
      const std::size_t p = position.at(it->second.module);
      if (p == c) continue;  // a module reading its own output sees its previous value
      if (g.viaKey[p * n + c].empty()) {
        g.after[p].push_back(c);
        ++g.indegree[c];
      }
      g.viaKey[p * n + c].push_back(port->key());
    }
  }
  return g;
}

// Every remaining module waits for another: walk the waits until one repeats to name the cycle.
[[noreturn]] void throwDependencyCycle(const Controller::Runtime& rt, const DependencyGraph& g,
                                       const std::vector<bool>& done) {
  const std::size_t n = g.n;
  std::size_t start = 0;
  while (done[start])
    ++start;
  std::vector<std::size_t> path{start};
  std::vector<int> seenAt(n, -1);
  seenAt[start] = 0;
  for (;;) {
    const std::size_t cur = path.back();
    std::size_t pred = n;
    for (std::size_t p = 0; p < n && pred == n; ++p) {
      if (!done[p] && !g.viaKey[p * n + cur].empty()) pred = p;
    }
    if (seenAt[pred] >= 0) {
      std::vector<std::size_t> cyc(path.begin() + seenAt[pred], path.end());
      std::reverse(cyc.begin(), cyc.end());
      std::string text;
      for (std::size_t k = 0; k < cyc.size(); ++k) {
        const std::size_t a = cyc[k];
        const std::size_t b = cyc[(k + 1) % cyc.size()];
        text += rt.modules[a]->name() + " -(" + join(g.viaKey[a * n + b]) + ")-> ";
      }
      text += rt.modules[cyc.front()]->name();
      throw ControllerError("dependency cycle in thread '" + rt.spec.name + "': " + text);
    }
    seenAt[pred] = static_cast<int>(path.size());
    path.push_back(pred);
  }
}

}  // namespace

Controller::Controller(Memory& memory, Broker& broker, const ModuleFactory& factory,
                       ModuleEnvironment environment)
    : memory_(memory), broker_(broker), factory_(factory), environment_(environment) {
  environment_.memory = &memory_;
  environment_.broker = &broker_;
}

Controller::~Controller() {
  try {
    stop();
  } catch (...) {
    // Destructors must not throw; stop() only throws on misuse, which cannot happen here.
  }
  // Memory outlives the controller: drop its clock and every subscription that points into its threads.
  memory_.setClock(nullptr);
  for (auto& rt : threads_) {
    if (rt->triggerSubscription != 0) memory_.events().unsubscribe(rt->triggerSubscription);
    for (auto& m : rt->modules) {
      for (SubscriptionId id : detail::ModuleControl::takeSubscriptions(*m))
        memory_.events().unsubscribe(id);
      detail::ModuleControl::setPlacement(*m, nullptr);
    }
  }
}

void Controller::configure(const ConfigNode& threads, const ConfigNode& parameters) {
  configure(parseControllerSpec(threads), parameters);
}

void Controller::configure(const ControllerSpec& spec, const ConfigNode& parameters) {
  if (configureAttempted_)
    throw ControllerError("configure() runs once per controller (make a new one to retry)");
  configureAttempted_ = true;
  spec_ = spec;

  // 1. Modules, by name from the factory, each in exactly one thread.
  createModules(parameters);
  checkParameterNames(parameters);
  // 2. Keys, providers and consumers.
  Wiring wiring = collectProviders();
  setUpWatchdog(wiring);
  checkInputsProvided(wiring);
  // 3. Order inside each thread: providers before their consumers.
  for (auto& rt : threads_)
    orderModules(*rt, wiring);
  // 4. Freeze memory: each provided key belongs to its provider's thread.
  freezeMemory(wiring);
  // 5. Attach, register with the broker, init.
  attachAndInit();
  // 6. Triggers: a triggered thread runs once per raise of its event (coalesced when it falls behind).
  subscribeTriggers();
  configured_ = true;
}

void Controller::createModules(const ConfigNode& parameters) {
  std::map<std::string, std::string> placed;  // module -> thread
  for (std::size_t ti = 0; ti < spec_.threads.size(); ++ti) {
    const ThreadSpec& ts = spec_.threads[ti];
    auto rt = std::make_unique<Runtime>();
    rt->spec = ts;
    rt->index = static_cast<int>(ti) + 1;
    for (std::size_t mi = 0; mi < ts.modules.size(); ++mi) {
      const std::string& name = ts.modules[mi];
      const std::string where = mi < ts.moduleLocations.size() ? ts.moduleLocations[mi].str() + ": " : "";
      const auto* entry = factory_.find(name);
      if (entry == nullptr) {
        std::vector<std::string> known;
        for (const auto& e : factory_.entries())
          known.push_back(e.name);
        throw ControllerError(where + "thread '" + ts.name + "': unknown module '" + name +
                              "' (known: " + join(known) + ")");
      }
      if (auto it = placed.find(name); it != placed.end()) {
        throw ControllerError(where + "module '" + name + "' is placed in thread '" + it->second +
                              "' and in '" + ts.name + "'; a module runs in one thread");
      }
      placed[name] = ts.name;
      auto module = entry->make();
      detail::ModuleControl::setEnvironment(*module, environment_);
      module->configure(parameters.isDefined() ? parameters[name] : ConfigNode());
      rt->modules.push_back(std::move(module));
    }
    threads_.push_back(std::move(rt));
  }
}

void Controller::checkParameterNames(const ConfigNode& parameters) const {
  if (!parameters.isDefined() || parameters.isNull()) return;
  // A list or a scalar here would leave every module at its defaults without a word.
  if (!parameters.isMap()) parameters.failExpected("a map of module names to maps of their parameters");
  for (const auto& name : parameters.keys()) {
    // Defaults may cover modules this run does not place; a name no factory knows is a typo.
    if (factory_.find(name) == nullptr) parameters[name].fail("parameters for unknown module '" + name + "'");
  }
}

Controller::Wiring Controller::collectProviders() {
  Wiring wiring;
  wiring.external.insert(spec_.externalKeys.begin(), spec_.externalKeys.end());
  for (auto& rt : threads_) {
    for (auto& m : rt->modules) {
      for (auto* port : m->ports()) {
        try {
          port->registerKey(memory_);
        } catch (const MemoryError& e) {
          throw ControllerError("module '" + m->name() + "' port '" + port->key() + "': " + e.what());
        }
        if (!port->isOutput()) continue;
        if (wiring.external.count(port->key())) {
          throw ControllerError("key '" + port->key() + "' is listed in external_keys but module '" +
                                m->name() + "' provides it");
        }
        auto [it, fresh] = wiring.providers.emplace(port->id(), Wiring::Provider{m.get(), rt->index});
        if (!fresh) {
          throw ControllerError("key '" + port->key() + "' is provided by module '" +
                                it->second.module->name() + "' (thread '" +
                                threads_[static_cast<std::size_t>(it->second.thread - 1)]->spec.name +
                                "') and by module '" + m->name() + "' (thread '" + rt->spec.name +
                                "'); each key has one provider");
        }
      }
    }
  }
  return wiring;
}

void Controller::setUpWatchdog(const Wiring& wiring) {
  watchdogReporter_ = -1;
  watched_.clear();
  if (spec_.watchdog.reportTo.empty()) return;
  watchdogKey_ = memory_.key<WatchdogStatus>(kWatchdogKey);
  for (std::size_t i = 0; i < threads_.size(); ++i) {
    if (threads_[i]->spec.name == spec_.watchdog.reportTo) watchdogReporter_ = static_cast<int>(i);
    for (const auto& w : spec_.watchdog.watch) {
      if (threads_[i]->spec.name == w) watched_.push_back(static_cast<int>(i));
    }
  }
  if (wiring.providers.count(watchdogKey_.id())) {
    throw ControllerError(std::string("key '") + kWatchdogKey +
                          "' is written by the controller's watchdog; module '" +
                          wiring.providers.at(watchdogKey_.id()).module->name() + "' may not provide it");
  }
}

void Controller::checkInputsProvided(const Wiring& wiring) const {
  for (const auto& rt : threads_) {
    for (const auto& m : rt->modules) {
      for (auto* port : m->ports()) {
        if (port->isOutput() || port->optional() || wiring.providers.count(port->id()) ||
            wiring.external.count(port->key())) {
          continue;
        }
        if (watchdogReporter_ >= 0 && port->id() == watchdogKey_.id()) continue;
        throw ControllerError(
            "module '" + m->name() + "' (thread '" + rt->spec.name + "') reads '" + port->key() +
            "' but no module provides it; add a provider to the threads configuration, list it "
            "in external_keys, or make the input optional");
      }
    }
  }
}

// Kahn's algorithm; ties keep the configured order, so the result is predictable.
void Controller::orderModules(Runtime& rt, const Wiring& wiring) {
  DependencyGraph g = dependencyGraph(rt, wiring);
  const std::size_t n = g.n;
  std::vector<std::size_t> order;
  std::vector<bool> done(n, false);
  while (order.size() < n) {
    std::size_t pick = n;
    for (std::size_t i = 0; i < n; ++i) {
      if (!done[i] && g.indegree[i] == 0) {
        pick = i;
        break;
      }
    }
    if (pick == n) throwDependencyCycle(rt, g, done);
    done[pick] = true;
    order.push_back(pick);
    for (std::size_t c : g.after[pick])
      --g.indegree[c];
  }
  std::vector<std::shared_ptr<Module>> sorted;
  for (std::size_t i : order)
    sorted.push_back(rt.modules[i]);
  rt.modules = std::move(sorted);
}

void Controller::freezeMemory(const Wiring& wiring) {
  std::unordered_map<KeyId, int> owners;
  for (const auto& [id, p] : wiring.providers)
    owners[id] = p.thread;
  if (watchdogReporter_ >= 0) owners[watchdogKey_.id()] = watchdogReporter_ + 1;
  std::vector<std::string> names;
  for (auto& rt : threads_)
    names.push_back(rt->spec.name);
  memory_.freeze(names, owners);
  memory_.setClock(clock_);
}

void Controller::attachAndInit() {
  for (auto& rt : threads_) {
    rt->view = &memory_.view(rt->index);
    rt->placement.mailbox = &rt->mailbox;
    rt->placement.threadIndex = rt->index;
    rt->placement.memory = &memory_;
    rt->placement.threadName = rt->spec.name;
    for (auto& m : rt->modules) {
      for (auto* port : m->ports())
        port->attach(*rt->view);
      detail::ModuleControl::setPlacement(*m, &rt->placement);
      broker_.registerModule(m);
    }
  }
  for (auto& rt : threads_) {
    for (auto& m : rt->modules) {
      ExecutionContext ctx;
      ctx.memory = &memory_;
      ctx.view = rt->view;
      ctx.threadIndex = rt->index;
      ctx.threadName = rt->spec.name.c_str();
      ctx.moduleName = m->name().c_str();
      ScopedContext scope(ctx);
      m->init();
    }
  }
}

void Controller::subscribeTriggers() {
  for (auto& rt : threads_) {
    if (rt->spec.trigger.empty()) continue;
    Runtime* raw = rt.get();
    try {
      rt->triggerSubscription = memory_.events().subscribeToEvent(rt->spec.trigger, [raw](Time) {
        raw->pendingTriggers.fetch_add(1, std::memory_order_acq_rel);
        std::lock_guard lock(raw->triggerMutex);
        raw->triggerReady.notify_one();
      });
    } catch (const MemoryError& e) {
      throw ControllerError(rt->spec.where.str() + ": thread '" + rt->spec.name +
                            "' is triggered by event '" + rt->spec.trigger + "', which no module declared (" +
                            e.what() + ")");
    }
  }
}

Controller::Runtime& Controller::runtime(const std::string& thread) const {
  for (const auto& rt : threads_) {
    if (rt->spec.name == thread) return *rt;
  }
  throw ControllerError("no thread named '" + thread + "'");
}

std::vector<std::string> Controller::threadNames() const {
  std::vector<std::string> out;
  for (const auto& rt : threads_)
    out.push_back(rt->spec.name);
  return out;
}

std::vector<std::string> Controller::order(const std::string& thread) const {
  std::vector<std::string> out;
  for (const auto& m : runtime(thread).modules)
    out.push_back(m->name());
  return out;
}

Time Controller::now() const {
  return clock_->now();
}
const Clock& Controller::clock() const {
  return *clock_;
}

void Controller::setPaused(const std::string& thread, bool paused) {
  runtime(thread).paused.store(paused);
}

void Controller::writeWatchdog(Runtime& rt, Time t) {
  WatchdogStatus status;
  for (std::size_t i = 0; i < watched_.size(); ++i) {
    const int w = watched_[i];
    const Runtime& other = *threads_[static_cast<std::size_t>(w)];
    std::int64_t missed;
    if (options_.mode == ClockMode::Lockstep) {
      // Counted when the due cycles were skipped, and read before this instant's cycles started, so a
      // watched thread finishing in parallel at the same instant cannot change the answer.
      missed = rt.watchedMissed[i];
    } else {
      // A hung thread cannot count its own misses: judge by the time since its last cycle started.
      const Time since = t - other.lastCompleted.load(std::memory_order_acquire);
      const Time period = std::max<Time>(1, other.spec.due(1));
      missed = std::max<std::int64_t>(0, since / period - 1);
    }
    status.worstMissedCycles = std::max(status.worstMissedCycles, missed);
    if (missed >= spec_.watchdog.missedCycles) {
      status.stalled = true;
      status.stalledThreads |= 1u << static_cast<unsigned>(w);
    }
  }
  Ref<WatchdogStatus> previous = rt.view->read(watchdogKey_);
  if (status.stalled && !(previous && previous->stalled)) {
    std::vector<std::string> names;
    for (int w : watched_) {
      if (status.stalledThreads & (1u << static_cast<unsigned>(w)))
        names.push_back(threads_[static_cast<std::size_t>(w)]->spec.name);
    }
    log().warn("watchdog: thread(s) {} missed {} cycles", join(names), status.worstMissedCycles);
  }
  rt.view->write(watchdogKey_, status);
}

void Controller::runCycle(Runtime& rt, Time t, std::uint64_t tick) {
  ExecutionContext ctx;
  ctx.memory = &memory_;
  ctx.view = rt.view;
  ctx.threadIndex = rt.index;
  ctx.threadName = rt.spec.name.c_str();
  ctx.tick = tick;
  ctx.now = t;
  ctx.postSequence = rt.postSequence;
  ctx.mailbox = &rt.mailbox;
  ScopedContext scope(ctx);
  rt.view->setTime(t);
  auto report = [&rt](const char* what) {
    // Reported and counted; the rest of the cycle still runs.
    const auto n = rt.errors.fetch_add(1, std::memory_order_relaxed);
    if (n < 10 || n % 1000 == 0) log().error("cycle failed: {}", what);
  };
  Mailbox::run(rt.delivered, report);
  try {
    if (watchdogReporter_ + 1 == rt.index) writeWatchdog(rt, t);
  } catch (const std::exception& e) {
    report(e.what());
  }
  for (auto& m : rt.modules) {
    currentContext().moduleName = m->name().c_str();
    std::lock_guard guard(m->lock());
    try {
      m->cycle();
    } catch (const std::exception& e) {
      report(e.what());
    } catch (...) {
      report("unknown exception");
    }
  }
  currentContext().moduleName = "";
  try {
    rt.view->publish();
  } catch (const std::exception& e) {
    // Only allocation can fail here; the thread's writes of this cycle stay unpublished.
    report(e.what());
  }
  rt.postSequence = currentContext().postSequence;
  rt.lastCompleted.store(t, std::memory_order_release);
  rt.cycles.fetch_add(1, std::memory_order_relaxed);
}

void Controller::start(const ControllerOptions& options) {
  if (!configured_) throw ControllerError("controller.start() before configure()");
  if (running_) throw ControllerError("controller is already running");
  if (started_) throw ControllerError("a stopped controller cannot be restarted; make a new one");
  started_ = true;
  options_ = options;
  stopping_ = false;
  clock_ = options_.mode == ClockMode::Lockstep ? static_cast<const Clock*>(&lockstepClock_) : &realClock_;
  memory_.setClock(clock_);
  startTime_ = clock_->now();
  for (auto& rt : threads_) {
    rt->lastCompleted.store(startTime_);
    rt->nextCycle = 0;
    if (options_.recordJitter) rt->jitterSamples.reserve(1 << 16);
    for (auto& m : rt->modules) {
      std::lock_guard guard(m->lock());
      m->start();
    }
  }
  running_ = true;
  for (auto& rt : threads_) {
    rt->placement.lockstep.store(options_.mode == ClockMode::Lockstep);
    rt->mailbox.open();
    rt->placement.running.store(true, std::memory_order_release);
  }
  for (auto& rt : threads_) {
    Runtime* raw = rt.get();
    if (options_.mode == ClockMode::Lockstep) {
      if (options_.parallel) rt->worker = std::thread([this, raw] { lockstepWorker(*raw); });
    } else {
      rt->worker = std::thread([this, raw] { realtimeWorker(*raw); });
    }
  }
}

void Controller::lockstepWorker(Runtime& rt) {
  nameThisThread(rt.spec.name);
  for (;;) {
    rt.go.acquire();
    if (rt.quit) return;
    const Time begin = wallNow();
    runCycle(rt, rt.goTime, rt.goTick);
    rt.duration.record(wallNow() - begin);
    rt.done->count_down();
  }
}

void Controller::runTick(Time t) {
  ++tick_;
  lockstepClock_.set(t);
  std::vector<Runtime*> due;
  for (auto& rt : threads_) {
    if (rt->spec.periodic()) {
      if (rt->spec.due(rt->nextCycle) != t - startTime_) continue;
      ++rt->nextCycle;
    } else if (rt->pendingTriggers.load(std::memory_order_acquire) == 0) {
      continue;
    }
    if (rt->paused.load()) {
      rt->skipped.fetch_add(1, std::memory_order_relaxed);
      rt->consecutiveMissed.fetch_add(1, std::memory_order_relaxed);
      rt->pendingTriggers.store(0);
      continue;
    }
    rt->consecutiveMissed.store(0, std::memory_order_relaxed);
    due.push_back(rt.get());
  }
  // Triggers raised by this instant's cycles run their threads at the same instant, in further rounds.
  for (int round = 0; round < 8 && !due.empty(); ++round) {
    for (Runtime* rt : due) {
      rt->view->acquire();
      rt->delivered = rt->mailbox.take();
      if (rt->index == watchdogReporter_ + 1) {
        rt->watchedMissed.clear();
        for (int w : watched_)
          rt->watchedMissed.push_back(threads_[static_cast<std::size_t>(w)]->consecutiveMissed.load());
      }
      if (!rt->spec.periodic()) {
        const int pending = rt->pendingTriggers.exchange(0);
        if (pending > 1)
          rt->skipped.fetch_add(static_cast<std::uint64_t>(pending - 1), std::memory_order_relaxed);
      }
    }
    if (options_.parallel && due.size() > 1) {
      std::latch done(static_cast<std::ptrdiff_t>(due.size() - 1));
      for (std::size_t i = 1; i < due.size(); ++i) {
        due[i]->goTime = t;
        due[i]->goTick = tick_;
        due[i]->done = &done;
        due[i]->go.release();
      }
      const Time begin = wallNow();
      runCycle(*due[0], t, tick_);
      due[0]->duration.record(wallNow() - begin);
      done.wait();
    } else {
      for (Runtime* rt : due) {
        const Time begin = wallNow();
        runCycle(*rt, t, tick_);
        rt->duration.record(wallNow() - begin);
      }
    }
    due.clear();
    for (auto& rt : threads_) {
      if (!rt->spec.periodic() && rt->pendingTriggers.load(std::memory_order_acquire) > 0 &&
          !rt->paused.load()) {
        due.push_back(rt.get());
      }
    }
    if (!due.empty()) ++tick_;
  }
}

void Controller::stepTo(Time t) {
  if (!running_ || options_.mode != ClockMode::Lockstep)
    throw ControllerError("stepTo() needs a running lockstep controller");
  // Triggers raised from outside (the body between steps) run at the current instant first.
  bool triggered = false;
  for (auto& rt : threads_)
    triggered |= !rt->spec.periodic() && rt->pendingTriggers.load() > 0;
  if (triggered) runTick(lockstepClock_.now());
  for (;;) {
    Time next = -1;
    for (auto& rt : threads_) {
      if (!rt->spec.periodic()) continue;
      const Time d = startTime_ + rt->spec.due(rt->nextCycle);
      if (next < 0 || d < next) next = d;
    }
    if (next < 0 || next > t) break;
    runTick(next);
  }
  if (t > lockstepClock_.now()) lockstepClock_.set(t);
}

void Controller::realtimeWorker(Runtime& rt) {
  nameThisThread(rt.spec.name);
  if (rt.spec.realtime && options_.requestRealtime) {
    sched_param param{};
    param.sched_priority = rt.spec.priority;
    const int err = pthread_setschedparam(pthread_self(), SCHED_FIFO, &param);
    if (err == 0) {
      rt.realtimeGranted = true;
    } else {
      log().info("thread '{}': SCHED_FIFO priority {} not permitted ({}); running at normal priority",
                 rt.spec.name, rt.spec.priority, std::strerror(err));
    }
  }
  const Time wallOrigin = wallNow() - realClock_.now();  // realClock_ time 0 on the monotonic clock
  std::int64_t k = 0;
  while (!stopping_.load(std::memory_order_acquire)) {
    Time due = 0;
    if (rt.spec.periodic()) {
      due = startTime_ + rt.spec.due(k);
      sleepUntilWall(wallOrigin + due);
    } else {
      std::unique_lock lock(rt.triggerMutex);
      rt.triggerReady.wait_for(lock, std::chrono::milliseconds(50),
                               [&] { return rt.pendingTriggers.load() > 0 || stopping_.load(); });
      if (rt.pendingTriggers.load() == 0) continue;
      const int pending = rt.pendingTriggers.exchange(0);
      if (pending > 1)
        rt.skipped.fetch_add(static_cast<std::uint64_t>(pending - 1), std::memory_order_relaxed);
    }
    if (stopping_.load(std::memory_order_acquire)) break;
    const Time begin = realClock_.now();
    if (rt.spec.periodic()) {
      const Time late = begin - due;
      rt.jitter.record(late);
      if (options_.recordJitter && rt.jitterSamples.size() < rt.jitterSamples.capacity())
        rt.jitterSamples.push_back(late);
    }
    if (rt.paused.load()) {
      rt.skipped.fetch_add(1, std::memory_order_relaxed);
      ++k;
      continue;
    }
    rt.view->acquire();
    rt.delivered = rt.mailbox.take();
    runCycle(rt, begin, 0);
    const Time took = realClock_.now() - begin;
    rt.duration.record(took);
    if (rt.spec.periodic()) {
      const Time period = rt.spec.due(k + 1) - rt.spec.due(k);
      if (took > period) {
        const auto n = rt.overruns.fetch_add(1, std::memory_order_relaxed);
        if (n < 5 || n % 100 == 0) {
          log().warn("cycle took {:.2f} ms, period {:.2f} ms (overrun {})", took * 1e-6, period * 1e-6,
                     n + 1);
        }
      }
      ++k;
      // Cycles whose due time has already passed are skipped, not run back to back.
      const Time nowT = realClock_.now();
      while (startTime_ + rt.spec.due(k) < nowT - (rt.spec.due(k + 1) - rt.spec.due(k))) {
        ++k;
        rt.skipped.fetch_add(1, std::memory_order_relaxed);
      }
    }
  }
}

void Controller::stop() {
  if (!running_) return;
  stopping_ = true;
  for (auto& rt : threads_) {
    if (options_.mode == ClockMode::Lockstep) {
      if (rt->worker.joinable()) {
        rt->quit = true;
        rt->go.release();
      }
    } else {
      std::lock_guard lock(rt->triggerMutex);
      rt->triggerReady.notify_all();
    }
  }
  for (auto& rt : threads_) {
    if (rt->worker.joinable()) rt->worker.join();
    rt->quit = false;
  }
  // Calls and events still queued run now, so nobody waits forever on a future of a stopped thread;
  // later posts are refused (the broker then calls directly).
  for (auto& rt : threads_) {
    rt->placement.running.store(false, std::memory_order_release);
    rt->mailbox.close();
    auto leftovers = rt->mailbox.take();
    Mailbox::run(leftovers, [](const char* what) { log().error("queued call at stop failed: {}", what); });
  }
  for (auto& rt : threads_) {
    for (auto& m : rt->modules) {
      std::lock_guard guard(m->lock());
      m->stop();
    }
  }
  running_ = false;
}

std::vector<ThreadStats> Controller::stats() const {
  std::vector<ThreadStats> out;
  for (const auto& rt : threads_) {
    ThreadStats s;
    s.name = rt->spec.name;
    s.cycles = rt->cycles.load();
    s.overruns = rt->overruns.load();
    s.skipped = rt->skipped.load();
    s.errors = rt->errors.load();
    s.durationMeanUs = rt->duration.meanMicros();
    s.durationP99Us = rt->duration.percentileMicros(0.99);
    s.durationMaxUs = rt->duration.maxMicros();
    s.jitterP99Us = rt->jitter.percentileMicros(0.99);
    s.jitterMaxUs = rt->jitter.maxMicros();
    s.realtimeScheduling = rt->realtimeGranted.load();
    out.push_back(s);
  }
  return out;
}

std::vector<Time> Controller::jitterSamples(const std::string& thread) const {
  if (running_) throw ControllerError("jitterSamples() after stop()");
  return runtime(thread).jitterSamples;
}

std::uint64_t Controller::digest() const {
  return memory_.digest();
}

}  // namespace splkit
