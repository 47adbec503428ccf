#pragma once

// Kicks inside the walk: a kick is two modified walk steps, never a stop.
//
// 1. The pre-step: the foot that will stand is placed so that the ball lies where the kicking foot's
//    strike meets it (bounded by how far a step may reach; out of reach, the walk walks on and tries
//    again at the next step).
// 2. The kick step: the kicking foot swings back to a retraction point, strikes along the kick direction
//    through the ball at the height of its centre and past it, and lands beside the standing foot. The
//    strike's speed comes from the kick engine's models (motion/kick): the ball's launch speed for the
//    target distance, then the foot speed the elastic collision needs, with the leg's virtual mass along
//    the direction. The standing foot's sway holds the centre of mass over it for the longer step.
//
// Directions: forward, turned (any angle outward to about 60 degrees) and sideways (outward, with the
// foot's outer side), each by the foot on the side the ball goes: the strike never crosses the standing
// foot. The contact point is where the foot outline's normal is the kick direction (FootOutline).
//
// Everything here is in the standing foot's frame (its ankle projection, x forward): plain geometry, no
// state, so the walk engine can plan, check and replay a kick step from any cycle.

#include <string>

#include "framework/Fields.h"
#include "motion/kick/BallLaunch.h"
#include "motion/kick/FootOutline.h"
#include "motion/walk/Pose2D.h"

namespace splkit::motion {

struct InWalkKickParameters {
  // The ball and the foot on it: the kick engine's (MotionEngine copies them from its `kick` section, so
  // both kicks share one ball model; not tunables of their own).
  BallLaunchModel launch;
  double ballRadius = 0.05;  // m
  double ballMass = 0.044;   // kg
  double restitution = 0.4;  // foot on ball, effective
  double footMass = 0.5;     // kg, the swinging leg's virtual mass along the kick direction
  double minFootSpeed = 0.3;
  double maxFootSpeed = 1.4;  // m/s; a longer kick is made at this speed (clipped)
  double lift = 0.035;        // m, the sole above the ground while it strikes
  double backswing = 0.05;    // m of the strike before the contact
  double followThrough = 0.05;
  double sideStrike = 0.04;  // m, a sideways kick's whole strike (backswing and follow-through in proportion)
  double contactAhead = 0.03;  // m, the kicking ankle ahead of the standing one at contact (forward kick)
  double landAhead = 0.04;     // m, where the kicking foot lands ahead of the standing one
  double retractTime = 0.1;    // s, from the step's start to the retraction point
  double landTime = 0.1;       // s, from the follow-through down to the landing
  double zmpFraction = 0.8;    // the kick step's sway (the walk's zmp_fraction, for the longer step)
  double reachX = 0.07;        // m, most the pre-step moves the standing foot from its nominal place, x
  double reachY = 0.035;       // and y
  double strikeShift = 0.03;   // m, most the strike moves to meet a ball the feet cannot be placed for
  // rad: a kick this close to the foot's axis strikes with the middle of the toe, the foot turned to
  // face the kick (the flat toe's normal barely changes along it); a wider one with the toe's rounding
  double faceAngle = 0.2;
  // rad the facing foot turns outward beyond the kick's angle: the foot lagging its command at speed
  // meets the ball turned inward (measured: 5 degrees on the simulated NAO, `splkit bench kick`)
  double faceOutward = 0.087;
  double maxTurnedAngle = 1.1;  // rad, the widest outward kick before it is a sideways one
  // A turned kick's foot moves along this share of the kick's angle (its sideways speed is the slow one):
  // only the part of its speed along the contact normal pushes the ball, and the strike is sped up for it.
  // 0.4, not 0.5: with the soles' static friction (the simulator's friction anchors) 0.5 fell in 3 of 40
  // turned kicks and 0.4 in none, the left one reaching farther (`splkit bench kick`, docs/benchmarks.md).
  double strikeTurn = 0.4;
  double turnedYaw = 0.0;  // rad, most a turned kick's foot turns toward the kick
  double waitTime = 4.0;   // s a kick waits for the ball to come within reach before it is refused

  template <class V>
  void visit(V&& v) const {
    v("foot_mass", footMass, within(0.05, 5.0, "kg, the leg's virtual mass along the kick"));
    v("min_foot_speed", minFootSpeed, within(0.05, 3.0, "m/s, slowest strike"));
    v("max_foot_speed", maxFootSpeed, within(0.1, 3.0, "m/s, fastest strike"));
    v("lift", lift, within(0.0, 0.08, "m, sole above the ground at the strike"));
    v("backswing", backswing, within(0.0, 0.15, "m of strike before the contact"));
    v("follow_through", followThrough, within(0.0, 0.15, "m of strike past the contact"));
    v("side_strike", sideStrike, within(0.01, 0.2, "m, a sideways kick's whole strike"));
    v("contact_ahead", contactAhead, within(-0.05, 0.12, "m, kicking ankle ahead of the standing one"));
    v("land_ahead", landAhead, within(-0.05, 0.12, "m, where the kicking foot lands"));
    v("retract_time", retractTime, within(0.03, 0.5, "s, to the retraction point"));
    v("land_time", landTime, within(0.03, 0.5, "s, from the follow-through to the ground"));
    v("zmp_fraction", zmpFraction, within(0.0, 1.5, "the kick step's sway toward the standing foot"));
    v("reach_x", reachX, within(0.0, 0.15, "m, the pre-step's reach forward and back"));
    v("reach_y", reachY, within(0.0, 0.1, "m, and sideways"));
    v("strike_shift", strikeShift, within(0.0, 0.08, "m, most the strike moves to meet the ball"));
    v("face_angle", faceAngle, within(0.0, 0.4, "rad, kicks struck with the toe's middle, foot turned"));
    v("face_outward", faceOutward, within(-0.3, 0.3, "rad, the facing foot turned outward beyond the kick"));
    v("max_turned_angle", maxTurnedAngle, within(0.3, 1.5, "rad, widest turned kick"));
    v("strike_turn", strikeTurn, within(0.0, 1.0, "share of a turned kick's angle its foot moves along"));
    v("turned_yaw", turnedYaw, within(0.0, 0.6, "rad, most a turned kick's foot turns toward it"));
    v("wait_time", waitTime, within(0.1, 60.0, "s, for the ball to come within reach"));
  }
  // Empty if every field is in range (and consistent), else what is wrong.
  std::string validate() const;
};

// One kick step, in the standing foot's frame: the kicking ankle's path and its timing.
struct WalkKickPlan {
  Side foot = Side::Left;                                // the kicking foot
  Eigen::Vector2d direction = Eigen::Vector2d::UnitX();  // unit
  Eigen::Vector2d retract = Eigen::Vector2d::Zero();     // ankle, start of the strike
  Eigen::Vector2d contact = Eigen::Vector2d::Zero();     // ankle when the foot meets the ball
  Eigen::Vector2d follow = Eigen::Vector2d::Zero();      // ankle, end of the strike
  Eigen::Vector2d land = Eigen::Vector2d::Zero();        // ankle, where the foot comes down
  Eigen::Vector2d ball = Eigen::Vector2d::Zero();        // where the ball must lie
  double yaw = 0.0;        // rad, the kicking foot's heading through the strike and at landing
  double footSpeed = 0.0;  // m/s at the contact
  bool clipped = false;    // the distance needs more than max_foot_speed
  double lift = 0.0;
  double retractTime = 0.0, strikeTime = 0.0, landTime = 0.0;
  double strikeRamp = 0.0;  // s the strike takes to reach its speed (and to lose it)

  double duration() const { return retractTime + strikeTime + landTime; }
  // How far along the strike the foot is `t` s into it (m).
  double strikeAt(double t) const;
  // Moves the strike (not the landing) by `d`: the ball lies there rather than at `ball`.
  void shift(const Eigen::Vector2d& d);
  // The kicking foot `t` s into the step, having started at `start`: its pose and lift.
  void swingAt(double t, const Pose2D& start, Pose2D& ankle, double& footLift) const;
};

class InWalkKick {
 public:
  // `footSeparation`: the walk's nominal distance between the ankles. Throws std::invalid_argument for
  // bad parameters.
  InWalkKick(const BodyModel& model, const InWalkKickParameters& params, double footSeparation);

  // The foot for a kick in `direction` (robot frame): the one on the side the ball goes; straight ahead,
  // the one on the ball's side.
  static Side footFor(const Eigen::Vector2d& ball, const Eigen::Vector2d& direction);
  // The kick step for `foot` sending the ball `distance` m along `direction` (standing foot's frame);
  // false with the reason in `why` for a direction the foot cannot kick (inward, backward).
  bool plan(Side foot, const Eigen::Vector2d& direction, double distance, WalkKickPlan& out,
            std::string& why) const;
  // Where the standing foot must be (the pre-step's target), in the frame the ball is given in, for the
  // plan and the ball there, the feet facing `heading`.
  Pose2D standingFootFor(const WalkKickPlan& plan, const Eigen::Vector2d& ball, double heading) const;
  // Where a step from the kicking foot at `kicking` puts the standing foot, nearest `wanted`; false when
  // the strike could not make up for the difference (strike_shift).
  bool placeStanding(const Pose2D& kicking, const Pose2D& wanted, Side kickingFoot, Pose2D& placed) const;
  const InWalkKickParameters& parameters() const { return p_; }

 private:
  InWalkKickParameters p_;
  FootOutline outline_;
  double separation_;
  double minSeparation_;
};

}  // namespace splkit::motion
