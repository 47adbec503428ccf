#include "behaviour/allocation/Capability.h"

#include <cmath>
#include <cstdio>

namespace splkit::alloc {
namespace {

constexpr std::array<const char*, kCapabilityCount> kNames = {"walk",         "kick",     "vision",
                                                              "localisation", "standing", "battery"};

// NaN fails both comparisons and would otherwise pass through std::clamp unchanged.
double clamp01(double x) {
  if (!(x > 0)) return 0;
  if (!(x < 1)) return 1;
  return x;
}

double applyRule(const FeedbackRule& rule, double level) {
  const bool reached = level >= rule.threshold;
  if (rule.mode == FeedbackMode::Binary) return reached ? 1.0 : 0.0;
  return reached ? level : 0.0;
}

}  // namespace

const char* name(Capability c) {
  const auto i = static_cast<std::size_t>(c);
  return i < kCapabilityCount ? kNames[i] : "unknown";
}

std::optional<Capability> parseCapability(std::string_view s) {
  for (Capability c : kAllCapabilities) {
    if (s == name(c)) return c;
  }
  return std::nullopt;
}

Feedback healthLevels(const HealthReadings& readings, const FeedbackParams& params) {
  Feedback h;
  h[Capability::Walk] = readings.walkOk ? 1.0 : 0.0;
  h[Capability::Kick] = readings.kickOk ? 1.0 : 0.0;
  h[Capability::Vision] =
      params.nominalCameraFps > 0 ? clamp01(readings.cameraFps / params.nominalCameraFps) : 0.0;
  h[Capability::Localisation] = clamp01(readings.localisationConfidence);
  h[Capability::Standing] = readings.fallen ? 0.0 : 1.0;
  h[Capability::Battery] = clamp01(readings.batteryFraction);
  return h;
}

Feedback feedback(const HealthReadings& readings, const FeedbackParams& params) {
  Feedback f = healthLevels(readings, params);
  for (Capability c : kAllCapabilities)
    f[c] = applyRule(params.rule(c), f[c]);
  return f;
}

Availability availability(const CapabilityVector& capabilities, const Feedback& f) {
  Availability b;
  for (Capability c : kAllCapabilities)
    b[c] = clamp01(capabilities[c]) * clamp01(f[c]);
  return b;
}

std::optional<UnmetNeed> firstUnmetNeed(const Needs& needs, const Availability& b) {
  for (Capability c : kAllCapabilities) {
    // Written as !(b >= need) so that a NaN availability counts as unmet.
    if (needs[c] > 0 && !(b[c] >= needs[c])) return UnmetNeed{c, needs[c], b[c]};
  }
  return std::nullopt;
}

std::string describe(const UnmetNeed& unmet) {
  char buffer[96];
  std::snprintf(buffer, sizeof buffer, "%s: needs %.2f, available %.2f", name(unmet.capability), unmet.needed,
                unmet.available);
  return buffer;
}

}  // namespace splkit::alloc
