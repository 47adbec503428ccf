#include "framework/ControllerSpec.h"

#include <cmath>
#include <set>

namespace splkit {

namespace {

ThreadSpec parseThread(const ConfigNode& node) {
  node.checkKeys({"name", "period_ms", "rate_hz", "trigger", "realtime", "priority", "modules"});
  ThreadSpec t;
  t.where = node.location();
  t.name = node.required<std::string>("name");
  if (t.name.empty() || t.name == "external")
    node["name"].fail("thread name must be non-empty and not 'external'");
  if (node.has("period_ms") && node.has("rate_hz"))
    node["rate_hz"].fail("give period_ms or rate_hz, not both");
  if (node.has("period_ms")) {
    const double ms = node["period_ms"].asInRange<double>(0.01, 10000.0);
    // Periods in whole microseconds are exact; finer ones are rounded to the nanosecond.
    t.periodNs = static_cast<std::int64_t>(std::llround(ms * 1e6));
    t.periodDen = 1;
  } else if (node.has("rate_hz")) {
    const double hz = node["rate_hz"].asInRange<double>(0.1, 100000.0);
    // Rational period: 30 Hz is exactly 1e9/30 ns per cycle, without drift over a long run.
    const double scaled = hz * 1000.0;
    if (std::fabs(scaled - std::round(scaled)) < 1e-6) {
      t.periodNs = 1'000'000'000'000LL;
      t.periodDen = static_cast<std::int64_t>(std::llround(scaled));
    } else {
      t.periodNs = static_cast<std::int64_t>(std::llround(1e9 / hz));
      t.periodDen = 1;
    }
  }
  t.trigger = node.get<std::string>("trigger", "");
  if (t.trigger.empty() && t.periodNs == 0) node.fail("a thread needs period_ms, rate_hz or trigger");
  t.realtime = node.get<bool>("realtime", false);
  if (node.has("priority")) t.priority = node["priority"].asInRange<int>(1, 99);
  const ConfigNode modules = node["modules"];
  if (!modules.isDefined()) node.fail("missing required key 'modules'");
  if (!modules.isSequence()) modules.fail("expected a list of module names");
  for (const auto& m : modules.elements()) {
    t.modules.push_back(m.as<std::string>());
    t.moduleLocations.push_back(m.location());
  }
  return t;
}

}  // namespace

ControllerSpec parseControllerSpec(const ConfigNode& root) {
  root.checkKeys({"threads", "watchdog", "external_keys"});
  ControllerSpec spec;
  spec.where = root.location();
  const ConfigNode threads = root["threads"];
  if (!threads.isDefined()) root.fail("missing required key 'threads'");
  if (!threads.isSequence() || threads.size() == 0) threads.fail("expected a non-empty list of threads");
  std::set<std::string> names;
  for (const auto& t : threads.elements()) {
    ThreadSpec ts = parseThread(t);
    if (!names.insert(ts.name).second) t["name"].fail("thread '" + ts.name + "' is defined twice");
    spec.threads.push_back(std::move(ts));
  }
  if (spec.threads.size() > 31) threads.fail("at most 31 threads");
  if (root.has("watchdog")) {
    const ConfigNode w = root["watchdog"];
    w.checkKeys({"watch", "missed_cycles", "report_to"});
    spec.watchdog.reportTo = w.required<std::string>("report_to");
    if (!names.count(spec.watchdog.reportTo))
      w["report_to"].fail("no thread named '" + spec.watchdog.reportTo + "'");
    spec.watchdog.missedCycles = w.has("missed_cycles") ? w["missed_cycles"].asInRange<int>(1, 100000) : 5;
    for (const auto& n : w["watch"].elements()) {
      const auto name = n.as<std::string>();
      if (!names.count(name)) n.fail("no thread named '" + name + "'");
      for (const auto& ts : spec.threads) {
        if (ts.name == name && ts.periodNs == 0) {
          n.fail("thread '" + name + "' has no period (give it period_ms or rate_hz to watch it)");
        }
      }
      spec.watchdog.watch.push_back(name);
    }
  }
  if (root.has("external_keys")) spec.externalKeys = root["external_keys"].as<std::vector<std::string>>();
  return spec;
}

}  // namespace splkit
