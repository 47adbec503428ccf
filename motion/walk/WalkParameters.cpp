#include "motion/walk/WalkParameters.h"

#include <cmath>
#include <string>

namespace splkit::motion {

namespace {
bool within(double v, double lo, double hi) {
  return std::isfinite(v) && v >= lo && v <= hi;
}
std::string bad(const char* name, double v, double lo, double hi) {
  return std::string(name) + " = " + std::to_string(v) + " is outside [" + std::to_string(lo) + ", " +
         std::to_string(hi) + "]";
}
}  // namespace

std::string WalkParameters::validate() const {
  struct Range {
    const char* name;
    double value, lo, hi;
  };
  const Range ranges[] = {
      {"cycleTime", cycleTime, 0.001, 0.1},
      {"stepDuration", stepDuration, 0.1, 1.0},
      {"minStepFraction", minStepFraction, 0.3, 1.0},
      {"maxStepFraction", maxStepFraction, 1.0, 3.0},
      {"stepHeight", stepHeight, 0.0, 0.08},
      {"torsoHeight", torsoHeight, 0.0, 0.5},
      {"footSeparation", footSeparation, 0.05, 0.3},
      {"minFootSeparation", minFootSeparation, 0.05, 0.3},
      {"comOffsetX", comOffsetX, -0.05, 0.05},
      {"torsoPitch", torsoPitch, -0.3, 0.5},
      {"zmpFraction", zmpFraction, 0.0, 1.5},
      {"comHeight", comHeight, 0.0, 0.5},
      {"maxForward", maxForward, 0.0, 1.0},
      {"maxBackward", maxBackward, 0.0, 1.0},
      {"maxSideways", maxSideways, 0.0, 1.0},
      {"maxTurn", maxTurn, 0.0, 4.0},
      {"maxAcceleration", maxAcceleration, 0.01, 10.0},
      {"maxTurnAcceleration", maxTurnAcceleration, 0.01, 50.0},
      {"gyroPitchGain", gyroPitchGain, -1.0, 1.0},
      {"gyroRollGain", gyroRollGain, -1.0, 1.0},
      {"gyroFilter", gyroFilter, 0.0, 1.0},
      {"armSwing", armSwing, 0.0, 5.0},
      {"headingGain", headingGain, 0.0, 1.0},
      {"unstableTilt", unstableTilt, 0.01, 1.0},
      {"placementGain", placementGain, 0.0, 3.0},
      {"maxPlacementShift", maxPlacementShift, 0.0, 0.1},
      {"maxHeadingCorrection", maxHeadingCorrection, 0.0, 0.5},
      {"startDuration", startDuration, 0.05, 5.0},
  };
  for (const Range& r : ranges)
    if (!within(r.value, r.lo, r.hi)) return bad(r.name, r.value, r.lo, r.hi);
  if (minFootSeparation > footSeparation)
    return "minFootSeparation = " + std::to_string(minFootSeparation) +
           " exceeds footSeparation = " + std::to_string(footSeparation);
  return {};
}

}  // namespace splkit::motion
