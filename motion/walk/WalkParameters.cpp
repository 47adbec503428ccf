#include "motion/walk/WalkParameters.h"

#include <string>

namespace splkit::motion {

std::string WalkParameters::validate() const {
  if (const std::string error = outOfRange(*this); !error.empty()) return error;
  const Within cycle = within(0.001, 0.1, "s");
  if (!fields::inRange(cycleTime, cycle)) return fields::rangeError("cycle_time", cycleTime, cycle);
  if (minFootSeparation > footSeparation)
    return "min_foot_separation = " + fields::number(minFootSeparation) +
           " exceeds foot_separation = " + fields::number(footSeparation);
  return {};
}

}  // namespace splkit::motion
