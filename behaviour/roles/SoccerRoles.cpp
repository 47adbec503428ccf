#include "behaviour/roles/SoccerRoles.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

#include "behaviour/allocation/Ahp.h"

namespace splkit::roles {
namespace {

// Below this a length counts as zero: a direction from it would be noise.
constexpr double kTiny = 1e-9;

std::string format(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g", value);
  return buffer;
}

[[noreturn]] void fail(std::string_view where, std::string_view field, std::string_view need, double got) {
  throw std::invalid_argument(std::string(where) + ": " + std::string(field) + " must be " +
                              std::string(need) + " (got " + format(got) + ")");
}

void requireFinite(std::string_view where, std::string_view field, double v) {
  if (!std::isfinite(v)) fail(where, field, "finite", v);
}
void requirePositive(std::string_view where, std::string_view field, double v) {
  if (!std::isfinite(v) || v <= 0) fail(where, field, "finite and > 0", v);
}
void requireNonNegative(std::string_view where, std::string_view field, double v) {
  if (!std::isfinite(v) || v < 0) fail(where, field, "finite and >= 0", v);
}
void requireRange(std::string_view where, std::string_view field, double v, double lo, double hi) {
  if (!std::isfinite(v) || v < lo || v > hi)
    fail(where, field, "in [" + format(lo) + ", " + format(hi) + "]", v);
}
void requireFinite(std::string_view where, const std::string& field, const Eigen::Vector2d& v) {
  requireFinite(where, field + ".x", v.x());
  requireFinite(where, field + ".y", v.y());
}

void checkField(std::string_view where, const FieldGeometry& f) {
  requirePositive(where, "field.halfLength", f.halfLength);
  requirePositive(where, "field.halfWidth", f.halfWidth);
  requireRange(where, "field.goalHalfWidth", f.goalHalfWidth, kTiny, f.halfWidth);
  requireRange(where, "field.goalAreaDepth", f.goalAreaDepth, kTiny, f.halfLength);
  requireRange(where, "field.goalAreaHalfWidth", f.goalAreaHalfWidth, kTiny, f.halfWidth);
  requireRange(where, "field.penaltyAreaDepth", f.penaltyAreaDepth, kTiny, f.halfLength);
  requireRange(where, "field.penaltyAreaHalfWidth", f.penaltyAreaHalfWidth, kTiny, f.halfWidth);
  requireRange(where, "field.penaltyMarkDistance", f.penaltyMarkDistance, kTiny, f.halfLength);
  requirePositive(where, "field.centreCircleRadius", f.centreCircleRadius);
  requireNonNegative(where, "field.borderStrip", f.borderStrip);
}

void checkTargets(std::string_view where, const TargetParams& p, const FieldGeometry& f) {
  requireNonNegative(where, "params.kickDistance", p.kickDistance);
  requireNonNegative(where, "params.keeperRadius", p.keeperRadius);
  requireRange(where, "params.keeperLineMargin", p.keeperLineMargin, 0, f.goalAreaDepth);
  requireRange(where, "params.defenderFraction", p.defenderFraction, 0, 1);
  requireNonNegative(where, "params.defenderAreaMargin", p.defenderAreaMargin);
  requireFinite(where, "params.supporterForward", p.supporterForward);
  requireNonNegative(where, "params.supporterSide", p.supporterSide);
  requireNonNegative(where, "params.supporterSeparation", p.supporterSeparation);
  requireRange(where, "params.fieldMargin", p.fieldMargin, 0, 0.5 * std::min(f.halfLength, f.halfWidth));
  requireRange(where, "params.strikerSearch.x", p.strikerSearch.x(), -1, 1);
  requireRange(where, "params.strikerSearch.y", p.strikerSearch.y(), -1, 1);
  requireRange(where, "params.supporterSearch.x", p.supporterSearch.x(), -1, 1);
  requireRange(where, "params.supporterSearch.y", p.supporterSearch.y(), -1, 1);
  requirePositive(where, "params.ballDeceleration", p.ballDeceleration);
  if (std::isnan(p.maxBallAge) || p.maxBallAge < 0) fail(where, "params.maxBallAge", ">= 0", p.maxBallAge);
  // The guarantees of rolePose need room: the supporter can always step supporterSeparation to the roomier
  // side of the striker (whose target is within kickDistance of a ball on the field) and stay inside the
  // margin; the defender's spot outside the penalty area is inside the field.
  const double supporterRoom = f.halfWidth - p.fieldMargin - p.kickDistance;
  if (p.supporterSeparation > supporterRoom)
    fail(where, "params.supporterSeparation",
         "<= field.halfWidth - fieldMargin - kickDistance = " + format(supporterRoom), p.supporterSeparation);
  const double sideRoom = f.halfWidth - p.fieldMargin - f.penaltyAreaHalfWidth;
  const double frontRoom = 2 * f.halfLength - p.fieldMargin - f.penaltyAreaDepth;
  if (p.defenderAreaMargin > std::min(sideRoom, frontRoom))
    fail(where, "params.defenderAreaMargin",
         "<= the room between the penalty area and the field margin (" +
             format(std::min(sideRoom, frontRoom)) + ")",
         p.defenderAreaMargin);
  const Eigen::Vector2d scale(f.halfLength, f.halfWidth);
  const double searchGap =
      (p.strikerSearch.cwiseProduct(scale) - p.supporterSearch.cwiseProduct(scale)).norm();
  if (searchGap < p.supporterSeparation)
    fail(where, "params.supporterSearch", "at least supporterSeparation from strikerSearch (distance in m)",
         searchGap);
}

void checkCostModel(std::string_view where, const CostParams& p) {
  requireNonNegative(where, "params.getUpSeconds", p.getUpSeconds);
  requireRange(where, "params.confidenceFloor", p.confidenceFloor, kTiny, 1);
  requireRange(where, "params.batteryFloor", p.batteryFloor, kTiny, 1);
  requireNonNegative(where, "params.temperatureWeight", p.temperatureWeight);
  requireNonNegative(where, "params.omnidirectionalRadius", p.omnidirectionalRadius);
}

void checkBall(std::string_view where, const BallView& b) {
  if (!b.known) return;
  requireFinite(where, "ball.position", b.position);
  requireFinite(where, "ball.velocity", b.velocity);
  requireNonNegative(where, "ball.age", b.age);
}

void checkRobot(std::string_view where, const RobotCondition& r) {
  requireFinite(where, "robot.position", r.position);
  requireFinite(where, "robot.heading", r.heading);
  requirePositive(where, "robot.speed", r.speed);
  requirePositive(where, "robot.turnRate", r.turnRate);
  requireRange(where, "robot.battery", r.battery, 0, 1);
  requireRange(where, "robot.temperature", r.temperature, 0, 1);
  requireRange(where, "robot.localisationConfidence", r.localisationConfidence, 0, 1);
}

void checkRole(std::string_view where, SoccerRole role) {
  if (static_cast<std::size_t>(role) >= kAllSoccerRoles.size())
    fail(where, "role", "one of goalkeeper, striker, supporter, defender", static_cast<double>(role));
}

// (-pi, pi]
double wrapAngle(double a) {
  a = std::remainder(a, 2 * std::numbers::pi);
  return a <= -std::numbers::pi ? a + 2 * std::numbers::pi : a;
}

double headingTo(const Eigen::Vector2d& from, const Eigen::Vector2d& to, double fallback) {
  const Eigen::Vector2d d = to - from;
  return d.norm() < kTiny ? fallback : std::atan2(d.y(), d.x());
}

Eigen::Vector2d clampToField(const Eigen::Vector2d& p, const FieldGeometry& f, double margin) {
  return {std::clamp(p.x(), -f.halfLength + margin, f.halfLength - margin),
          std::clamp(p.y(), -f.halfWidth + margin, f.halfWidth - margin)};
}

std::optional<Eigen::Vector2d> ballNow(const BallView& ball, const FieldGeometry& f, const TargetParams& p) {
  if (!ball.known || ball.age > p.maxBallAge) return std::nullopt;
  Eigen::Vector2d position = ball.position;
  const double speed = ball.velocity.norm();
  if (speed > kTiny && ball.age > 0) {
    // Constant rolling deceleration until it stops: s = v t - a t^2 / 2 with t capped at the stop time.
    const double t = std::min(ball.age, speed / p.ballDeceleration);
    const double travelled = speed * t - 0.5 * p.ballDeceleration * t * t;
    position += ball.velocity / speed * travelled;
  }
  // A ball beyond the lines is out and comes back in near where it left; the lines are the better guess.
  return clampToField(position, f, 0.0);
}

// The goalkeeper blocks the straight shot: on the line from its goal centre to the ball, close to the
// goal line so that it can still reach both posts with a dive or a step, but in front of it so that a ball
// rolling in is met before the line. 0.5 m out (inside the 0.6 m deep goal area) a robot narrows the angle
// left to a shooter noticeably more than standing on the line would, and is still a few steps from either
// post.
RolePose goalkeeperPose(const Eigen::Vector2d& ball, const FieldGeometry& f, const TargetParams& p) {
  const Eigen::Vector2d goal = f.ownGoal();
  const Eigen::Vector2d d = ball - goal;
  const double n = d.norm();
  const Eigen::Vector2d dir = n > kTiny ? Eigen::Vector2d(d / n) : Eigen::Vector2d(1, 0);
  Eigen::Vector2d at = goal + dir * std::min(p.keeperRadius, n);
  // Never on the line itself: for a ball at a steep angle, move out along the same line to the margin, so
  // that it still blocks the shot.
  const double lineX = -f.halfLength + p.keeperLineMargin;
  if (at.x() < lineX && d.x() > kTiny) at = goal + d * ((lineX - goal.x()) / d.x());
  // Inside its own goal area, and no wider than the goal: beyond the posts there is nothing to block.
  const double halfWidth = std::min(f.goalHalfWidth, f.goalAreaHalfWidth);
  at.x() = std::clamp(at.x(), lineX, -f.halfLength + f.goalAreaDepth);
  at.y() = std::clamp(at.y(), -halfWidth, halfWidth);
  return {at, headingTo(at, ball, 0.0)};
}

// The striker kicks toward the opponent goal centre, so it stands on the far side of the ball from that
// goal. kickDistance 0.2 m, ball centre to robot origin, is the ball's 0.05 m radius, the toe's 0.05 m
// ahead of the ankle (FACTS.md 1) and about 0.1 m for the last alignment steps before the kick. Not
// clamped to the lines: near the goal line the spot behind the ball may be just outside them, on the
// carpet, where robots may walk.
RolePose strikerPose(const Eigen::Vector2d& ball, const FieldGeometry& f, const TargetParams& p) {
  const Eigen::Vector2d goal = f.opponentGoal();
  const Eigen::Vector2d d = ball - goal;
  const double n = d.norm();
  const Eigen::Vector2d away = n > kTiny ? Eigen::Vector2d(d / n) : Eigen::Vector2d(-1, 0);
  const Eigen::Vector2d at = clampToField(ball + away * p.kickDistance, f, -f.borderStrip);
  return {at, std::atan2(-away.y(), -away.x())};
}

// The supporter is the striker's outlet: ahead of the ball, so that a rebound or a pass forward finds it,
// and toward the side with more room (away from the nearer touch line), where an opponent blocking the
// striker is not also blocking it. It never stands on the striker's spot: two robots on one ball obstruct
// each other and risk pushing calls.
RolePose supporterPose(const Eigen::Vector2d& ball, const FieldGeometry& f, const TargetParams& p) {
  const double side = ball.y() > 0 ? -1.0 : 1.0;  // a ball on the centre line: left, to be deterministic
  const Eigen::Vector2d striker = strikerPose(ball, f, p).position;
  Eigen::Vector2d at =
      clampToField(ball + Eigen::Vector2d(p.supporterForward, side * p.supporterSide), f, p.fieldMargin);
  if ((at - striker).norm() < p.supporterSeparation) {
    // Step sideways to the roomier side; checkTargets made sure there is room for it.
    at.y() = striker.y() + side * p.supporterSeparation;
    at = clampToField(at, f, p.fieldMargin);
  }
  return {at, headingTo(at, ball, 0.0)};
}

// The defender closes the path from the ball to the goal well before the goalkeeper has to: a third of the
// way out is far enough from the keeper to be a second obstacle, near enough to the goal to be back in
// time. The penalty area is the goalkeeper's: a defender inside it would get in the keeper's way, so it
// stays defenderAreaMargin (a robot's radius plus a little) outside, moved out along the same line so that
// it still blocks it.
RolePose defenderPose(const Eigen::Vector2d& ball, const FieldGeometry& f, const TargetParams& p) {
  const Eigen::Vector2d goal = f.ownGoal();
  const Eigen::Vector2d d = ball - goal;
  const double front = -f.halfLength + f.penaltyAreaDepth + p.defenderAreaMargin;
  const double halfWidth = f.penaltyAreaHalfWidth + p.defenderAreaMargin;
  // The goal centre is inside the (widened) area; the segment leaves it at the first constraint it breaks.
  const double inf = std::numeric_limits<double>::infinity();
  const double exitFront = d.x() > kTiny ? (front - goal.x()) / d.x() : inf;
  const double exitSide = std::abs(d.y()) > kTiny ? halfWidth / std::abs(d.y()) : inf;
  const double exit = std::min(exitFront, exitSide);
  Eigen::Vector2d at;
  if (exit <= 1.0) {
    at = goal + d * std::max(p.defenderFraction, exit);
  } else {
    // The ball is in (or at the edge of) the area: wait at the nearest point outside it, ready for the
    // clearance.
    const Eigen::Vector2d atFront(front, std::clamp(ball.y(), -halfWidth, halfWidth));
    const Eigen::Vector2d atSide(ball.x(), ball.y() >= 0 ? halfWidth : -halfWidth);
    at = (atFront - ball).norm() <= (atSide - ball).norm() ? atFront : atSide;
  }
  at = clampToField(at, f, p.fieldMargin);
  return {at, headingTo(at, ball, 0.0)};
}

}  // namespace

const char* name(SoccerRole r) {
  switch (r) {
    case SoccerRole::Goalkeeper:
      return "goalkeeper";
    case SoccerRole::Striker:
      return "striker";
    case SoccerRole::Supporter:
      return "supporter";
    case SoccerRole::Defender:
      return "defender";
  }
  return "unknown";
}

std::optional<SoccerRole> parseSoccerRole(std::string_view s) {
  for (SoccerRole r : kAllSoccerRoles) {
    if (s == name(r)) return r;
  }
  return std::nullopt;
}

void validate(const FieldGeometry& field) {
  checkField("validate", field);
}
void validate(const TargetParams& params, const FieldGeometry& field) {
  checkField("validate", field);
  checkTargets("validate", params, field);
}
void validate(const CostParams& params, const FieldGeometry& field) {
  checkField("validate", field);
  checkTargets("validate", params.targets, field);
  checkCostModel("validate", params);
}

std::optional<Eigen::Vector2d> currentBall(const BallView& ball, const FieldGeometry& field,
                                           const TargetParams& params) {
  checkField("currentBall", field);
  checkTargets("currentBall", params, field);
  checkBall("currentBall", ball);
  return ballNow(ball, field, params);
}

namespace {

RolePose poseFor(SoccerRole role, const BallView& ball, const FieldGeometry& f, const TargetParams& p) {
  const std::optional<Eigen::Vector2d> now = ballNow(ball, f, p);
  // Without a ball the keeper and the defender guard against the kick-off ball, the most likely place for
  // a lost ball to reappear; the striker waits at the centre spot, from where it sees most of the field;
  // the supporter looks over the opponent half, which the others do not watch.
  const Eigen::Vector2d b = now.value_or(Eigen::Vector2d::Zero());
  const Eigen::Vector2d scale(f.halfLength, f.halfWidth);
  switch (role) {
    case SoccerRole::Goalkeeper:
      return goalkeeperPose(b, f, p);
    case SoccerRole::Striker:
      return now ? strikerPose(b, f, p) : RolePose{p.strikerSearch.cwiseProduct(scale), 0.0};
    case SoccerRole::Supporter:
      return now ? supporterPose(b, f, p) : RolePose{p.supporterSearch.cwiseProduct(scale), 0.0};
    case SoccerRole::Defender:
      return defenderPose(b, f, p);
  }
  return {};  // unreachable: checkRole ran first
}

}  // namespace

RolePose rolePose(SoccerRole role, const BallView& ball, const FieldGeometry& field,
                  const TargetParams& params) {
  checkRole("rolePose", role);
  checkField("rolePose", field);
  checkTargets("rolePose", params, field);
  checkBall("rolePose", ball);
  return poseFor(role, ball, field, params);
}

alloc::Task roleTask(SoccerRole role, const BallView& ball, const FieldGeometry& field,
                     const TargetParams& params, double radius) {
  requireNonNegative("roleTask", "radius", radius);
  alloc::Task task;
  task.target = rolePose(role, ball, field, params).position;
  task.radius = radius;
  return task;
}

alloc::Costs poseCosts(const RobotCondition& robot, const RolePose& target, const CostParams& params) {
  checkRobot("poseCosts", robot);
  checkCostModel("poseCosts", params);
  requireFinite("poseCosts", "target.position", target.position);
  requireFinite("poseCosts", "target.heading", target.heading);

  const Eigen::Vector2d d = target.position - robot.position;
  const double distance = d.norm();

  // Turning. The NAO walks forward about twice as fast as sideways or backward, so for a long walk it
  // turns toward the target, walks forward and turns to the final heading on arrival; a short one it
  // side-steps while turning once. By the triangle inequality the long form never turns less, so the cost
  // does not drop as the target moves past omnidirectionalRadius.
  double turn;
  if (distance > params.omnidirectionalRadius) {
    const double bearing = std::atan2(d.y(), d.x());
    turn = std::abs(wrapAngle(bearing - robot.heading)) + std::abs(wrapAngle(target.heading - bearing));
  } else {
    turn = std::abs(wrapAngle(target.heading - robot.heading));
  }

  // Time [s]. Walking and turning add rather than overlap: a walking engine shares one step budget between
  // translation and rotation, so turning while walking slows the walk. A fallen robot must get up first.
  double time = distance / robot.speed + turn / robot.turnRate + (robot.fallen ? params.getUpSeconds : 0.0);
  // A robot unsure where it is walks slower (it stops to look for landmarks, its path keeps being corrected)
  // and may be walking to the wrong place altogether; both grow as confidence falls, so the whole estimate
  // is divided by it. The get-up is included: after a fall the pose is usually lost too, which the low
  // confidence reported then stands for. The floor keeps a lost robot's time finite (10x at the default
  // floor), so it still bids and stays comparable; whether it may bid at all is the capability filter's call
  // (SPEC.md 7.3).
  time /= std::max(robot.localisationConfidence, params.confidenceFloor);

  // Energy [m of cool, fully charged walking]. Walking energy grows with the distance walked. Hot joints
  // cost more per metre (motor resistance rises with temperature and the walk needs more current) and risk
  // the firmware cutting stiffness; quadratic, so warm is nearly free and at the limit it is 1 + weight
  // (3x by default). The same metres are a larger share of a low battery; the floor keeps a flat one finite.
  const double heat = 1.0 + params.temperatureWeight * robot.temperature * robot.temperature;
  const double energy = distance * heat / std::max(robot.battery, params.batteryFloor);

  return {time, energy, distance};
}

alloc::Costs roleCosts(SoccerRole role, const RobotCondition& robot, const BallView& ball,
                       const FieldGeometry& field, const CostParams& params) {
  checkRole("roleCosts", role);
  checkRobot("roleCosts", robot);
  checkField("roleCosts", field);
  checkTargets("roleCosts", params.targets, field);
  checkCostModel("roleCosts", params);
  checkBall("roleCosts", ball);
  return poseCosts(robot, poseFor(role, ball, field, params.targets), params);
}

// The natures, rows and columns (time, energy, distance), Saaty's 1..9 scale: a_jk = how much more j
// matters than k when choosing who takes the role. Weights and CRs below are SPEC.md 7.1's column means
// (the eigenvector method gives the same weights to 0.002 and CRs of 0.003..0.016).
Eigen::Matrix3d defaultNature(SoccerRole role) {
  checkRole("defaultNature", role);
  Eigen::Matrix3d a;
  switch (role) {
    case SoccerRole::Striker:
      // A race for the ball: whoever gets there first wins possession, so time dominates. Distance beats
      // energy a little: the nearest robot is the safe fallback when speed figures are off, and a striker
      // spends its energy whoever it is. time >> distance > energy.
      // Weights (0.738, 0.094, 0.168), CR 0.021.
      a << 1, 7, 5,             //
          1.0 / 7, 1, 1.0 / 2,  //
          1.0 / 5, 2, 1;
      break;
    case SoccerRole::Goalkeeper:
      // Held for a long time and rarely urgent (the ball is mostly far away): the keeper should be a robot
      // already near the goal (distance) that stays fresh for the rest of the half (energy); being fast
      // matters least. distance > energy > time.
      // Weights (0.123, 0.320, 0.557), CR 0.020.
      a << 1, 1.0 / 3, 1.0 / 4,  //
          3, 1, 1.0 / 2,         //
          4, 2, 1;
      break;
    case SoccerRole::Supporter:
      // Follows play all the time: it should be in place soon (time), but it walks the most of any role, so
      // energy comes next; distance is secondary to both. time > energy > distance.
      // Weights (0.539, 0.297, 0.164), CR 0.010.
      a << 1, 2, 3,       //
          1.0 / 2, 1, 2,  //
          1.0 / 3, 1.0 / 2, 1;
      break;
    case SoccerRole::Defender:
      // Must close the path to goal before a counter-attack arrives (time), best by a robot already back
      // in its own half (distance, trusted even when speed figures are off); it walks little, so energy
      // matters least. distance > time > energy.
      // Weights (0.309, 0.110, 0.581), CR 0.004.
      a << 1, 3, 1.0 / 2,       //
          1.0 / 3, 1, 1.0 / 5,  //
          2, 5, 1;
      break;
  }
  return a;
}

Eigen::Vector3d defaultCriteriaWeights(SoccerRole role) {
  const ahp::Priorities p = ahp::priorities(defaultNature(role), ahp::WeightMethod::ColumnMean, name(role));
  return p.weights;
}

}  // namespace splkit::roles
