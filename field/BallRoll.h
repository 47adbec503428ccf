#pragma once

// A ball rolling on the carpet, slowed at a constant rate until it stops (the field's rolling
// deceleration, 0.33 m/s^2 on SPL turf: FACTS 5). Exact for any step, so many small steps land where one
// long one does: the ball filter's prediction and a teammate's report rolled on by its age both use it.

#include <Eigen/Core>
#include <algorithm>

namespace splkit {

struct RolledBall {
  Eigen::Vector2d position = Eigen::Vector2d::Zero(), velocity = Eigen::Vector2d::Zero();
};

// deceleration >= 0 (m/s^2); dt >= 0 (s). A ball at rest stays where it is.
inline RolledBall rollBall(const Eigen::Vector2d& position, const Eigen::Vector2d& velocity, double dt,
                           double deceleration) {
  RolledBall out{position, velocity};
  const double speed = velocity.norm();
  if (!(speed > 0) || !(dt > 0)) return out;
  const double moving = deceleration > 0 ? std::min(dt, speed / deceleration) : dt;
  const Eigen::Vector2d direction = velocity / speed;
  out.position += velocity * moving - 0.5 * deceleration * moving * moving * direction;
  const double newSpeed = moving < dt || deceleration * moving >= speed ? 0.0 : speed - deceleration * moving;
  out.velocity = direction * newSpeed;
  return out;
}

}  // namespace splkit
