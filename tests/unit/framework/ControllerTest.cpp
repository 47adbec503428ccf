#include "framework/Controller.h"

#include <gtest/gtest.h>

#include <chrono>
#include <future>
#include <thread>

using namespace splkit;
using Seen = std::pair<int, int>;

namespace {

// Counts its cycles into "count".
class Counter final : public Module {
 public:
  Counter() : Module("Counter", "Counts cycles") {
    bindMethod("cycles", "Cycles counted so far", {}, &Counter::cycles);
    bindMethod("add", "Adds to the count (writes memory from a call)", {{"n", "amount"}}, &Counter::add);
  }
  void cycle() override {
    ++cycles_;
    count_.set(count_.get().valueOr(0) + 1);
  }
  int cycles() const { return cycles_; }
  void add(int n) { count_.set(count_.get().valueOr(0) + n); }

 private:
  int cycles_ = 0;
  Output<int> count_{this, "count"};
};

// Calls another module by name from its cycle: blocking (an error across threads) and posted.
class Caller final : public Module {
 public:
  Caller() : Module("Caller", "Calls Counter") {}
  void cycle() override {
    Broker& broker = *environment().broker;
    try {
      broker.call("Counter", "cycles", nlohmann::json::array());
      blockingWorked_.set(true);
    } catch (const CallError&) {
      blockingWorked_.set(false);
    }
    if (!pending_.valid()) {
      pending_ = broker.post("Counter", "cycles", nlohmann::json::array());
    } else if (pending_.wait_for(std::chrono::seconds(0)) == std::future_status::ready) {
      answers_.set(answers_.get().valueOr(0) + 1);
      lastAnswer_.set(pending_.get().get<int>());
    }
  }

 private:
  std::future<nlohmann::json> pending_;
  Output<bool> blockingWorked_{this, "caller.blocking"};
  Output<int> answers_{this, "caller.answers"};
  Output<int> lastAnswer_{this, "caller.last"};
};

// Records the time of every cycle (to check the schedule itself, not only the counts).
class Clocked final : public Module {
 public:
  Clocked() : Module("Clocked", "Records cycle times") {}
  void cycle() override { times_.edit().push_back(now()); }

 private:
  Output<std::vector<Time>> times_{this, "clocked.times"};
};

// Doubles "count" into "doubled" (same thread: sees this cycle's count).
class Doubler final : public Module {
 public:
  Doubler() : Module("Doubler", "Doubles the count") {}
  void cycle() override {
    if (auto c = count_()) doubled_.set(2 * *c);
  }

 private:
  Input<int> count_{this, "count"};
  Output<int> doubled_{this, "doubled"};
};

// Another thread: records what it saw of "count" and "doubled" as a pair.
class Observer final : public Module {
 public:
  Observer() : Module("Observer", "Sees the counter thread") {}
  void cycle() override { seen_.set({count_().valueOr(-1), doubled_().valueOr(-1)}); }

 private:
  Input<int> count_{this, "count"};
  Input<int> doubled_{this, "doubled"};
  Output<std::pair<int, int>> seen_{this, "seen"};
};

class CycleA final : public Module {
 public:
  CycleA() : Module("CycleA", "") {}
  void cycle() override {}
  Input<int> in{this, "y"};
  Output<int> out{this, "x"};
};
class CycleB final : public Module {
 public:
  CycleB() : Module("CycleB", "") {}
  void cycle() override {}
  Input<int> in{this, "x"};
  Output<int> out{this, "y"};
};
// Replies to what PingB said last cycle; PingB reads this cycle's ping. Previous breaks the cycle.
class PingA final : public Module {
 public:
  PingA() : Module("PingA", "") {}
  void cycle() override { out.set(in().valueOr(-1) + 1); }
  Input<int> in{this, "pong", Need::Previous};
  Output<int> out{this, "ping"};
};
class PingB final : public Module {
 public:
  PingB() : Module("PingB", "") {}
  void cycle() override { out.set(in().valueOr(-100) * 10); }
  Input<int> in{this, "ping"};
  Output<int> out{this, "pong"};
};

class Lonely final : public Module {
 public:
  Lonely() : Module("Lonely", "") {}
  void cycle() override {}
  Input<double> in{this, "nobody.writes.this"};
};
class SecondCounter final : public Module {
 public:
  SecondCounter() : Module("SecondCounter", "") {}
  void cycle() override {}
  Output<int> out{this, "count"};
};
class WrongType final : public Module {
 public:
  WrongType() : Module("WrongType", "") {}
  void cycle() override {}
  Input<double> in{this, "count"};
};

// Reads a key nobody wrote with value(): the controller must report it, not crash.
class CarelessReader final : public Module {
 public:
  CarelessReader() : Module("CarelessReader", "") {}
  void cycle() override { out_.set(in_().value() + 1); }

 private:
  Input<int> in_{this, "never", Need::Optional};
  Output<int> out_{this, "careless"};
};

class Watcher final : public Module {
 public:
  Watcher() : Module("Watcher", "Reads the watchdog") {}
  void cycle() override { stalled_.set(dog_().valueOr({}).stalled); }

 private:
  Input<WatchdogStatus> dog_{this, kWatchdogKey};
  Output<bool> stalled_{this, "watcher.stalled"};
};

// Raises "tick" every cycle; TickListener's thread is triggered by it.
class Ticker final : public Module {
 public:
  Ticker() : Module("Ticker", "") {}
  void init() override { event_ = memory().declareEvent<int>("tick"); }
  void cycle() override { memory().raiseEvent(event_, ++n_); }

 private:
  EventKey<int> event_;
  int n_ = 0;
  Output<int> dummy_{this, "ticker.dummy"};
};
class TickListener final : public Module {
 public:
  TickListener() : Module("TickListener", "") {}
  void init() override {
    subscribe<int>(memory().events().event<int>("tick"),
                   [this](const EventRecord<int>& r) { lastQueued_ = r.value; });
  }
  void cycle() override {
    runs_.set(runs_.get().valueOr(0) + 1);
    queued_.set(lastQueued_);
  }

 private:
  int lastQueued_ = 0;
  Output<int> runs_{this, "listener.runs"};
  Output<int> queued_{this, "listener.queued"};
};

ModuleFactory testFactory() {
  ModuleFactory f;
  f.add<Counter>("Counter", "");
  f.add<Doubler>("Doubler", "");
  f.add<Observer>("Observer", "");
  f.add<CycleA>("CycleA", "");
  f.add<CycleB>("CycleB", "");
  f.add<PingA>("PingA", "");
  f.add<PingB>("PingB", "");
  f.add<Lonely>("Lonely", "");
  f.add<SecondCounter>("SecondCounter", "");
  f.add<WrongType>("WrongType", "");
  f.add<CarelessReader>("CarelessReader", "");
  f.add<Watcher>("Watcher", "");
  f.add<Ticker>("Ticker", "");
  f.add<TickListener>("TickListener", "");
  f.add<Caller>("Caller", "");
  f.add<Clocked>("Clocked", "");
  return f;
}

struct Rig {
  Memory memory;
  Broker broker;
  ModuleFactory factory = testFactory();
  Controller controller{memory, broker, factory};
  void configure(const std::string& yaml) {
    const Config c = Config::fromString(yaml, "threads.yaml");
    controller.configure(c.root());
  }
};

std::string configureError(const std::string& yaml) {
  Rig rig;
  try {
    rig.configure(yaml);
  } catch (const std::exception& e) {
    return e.what();
  }
  return "no error";
}

const char* kTwoThreads =
    "threads:\n"
    "  - {name: action, period_ms: 12, modules: [Doubler, Counter]}\n"
    "  - {name: planning, rate_hz: 30, modules: [Observer]}\n";

}  // namespace

TEST(Controller, OrdersModulesByTheirDeclaredInputsAndOutputs) {
  Rig rig;
  rig.configure(kTwoThreads);
  EXPECT_EQ(rig.controller.order("action"), (std::vector<std::string>{"Counter", "Doubler"}));
}

TEST(Controller, APreviousInputBreaksACycleAndSeesTheLastCycleValue) {
  Rig rig;
  // Listed in the "wrong" order: PingB must still run after PingA, whose input does not order PingB.
  rig.configure("threads:\n  - {name: t, period_ms: 10, modules: [PingB, PingA]}\n");
  EXPECT_EQ(rig.controller.order("t"), (std::vector<std::string>{"PingA", "PingB"}));
  rig.controller.start();
  rig.controller.stepTo(0);  // A: -1 + 1 = 0; B: 0
  EXPECT_EQ(rig.memory.getData<int>("pong").value(), 0);
  rig.controller.stepTo(fromMilliseconds(10));  // A: 0 + 1 = 1; B: 10
  EXPECT_EQ(rig.memory.getData<int>("ping").value(), 1);
  EXPECT_EQ(rig.memory.getData<int>("pong").value(), 10);
  rig.controller.stepTo(fromMilliseconds(20));  // A: 11; B: 110
  EXPECT_EQ(rig.memory.getData<int>("pong").value(), 110);
  rig.controller.stop();
}

TEST(Controller, ADependencyCycleIsAnErrorNamingModulesAndKeys) {
  const std::string e = configureError("threads:\n  - {name: t, period_ms: 10, modules: [CycleA, CycleB]}\n");
  EXPECT_NE(e.find("dependency cycle in thread 't'"), std::string::npos) << e;
  EXPECT_NE(e.find("CycleA"), std::string::npos) << e;
  EXPECT_NE(e.find("CycleB"), std::string::npos) << e;
  EXPECT_NE(e.find("(x)"), std::string::npos) << e;
  EXPECT_NE(e.find("(y)"), std::string::npos) << e;
}

TEST(Controller, ACycleAcrossThreadsIsFineEachSeesThePreviousSnapshot) {
  EXPECT_EQ(configureError("threads:\n  - {name: a, period_ms: 10, modules: [CycleA]}\n"
                           "  - {name: b, period_ms: 10, modules: [CycleB]}\n"),
            "no error");
}

TEST(Controller, AMissingProviderIsAnErrorNamingModuleAndKey) {
  const std::string e = configureError("threads:\n  - {name: t, period_ms: 10, modules: [Lonely]}\n");
  EXPECT_NE(e.find("module 'Lonely' (thread 't') reads 'nobody.writes.this' but no module provides it"),
            std::string::npos)
      << e;
  EXPECT_EQ(configureError("threads:\n  - {name: t, period_ms: 10, modules: [Lonely]}\n"
                           "external_keys: [nobody.writes.this]\n"),
            "no error");
}

TEST(Controller, TwoProvidersOfOneKeyIsAnError) {
  const std::string e =
      configureError("threads:\n  - {name: t, period_ms: 10, modules: [Counter, SecondCounter]}\n");
  EXPECT_NE(e.find("'count' is provided by module 'Counter'"), std::string::npos) << e;
}

TEST(Controller, PortTypeMismatchBetweenModulesIsAnError) {
  const std::string e =
      configureError("threads:\n  - {name: t, period_ms: 10, modules: [Counter, WrongType]}\n");
  EXPECT_NE(e.find("module 'WrongType' port 'count'"), std::string::npos) << e;
}

TEST(Controller, ModuleParametersThatAreNotAMapAreAnErrorWithFileAndLine) {
  for (const std::string modules : {"modules: [1, 2]\n", "modules: 3\n"}) {
    Rig rig;
    const Config threads =
        Config::fromString("threads:\n  - {name: t, period_ms: 10, modules: [Counter]}\n", "threads.yaml");
    const Config parameters = Config::fromString(modules, "scenario.yaml");
    try {
      rig.controller.configure(threads.root(), parameters.root()["modules"]);
      ADD_FAILURE() << modules << " accepted";
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find("scenario.yaml:1:"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("expected a map of module names"), std::string::npos) << e.what();
    }
  }
}

TEST(Controller, UnknownModuleIsAnErrorWithFileAndLine) {
  const std::string e =
      configureError("threads:\n  - name: t\n    period_ms: 10\n    modules: [Counter, Countr]\n");
  EXPECT_NE(e.find("threads.yaml:4:"), std::string::npos) << e;
  EXPECT_NE(e.find("unknown module 'Countr'"), std::string::npos) << e;
}

TEST(Controller, BadThreadSpecsAreConfigErrorsWithLines) {
  EXPECT_NE(
      configureError("threads:\n  - {name: t, modules: [Counter]}\n").find("period_ms, rate_hz or trigger"),
      std::string::npos);
  EXPECT_NE(
      configureError("threads:\n  - {name: t, period_ms: 0, modules: [Counter]}\n").find("threads.yaml:2:"),
      std::string::npos);
  EXPECT_NE(configureError("threads:\n  - {name: t, perod_ms: 5, modules: [Counter]}\n").find("period_ms"),
            std::string::npos);
  EXPECT_NE(configureError("threads:\n  - {name: t, period_ms: 5, modules: [Counter]}\n"
                           "  - {name: t, period_ms: 5, modules: [Doubler]}\n")
                .find("defined twice"),
            std::string::npos);
  EXPECT_NE(configureError("threads:\n  - {name: t, period_ms: 5, modules: [Counter]}\n"
                           "  - {name: u, period_ms: 5, modules: [Counter]}\n")
                .find("in one thread"),
            std::string::npos);
}

TEST(Controller, LockstepRunsEveryDueCycleAtItsExactTime) {
  Rig rig;
  rig.configure(kTwoThreads);
  rig.controller.start();
  rig.controller.stepTo(fromSeconds(1.0));
  const auto stats = rig.controller.stats();
  EXPECT_EQ(stats[0].cycles, 84u);  // 0, 12, ..., 996 ms
  EXPECT_EQ(stats[1].cycles, 31u);  // 0, 1/30, ..., 1 s
  rig.controller.stop();
  EXPECT_EQ(rig.memory.getData<int>("count").value(), 84);
  EXPECT_EQ(rig.memory.getData<int>("doubled").value(), 168);  // same-thread, same-cycle
}

TEST(Controller, CrossThreadReadsSeeOneConsistentEarlierSnapshot) {
  Rig rig;
  rig.configure(kTwoThreads);
  rig.controller.start();
  // At t = 0 both threads run at the same instant: planning must not see action's cycle of that instant.
  rig.controller.stepTo(0);
  EXPECT_EQ(rig.memory.getData<Seen>("seen").value(), (std::make_pair(-1, -1)));
  for (int i = 1; i <= 90; ++i) {
    rig.controller.stepTo(fromSeconds(i / 30.0));
    const auto seen = rig.memory.getData<Seen>("seen").value();
    EXPECT_EQ(seen.second, 2 * seen.first) << "torn snapshot at step " << i;
  }
}

TEST(Controller, LockstepIsBitIdenticalParallelOrSequentialAndAcrossRuns) {
  auto run = [](bool parallel) {
    Rig rig;
    rig.configure(kTwoThreads);
    ControllerOptions o;
    o.parallel = parallel;
    rig.controller.start(o);
    for (int i = 1; i <= 500; ++i)
      rig.controller.stepTo(fromMilliseconds(7 * i));
    rig.controller.stop();
    return std::make_pair(rig.controller.digest(), rig.memory.getData<Seen>("seen").value());
  };
  const auto a = run(true);
  EXPECT_EQ(a, run(true));
  EXPECT_EQ(a, run(false));
}

TEST(Controller, AModuleThatThrowsIsReportedAndTheOthersStillRun) {
  Rig rig;
  rig.configure("threads:\n  - {name: t, period_ms: 10, modules: [CarelessReader, Counter]}\n");
  rig.controller.start();
  rig.controller.stepTo(fromMilliseconds(95));
  EXPECT_EQ(rig.controller.stats()[0].errors, 10u);
  EXPECT_EQ(rig.memory.getData<int>("count").value(), 10);
  EXPECT_FALSE(rig.memory.getData<int>("careless").written());
}

TEST(Controller, WatchdogTripsWhenAWatchedThreadStopsAndClearsWhenItResumes) {
  Rig rig;
  rig.configure(
      "threads:\n"
      "  - {name: action, period_ms: 12, modules: [Watcher]}\n"
      "  - {name: planning, rate_hz: 30, modules: [Counter]}\n"
      "watchdog: {watch: [planning], missed_cycles: 5, report_to: action}\n");
  rig.controller.start();
  rig.controller.stepTo(fromSeconds(1.0));
  EXPECT_FALSE(rig.memory.getData<bool>("watcher.stalled").value());
  rig.controller.setPaused("planning", true);
  rig.controller.stepTo(fromSeconds(1.15));  // due at 1.033, 1.067, 1.1, 1.133: 4 missed, not yet 5
  EXPECT_EQ(rig.memory.getData<WatchdogStatus>(kWatchdogKey).value().worstMissedCycles, 4);
  EXPECT_FALSE(rig.memory.getData<bool>("watcher.stalled").value());
  rig.controller.stepTo(fromSeconds(1.3));
  EXPECT_TRUE(rig.memory.getData<bool>("watcher.stalled").value());
  const auto dog = rig.memory.getData<WatchdogStatus>(kWatchdogKey).value();
  EXPECT_EQ(dog.stalledThreads, 2u);    // bit 1: planning
  EXPECT_EQ(dog.worstMissedCycles, 8);  // action last ran at 1.296 s: planning was due 1.033 ... 1.267
  rig.controller.setPaused("planning", false);
  rig.controller.stepTo(fromSeconds(1.5));
  EXPECT_FALSE(rig.memory.getData<bool>("watcher.stalled").value());
}

TEST(Controller, EventTriggeredThreadRunsAtTheSameInstantOncePerRaise) {
  Rig rig;
  rig.configure(
      "threads:\n"
      "  - {name: camera, rate_hz: 30, modules: [Ticker]}\n"
      "  - {name: perception, trigger: tick, modules: [TickListener]}\n");
  rig.controller.start();
  rig.controller.stepTo(fromSeconds(1.0));
  EXPECT_EQ(rig.memory.getData<int>("listener.runs").value(), 31);
  // The queued copy of the event reached the listener's own thread before its cycle.
  EXPECT_EQ(rig.memory.getData<int>("listener.queued").value(), 31);
}

TEST(Controller, RealTimeRunsAllThreadsAndExchangesData) {
  Rig rig;
  rig.configure(
      "threads:\n"
      "  - {name: action, period_ms: 2, realtime: true, modules: [Doubler, Counter]}\n"
      "  - {name: planning, period_ms: 5, modules: [Observer]}\n");
  ControllerOptions o;
  o.mode = ClockMode::RealTime;
  o.recordJitter = true;
  rig.controller.start(o);
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  // Reads from outside while the threads run.
  for (int i = 0; i < 50; ++i) {
    auto seen = rig.memory.getData<Seen>("seen");
    if (seen) {
      EXPECT_EQ(seen->second, 2 * seen->first);
    }
  }
  rig.controller.stop();
  const auto stats = rig.controller.stats();
  EXPECT_GT(stats[0].cycles, 10u);
  EXPECT_GT(stats[1].cycles, 5u);
  const auto seen = rig.memory.getData<Seen>("seen").value();
  EXPECT_GT(seen.first, 0);
  EXPECT_EQ(seen.second, 2 * seen.first);
  EXPECT_FALSE(rig.controller.jitterSamples("action").empty());
}

TEST(Controller, CallsByNameWhileRealTimeThreadsRunGoThroughTheModulesThread) {
  Rig rig;
  rig.configure("threads:\n  - {name: action, period_ms: 1, modules: [Counter]}\n");
  ControllerOptions o;
  o.mode = ClockMode::RealTime;
  rig.controller.start(o);
  Proxy counter(rig.broker, "Counter");
  int last = 0;
  for (int i = 0; i < 20; ++i) {
    const int now = counter.call<int>("cycles");  // reads state the cycle writes: TSan checks the hand-off
    EXPECT_GE(now, last);
    last = now;
    counter.call<void>("add", 1000);  // writes memory from the module's own thread
  }
  rig.controller.stop();
  const int count = rig.memory.getData<int>("count").value();
  EXPECT_EQ(count, counter.call<int>("cycles") + 20 * 1000);
}

TEST(Controller, ACycleMayNotBlockOnAnotherThreadButMayPost) {
  Rig rig;
  rig.configure(
      "threads:\n"
      "  - {name: action, period_ms: 10, modules: [Counter]}\n"
      "  - {name: planning, period_ms: 10, modules: [Caller]}\n");
  rig.controller.start();
  rig.controller.stepTo(fromMilliseconds(100));
  EXPECT_FALSE(rig.memory.getData<bool>("caller.blocking").value());
  // Posted at t, run by action at t + 10 ms, answered into the caller's mailbox and seen at the start of
  // its cycle at t + 20 ms; the caller posts again the cycle after: answers at 20, 50 and 80 ms.
  EXPECT_EQ(rig.memory.getData<int>("caller.answers").value(), 3);
  EXPECT_GT(rig.memory.getData<int>("caller.last").value(), 0);
}

TEST(Controller, LockstepCallsFromOutsideRunBetweenSteps) {
  Rig rig;
  rig.configure("threads:\n  - {name: action, period_ms: 10, modules: [Counter]}\n");
  rig.controller.start();
  rig.controller.stepTo(fromMilliseconds(45));
  Proxy counter(rig.broker, "Counter");
  EXPECT_EQ(counter.call<int>("cycles"), 5);
  auto posted = counter.post("cycles");
  rig.controller.stepTo(fromMilliseconds(55));  // the post runs at the start of the cycle at 50 ms
  EXPECT_EQ(posted.get(), 5);
}

TEST(Controller, CycleTimesFollowTheScheduleExactly) {
  Rig rig;
  rig.configure("threads:\n  - {name: p, rate_hz: 30, modules: [Clocked]}\n");
  rig.controller.start();
  rig.controller.stepTo(fromSeconds(2.0));
  const auto times = rig.memory.getData<std::vector<Time>>("clocked.times").value();
  ASSERT_EQ(times.size(), 61u);
  for (std::size_t k = 0; k < times.size(); ++k) {
    EXPECT_EQ(times[k], static_cast<Time>(k) * kNanosPerSecond / 30) << k;
  }
}

TEST(Controller, EventsTriggersWatchdogAndFaultsStayDeterministic) {
  auto run = [](bool parallel) {
    Rig rig;
    rig.configure(
        "threads:\n"
        "  - {name: action, period_ms: 12, modules: [Watcher, Doubler, Counter]}\n"
        "  - {name: camera, rate_hz: 30, modules: [Ticker]}\n"
        "  - {name: perception, trigger: tick, modules: [TickListener, Observer]}\n"
        "watchdog: {watch: [camera], missed_cycles: 3, report_to: action}\n");
    ControllerOptions o;
    o.parallel = parallel;
    rig.controller.start(o);
    rig.controller.stepTo(fromSeconds(0.5));
    rig.controller.setPaused("camera", true);
    rig.controller.stepTo(fromSeconds(0.9));
    rig.controller.setPaused("camera", false);  // resumes at 0.9 s, an instant where action is due too
    rig.controller.stepTo(fromSeconds(1.5));
    rig.controller.stop();
    return rig.controller.digest();
  };
  const auto reference = run(false);
  for (int i = 0; i < 5; ++i)
    EXPECT_EQ(run(true), reference) << i;
}

TEST(Controller, SubscriptionsDoNotOutliveTheController) {
  Memory memory;
  Broker broker;
  ModuleFactory factory = testFactory();
  {
    Controller controller(memory, broker, factory);
    const Config c = Config::fromString(
        "threads:\n  - {name: camera, rate_hz: 30, modules: [Ticker]}\n"
        "  - {name: perception, trigger: tick, modules: [TickListener]}\n",
        "threads.yaml");
    controller.configure(c.root());
    controller.start();
    controller.stepTo(fromSeconds(0.1));
  }
  // The trigger and the listener's queued subscription pointed into the controller's threads.
  EXPECT_NO_THROW(memory.raiseEvent(memory.events().event<int>("tick"), 1));
  EXPECT_EQ(memory.events().listEvents()[0].subscribers, 0u);
}

TEST(Controller, ConfigureAndStartAreOneShot) {
  Rig rig;
  EXPECT_THROW(rig.configure("threads:\n  - {name: t, period_ms: 10, modules: [Lonely]}\n"), ControllerError);
  EXPECT_THROW(rig.configure("threads:\n  - {name: t, period_ms: 10, modules: [Counter]}\n"),
               ControllerError);
  Rig other;
  other.configure("threads:\n  - {name: t, period_ms: 10, modules: [Counter]}\n");
  other.controller.start();
  other.controller.stop();
  EXPECT_THROW(other.controller.start(), ControllerError);
}
