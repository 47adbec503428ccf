#pragma once

// The fall engine: watches the IMU every cycle (motion/fall's FallDetector); with protection on, a
// predicted fall takes the protective motion (fall_front or fall_back of the robot description: low
// stiffness, arms placed), then the robot lies still for a while and gets up (getup_front or getup_back),
// and tries again if it is still lying. While it does any of this it owns the joints.

#include <array>
#include <string>

#include "framework/Body.h"
#include "framework/Fields.h"
#include "modules/robot/RobotDescription.h"
#include "motion/fall/FallDetector.h"
#include "motion/special/KeyframeMotion.h"

namespace splkit {

struct FallSettings {
  bool protection = true;
  double getUpDelay = 0.5;
  int getUpAttempts = 5;

  template <class V>
  void visit(V&& v) const {
    v("protection", protection, described("detect falls, fall safely and get up"));
    v("getup_delay", getUpDelay, within(0.0, 10.0, "s lying still before getting up"));
    v("getup_attempts", getUpAttempts, within(0, 100, "get-up tries before staying down"));
  }
};

class FallMotion {
 public:
  enum class Phase { None, Fall, Lying, GetUp };  // None: the joints are not the fall engine's
  // What a cycle started or ended, for the engine that owns the joints to react.
  enum class Event { None, Falling, GettingUp, CaughtItself, GotUp };

  // Throws if protection is on and the robot description lacks one of the four motions.
  FallMotion(const RobotDescription& robot, const FallSettings& settings);

  Event update(const SensorFrame& sensed, const JointArray<float>& from, double t);
  Phase phase() const { return phase_; }
  bool busy() const { return phase_ != Phase::None; }
  // Whether a protective or get-up motion has been started, and its command at t (lying holds the last).
  bool started() const { return sequence_.started(); }
  void command(double t, ActuatorFrame& out) const;
  double progress(double t) const { return sequence_.progress(t); }
  const std::string& playing() const { return sequence_.name(); }
  const motion::FallStatus& status() const { return detector_.status(); }
  int falls() const { return falls_; }
  int attempts() const { return attempts_; }

 private:
  Event startFalling(const motion::FallStatus& fall, const JointArray<float>& from, double t);
  const char* getUpFor(motion::LyingSide side) const;
  void play(const char* name, const JointArray<float>& from, double t);

  const RobotDescription& robot_;
  FallSettings settings_;
  std::array<float, kJointCount> maxSpeed_{};
  motion::FallDetector detector_;
  motion::KeyframeMotion sequence_;
  Phase phase_ = Phase::None;
  double lyingSince_ = 0.0;
  int attempts_ = 0;
  int falls_ = 0;
};

}  // namespace splkit
