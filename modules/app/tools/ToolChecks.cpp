#include "modules/app/tools/ToolChecks.h"

#include <fmt/format.h>
#include <charconv>
#include <cmath>
#include <numbers>

namespace splkit {

namespace {

std::string withUnit(double lo, double hi, const std::string& unit) {
  return fmt::format("{:g}..{:g}{}{}", lo, hi, unit.empty() ? "" : " ", unit);
}

}  // namespace

void checkWithin(double v, double lo, double hi, const std::string& what, const std::string& unit) {
  if (!std::isfinite(v)) throw ToolUsageError(fmt::format("{} {:g} is not a finite number", what, v));
  if (v < lo || v > hi) {
    throw ToolUsageError(fmt::format("{} {:g} is out of range {}", what, v, withUnit(lo, hi, unit)));
  }
}

double parseNumber(const std::string& text, const std::string& what) {
  double v = 0.0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, v);
  if (ec != std::errc() || ptr != end || text.empty()) {
    constexpr std::size_t kShown = 40;
    const std::string shown = text.size() > kShown ? text.substr(0, kShown) + "..." : text;
    throw ToolUsageError(fmt::format("{} '{}' is not a number", what, shown));
  }
  return v;
}

vision::Camera parseCamera(const std::string& name) {
  if (name == "top") return vision::Camera::Top;
  if (name == "bottom") return vision::Camera::Bottom;
  throw ToolUsageError("--camera: '" + name + "' is neither top nor bottom");
}

// FACTS 1 joint limits; the head pitch range narrows with yaw (shell contact), linearly here between the
// limits at yaw 0 and at the yaw limit.
void checkCameraPose(double headYaw, double headPitch, double torsoHeight, double torsoRoll,
                     double torsoPitch) {
  const double yawLimit = 2.0857;
  checkWithin(headYaw, -yawLimit, yawLimit, "--head-yaw", "rad (the NAO's range)");
  const double f = std::abs(headYaw) / yawLimit;
  const double pitchMin = -0.672 + f * (0.672 - 0.449), pitchMax = 0.5149 - f * (0.5149 - 0.330);
  if (!std::isfinite(headPitch)) checkWithin(headPitch, pitchMin, pitchMax, "--head-pitch", "rad");
  if (headPitch < pitchMin - 1e-9 || headPitch > pitchMax + 1e-9) {
    throw ToolUsageError(fmt::format("--head-pitch {:g} is out of range {} at this yaw (the NAO's range)",
                                     headPitch, withUnit(pitchMin, pitchMax, "rad")));
  }
  checkWithin(torsoHeight, 0.05, 1.0, "--torso-height", "m above the ground");
  // Beyond 90 degrees the robot is lying, not looking.
  checkWithin(torsoRoll, -std::numbers::pi / 2, std::numbers::pi / 2, "--torso-roll", "rad");
  checkWithin(torsoPitch, -std::numbers::pi / 2, std::numbers::pi / 2, "--torso-pitch", "rad");
}

}  // namespace splkit
