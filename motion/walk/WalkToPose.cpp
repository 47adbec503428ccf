#include "motion/walk/WalkToPose.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace splkit::motion {

std::string WalkToPoseParameters::validate() const {
  if (const std::string error = outOfRange(*this); !error.empty()) return error;
  if (nearDistance > farDistance)
    return "near_distance = " + fields::number(nearDistance) +
           " exceeds far_distance = " + fields::number(farDistance);
  return {};
}

WalkToPose::WalkToPose(const WalkToPoseParameters& params) : p_(params) {
  if (const std::string why = p_.validate(); !why.empty())
    throw std::invalid_argument("walk to pose parameters: " + why);
}

// The heading to turn by now: toward the target far from it, to the target's heading near it, a blend of
// the two between (so the turn is continuous as the robot closes in).
double WalkToPose::headingToTurn(const Pose2D& remaining, double distance) const {
  if (distance <= p_.nearDistance || distance < 1e-9) return remaining.theta;
  const double bearing = std::atan2(remaining.y, remaining.x);
  if (distance >= p_.farDistance) return bearing;
  const double w = (distance - p_.nearDistance) / std::max(p_.farDistance - p_.nearDistance, 1e-9);
  return wrapAngle(remaining.theta + w * wrapAngle(bearing - remaining.theta));
}

WalkToPoseStep WalkToPose::step(const Pose2D& remaining) {
  WalkToPoseStep out;
  if (!(std::isfinite(remaining.x) && std::isfinite(remaining.y) && std::isfinite(remaining.theta))) {
    arrived_ = false;
    return out;
  }
  const double distance = std::hypot(remaining.x, remaining.y);
  const double turnLeft = std::abs(wrapAngle(remaining.theta));
  const double slack = arrived_ ? 2.0 : 1.0;  // once there, only a push beyond twice the tolerance
  arrived_ = distance < slack * p_.positionTolerance && turnLeft < slack * p_.angleTolerance;
  out.arrived = arrived_;
  if (arrived_) return out;

  const double turn = headingToTurn(remaining, distance);
  const double rate =
      std::min({p_.maxTurn, p_.turnGain * std::abs(turn), std::sqrt(2.0 * p_.turnBraking * std::abs(turn))});
  out.velocity.z() = std::copysign(rate, turn);
  if (distance > 1e-9) {
    // Decelerating into the target: the braking curve, then proportional at the very end.
    double speed =
        std::min({p_.maxSpeed, p_.positionGain * distance, std::sqrt(2.0 * p_.braking * distance)});
    // A large turn still to make comes first: the walk is slow and poorly odometered sideways and back.
    const double excess = (std::abs(turn) - p_.turnFirstAngle) / p_.turnFirstAngle;
    speed *= std::clamp(1.0 - excess, 0.0, 1.0);
    out.velocity.x() = speed * remaining.x / distance;
    out.velocity.y() = speed * remaining.y / distance;
  }
  return out;
}

}  // namespace splkit::motion
