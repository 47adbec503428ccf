#pragma once

// The kick's ground frame and the standing leg's balance. The ground frame is the robot frame of the
// stand the kick starts from: on the ground under the torso, x forward, soles at z = 0. The standing foot
// stays where it stood; the torso keeps the stand's height and orientation and moves only sideways and
// forwards, so that the centre of mass stays over the standing sole (SPEC 4: "the standing leg keeps the
// centre of mass over its foot throughout").

#include <Eigen/Geometry>

#include "motion/kinematics/BodyModel.h"

namespace splkit::motion {

class KickStance {
 public:
  // `stand`: the joint angles the kick starts and ends in; `comOffset`: where the centre of mass is held,
  // relative to the standing sole's centre (x forward, y toward the kicking foot), m.
  KickStance(const BodyModel& model, const JointAngles& stand, const Eigen::Vector2d& comOffset);

  const JointAngles& stand() const { return stand_; }
  // The ankle (AnkleRoll frame) of a foot where it stands, ground frame.
  const Eigen::Isometry3d& ankleAtStand(Side s) const { return s == Side::Left ? leftAnkle_ : rightAnkle_; }
  Eigen::Vector2d soleCentreAtStand(Side s) const;
  // The torso in the ground frame at horizontal position xy (stand height and orientation).
  Eigen::Isometry3d torsoAt(const Eigen::Vector2d& xy) const;
  Eigen::Vector2d standTorso() const { return Eigen::Vector2d::Zero(); }
  // Where the centre of mass is held while `support` stands alone, ground frame.
  Eigen::Vector2d balancePoint(Side support) const;

  // Both feet where they stood, the torso at xy: the legs' angles written into q.
  bool placeLegs(const Eigen::Vector2d& torsoXy, JointAngles& q) const;
  // The kicking leg's angles are in q: solves the standing leg for the torso that puts the centre of
  // mass on the balance point, starting from `torsoXy` (updated). False when the standing leg cannot
  // reach (then q holds the nearest it found).
  bool balance(Side support, JointAngles& q, Eigen::Vector2d& torsoXy) const;
  // The kicking foot's ankle at `kickAnkle` (ground frame) and the body balanced on the other: both legs,
  // iterated since each leg's angles move the torso the other hangs from. The kicking foot's orientation
  // may miss by up to `tilt` rad (a foot in the air need not be flat; the ankle roll's range ends first).
  bool balancedWithFootAt(Side kick, const Eigen::Isometry3d& kickAnkle, JointAngles& q,
                          Eigen::Vector2d& torsoXy, double tilt = 0.06) const;
  // Centre of mass in the ground frame.
  Eigen::Vector3d comInGround(const JointAngles& q, const Eigen::Vector2d& torsoXy) const;

  double hipYaw() const { return stand_[joint::LHipYawPitch]; }
  const BodyModel& model() const { return model_; }

 private:
  const BodyModel& model_;
  JointAngles stand_;
  Eigen::Vector2d comOffset_;
  Eigen::Matrix3d torsoRotation_;  // torso in the ground frame at the stand
  double torsoHeight_ = 0.0;
  Eigen::Isometry3d leftAnkle_, rightAnkle_;
};

inline Side other(Side s) {
  return s == Side::Left ? Side::Right : Side::Left;
}

}  // namespace splkit::motion
