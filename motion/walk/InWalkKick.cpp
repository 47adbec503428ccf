#include "motion/walk/InWalkKick.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "motion/PoseInterpolator.h"
#include "motion/kick/KickDynamics.h"

namespace splkit::motion {

namespace {
constexpr double kMaxStandingTurn = 0.3;  // rad, between the feet after the pre-step
}

std::string InWalkKickParameters::validate() const {
  if (std::string why = outOfRange(*this); !why.empty()) return why;
  if (minFootSpeed > maxFootSpeed) return "min_foot_speed is above max_foot_speed";
  if (!(ballRadius > 0.0) || !(ballMass > 0.0) || !(restitution >= 0.0 && restitution <= 1.0) ||
      !(launch.rollingDeceleration > 0.0))
    return "the ball model (from the kick's parameters) needs a radius, a mass, a restitution in [0, 1] "
           "and a rolling deceleration";
  if (backswing + followThrough <= 0.0) return "backswing and follow_through are both 0: no strike";
  return "";
}

double WalkKickPlan::strikeAt(double t) const {
  // A velocity ramp 3u^2 - 2u^3 integrates to u^3 - u^4 / 2, half the ramp at full speed.
  const auto ramp = [](double u) { return u * u * u - u * u * u * u / 2.0; };
  const double length = (follow - retract).norm(), v = footSpeed, r = strikeRamp;
  if (t <= 0.0) return 0.0;
  if (t >= strikeTime) return length;
  if (t < r) return v * r * ramp(t / r);
  if (t > strikeTime - r) return length - v * r * ramp((strikeTime - t) / r);
  return v * r / 2.0 + v * (t - r);
}

void WalkKickPlan::shift(const Eigen::Vector2d& d) {
  retract += d, contact += d, follow += d, ball += d;
}

void WalkKickPlan::swingAt(double t, const Pose2D& start, Pose2D& ankle, double& footLift) const {
  // Out to the retraction point while lifting, through the strike at the lift, then down to land. The
  // strike holds its speed over the middle of the path (ramps that take half the shorter of backswing and
  // follow-through), so a ball a little nearer or farther than planned is met at the same speed.
  const auto at = [this](const Eigen::Vector2d& p) { return Pose2D(p.x(), p.y(), yaw); };
  if (t < retractTime) {
    const double u = smoothstep5(std::clamp(t / retractTime, 0.0, 1.0));
    ankle = Pose2D::lerp(start, at(retract), u);
    footLift = lift * u;
  } else if (t < retractTime + strikeTime) {
    ankle = at(retract + strikeAt(t - retractTime) * (follow - retract).normalized());
    footLift = lift;
  } else {
    const double u = smoothstep5(std::clamp((t - retractTime - strikeTime) / landTime, 0.0, 1.0));
    ankle = at(follow + u * (land - follow));
    footLift = lift * (1.0 - u);
  }
}

InWalkKick::InWalkKick(const BodyModel& model, const InWalkKickParameters& params, double footSeparation)
    : p_(params),
      outline_(FootOutline::fromModel(model)),
      separation_(footSeparation),
      minSeparation_(2.0 * model.soleHalfSize.y() + 0.005) {
  if (const std::string why = p_.validate(); !why.empty())
    throw std::invalid_argument("in-walk kick parameters: " + why);
}

Side InWalkKick::footFor(const Eigen::Vector2d& ball, const Eigen::Vector2d& direction) {
  const double angle = std::atan2(direction.y(), direction.x());
  if (std::abs(angle) < 0.2) return ball.y() >= 0.0 ? Side::Left : Side::Right;
  return angle > 0.0 ? Side::Left : Side::Right;
}

bool InWalkKick::plan(Side foot, const Eigen::Vector2d& direction, double distance, WalkKickPlan& out,
                      std::string& why) const {
  if (!(direction.norm() > 1e-9) || !direction.allFinite() || !std::isfinite(distance) || distance <= 0.0) {
    why = "no kick direction or distance";
    return false;
  }
  const double s = foot == Side::Left ? 1.0 : -1.0;
  const Eigen::Vector2d d = direction.normalized();
  const double outward = std::atan2(s * d.y(), d.x());  // > 0: away from the standing foot
  if (outward < -0.2 || outward > M_PI / 2 + 1e-9) {
    why = "an in-walk kick goes forward or outward, to the kicking foot's side";
    return false;
  }
  // Turned kicks wider than the limit strike sideways, with the foot's outer side.
  const double angle = std::atan2(d.y(), d.x());
  const double strikeAngle = outward > p_.maxTurnedAngle       ? s * M_PI / 2
                             : std::abs(angle) <= p_.faceAngle ? angle
                                                               : p_.strikeTurn * angle;
  const Eigen::Vector2d strike(std::cos(strikeAngle), std::sin(strikeAngle));
  WalkKickPlan k;
  k.foot = foot;
  k.direction = d;
  // A sideways strike is the hip's roll alone: a shorter one, which keeps the leg's mass nearer the
  // standing foot.
  const bool sideways = outward > p_.maxTurnedAngle;
  const double scale = sideways ? p_.sideStrike / (p_.backswing + p_.followThrough) : 1.0;
  const double back = scale * p_.backswing, through = scale * p_.followThrough;
  k.retract = Eigen::Vector2d((p_.contactAhead - back) * std::max(0.0, strike.x()), s * separation_);
  k.contact = k.retract + back * strike;
  k.follow = k.contact + through * strike;
  k.land = Eigen::Vector2d(p_.landAhead, s * separation_);
  // Near the foot's axis the foot turns to face the kick and strikes with the middle of its toe, the ball
  // on its axis; wider, the ball is met where the outline's normal is the kick.
  // A turned kick's foot turns part of the way (the legs share one hip yaw joint).
  const bool facing = std::abs(angle) <= p_.faceAngle;
  k.yaw = facing     ? angle + s * p_.faceOutward
          : sideways ? 0.0
                     : std::copysign(std::min(std::abs(angle), p_.turnedYaw), angle);
  const Eigen::Vector2d axis(std::cos(k.yaw), std::sin(k.yaw));
  const Eigen::Vector2d normal = facing
                                     ? Eigen::Vector2d::UnitX()
                                     : Eigen::Vector2d(axis.x() * d.x() + axis.y() * d.y(),
                                                       -axis.y() * d.x() + axis.x() * d.y());  // foot frame
  const FootContact c = outline_.contactFor(foot, normal);
  if (!c.valid) {
    why = "the foot's outline has no contact point for that direction";
    return false;
  }
  const Eigen::Vector2d point(axis.x() * c.point.x() - axis.y() * c.point.y(),
                              axis.y() * c.point.x() + axis.x() * c.point.y());
  k.ball = k.contact + point + p_.ballRadius * (facing ? axis : d);
  const double ballSpeed = launchSpeed(p_.launch, distance);
  const double needed = footSpeedFor(ballSpeed, p_.footMass, p_.ballMass, p_.restitution) /
                        std::max(0.3, std::cos(angle - strikeAngle));
  k.clipped = needed > p_.maxFootSpeed;
  k.footSpeed = std::clamp(needed, p_.minFootSpeed, p_.maxFootSpeed);
  k.lift = p_.lift;
  k.retractTime = p_.retractTime;
  k.strikeRamp = std::min(back, through) / k.footSpeed;
  k.strikeTime = (back + through) / k.footSpeed + k.strikeRamp;
  k.landTime = p_.landTime;
  out = k;
  return true;
}

Pose2D InWalkKick::standingFootFor(const WalkKickPlan& plan, const Eigen::Vector2d& ball,
                                   double heading) const {
  const double c = std::cos(heading), s = std::sin(heading);
  const Eigen::Vector2d offset(c * plan.ball.x() - s * plan.ball.y(), s * plan.ball.x() + c * plan.ball.y());
  const Eigen::Vector2d at = ball - offset;
  return {at.x(), at.y(), heading};
}

bool InWalkKick::placeStanding(const Pose2D& kicking, const Pose2D& wanted, Side kickingFoot,
                               Pose2D& placed) const {
  const double s = kickingFoot == Side::Left ? 1.0 : -1.0;
  const Pose2D rel = kicking.inverse() * wanted;
  // The standing foot is on the far side of the kicking one, no closer than the feet's width.
  const double nearest = minSeparation_, farthest = std::max(nearest, separation_ + p_.reachY);
  Pose2D clamped(std::clamp(rel.x, -p_.reachX, p_.reachX), -s * std::clamp(-s * rel.y, nearest, farthest),
                 std::clamp(rel.theta, -kMaxStandingTurn, kMaxStandingTurn));
  placed = kicking * clamped;
  return std::abs(clamped.x - rel.x) <= p_.strikeShift && std::abs(clamped.y - rel.y) <= p_.strikeShift &&
         std::abs(clamped.theta - rel.theta) < 1e-9;
}

}  // namespace splkit::motion
