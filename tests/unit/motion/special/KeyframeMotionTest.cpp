#include "motion/special/KeyframeMotion.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using namespace splkit::motion;

namespace {

KeyframeAngles filled(float v) {
  KeyframeAngles a;
  a.fill(v);
  return a;
}

Keyframe frame(double duration, std::initializer_list<std::pair<int, float>> targets,
               float stiffness = 1.0f) {
  Keyframe k;
  k.duration = duration;
  k.stiffness = stiffness;
  for (const auto& [j, v] : targets)
    k.target[static_cast<std::size_t>(j)] = v;
  return k;
}

}  // namespace

TEST(KeyframeMotion, StartsFromTheCurrentAnglesAndReachesTheTargets) {
  KeyframeSequence s{"test", {frame(1.0, {{joint::LKneePitch, 1.0f}, {joint::HeadYaw, -0.5f}})}};
  KeyframeAngles current = filled(0.2f);
  KeyframeMotion m;
  m.start(s, current, filled(10.0f), 5.0);
  EXPECT_DOUBLE_EQ(m.duration(), 1.0);
  // No jump at the start: every joint where it was measured, also before the start time.
  for (double t : {4.0, 5.0}) {
    const JointCommand c = m.at(t);
    for (std::size_t j = 0; j < current.size(); ++j)
      EXPECT_FLOAT_EQ(c.position[j], current[j]) << j;
  }
  const JointCommand end = m.at(6.0);
  EXPECT_FLOAT_EQ(end.position[joint::LKneePitch], 1.0f);
  EXPECT_FLOAT_EQ(end.position[joint::HeadYaw], -0.5f);
  EXPECT_FLOAT_EQ(end.position[joint::RKneePitch], 0.2f);  // not in the frame: held
  // Smooth: the quintic smoothstep is half-way at half time and starts with zero velocity.
  EXPECT_NEAR(m.at(5.5).position[joint::LKneePitch], 0.6f, 1e-5);
  EXPECT_NEAR(m.at(5.001).position[joint::LKneePitch], 0.2f, 1e-5);
}

TEST(KeyframeMotion, JointsAFrameLeavesOutHoldThePreviousFramesTarget) {
  KeyframeSequence s{"test",
                     {frame(0.5, {{joint::LHipPitch, -1.0f}}), frame(0.5, {{joint::LKneePitch, 2.0f}})}};
  KeyframeMotion m;
  m.start(s, filled(0.0f), filled(100.0f), 0.0);
  EXPECT_FLOAT_EQ(m.at(0.75).position[joint::LHipPitch], -1.0f);
  EXPECT_FLOAT_EQ(m.at(1.0).position[joint::LKneePitch], 2.0f);
  EXPECT_FLOAT_EQ(m.at(1.0).position[joint::LHipPitch], -1.0f);
}

TEST(KeyframeMotion, FramesAreLengthenedSoNoJointExceedsItsSpeedLimit) {
  KeyframeSequence s{"test",
                     {frame(0.1, {{joint::LShoulderPitch, 2.0f}, {joint::RShoulderPitch, 0.1f}}),
                      frame(2.0, {{joint::LShoulderPitch, 1.9f}})}};
  KeyframeAngles speed = filled(8.0f);
  speed[joint::LShoulderPitch] = 1.0f;
  KeyframeMotion m;
  m.start(s, filled(0.0f), speed, 0.0);
  EXPECT_NEAR(m.frameDuration(0), 15.0 / 8.0 * 2.0 / 1.0, 1e-6);  // stretched from 0.1 s
  EXPECT_DOUBLE_EQ(m.frameDuration(1), 2.0);                      // already slow enough
  EXPECT_NEAR(m.duration(), 3.75 + 2.0, 1e-6);
  // Sampled finely, no joint moves faster than its limit (allowing for float rounding).
  double peak = 0.0;
  for (double t = 0.0; t < m.duration(); t += 1e-3) {
    const float a = m.at(t).position[joint::LShoulderPitch],
                b = m.at(t + 1e-3).position[joint::LShoulderPitch];
    peak = std::max(peak, std::abs(double{b} - double{a}) / 1e-3);
  }
  EXPECT_LE(peak, 1.0 + 1e-3);
  EXPECT_GT(peak, 0.95);  // and the stretch is no longer than needed
  // speedScale uses only a fraction of the limit.
  m.start(s, filled(0.0f), speed, 0.0, 0.5);
  EXPECT_NEAR(m.frameDuration(0), 15.0 / 8.0 * 2.0 / 0.5, 1e-6);
}

TEST(KeyframeMotion, ReportsFrameProgressAndDone) {
  KeyframeSequence s{"test", {frame(1.0, {{joint::HeadPitch, 0.3f}}, 0.5f), frame(3.0, {}, 0.2f)}};
  s.frames[1].jointStiffness[joint::HeadPitch] = 0.9f;
  KeyframeMotion m;
  EXPECT_FALSE(m.started());
  m.start(s, filled(0.0f), filled(5.0f), 10.0);
  EXPECT_TRUE(m.started());
  EXPECT_EQ(m.name(), "test");
  EXPECT_EQ(m.frameCount(), 2u);
  EXPECT_EQ(m.frameAt(10.5), 0u);
  EXPECT_EQ(m.frameAt(11.5), 1u);
  EXPECT_EQ(m.frameAt(14.0), 2u);
  EXPECT_DOUBLE_EQ(m.progress(12.0), 0.5);
  EXPECT_FALSE(m.done(13.99));
  EXPECT_TRUE(m.done(14.0));
  EXPECT_FLOAT_EQ(m.at(10.5).stiffness[joint::LKneePitch], 0.5f);
  EXPECT_FLOAT_EQ(m.at(12.0).stiffness[joint::LKneePitch], 0.2f);
  EXPECT_FLOAT_EQ(m.at(12.0).stiffness[joint::HeadPitch], 0.9f);
  // After the end: the last frame's targets at its stiffness.
  EXPECT_FLOAT_EQ(m.at(100.0).position[joint::HeadPitch], 0.3f);
  EXPECT_FLOAT_EQ(m.at(100.0).stiffness[joint::HeadPitch], 0.9f);
}

TEST(KeyframeMotion, RejectsInvalidSequencesAndInputs) {
  KeyframeMotion m;
  const KeyframeAngles zero = filled(0.0f), speed = filled(1.0f);
  EXPECT_THROW(m.start(KeyframeSequence{"empty", {}}, zero, speed, 0.0), std::invalid_argument);
  KeyframeSequence bad{"bad", {frame(-1.0, {})}};
  EXPECT_THROW(m.start(bad, zero, speed, 0.0), std::invalid_argument);
  bad.frames[0] = frame(1.0, {{joint::LHand, std::numeric_limits<float>::quiet_NaN()}});
  EXPECT_THROW(m.start(bad, zero, speed, 0.0), std::invalid_argument);
  bad.frames[0] = frame(1.0, {}, 1.5f);
  try {
    bad.validate();
    ADD_FAILURE() << "stiffness 1.5 accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'bad' frame 1"), std::string::npos) << e.what();
  }
  const KeyframeSequence ok{"ok", {frame(1.0, {})}};
  KeyframeAngles nanAngles = zero;
  nanAngles[3] = std::numeric_limits<float>::infinity();
  EXPECT_THROW(m.start(ok, nanAngles, speed, 0.0), std::invalid_argument);
  EXPECT_THROW(m.start(ok, zero, zero, 0.0), std::invalid_argument);
  EXPECT_THROW(m.start(ok, zero, speed, 0.0, 0.0), std::invalid_argument);
  EXPECT_FALSE(m.started());
  EXPECT_NO_THROW(m.start(ok, zero, speed, 0.0));
}
