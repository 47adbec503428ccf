// The kick as a motion: a kick just after a walk waits in the stand until the robot has come to rest;
// one from a robot that stood still starts at once.
#include "modules/motion/KickMotion.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/unit/motion/kinematics/NaoModel.h"

namespace splkit {
namespace {

KickMotion makeKick() {
  return KickMotion(test::naoModel(), motion::KickParameters(), test::naoStandPose());
}

// The first time settled() answers true, feeding `rate(t)` every 12 ms from t = 0; -1 if not within 5 s.
template <class Rate>
double settledAt(KickMotion& k, Rate rate, bool afterWalk = true) {
  for (double t = 0.0; t < 5.0; t += 0.012)
    if (k.settled(rate(t), t, afterWalk)) return t;
  return -1.0;
}

}  // namespace

TEST(KickMotion, AKickFromAStillStandStartsAtOnce) {
  KickMotion k = makeKick();
  EXPECT_EQ(settledAt(
                k, [](double) { return 0.2; }, false),
            0.0);  // no walk just before: no wait
}

TEST(KickMotion, AfterAWalkItWaitsUntilTheRockingHasDiedDown) {
  KickMotion k = makeKick();
  // Rocking at 0.1 rad/s, dying down with a 0.3 s time constant, over 0.01 of noise-like floor.
  const double t = settledAt(k, [](double s) { return 0.01 + 0.1 * std::exp(-s / 0.3); });
  // 0.1 exp(-t / 0.3) < 0.02 from t = 0.48 s; the low-pass lags it by about its 0.1 s (0.60).
  EXPECT_GT(t, 0.53);
  EXPECT_LT(t, 0.75);
}

TEST(KickMotion, AfterAWalkItWaitsAtLeastTheMinimumAndAtMostTheLongest) {
  KickMotion still = makeKick();
  const double t = settledAt(still, [](double) { return 0.0; });
  EXPECT_GE(t, 0.3 - 1e-9);
  EXPECT_LT(t, 0.32);
  KickMotion rocking = makeKick();
  const double u = settledAt(rocking, [](double) { return 0.2; });
  EXPECT_GE(u, 1.5 - 1e-9);  // then start's own checks decide
  EXPECT_LT(u, 1.52);
  KickMotion broken = makeKick();
  EXPECT_GE(settledAt(broken, [](double) { return std::nan(""); }), 1.5 - 1e-9);
}

TEST(KickMotion, LeavingTheStandStartsTheWaitAfresh) {
  KickMotion k = makeKick();
  for (double t = 0.0; t < 0.29; t += 0.012)
    ASSERT_FALSE(k.settled(0.0, t, true));
  k.unsettle();  // the stand was left (the walk's stand is played again), or the request went away
  EXPECT_FALSE(k.settled(0.0, 0.3, true));
  EXPECT_FALSE(k.settled(0.0, 0.5, true));
  EXPECT_TRUE(k.settled(0.0, 0.61, true));
}

}  // namespace splkit
