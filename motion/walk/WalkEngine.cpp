#include "motion/walk/WalkEngine.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "motion/PoseInterpolator.h"
#include "motion/kinematics/ForwardKinematics.h"
#include "motion/kinematics/Joints.h"
#include "motion/kinematics/LegKinematics.h"

namespace splkit::motion {

namespace {
constexpr double kGravity = 9.81;
constexpr double kTiny = 1e-6;
constexpr double kStanceTolerance = 0.006;     // m
constexpr double kStanceTurnTolerance = 0.03;  // rad

double clampAbs(double v, double limit) {
  return std::clamp(v, -limit, limit);
}

// A step carries the body only once the swing foot has weight on it: a light touch (noise, a scuff) must
// not end the step.
constexpr double kLandedLoad = 0.5;  // kg

Eigen::Isometry3d ankleTarget(const Pose2D& inGround, double z, double pitch) {
  Eigen::Isometry3d g = Eigen::Isometry3d::Identity();
  g.translation() = Eigen::Vector3d(inGround.x, inGround.y, z);
  g.linear() = Eigen::AngleAxisd(inGround.theta, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  // The torso leans by `pitch`: the feet, flat on the ground, are seen rotated the other way.
  return Eigen::Isometry3d(Eigen::AngleAxisd(-pitch, Eigen::Vector3d::UnitY())) * g;
}
}  // namespace

const char* walkStateName(WalkState s) {
  switch (s) {
    case WalkState::Standing:
      return "standing";
    case WalkState::Walking:
      return "walking";
    case WalkState::Stopping:
      return "stopping";
    case WalkState::Starting:
      return "starting";
    case WalkState::Settling:
      return "settling";
  }
  return "?";
}

WalkEngine::WalkEngine(const BodyModel& model, const WalkParameters& params, const JointAngles& stand,
                       const InWalkKickParameters& kick)
    : model_(model), p_(params), inWalkKick_(model, kick, params.footSeparation) {
  if (const std::string why = p_.validate(); !why.empty())
    throw std::invalid_argument("walk parameters: " + why);
  const int leftAnkle = model_.linkIndex("LAnkleRoll");
  const int rightAnkle = model_.linkIndex("RAnkleRoll");
  if (leftAnkle < 0 || rightAnkle < 0)
    throw std::invalid_argument("walk: the body model has no LAnkleRoll/RAnkleRoll links");
  const auto poses = linkPoses(model_, stand);
  const Eigen::Vector3d l = poses[static_cast<std::size_t>(leftAnkle)].translation();
  const Eigen::Vector3d r = poses[static_cast<std::size_t>(rightAnkle)].translation();
  torsoHeight_ = p_.torsoHeight > 0.0 ? p_.torsoHeight : -(l.z() + r.z()) / 2.0;
  torsoBackX_ = -(l.x() + r.x()) / 2.0;
  const double ankleAboveGround = -model_.soleInFoot.z();
  const double comHeight =
      p_.comHeight > 0.0 ? p_.comHeight : centreOfMass(model_, stand).z() + torsoHeight_ + ankleAboveGround;
  if (!(comHeight > 0.05))
    throw std::invalid_argument("walk: the stand pose puts the centre of mass at " +
                                std::to_string(comHeight) + " m above the ground");
  pendulumTime_ = std::sqrt(comHeight / kGravity);
  base_ = stand;
  reset(stand);
  standQ_ = out_.q;
}

Eigen::Vector3d WalkEngine::limit(const Eigen::Vector3d& request) const {
  Eigen::Vector3d v = request;
  for (int i = 0; i < 3; ++i)
    if (!std::isfinite(v(i))) v(i) = 0.0;
  const double fx = v.x() >= 0.0 ? p_.maxForward : p_.maxBackward;
  const Eigen::Vector3d scale(fx, p_.maxSideways, p_.maxTurn);
  double norm = 0.0;
  for (int i = 0; i < 3; ++i) {
    if (scale(i) <= 0.0) {
      v(i) = 0.0;
      continue;
    }
    norm += (v(i) / scale(i)) * (v(i) / scale(i));
  }
  if (norm > 1.0) v /= std::sqrt(norm);
  return v;
}

void WalkEngine::reset(const JointAngles& current) {
  base_ = current;
  const double half = p_.footSeparation / 2.0;
  left_ = Pose2D(0.0, half, 0.0);
  right_ = Pose2D(0.0, -half, 0.0);
  swingStart_ = swingTarget_ = left_;
  walkStart_ = walkTarget_ = Pose2D();
  carry_ = Pose2D();
  swayCarry_ = 0.0;
  t_ = 0.0;
  stepStart_ = 0.0;
  speed_.setZero();
  gyro_.setZero();
  tilt_.setZero();
  stepTime_ = p_.stepDuration;
  heading_ = lastHeading_ = lastPlanHeading_ = desiredHeading_ = pendingPlanTurn_ = 0.0;
  stepEmpty_ = true;
  stepT_ = p_.stepDuration;
  stepZmp_ = p_.zmpFraction;
  kickStep_ = false;
  dropKick("the walk was reset before the kick was made");
  kick_ = PendingKick();
  torso_ = Pose2D(torsoBackX_ + p_.comOffsetX, 0.0, 0.0);
  out_ = WalkOutput();
  out_.kick = kickStatus_;
  out_.q = base_;
  bool reachable = true;
  solve(left_, 0.0, right_, 0.0, Pose2D(torsoBackX_ + p_.comOffsetX, 0.0, 0.0), out_.q, reachable);
  out_.reachable = reachable;
}

double WalkEngine::sway(double t) const {
  // The periodic solution of y'' = (y - p) / Tc^2 with the zero-moment point p at distance d toward the
  // support foot: the centre of mass crosses the midline at both step boundaries, with the same speed, and
  // comes closest to the support foot halfway.
  const double T = stepT_;
  const double d = stepZmp_ * p_.footSeparation / 2.0;
  return d * (1.0 - std::cosh((t - T / 2.0) / pendulumTime_) / std::cosh(T / (2.0 * pendulumTime_)));
}

void WalkEngine::startStep(bool walk, const Eigen::Vector3d& request) {
  const double T = p_.stepDuration;
  // Speeds change only once the sway has built up, and not while the walk is winding down.
  const bool moving = walk && out_.state == WalkState::Walking;
  Eigen::Vector3d target = moving ? limit(request) : Eigen::Vector3d::Zero();
  // A body that tips (tilt plus where its tilt rate takes it) walks slower until it has settled: the
  // feet then go where balance needs them rather than where the request would have them.
  const Eigen::Vector2d tipping = tilt_.cwiseAbs() + pendulumTime_ * gyro_.cwiseAbs();
  const double excess = (tipping.maxCoeff() - p_.unstableTilt) / p_.unstableTilt;
  if (excess > 0.0) target *= std::max(0.0, 1.0 - excess);
  speed_.x() += clampAbs(target.x() - speed_.x(), p_.maxAcceleration * T);
  speed_.y() += clampAbs(target.y() - speed_.y(), p_.maxAcceleration * T);
  speed_.z() += clampAbs(target.z() - speed_.z(), p_.maxTurnAcceleration * T);

  const Pose2D support = swingLeft_ ? right_ : left_;
  swingStart_ = swingLeft_ ? left_ : right_;
  const double side = swingLeft_ ? 1.0 : -1.0;
  // Steps as long as the speed asks for over the time steps have been taking (they end when the foot
  // lands, which is rarely at the nominal time), so that the speed walked is the speed requested.
  const double d = stepTime_;
  // Heading hold: the plan follows what the gyro saw (absorbSpin), so a support foot that spun on the
  // carpet leaves the plan off the heading the requests asked for; the next steps turn it back, a part of
  // the gap per step, bounded.
  const double headingError = std::remainder(desiredHeading_ - out_.odometry.theta, 2.0 * M_PI);
  const double correction =
      moving ? std::clamp(p_.headingGain * headingError, -p_.maxHeadingCorrection, p_.maxHeadingCorrection)
             : 0.0;
  const double dx = speed_.x() * d, dy = speed_.y() * d, dtheta = speed_.z() * d + correction;
  // Only the leading foot steps out sideways and turns out; the trailing foot closes up.
  const double leadY = dy * side > 0.0 ? 2.0 * dy : 0.0;
  const double leadTheta = dtheta * side > 0.0 ? 2.0 * dtheta : 0.0;
  const Pose2D halfStance(0.0, side * p_.footSeparation / 2.0, 0.0);
  swingTarget_ = support * halfStance * Pose2D(dx, leadY, leadTheta) * halfStance;

  // Step to where the body is going: the torso's tilt and tilt rate say where the centre of mass is headed
  // (its capture point, h (angle + Tc rate)); the swing foot goes part of that way further, never closer
  // to the support foot than the minimum stance.
  if (p_.placementGain > 0.0 && out_.state != WalkState::Starting) {
    const double h = pendulumTime_ * pendulumTime_ * kGravity;
    Eigen::Vector2d capture(h * (tilt_.y() + pendulumTime_ * gyro_.y()),
                            -h * (tilt_.x() + pendulumTime_ * gyro_.x()));
    capture = (p_.placementGain * capture).cwiseMax(-p_.maxPlacementShift).cwiseMin(p_.maxPlacementShift);
    Pose2D rel = support.inverse() * swingTarget_;
    rel.x += capture.x();
    rel.y = side > 0 ? std::max(rel.y + capture.y(), p_.minFootSeparation)
                     : std::min(rel.y + capture.y(), -p_.minFootSeparation);
    swingTarget_ = support * rel;
  }
  planKickStep(support, moving);
  const Pose2D nominal = support * halfStance * halfStance;
  const Pose2D startOffset = nominal.inverse() * swingStart_;
  // A step in place, with the feet (nearly) side by side: the walk may stop after it. Nearly, because
  // foot placement keeps nudging the feet by a few millimetres.
  stepEmpty_ = speed_.norm() < kTiny && std::hypot(startOffset.x, startOffset.y) < kStanceTolerance &&
               std::abs(startOffset.theta) < kStanceTurnTolerance;

  const Pose2D walkNow = out_.odometry;
  walkStart_ = Pose2D::midpoint(support, swingStart_);
  walkTarget_ = Pose2D::midpoint(support, swingTarget_);
  carry_ = walkStart_.inverse() * walkNow;
}

// Where the step has the body this cycle: the swing foot, its lift, the walk frame, the sway and the
// torso they give.
struct WalkEngine::StepPose {
  bool settling = false;
  double swingTime = 0.0;  // s into the step at which the swing foot may land
  Pose2D swing;
  double lift = 0.0;
  Pose2D walk;
  double swayY = 0.0;
  Pose2D torso;
};

const WalkOutput& WalkEngine::cycle(const WalkInput& in) {
  filterSensors(in);
  takeKick(in.kick);
  if (!advanceState(in)) return out_;
  t_ += p_.cycleTime;
  if (out_.state == WalkState::Starting) {
    shiftWeight(in);
    return out_;
  }
  const StepPose pose = planStep();
  torso_ = pose.torso;
  out_.reachable = solveStep(pose);
  balance(pose);
  out_.leftSupport = !swingLeft_;
  out_.phase = t_ / stepT_;
  out_.odometry = pose.walk;
  out_.speed = speed_;
  absorbSpin(swingLeft_ ? right_ : left_);
  if (pose.settling) {
    if (t_ >= p_.stepDuration / 2.0 + p_.startDuration) finishSettling();
    return out_;
  }
  endStepIfLanded(in, pose);
  return out_;
}

void WalkEngine::filterSensors(const WalkInput& in) {
  if (in.torsoAngle.allFinite()) tilt_ += p_.gyroFilter * (in.torsoAngle - tilt_);
  if (in.gyro.allFinite()) {
    gyro_ += p_.gyroFilter * (in.gyro.head<2>() - gyro_);
    // The torso's heading as the gyro sees it (the torso stays upright while walking, so its z rate is
    // the rate of turn), against which the plan's heading is held.
    if (out_.state != WalkState::Standing) heading_ = wrapAngle(heading_ + in.gyro.z() * p_.cycleTime);
  }
  desiredHeading_ = wrapAngle(desiredHeading_ + speed_.z() * p_.cycleTime);
}

// The state changes the request asks for; false while standing without a request to walk (nothing to do).
bool WalkEngine::advanceState(const WalkInput& in) {
  switch (out_.state) {
    case WalkState::Standing: {
      if (!in.walk) return false;
      // Shift the weight onto the first support foot (the leading foot for the request swings first).
      const Eigen::Vector3d v = limit(in.request);
      swingLeft_ = !(v.y() < -kTiny || (std::abs(v.y()) <= kTiny && v.z() < -kTiny));
      out_.state = WalkState::Starting;
      t_ = 0.0;
      heading_ = lastHeading_ = lastPlanHeading_ = desiredHeading_ = out_.odometry.theta;
      pendingPlanTurn_ = 0.0;
      break;
    }
    case WalkState::Starting:
    case WalkState::Settling:
      break;
    case WalkState::Walking:
      if (!in.walk) out_.state = WalkState::Stopping;
      break;
    case WalkState::Stopping:
      if (in.walk) out_.state = WalkState::Walking;
      break;
  }
  return true;
}

// In double support the centre of mass moves over to where the pendulum's periodic motion has it at
// mid-step, at rest; the first step then begins there, half-way through.
void WalkEngine::shiftWeight(const WalkInput& in) {
  const double T = p_.stepDuration;
  const double supportSide = swingLeft_ ? -1.0 : 1.0;
  const double amplitude = sway(T / 2.0);
  const double u = std::min(t_ / p_.startDuration, 1.0);
  const double swayY = supportSide * amplitude * smoothstep5(u);
  out_.q = base_;
  bool reachable = true;
  const Pose2D walk = out_.odometry;
  torso_ = walk * Pose2D(torsoBackX_ + p_.comOffsetX, swayY, 0.0);
  solve(left_, 0.0, right_, 0.0, torso_, out_.q, reachable);
  out_.reachable = reachable;
  absorbSpin(swingLeft_ ? right_ : left_);
  out_.leftSupport = !swingLeft_;
  out_.phase = 0.0;
  if (u >= 1.0) {
    out_.state = in.walk ? WalkState::Walking : WalkState::Stopping;
    t_ = T / 2.0;
    stepStart_ = T / 2.0;
    swayCarry_ = 0.0;
    startStep(false, Eigen::Vector3d::Zero());
  }
}

// Step planning and the pendulum: the swing foot and the walk frame along the step, and the sway.
WalkEngine::StepPose WalkEngine::planStep() const {
  const double T = p_.stepDuration;
  StepPose pose;
  // The swing foot: lifted and carried over, landing after minStepFraction of the step (no swing while
  // settling: the last half step only brings the weight over before both feet share it again).
  const bool settling = pose.settling = out_.state == WalkState::Settling;
  const double swingTime = pose.swingTime = kickStep_ ? stepT_ : p_.minStepFraction * T;
  const double u = std::clamp((t_ - stepStart_) / (swingTime - stepStart_), 0.0, 1.0);
  pose.swing = settling ? swingStart_ : Pose2D::lerp(swingStart_, swingTarget_, smoothstep5(u));
  const double s = std::sin(M_PI * u);
  // The first step starts half-way (see Starting): a lower lift keeps its foot as fast as any other.
  pose.lift = settling ? 0.0 : p_.stepHeight * s * s * (swingTime - stepStart_) / swingTime;
  if (kickStep_) {
    const Pose2D support = swingLeft_ ? right_ : left_;
    Pose2D foot;
    kick_.plan.swingAt(t_, support.inverse() * swingStart_, foot, pose.lift);
    pose.swing = support * foot;
  }

  // The walk frame and the sway; what an early or late switch left over fades out in half a step.
  const double fade = std::max(0.0, 1.0 - (t_ - stepStart_) / (0.5 * T));
  const Pose2D carried(carry_.x * fade, carry_.y * fade, carry_.theta * fade);
  pose.walk =
      Pose2D::lerp(walkStart_, walkTarget_, std::min((t_ - stepStart_) / (stepT_ - stepStart_), 1.0)) *
      carried;
  // A kick step turns its foot early (to face the kick): the torso keeps halfway between the feet's
  // headings, the one way the legs' shared hip yaw joint can turn them.
  if (kickStep_)
    pose.walk.theta =
        wrapAngle(Pose2D::midpoint(swingLeft_ ? right_ : left_, pose.swing).theta + carried.theta);
  const double supportSide = swingLeft_ ? -1.0 : 1.0;
  const double amplitude = sway(T / 2.0);
  if (settling && t_ > T / 2.0) {
    pose.swayY =
        supportSide * amplitude * (1.0 - smoothstep5(std::min((t_ - T / 2.0) / p_.startDuration, 1.0)));
  } else {
    pose.swayY = supportSide * sway(std::min(t_, latestStepEnd())) + swayCarry_ * fade;
  }
  pose.torso = pose.walk * Pose2D(torsoBackX_ + p_.comOffsetX, pose.swayY, 0.0);
  return pose;
}

// The legs by IK for the step's feet under its torso; false when a foot is out of reach.
bool WalkEngine::solveStep(const StepPose& pose) {
  const Pose2D& leftFoot = swingLeft_ ? pose.swing : left_;
  const Pose2D& rightFoot = swingLeft_ ? right_ : pose.swing;
  bool reachable = true;
  out_.q = base_;
  solve(leftFoot, swingLeft_ ? pose.lift : 0.0, rightFoot, swingLeft_ ? 0.0 : pose.lift, pose.torso, out_.q,
        reachable);
  return reachable;
}

// Feedback: the support ankle pushes against the torso's rotation, and the arms swing against the legs.
void WalkEngine::balance(const StepPose& pose) {
  const int anklePitch = swingLeft_ ? joint::RAnklePitch : joint::LAnklePitch;
  const int ankleRoll = swingLeft_ ? joint::RAnkleRoll : joint::LAnkleRoll;
  out_.q[static_cast<std::size_t>(anklePitch)] += p_.gyroPitchGain * gyro_.y();
  out_.q[static_cast<std::size_t>(ankleRoll)] += p_.gyroRollGain * gyro_.x();
  for (int j : {anklePitch, ankleRoll}) {
    auto& a = out_.q[static_cast<std::size_t>(j)];
    a = std::clamp(a, model_.lower[static_cast<std::size_t>(j)], model_.upper[static_cast<std::size_t>(j)]);
  }
  const Pose2D& leftFoot = swingLeft_ ? pose.swing : left_;
  const Pose2D& rightFoot = swingLeft_ ? right_ : pose.swing;
  const Pose2D lRel = pose.torso.inverse() * leftFoot, rRel = pose.torso.inverse() * rightFoot;
  const double swingArm = p_.armSwing * (rRel.x - lRel.x) / 2.0;
  out_.q[joint::LShoulderPitch] = base_[joint::LShoulderPitch] - swingArm;
  out_.q[joint::RShoulderPitch] = base_[joint::RShoulderPitch] + swingArm;
}

// Feet side by side and the weight on both: stand where the feet are.
void WalkEngine::finishSettling() {
  dropKick("the walk stopped before the ball came within reach");
  out_.state = WalkState::Standing;
  carry_ = Pose2D();
  swayCarry_ = 0.0;
  t_ = 0.0;
  stepStart_ = 0.0;
  walkStart_ = walkTarget_ = Pose2D::midpoint(left_, right_);
  out_.odometry = walkStart_;
  out_.phase = 0.0;
  out_.q = base_;
  bool reachable = true;
  solve(left_, 0.0, right_, 0.0, walkStart_ * Pose2D(torsoBackX_ + p_.comOffsetX, 0.0, 0.0), out_.q,
        reachable);
  out_.reachable = reachable;
}

// The end of the step: the swing foot carries the weight, or it has taken too long.
void WalkEngine::endStepIfLanded(const WalkInput& in, const StepPose& pose) {
  const double swingLoad = swingLeft_ ? in.fsrLeft : in.fsrRight;
  const double supportLoad = swingLeft_ ? in.fsrRight : in.fsrLeft;
  const bool landed = std::isfinite(swingLoad) && std::isfinite(supportLoad) && swingLoad > kLandedLoad &&
                      swingLoad > supportLoad;
  if (!((t_ >= pose.swingTime && landed) || t_ >= latestStepEnd() - p_.cycleTime / 2.0)) return;
  (swingLeft_ ? left_ : right_) = pose.swing;
  swayCarry_ = pose.swayY;
  ++out_.steps;
  // A kick step's time is its own: it says nothing of how long the walk's steps take.
  if (stepStart_ == 0.0 && !kickStep_) stepTime_ += 0.5 * (t_ - stepTime_);
  if (kickStep_) finishKick();
  if (kick_.active && kick_.stage == PendingKick::Stage::PreStep) kickStatus_.preStepSeconds = t_;
  const bool stop = out_.state == WalkState::Stopping && stepEmpty_;
  swingLeft_ = !swingLeft_;
  t_ = 0.0;
  stepStart_ = 0.0;
  startStep(in.walk, in.request);
  if (stop) {
    dropKick("the walk stopped before the kick was made");  // its kick step would be cut off
    out_.state = WalkState::Settling;
    swingTarget_ = swingStart_;
    walkTarget_ = walkStart_;
  }
}

void WalkEngine::absorbSpin(const Pose2D& support) {
  // What the torso turned beyond the plan happened about the support foot (it spun on the carpet):
  // turning the whole plan with it changes no joint angle, and keeps the odometry true. The gyro's last
  // cycle is the body following the previous cycle's command, so it is held against that cycle's turn.
  const double spin = std::remainder((heading_ - lastHeading_) - pendingPlanTurn_, 2.0 * M_PI);
  pendingPlanTurn_ = std::remainder(out_.odometry.theta - lastPlanHeading_, 2.0 * M_PI);
  lastHeading_ = heading_;
  if (std::abs(spin) > 1e-12) {
    const Pose2D about =
        Pose2D(support.x, support.y, 0.0) * Pose2D(0.0, 0.0, spin) * Pose2D(-support.x, -support.y, 0.0);
    for (Pose2D* p :
         {&left_, &right_, &swingStart_, &swingTarget_, &walkStart_, &walkTarget_, &out_.odometry})
      *p = about * *p;
  }
  lastPlanHeading_ = out_.odometry.theta;
}

void WalkEngine::solve(const Pose2D& leftFoot, double leftLift, const Pose2D& rightFoot, double rightLift,
                       const Pose2D& torso, JointAngles& q, bool& reachable) const {
  const Pose2D l = torso.inverse() * leftFoot;
  const Pose2D r = torso.inverse() * rightFoot;
  const LegsIk ik = solveLegs(model_, ankleTarget(l, leftLift - torsoHeight_, p_.torsoPitch),
                              ankleTarget(r, rightLift - torsoHeight_, p_.torsoPitch), q);
  q = ik.q;
  reachable = ik.reachable;
}

}  // namespace splkit::motion
