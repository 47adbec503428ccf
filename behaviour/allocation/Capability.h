#pragma once
// Capability matrices (SPEC.md 7.3): before bidding, robot i works out how available each of its
// capabilities is, b_i = diag(C_i) f_i, and bids for a task only if every capability the task needs is
// available enough. A robot that cannot walk, has fallen or has a dead camera then stays out of the auction
// instead of winning a task and failing it later.
//
//   C_i  CapabilityVector  what the body has, 0..1 each (a robot without a kicker has kick = 0)
//   f_i  Feedback          how healthy each capability is right now, 0..1, from raw readings
//   b_i  Availability      C_ik * f_ik
//   n_j  Needs             per capability the least availability task j accepts (0: not needed)
//
// Everything is a fixed-size array of doubles and a pure function: no heap, cheap enough to run for every
// announcement.

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace splkit::alloc {

enum class Capability : std::uint8_t { Walk, Kick, Vision, Localisation, Standing, Battery };
inline constexpr std::size_t kCapabilityCount = 6;
inline constexpr std::array<Capability, kCapabilityCount> kAllCapabilities = {
    Capability::Walk,         Capability::Kick,     Capability::Vision,
    Capability::Localisation, Capability::Standing, Capability::Battery};

const char* name(Capability c);  // "walk", "kick", "vision", "localisation", "standing", "battery"
std::optional<Capability> parseCapability(std::string_view s);

// One level per capability. The tag keeps the four vectors apart, so canBid(availability, needs) with the
// arguments swapped does not compile.
template <class Tag>
struct CapabilityLevels {
  std::array<double, kCapabilityCount> level{};

  constexpr double& operator[](Capability c) { return level[static_cast<std::size_t>(c)]; }
  constexpr double operator[](Capability c) const { return level[static_cast<std::size_t>(c)]; }
  static constexpr CapabilityLevels filled(double value) {
    CapabilityLevels l;
    l.level.fill(value);
    return l;
  }
  friend constexpr bool operator==(const CapabilityLevels&, const CapabilityLevels&) = default;
};

struct CapabilityVectorTag;
struct FeedbackTag;
struct AvailabilityTag;
struct NeedsTag;
using CapabilityVector = CapabilityLevels<CapabilityVectorTag>;
using Feedback = CapabilityLevels<FeedbackTag>;
using Availability = CapabilityLevels<AvailabilityTag>;
using Needs = CapabilityLevels<NeedsTag>;

// What the robot knows about its own health this cycle.
struct HealthReadings {
  bool walkOk = true;                 // the walking engine reports no fault
  bool kickOk = true;                 // the kick engine reports no fault
  double cameraFps = 30;              // camera frames actually arriving per second
  double localisationConfidence = 1;  // 0..1, from the localisation filter
  bool fallen = false;
  double batteryFraction = 1;  // 0..1
};

// How a health level (0..1) becomes a feedback value.
//   Binary:     1 when level >= threshold, else 0.
//   Continuous: the level itself, but 0 below the threshold (a half-working capability still counts, one
//               below the floor does not).
enum class FeedbackMode : std::uint8_t { Binary, Continuous };
struct FeedbackRule {
  FeedbackMode mode = FeedbackMode::Binary;
  double threshold = 0.5;
};

struct FeedbackParams {
  double nominalCameraFps = 30;  // the vision health level is cameraFps / nominalCameraFps
  std::array<FeedbackRule, kCapabilityCount> rules = {{
      {FeedbackMode::Binary, 0.5},      // walk
      {FeedbackMode::Binary, 0.5},      // kick
      {FeedbackMode::Binary, 0.5},      // vision: at least half the frames
      {FeedbackMode::Continuous, 0.3},  // localisation: confidence, dead below 0.3
      {FeedbackMode::Binary, 0.5},      // standing
      {FeedbackMode::Continuous, 0.1},  // battery: charge, dead below 10 %
  }};

  constexpr FeedbackRule& rule(Capability c) { return rules[static_cast<std::size_t>(c)]; }
  constexpr const FeedbackRule& rule(Capability c) const { return rules[static_cast<std::size_t>(c)]; }
};

// Health levels in 0..1 before the rules apply: booleans give 0 or 1, fallen gives standing 0, the camera
// gives its frame rate over the nominal one; everything is clamped and an unknown (NaN) reading gives 0,
// since a sensor that cannot say it is fine is not trusted.
Feedback healthLevels(const HealthReadings& readings, const FeedbackParams& params);
// f_i: healthLevels through each capability's rule.
Feedback feedback(const HealthReadings& readings, const FeedbackParams& params);

// b_i = diag(C_i) f_i, each factor clamped to 0..1 (NaN counts as 0).
Availability availability(const CapabilityVector& capabilities, const Feedback& feedback);
inline Availability availability(const CapabilityVector& capabilities, const HealthReadings& readings,
                                 const FeedbackParams& params) {
  return availability(capabilities, feedback(readings, params));
}

// A need the robot does not meet: why it stays out of an auction.
struct UnmetNeed {
  Capability capability = Capability::Walk;
  double needed = 0;
  double available = 0;
};

// The first capability (in enum order) with needs > 0 and availability below it; none if the robot may bid.
std::optional<UnmetNeed> firstUnmetNeed(const Needs& needs, const Availability& availability);
inline bool canBid(const Needs& needs, const Availability& availability) {
  return !firstUnmetNeed(needs, availability).has_value();
}

// "vision: needs 0.50, available 0.00" for logs and reports.
std::string describe(const UnmetNeed& unmet);

}  // namespace splkit::alloc
