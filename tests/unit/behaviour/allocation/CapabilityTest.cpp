#include "behaviour/allocation/Capability.h"

#include <gtest/gtest.h>

#include <limits>
#include <string>
#include <type_traits>

namespace splkit::alloc {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// A task like "reach the goal": walk, stay up, know where it is.
Needs reachNeeds() {
  Needs n;
  n[Capability::Walk] = 1;
  n[Capability::Standing] = 1;
  n[Capability::Localisation] = 0.5;
  return n;
}

TEST(Capability, NamesRoundTrip) {
  const char* expected[] = {"walk", "kick", "vision", "localisation", "standing", "battery"};
  for (std::size_t i = 0; i < kCapabilityCount; ++i) {
    EXPECT_STREQ(name(kAllCapabilities[i]), expected[i]);
    EXPECT_EQ(parseCapability(expected[i]), kAllCapabilities[i]);
  }
  EXPECT_FALSE(parseCapability("Walk").has_value());
  EXPECT_FALSE(parseCapability("").has_value());
}

TEST(Capability, HealthyDefaultsGiveFullFeedback) {
  const Feedback f = feedback(HealthReadings{}, FeedbackParams{});
  EXPECT_EQ(f, Feedback::filled(1.0));
}

TEST(Capability, RawReadingsBecomeHealthLevels) {
  HealthReadings r;
  r.walkOk = false;
  r.cameraFps = 12;
  r.localisationConfidence = 0.7;
  r.fallen = true;
  r.batteryFraction = 1.4;  // a gauge reading above full is full
  const Feedback h = healthLevels(r, FeedbackParams{});
  EXPECT_EQ(h[Capability::Walk], 0.0);
  EXPECT_EQ(h[Capability::Kick], 1.0);
  EXPECT_DOUBLE_EQ(h[Capability::Vision], 12.0 / 30.0);
  EXPECT_DOUBLE_EQ(h[Capability::Localisation], 0.7);
  EXPECT_EQ(h[Capability::Standing], 0.0);
  EXPECT_EQ(h[Capability::Battery], 1.0);
}

TEST(Capability, UnknownReadingsCountAsDead) {
  HealthReadings r;
  r.cameraFps = kNaN;
  r.localisationConfidence = kNaN;
  r.batteryFraction = -0.2;
  FeedbackParams p;
  const Feedback h = healthLevels(r, p);
  EXPECT_EQ(h[Capability::Vision], 0.0);
  EXPECT_EQ(h[Capability::Localisation], 0.0);
  EXPECT_EQ(h[Capability::Battery], 0.0);
  p.nominalCameraFps = 0;
  EXPECT_EQ(healthLevels(HealthReadings{}, p)[Capability::Vision], 0.0);
}

TEST(Capability, BinaryAndContinuousRules) {
  FeedbackParams p;
  p.rule(Capability::Vision) = {FeedbackMode::Binary, 0.5};
  p.rule(Capability::Localisation) = {FeedbackMode::Continuous, 0.3};
  HealthReadings r;
  r.cameraFps = 15;  // exactly half: the threshold is reached
  r.localisationConfidence = 0.6;
  Feedback f = feedback(r, p);
  EXPECT_EQ(f[Capability::Vision], 1.0);
  EXPECT_DOUBLE_EQ(f[Capability::Localisation], 0.6);

  r.cameraFps = 14.9;
  r.localisationConfidence = 0.29;
  f = feedback(r, p);
  EXPECT_EQ(f[Capability::Vision], 0.0);
  EXPECT_EQ(f[Capability::Localisation], 0.0);

  // The same readings through swapped modes.
  p.rule(Capability::Vision) = {FeedbackMode::Continuous, 0.2};
  p.rule(Capability::Localisation) = {FeedbackMode::Binary, 0.25};
  f = feedback(r, p);
  EXPECT_DOUBLE_EQ(f[Capability::Vision], 14.9 / 30.0);
  EXPECT_EQ(f[Capability::Localisation], 1.0);
}

TEST(Capability, AvailabilityIsTheDiagonalProduct) {
  CapabilityVector c = CapabilityVector::filled(1.0);
  c[Capability::Kick] = 0;       // no kicker
  c[Capability::Vision] = 0.5;   // one of two cameras
  c[Capability::Battery] = 1.5;  // out of range: clamped
  Feedback f = Feedback::filled(1.0);
  f[Capability::Walk] = 0.8;
  f[Capability::Vision] = 0.5;
  f[Capability::Localisation] = kNaN;
  const Availability b = availability(c, f);
  EXPECT_DOUBLE_EQ(b[Capability::Walk], 0.8);
  EXPECT_EQ(b[Capability::Kick], 0.0);
  EXPECT_DOUBLE_EQ(b[Capability::Vision], 0.25);
  EXPECT_EQ(b[Capability::Localisation], 0.0);
  EXPECT_EQ(b[Capability::Standing], 1.0);
  EXPECT_EQ(b[Capability::Battery], 1.0);
}

TEST(Capability, HealthyRobotBidsFallenOneSaysWhyNot) {
  const CapabilityVector body = CapabilityVector::filled(1.0);
  const FeedbackParams p;
  HealthReadings r;
  EXPECT_TRUE(canBid(reachNeeds(), availability(body, r, p)));
  EXPECT_FALSE(firstUnmetNeed(reachNeeds(), availability(body, r, p)).has_value());

  r.fallen = true;
  const auto unmet = firstUnmetNeed(reachNeeds(), availability(body, r, p));
  ASSERT_TRUE(unmet.has_value());
  EXPECT_EQ(unmet->capability, Capability::Standing);
  EXPECT_EQ(unmet->needed, 1.0);
  EXPECT_EQ(unmet->available, 0.0);
  EXPECT_EQ(describe(*unmet), "standing: needs 1.00, available 0.00");
  EXPECT_FALSE(canBid(reachNeeds(), availability(body, r, p)));
}

TEST(Capability, FirstUnmetNeedIsInCapabilityOrder) {
  HealthReadings r;
  r.walkOk = false;
  r.fallen = true;
  r.localisationConfidence = 0.4;  // continuous: 0.4 < the task's 0.5
  const Availability b = availability(CapabilityVector::filled(1.0), r, FeedbackParams{});
  EXPECT_EQ(firstUnmetNeed(reachNeeds(), b)->capability, Capability::Walk);
  r.walkOk = true;
  EXPECT_EQ(firstUnmetNeed(reachNeeds(), availability(CapabilityVector::filled(1.0), r, FeedbackParams{}))
                ->capability,
            Capability::Localisation);
}

TEST(Capability, RobotWithoutKickerBidsOnlyWhereNoKickIsNeeded) {
  CapabilityVector body = CapabilityVector::filled(1.0);
  body[Capability::Kick] = 0;
  const Availability b = availability(body, HealthReadings{}, FeedbackParams{});
  EXPECT_TRUE(canBid(reachNeeds(), b));
  Needs clear = reachNeeds();
  clear[Capability::Kick] = 1;
  const auto unmet = firstUnmetNeed(clear, b);
  ASSERT_TRUE(unmet.has_value());
  EXPECT_EQ(unmet->capability, Capability::Kick);
}

TEST(Capability, NeedsAreMinimaAndZeroMeansNotNeeded) {
  Availability b = Availability::filled(0.0);
  EXPECT_TRUE(canBid(Needs{}, b));
  b[Capability::Battery] = kNaN;  // not needed: an unknown value does not matter
  EXPECT_TRUE(canBid(Needs{}, b));
  Needs n;
  n[Capability::Battery] = 0.3;
  EXPECT_FALSE(canBid(n, b));  // needed and unknown: unmet
  b[Capability::Battery] = 0.3;
  EXPECT_TRUE(canBid(n, b));  // equal meets the minimum
  b[Capability::Battery] = 0.2999;
  EXPECT_FALSE(canBid(n, b));
}

TEST(Capability, CheapValueTypes) {
  static_assert(std::is_trivially_copyable_v<Availability>);
  static_assert(sizeof(Availability) == kCapabilityCount * sizeof(double));
  static_assert(!std::is_same_v<Needs, Availability>);
  constexpr Needs n = Needs::filled(0.5);
  static_assert(n[Capability::Kick] == 0.5);
  SUCCEED();
}

}  // namespace
}  // namespace splkit::alloc
