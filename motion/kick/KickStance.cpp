#include "motion/kick/KickStance.h"

#include "motion/kinematics/ForwardKinematics.h"
#include "motion/kinematics/LegKinematics.h"

namespace splkit::motion {

namespace {

// With the hip yaw held, a leg meets the position and the sole's normal exactly when it can; the small
// turn about the normal left over (up to about two degrees with the torso over the standing foot) does not
// matter to a foot in the air or flat on the carpet, so reachability is judged by the position alone.
bool legMet(const LegIk& ik, double tilt = 0.06) {
  return ik.positionError < 1e-4 && ik.rotationError < tilt;
}

}  // namespace

KickStance::KickStance(const BodyModel& model, const JointAngles& stand, const Eigen::Vector2d& comOffset)
    : model_(model), stand_(stand), comOffset_(comOffset) {
  const Eigen::Isometry3d left = linkPose(model, stand, model.leg(Side::Left).links[5]);
  const Eigen::Isometry3d right = linkPose(model, stand, model.leg(Side::Right).links[5]);
  // The soles lie flat on the ground: the left sole's frame gives the ground's orientation.
  torsoRotation_ = left.linear().transpose();
  const Eigen::Vector3d soleL = torsoRotation_ * ankleToSole(model, Side::Left, left).translation();
  const Eigen::Vector3d soleR = torsoRotation_ * ankleToSole(model, Side::Right, right).translation();
  torsoHeight_ = -0.5 * (soleL.z() + soleR.z());
  const Eigen::Isometry3d torso = torsoAt(Eigen::Vector2d::Zero());
  leftAnkle_ = torso * left;
  rightAnkle_ = torso * right;
}

Eigen::Vector2d KickStance::soleCentreAtStand(Side s) const {
  return ankleToSole(model_, s, ankleAtStand(s)).translation().head<2>();
}

Eigen::Isometry3d KickStance::torsoAt(const Eigen::Vector2d& xy) const {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = torsoRotation_;
  t.translation() = Eigen::Vector3d(xy.x(), xy.y(), torsoHeight_);
  return t;
}

Eigen::Vector2d KickStance::balancePoint(Side support) const {
  const double towardKick = support == Side::Left ? -comOffset_.y() : comOffset_.y();
  return soleCentreAtStand(support) + Eigen::Vector2d(comOffset_.x(), towardKick);
}

bool KickStance::placeLegs(const Eigen::Vector2d& torsoXy, JointAngles& q) const {
  const Eigen::Isometry3d toTorso = torsoAt(torsoXy).inverse();
  bool ok = true;
  for (const Side s : {Side::Left, Side::Right}) {
    const LegIk ik = solveLegWithHipYaw(model_, s, toTorso * ankleAtStand(s), hipYaw());
    setLegAngles(model_, s, ik.angles, q);
    ok = ok && legMet(ik);
  }
  return ok;
}

Eigen::Vector3d KickStance::comInGround(const JointAngles& q, const Eigen::Vector2d& torsoXy) const {
  return torsoAt(torsoXy) * centreOfMass(model_, q);
}

bool KickStance::balance(Side support, JointAngles& q, Eigen::Vector2d& torsoXy) const {
  const Eigen::Vector2d goal = balancePoint(support);
  bool reachable = false;
  // The centre of mass moves with the torso nearly one to one (the standing leg's own share is small),
  // so a few fixed-point steps converge to well under a millimetre.
  for (int i = 0; i < 4; ++i) {
    const LegIk ik =
        solveLegWithHipYaw(model_, support, torsoAt(torsoXy).inverse() * ankleAtStand(support), hipYaw());
    setLegAngles(model_, support, ik.angles, q);
    reachable = legMet(ik);
    torsoXy += goal - comInGround(q, torsoXy).head<2>();
  }
  const LegIk ik =
      solveLegWithHipYaw(model_, support, torsoAt(torsoXy).inverse() * ankleAtStand(support), hipYaw());
  setLegAngles(model_, support, ik.angles, q);
  return reachable && legMet(ik);
}

bool KickStance::balancedWithFootAt(Side kick, const Eigen::Isometry3d& kickAnkle, JointAngles& q,
                                    Eigen::Vector2d& torsoXy, double tilt) const {
  bool ok = false;
  for (int i = 0; i < 4; ++i) {
    const LegIk ik = solveLegWithHipYaw(model_, kick, torsoAt(torsoXy).inverse() * kickAnkle, hipYaw());
    setLegAngles(model_, kick, ik.angles, q);
    const bool standing = balance(other(kick), q, torsoXy);
    ok = legMet(ik, tilt) && standing;
  }
  const LegIk ik = solveLegWithHipYaw(model_, kick, torsoAt(torsoXy).inverse() * kickAnkle, hipYaw());
  setLegAngles(model_, kick, ik.angles, q);
  return ok && legMet(ik, tilt);
}

}  // namespace splkit::motion
