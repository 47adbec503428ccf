#include "framework/Controller.h"

#include <gtest/gtest.h>

#include <chrono>
#include <thread>

using namespace splkit;
using Seen = std::pair<int, int>;

namespace {

// Counts its cycles into "count".
class Counter final : public Module {
 public:
  Counter() : Module("Counter", "Counts cycles") {}
  void cycle() override { count_.set(count_.get().valueOr(0) + 1); }

 private:
  Output<int> count_{this, "count"};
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
    memory().subscribeToEvent<int>(
        memory().events().event<int>("tick"), [this](const EventRecord<int>& r) { lastQueued_ = r.value; },
        inMyThread());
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
  f.add<Lonely>("Lonely", "");
  f.add<SecondCounter>("SecondCounter", "");
  f.add<WrongType>("WrongType", "");
  f.add<CarelessReader>("CarelessReader", "");
  f.add<Watcher>("Watcher", "");
  f.add<Ticker>("Ticker", "");
  f.add<TickListener>("TickListener", "");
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
  rig.controller.stepTo(fromSeconds(1.15));  // 4 missed cycles: not yet
  EXPECT_FALSE(rig.memory.getData<bool>("watcher.stalled").value());
  rig.controller.stepTo(fromSeconds(1.3));
  EXPECT_TRUE(rig.memory.getData<bool>("watcher.stalled").value());
  const auto dog = rig.memory.getData<WatchdogStatus>(kWatchdogKey).value();
  EXPECT_EQ(dog.stalledThreads, 2u);  // bit 1: planning
  EXPECT_GE(dog.worstMissedCycles, 5);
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

TEST(Controller, MethodCallsByNameWhileThreadsRun) {
  Rig rig;
  rig.configure("threads:\n  - {name: action, period_ms: 1, modules: [Counter]}\n");
  ControllerOptions o;
  o.mode = ClockMode::RealTime;
  rig.controller.start(o);
  auto& counter = rig.broker.module("Counter");
  EXPECT_THROW(counter.callMethod("missing", nlohmann::json::array()), CallError);
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  rig.controller.stop();
  EXPECT_GT(rig.memory.getData<int>("count").value(), 0);
}
