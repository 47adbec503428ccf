#include <gtest/gtest.h>

#include "framework/ControllerSpec.h"

using namespace splkit;

TEST(ControllerSpec, RatesBecomeExactRationalPeriods) {
  const Config c = Config::fromString("threads:\n  - {name: p, rate_hz: 30, modules: []}\n", "t.yaml");
  const auto spec = parseControllerSpec(c.root());
  const ThreadSpec& t = spec.threads[0];
  EXPECT_EQ(t.due(30), kNanosPerSecond);
  EXPECT_EQ(t.due(1), 33'333'333);
  EXPECT_EQ(t.due(30 * 3600 * 24), 3600LL * 24 * kNanosPerSecond);  // no drift over a day
}

TEST(ControllerSpec, WatchdogNeedsKnownPeriodicThreads) {
  const Config c = Config::fromString(
      "threads:\n  - {name: a, period_ms: 12, modules: []}\n  - {name: b, trigger: x, modules: []}\n"
      "watchdog: {watch: [b], report_to: a}\n",
      "t.yaml");
  try {
    parseControllerSpec(c.root());
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("t.yaml:4:"), std::string::npos) << e.what();
  }
  const Config d = Config::fromString(
      "threads:\n  - {name: a, period_ms: 12, modules: []}\nwatchdog: {watch: [zz], report_to: a}\n",
      "t.yaml");
  EXPECT_THROW(parseControllerSpec(d.root()), ConfigError);
}
