#pragma once

// The minimal built-in body: joint servos and nothing else, for framework-level tests that need a body
// but no physics (runs use the simulator's SimBody). It says what it is in its description.
//
// - Each joint with stiffness > 0 moves toward its target at up to its no-load speed (scaled by the
//   stiffness), within its limits; with stiffness 0 it stays where it is (there is no gravity).
// - Measured positions carry seeded Gaussian encoder noise (configurable, default 0).
// - IMU, FSRs, touch, sonar and battery report constants: upright, at rest, full battery. No physics.

#include <mutex>

#include "framework/Body.h"
#include "framework/Random.h"
#include "modules/robot/RobotDescription.h"

namespace splkit {

struct MinimalBodyOptions {
  std::string initialPose;     // empty: all joints at 0
  double jointNoiseRad = 0.0;  // sigma of measured-position noise
  std::uint64_t seed = 1;
};

class MinimalBody final : public Body {
 public:
  MinimalBody(RobotDescription robot, const MinimalBodyOptions& options);

  std::string description() const override;
  Time cycleTime() const override { return robot_.cycleTime; }
  SensorFrame sensors() override;
  void actuate(const ActuatorFrame& command) override;

  // Advances the servos to time t and measures (the simulation loop calls this once per body cycle).
  void step(Time t);
  JointArray<float> truePositions() const;

 private:
  RobotDescription robot_;
  MinimalBodyOptions options_;
  mutable std::mutex mutex_;
  Random random_;
  JointArray<float> position_{};
  ActuatorFrame command_{};
  SensorFrame frame_{};
  Time time_ = 0;
  std::uint64_t cycle_ = 0;
};

}  // namespace splkit
