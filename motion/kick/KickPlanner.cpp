#include "motion/kick/KickPlanner.h"

#include <algorithm>
#include <cmath>

#include "motion/kinematics/ForwardKinematics.h"
#include "motion/kinematics/LegKinematics.h"

namespace splkit::motion {

namespace {

Eigen::Isometry3d flatAnkleAt(const Eigen::Matrix3d& rotation, const Eigen::Vector3d& position) {
  Eigen::Isometry3d a = Eigen::Isometry3d::Identity();
  a.linear() = rotation;
  a.translation() = position;
  return a;
}

}  // namespace

KickPlanner::KickPlanner(const BodyModel& model, const KickParameters& params, const JointAngles& stand)
    : model_(model),
      params_(params),
      stance_(model, stand, {params.comOffsetX, params.comOffsetY}),
      outline_(FootOutline::fromModel(model)) {}

Eigen::Vector2d KickPlanner::nominalBall(Side foot, const Eigen::Vector2d& direction) const {
  const Eigen::Vector2d d = direction.normalized();
  const FootContact c = outline_.contactFor(foot, d);
  const Eigen::Vector2d inward = sided(other(foot), Eigen::Vector3d(0, params_.inwardReach, 0)).head<2>();
  Eigen::Vector2d ankle = stance_.ankleAtStand(foot).translation().head<2>() +
                          Eigen::Vector2d(params_.forwardReach, 0.0) + inward;
  // An outward kick retracts toward the standing leg: the place moves along the kick until the shortest
  // retraction clears the standing shin; an inward kick's strike crosses in front of it, so it moves
  // forward.
  const bool outward = sided(foot, Eigen::Vector3d(0, 1, 0)).y() * d.y() > 0;
  const Eigen::Vector2d away = outward ? d : Eigen::Vector2d::UnitX();
  for (int i = 0; i < 40 && !strikeClear(foot, ankle, d, params_.retractionBase); ++i)
    ankle += 0.005 * away;
  // And forward until the ball lies clear of the standing foot (an inward kick's ball is in front of it).
  for (int i = 0; i < 40 && !ballClear(foot, ankle + c.point + params_.ballRadius * d); ++i)
    ankle.x() += 0.005;
  return ankle + c.point + params_.ballRadius * d;
}

Side KickPlanner::preferredFoot(const Eigen::Vector2d& ball, const Eigen::Vector2d& direction) const {
  const double angle = std::atan2(direction.y(), direction.x());
  if (std::abs(angle) >= M_PI / 6) return angle > 0 ? Side::Right : Side::Left;  // the inward kick
  return ball.y() >= 0 ? Side::Left : Side::Right;
}

KickPlan KickPlanner::plan(const KickRequest& request) const {
  KickPlan refused;
  const Eigen::Vector2d toTarget = request.target - request.ball;
  if (!request.ball.allFinite() || !request.target.allFinite()) {
    refused.refusal = "ball or target not finite";
    return refused;
  }
  if (toTarget.norm() < 0.05) {
    refused.refusal = "target within 5 cm of the ball";
    return refused;
  }
  const Eigen::Vector2d d = toTarget.normalized();
  if (d.x() < 0) {
    // Behind: the front of a foot cannot push it there; the robot must turn toward it first.
    refused.refusal = "target behind the ball (turn first)";
    refused.alignment = Eigen::Vector3d(0, 0, std::atan2(d.y(), d.x()));
    refused.direction = d;
    return refused;
  }
  std::vector<Side> feet;
  if (request.foot != KickFoot::Right) feet.push_back(Side::Left);
  if (request.foot != KickFoot::Left) feet.push_back(Side::Right);
  std::optional<KickPlan> best;
  KickPlan firstRefusal;
  double bestCost = INFINITY;
  for (const Side foot : feet) {
    KickPlan p = planFoot(request, foot);
    if (!p.ok) {
      if (firstRefusal.refusal.empty()) firstRefusal = p;
      continue;
    }
    // How far the leg moves from the stand over both knots, and how far the striking foot tilts (an
    // outward angled kick strikes with the ankle roll at its limit: weaker, less true, and it falls more).
    double cost = 10.0 * p.contactTilt;
    for (int j = 0; j < joint::Count; ++j) {
      const auto k = static_cast<std::size_t>(j);
      cost +=
          std::abs(p.atContact[k] - stance_.stand()[k]) + std::abs(p.atRetraction[k] - stance_.stand()[k]);
    }
    if (cost < bestCost) bestCost = cost, best = std::move(p);
  }
  if (best) return *best;
  // Neither foot: ask for the alignment that brings the ball to the nominal place of the foot to use.
  const Side nearer = feet.size() == 1 ? feet[0] : preferredFoot(request.ball, d);
  firstRefusal.alignment.head<2>() = request.ball - nominalBall(nearer, d);
  firstRefusal.foot = nearer;
  return firstRefusal;
}

KickPlan KickPlanner::planFoot(const KickRequest& request, Side foot) const {
  KickPlan p;
  p.foot = foot;
  const Eigen::Vector2d toTarget = request.target - request.ball;
  p.direction = toTarget.normalized();
  p.distance = toTarget.norm();
  p.contact = outline_.contactFor(foot, p.direction);
  if (!p.contact.valid) {
    p.refusal = "no contact point on the foot for that direction";
    return p;
  }
  p.ballSpeed = launchSpeed(params_.launch, p.distance);
  Eigen::Vector2d torso = stance_.standTorso();
  if (!contactKnot(request, p, torso)) {
    p.refusal = "ball out of the kicking foot's reach";
    return p;
  }
  // Virtual mass and collision: the foot speed the ball speed needs (torso-frame direction).
  const Eigen::Vector3d d3(p.direction.x(), p.direction.y(), 0.0);
  const Eigen::Vector3d dTorso = stance_.torsoAt(torso).linear().transpose() * d3;
  p.footMass = virtualMass(model_, p.atContact, foot, contactInFoot(p), dTorso);
  p.footSpeed = footSpeedFor(p.ballSpeed, p.footMass, params_.ballMass, params_.restitution);
  if (!fitSpeed(p)) return p;
  p.contactVelocities = legJointVelocities(model_, p.atContact, foot, contactInFoot(p), p.footSpeed * dTorso);
  if (!retractionKnot(p, torso)) {
    p.refusal = "retraction point out of the kicking foot's reach";
    return p;
  }
  if (!ballClear(foot, request.ball)) {
    p.refusal = "ball against the standing foot";
    return p;
  }
  if (!clearOfSupport(p)) {
    p.refusal = "kicking foot would hit the standing leg";
    return p;
  }
  buildTrajectory(p);
  p.ok = true;
  return p;
}

Eigen::Vector3d KickPlanner::contactInFoot(const KickPlan& p) const {
  return {p.contact.point.x(), p.contact.point.y(), model_.soleInFoot.z() + params_.faceHeight};
}

// The contact knot: the outline's point touches the ball on the line of centres, at the height of the
// ball's centre (the striking face centred on it). Where the foot cannot be held quite flat (the ankle
// roll at its limit), the tilt moves the point a few millimetres: the ankle target is corrected by what
// the forward kinematics show until the point is where it must be.
bool KickPlanner::contactKnot(const KickRequest& request, KickPlan& p, Eigen::Vector2d& torso) const {
  const Eigen::Matrix3d flat = stance_.ankleAtStand(p.foot).linear();
  const Eigen::Vector2d surface = request.ball - params_.ballRadius * p.direction;
  const Eigen::Vector3d want(surface.x(), surface.y(), params_.ballRadius);
  const Eigen::Vector3d inFoot = contactInFoot(p);
  Eigen::Vector3d ankle = want - flat * inFoot;
  bool reached = false;
  for (int i = 0; i < 6; ++i) {
    p.atContact = stance_.stand();
    reached =
        stance_.balancedWithFootAt(p.foot, flatAnkleAt(flat, ankle), p.atContact, torso, params_.contactTilt);
    const Eigen::Vector3d got =
        stance_.torsoAt(torso) * linkPose(model_, p.atContact, model_.leg(p.foot).links[5]) * inFoot;
    ankle += want - got;
    if ((want - got).norm() < 2e-4) break;
  }
  p.contactAnkle = ankle;
  const Eigen::Isometry3d foot =
      stance_.torsoAt(torso) * linkPose(model_, p.atContact, model_.leg(p.foot).links[5]);
  p.contactTilt = std::acos(std::clamp(foot.linear()(2, 2), -1.0, 1.0));
  return reached && (want - foot * inFoot).norm() < 1e-3;
}

// The retraction knot, on the circle round the contact whose radius grows with the speed. Toward the
// standing leg the circle shrinks to what clears it, and where the leg cannot reach it (outward, the
// hip roll and ankle roll at their limits) to what it can reach, down to a third of retraction_base.
bool KickPlanner::retractionKnot(KickPlan& p, const Eigen::Vector2d& torsoAtContact) const {
  const Eigen::Matrix3d flat = stance_.ankleAtStand(p.foot).linear();
  const Eigen::Vector3d d3(p.direction.x(), p.direction.y(), 0.0);
  const double shortest = params_.retractionBase / 3.0;
  p.retractionRadius = params_.retractionBase + params_.retractionPerSpeed * p.footSpeed;
  while (p.retractionRadius > shortest &&
         !strikeClear(p.foot, p.contactAnkle.head<2>(), p.direction, p.retractionRadius))
    p.retractionRadius = std::max(shortest, p.retractionRadius - 0.005);
  for (; p.retractionRadius >= shortest; p.retractionRadius -= 0.005) {
    p.retractionAnkle = p.contactAnkle - p.retractionRadius * d3;
    p.atRetraction = stance_.stand();
    Eigen::Vector2d torso = torsoAtContact;
    if (stance_.balancedWithFootAt(p.foot, flatAnkleAt(flat, p.retractionAnkle), p.atRetraction, torso,
                                   params_.airTilt))
      return true;  // whether that strike clears the standing leg is clearOfSupport's to say
  }
  return false;
}

// Caps the foot speed at the parameter and at what the joints can do at contact; a capped kick is
// still made (the ball goes as far as it can), and says so.
bool KickPlanner::fitSpeed(KickPlan& p) const {
  double scale = p.footSpeed > params_.maxFootSpeed ? params_.maxFootSpeed / p.footSpeed : 1.0;
  const Eigen::Vector3d d3(p.direction.x(), p.direction.y(), 0.0);
  const LegVector qd = legJointVelocities(model_, p.atContact, p.foot, contactInFoot(p), d3);  // per m/s
  const LegVector limits = 0.9 * legVector(model_, p.foot, model_.maxSpeed);
  for (int k = 0; k < 5; ++k) {
    if (std::abs(qd[k]) * p.footSpeed * scale > limits[k])
      scale = limits[k] / (std::abs(qd[k]) * p.footSpeed);
  }
  if (!(p.footSpeed > 0) || !std::isfinite(p.footSpeed)) {
    p.refusal = "no foot speed for that kick";
    return false;
  }
  p.reachable = p.distance;
  if (scale < 1.0) {
    p.clipped = true;
    p.footSpeed *= scale;
    p.ballSpeed = ballSpeedAfter(p.footSpeed, p.footMass, params_.ballMass, params_.restitution);
    p.reachable = reachedDistance(params_.launch, p.ballSpeed);
  }
  return true;
}

bool KickPlanner::clearOfSupport(const KickPlan& p) const {
  return strikeClear(p.foot, p.contactAnkle.head<2>(), p.direction, p.retractionRadius);
}

bool KickPlanner::ballClear(Side foot, const Eigen::Vector2d& ball) const {
  const Side support = other(foot);
  const Eigen::Vector2d sole = stance_.soleCentreAtStand(support);
  const Eigen::Vector2d h = model_.soleHalfSize;
  const Eigen::Vector2d nearest = sole + (ball - sole).cwiseMax(-h).cwiseMin(h);
  return (ball - nearest).norm() >= params_.ballRadius + params_.clearance;
}

// The strike from the retraction to the follow-through, against the standing leg: the kicking foot is
// raised above the standing foot's plate, so what it can hit is the standing shin, a post of
// shin_radius round the standing ankle; and the two shins must pass each other.
bool KickPlanner::strikeClear(Side foot, const Eigen::Vector2d& contactAnkle, const Eigen::Vector2d& d,
                              double retraction) const {
  const Eigen::Vector2d shin = stance_.ankleAtStand(other(foot)).translation().head<2>();
  const Eigen::Vector2d h = model_.soleHalfSize;
  for (int i = 0; i <= 20; ++i) {
    const double s = -retraction + (retraction + params_.followThrough) * i / 20.0;
    const Eigen::Vector2d ankle = contactAnkle + s * d;
    const Eigen::Vector2d sole = ankle + sided(foot, model_.soleInFoot).head<2>();
    const Eigen::Vector2d nearest = sole + (shin - sole).cwiseMax(-h).cwiseMin(h);
    if ((nearest - shin).norm() < params_.shinRadius + params_.clearance) return false;
    if ((ankle - shin).norm() < 2 * params_.shinRadius + params_.clearance) return false;
  }
  return true;
}

namespace {
// The splines' knots: shifted, lifted, retraction, contact, follow-through, lifted, shifted.
constexpr std::size_t kContactKnot = 3;
}  // namespace

void KickPlanner::buildTrajectory(KickPlan& p) const {
  KickTrajectory& tr = p.trajectory;
  tr.kick = p.foot;
  const Side support = other(p.foot);
  // Weight onto the standing foot with both feet down.
  JointAngles shifted = stance_.stand();
  Eigen::Vector2d torso = stance_.standTorso();
  for (int i = 0; i < 5; ++i) {
    stance_.placeLegs(torso, shifted);
    torso += stance_.balancePoint(support) - stance_.comInGround(shifted, torso).head<2>();
  }
  stance_.placeLegs(torso, shifted);
  tr.shiftedTorso = torso;
  // The foot lifted over its place to the height it strikes at, and the follow-through.
  const Eigen::Isometry3d standAnkle = stance_.ankleAtStand(p.foot);
  Eigen::Isometry3d lifted = standAnkle;
  lifted.translation().z() = p.contactAnkle.z();
  JointAngles up = shifted;
  Eigen::Vector2d t = torso;
  stance_.balancedWithFootAt(p.foot, lifted, up, t, params_.airTilt);
  Eigen::Isometry3d follow = standAnkle;
  follow.translation() =
      p.contactAnkle + params_.followThrough * Eigen::Vector3d(p.direction.x(), p.direction.y(), 0);
  JointAngles through = p.atContact;
  stance_.balancedWithFootAt(p.foot, follow, through, t, params_.airTilt);

  const double strike = std::clamp(2.0 * p.retractionRadius / p.footSpeed, 0.05, 0.4);
  const double settle = std::clamp(2.0 * params_.followThrough / p.footSpeed, 0.04, 0.3);
  const std::vector<const JointAngles*> poses = {&shifted, &up, &p.atRetraction, &p.atContact,
                                                 &through, &up, &shifted};
  std::vector<double> durations = {params_.liftTime, params_.retractTime, strike,
                                   settle,           params_.returnTime,  params_.lowerTime};
  // A quintic between knots can run faster than either end; a segment whose joints would pass their
  // speed limits is stretched until none does (the contact velocity itself is within them: fitSpeed).
  for (int round = 0; round < 12; ++round) {
    splines(p, poses, durations);
    bool stretched = false;
    for (std::size_t seg = 0; seg < durations.size(); ++seg) {
      if (peakSpeedRatio(p, seg) > 1.0) durations[seg] *= 1.15, stretched = true;
    }
    if (!stretched) break;
  }
}

void KickPlanner::splines(KickPlan& p, const std::vector<const JointAngles*>& poses,
                          const std::vector<double>& durations) const {
  KickTrajectory& tr = p.trajectory;
  std::vector<double> times = {params_.shiftTime};
  for (const double d : durations)
    times.push_back(times.back() + d);
  tr.shiftEnd = times.front();
  tr.contact = times[kContactKnot];
  tr.singleEnd = times.back();
  tr.end = tr.singleEnd + params_.unshiftTime;
  tr.knots = times;
  for (int k = 0; k < 5; ++k) {
    std::vector<SplineKnot> js;
    for (std::size_t n = 0; n < poses.size(); ++n) {
      const double q = legVector(model_, p.foot, *poses[n])[k];
      js.push_back({times[n], q, n == kContactKnot ? p.contactVelocities[k] : 0.0, 0.0});
    }
    tr.leg[static_cast<std::size_t>(k)] = QuinticSpline(js);
  }
}

double KickPlanner::peakSpeedRatio(const KickPlan& p, std::size_t segment) const {
  const KickTrajectory& tr = p.trajectory;
  const LegVector limits = legVector(model_, p.foot, model_.maxSpeed);
  double worst = 0.0;
  for (int i = 0; i <= 24; ++i) {
    const double t = tr.knots[segment] + (tr.knots[segment + 1] - tr.knots[segment]) * i / 24.0;
    for (int k = 0; k < 5; ++k)
      worst = std::max(worst, std::abs(tr.leg[static_cast<std::size_t>(k)].velocity(t)) / limits[k]);
  }
  return worst;
}

}  // namespace splkit::motion
