#pragma once

// Plans a kick (SPEC 4): from the ball and the target in the robot frame, the launch speed (ball model),
// the contact point on the foot's outline, the retraction point on a circle round the ball whose radius
// grows with the speed, the leg at both knots (IK, balanced on the standing leg), the foot's virtual mass
// and with it the foot speed from the collision model, the joint velocities at contact, and a quintic
// spline per kicking-leg joint through the knots. Either foot kicks in any direction from straight
// sideways inwards to straight sideways outwards; the planner tries both feet and takes the one that
// moves the leg least. When neither can (the ball out of the reachable contact region, the target
// behind), the plan says why and how the robot must move to make the kick possible.

#include <Eigen/Core>
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "framework/Fields.h"
#include "motion/kick/BallLaunch.h"
#include "motion/kick/FootOutline.h"
#include "motion/kick/KickDynamics.h"
#include "motion/kick/KickStance.h"
#include "motion/kick/QuinticSpline.h"

namespace splkit::motion {

struct KickParameters {
  BallLaunchModel launch;
  double ballRadius = 0.05;  // m
  double ballMass = 0.044;   // kg
  // Foot on ball, effective: the simulator's contact has none (its links have no restitution), but the
  // leg its servos hold on course pushes on through the follow-through; 0.4 puts the 1 and 2 m kicks of
  // bench kick within a few percent. A real NAO needs its own value from the same bench on a real field.
  double restitution = 0.4;
  double faceHeight = 0.01;          // m, the foot's striking face centre above the sole
  double retractionBase = 0.05;      // m, the retraction circle's radius for a slow kick
  double retractionPerSpeed = 0.04;  // m per m/s of foot speed
  // m past the contact point: long enough that a foot lagging its command still meets the ball at speed
  double followThrough = 0.09;
  double maxFootSpeed = 2.0;  // m/s; a longer kick is made at this speed (plan.clipped)
  double clearance = 0.008;   // m, kept between the kicking foot and the standing leg
  double contactTilt = 0.15;  // rad, most the striking foot may miss flat (the ankle roll's limit)
  double airTilt = 0.4;       // rad, and elsewhere in the air
  // m, the shin as a post round the ankle: the NAO model's tibia capsule (r 35 mm) is 30 mm wide where
  // a foot raised to the ball's centre passes under its rounded end.
  double shinRadius = 0.03;
  double forwardReach = 0.05;  // m, the kicking foot's nominal place ahead of where it stands
  double inwardReach = 0.0;    // m, and toward the standing foot (its inner edge clears the shin)
  double comOffsetX = 0.0;     // m, centre of mass ahead of the standing sole centre
  double comOffsetY = 0.01;    // m, and toward the kicking foot
  double shiftTime = 0.35;     // s, weight onto the standing foot
  double liftTime = 0.15;      // s, kicking foot up to the ball's height
  double retractTime = 0.18;   // s, to the retraction point
  double returnTime = 0.2;     // s, from the follow-through back over its place
  double lowerTime = 0.12;     // s, foot down
  double unshiftTime = 0.3;    // s, weight back on both feet

  template <class V>
  void visit(V&& v) const {
    v("rolling_deceleration", launch.rollingDeceleration, within(0.01, 5.0, "m/s^2, ball on carpet"));
    v("sliding_friction", launch.slidingFriction, within(0.0, 2.0, "ball on carpet while sliding; 0: none"));
    v("ball_radius", ballRadius, within(0.01, 0.2, "m"));
    v("ball_mass", ballMass, within(0.001, 1.0, "kg"));
    v("restitution", restitution, within(0.0, 1.0, "foot on ball"));
    v("face_height", faceHeight, within(0.0, 0.05, "m, striking face centre above the sole"));
    v("retraction_base", retractionBase, within(0.01, 0.2, "m, retraction radius of a slow kick"));
    v("retraction_per_speed", retractionPerSpeed, within(0.0, 0.2, "m per m/s of foot speed"));
    v("follow_through", followThrough, within(0.0, 0.1, "m past the contact"));
    v("max_foot_speed", maxFootSpeed, within(0.1, 5.0, "m/s"));
    v("clearance", clearance, within(0.0, 0.05, "m, kicking foot to standing leg"));
    v("contact_tilt", contactTilt, within(0.0, 0.5, "rad, most the striking foot may miss flat"));
    v("air_tilt", airTilt, within(0.0, 1.0, "rad, most the raised foot may miss flat elsewhere"));
    v("shin_radius", shinRadius, within(0.0, 0.1, "m, the shin as a post round the ankle"));
    v("inward_reach", inwardReach, within(-0.05, 0.1, "m, nominal kicking foot inward of its place"));
    v("forward_reach", forwardReach, within(-0.05, 0.15, "m, nominal kicking foot ahead of its place"));
    v("com_offset_x", comOffsetX, within(-0.05, 0.05, "m, centre of mass ahead of the standing sole"));
    v("com_offset_y", comOffsetY, within(-0.05, 0.05, "m, centre of mass toward the kicking foot"));
    v("shift_time", shiftTime, within(0.05, 2.0, "s"));
    v("lift_time", liftTime, within(0.03, 1.0, "s"));
    v("retract_time", retractTime, within(0.03, 1.0, "s"));
    v("return_time", returnTime, within(0.03, 1.0, "s"));
    v("lower_time", lowerTime, within(0.03, 1.0, "s"));
    v("unshift_time", unshiftTime, within(0.05, 2.0, "s"));
  }
};

enum class KickFoot { Auto, Left, Right };

struct KickRequest {
  Eigen::Vector2d ball = Eigen::Vector2d::Zero();    // robot frame, m
  Eigen::Vector2d target = Eigen::Vector2d::Zero();  // where the ball should stop, robot frame, m
  KickFoot foot = KickFoot::Auto;
};

// The joints of a planned kick over time. Double support (shift, unshift) is Cartesian: both feet stay
// where they stood while the torso moves along a quintic smoothstep; single support is the splines.
struct KickTrajectory {
  Side kick = Side::Left;
  Eigen::Vector2d shiftedTorso = Eigen::Vector2d::Zero();  // torso xy once the weight is on the support
  double shiftEnd = 0.0, contact = 0.0, singleEnd = 0.0, end = 0.0;  // s from the start
  std::array<QuinticSpline, 5> leg;  // HipRoll .. AnkleRoll of the kicking leg
  std::vector<double> knots;         // the splines' knot times: shifted, lifted, retraction, contact, ...
};

struct KickPlan {
  bool ok = false;
  std::string refusal;  // why not, when !ok
  // How the robot should move (robot frame: dx, dy m, dtheta rad) for the kick to become possible;
  // zero when ok.
  Eigen::Vector3d alignment = Eigen::Vector3d::Zero();
  Side foot = Side::Left;
  Eigen::Vector2d direction = Eigen::Vector2d::UnitX();  // unit, robot frame
  double distance = 0.0;                                 // m, asked
  double reachable = 0.0;  // m, what the clipped foot speed gives (== distance unless clipped)
  bool clipped = false;
  double ballSpeed = 0.0;  // m/s at launch
  double footSpeed = 0.0;  // m/s at contact along the direction
  double footMass = 0.0;   // kg, virtual mass along the direction at contact
  double retractionRadius = 0.0;
  double contactTilt = 0.0;  // rad, the striking foot's sole from level at contact
  FootContact contact;       // on the foot's outline (ankle frame)
  Eigen::Vector3d contactAnkle = Eigen::Vector3d::Zero();     // kicking ankle at contact, ground frame
  Eigen::Vector3d retractionAnkle = Eigen::Vector3d::Zero();  // and at the retraction point
  JointAngles atContact{}, atRetraction{};
  LegVector contactVelocities = LegVector::Zero();  // rad/s of the kicking leg at contact
  KickTrajectory trajectory;
};

class KickPlanner {
 public:
  KickPlanner(const BodyModel& model, const KickParameters& params, const JointAngles& stand);
  KickPlan plan(const KickRequest& request) const;
  const KickStance& stance() const { return stance_; }
  const FootOutline& outline() const { return outline_; }
  const KickParameters& parameters() const { return params_; }
  // The foot to align for: for a kick 30 degrees or more to a side the inward one (the other foot's
  // outward kick strikes with its ankle roll at the limit), else the one on the ball's side.
  Side preferredFoot(const Eigen::Vector2d& ball, const Eigen::Vector2d& direction) const;
  // Where the ball must lie for this foot to kick in `direction` from its nominal place, robot frame.
  Eigen::Vector2d nominalBall(Side foot, const Eigen::Vector2d& direction) const;

 private:
  KickPlan planFoot(const KickRequest& request, Side foot) const;
  bool clearOfSupport(const KickPlan& p) const;
  bool contactKnot(const KickRequest& request, KickPlan& p, Eigen::Vector2d& torso) const;
  bool retractionKnot(KickPlan& p, const Eigen::Vector2d& torsoAtContact) const;
  Eigen::Vector3d contactInFoot(const KickPlan& p) const;  // the contact point in the ankle frame
  // The ball (ground frame) clear of the standing foot's sole.
  bool ballClear(Side foot, const Eigen::Vector2d& ball) const;
  // The strike from the retraction to the follow-through clear of the standing leg (ground frame).
  bool strikeClear(Side foot, const Eigen::Vector2d& contactAnkle, const Eigen::Vector2d& direction,
                   double retraction) const;
  bool fitSpeed(KickPlan& p) const;
  void buildTrajectory(KickPlan& p) const;
  void splines(KickPlan& p, const std::vector<const JointAngles*>& poses,
               const std::vector<double>& durations) const;
  // The most any kicking-leg joint uses of its speed limit within one spline segment (sampled).
  double peakSpeedRatio(const KickPlan& p, std::size_t segment) const;

  const BodyModel& model_;
  KickParameters params_;
  KickStance stance_;
  FootOutline outline_;
};

}  // namespace splkit::motion
