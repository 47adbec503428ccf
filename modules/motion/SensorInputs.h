#pragma once

// A body's sensor frame as the inputs of motion's plain libraries, in one place for the motion module and
// the tests that drive those libraries from a simulated body.

#include <cmath>

#include "framework/Body.h"
#include "motion/fall/FallDetector.h"

namespace splkit {

// The weight on one foot, kg: the sum of its FSRs, a non-finite reading counted as nothing.
inline float footLoad(const std::array<float, kFsrPerFoot>& fsr) {
  float sum = 0.0f;
  for (float v : fsr)
    sum += std::isfinite(v) ? v : 0.0f;
  return sum;
}

// One FallDetector sample at `time` (s) from a sensor frame.
inline motion::FallInput fallInput(const SensorFrame& s, double time) {
  motion::FallInput in;
  in.time = time;
  in.torsoAngle = s.torsoAngle.cast<double>();
  in.gyro = s.gyroscope.cast<double>();
  in.accelerometer = s.accelerometer.cast<double>();
  in.leftFootLoad = footLoad(s.fsrLeft);
  in.rightFootLoad = footLoad(s.fsrRight);
  return in;
}

}  // namespace splkit
