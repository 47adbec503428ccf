#include "modules/motion/MotionEngine.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "framework/Logging.h"
#include "framework/Services.h"
#include "modules/body/BodyTraits.h"
#include "modules/motion/JointVectors.h"
#include "modules/motion/SensorInputs.h"
#include "modules/robot/KinematicModel.h"

namespace splkit {

namespace {
constexpr const char* kWalkStand = "walk_stand";

void reportWalkKick(const motion::WalkKickStatus& k, motion::MotionStatus& status) {
  status.walkKickId = k.id;
  status.walkKickPending = k.pending;
  status.walkKicks = static_cast<std::uint32_t>(k.kicks);
  status.walkKickSeconds = static_cast<float>(k.seconds);
  status.walkKickPreStepSeconds = static_cast<float>(k.preStepSeconds);
  status.walkKickRefusal = k.refusal;
}
}  // namespace

const char* MotionEngine::modeName(Mode m) {
  switch (m) {
    case Mode::Pose:
      return "pose";
    case Mode::ToWalk:
      return "to_walk";
    case Mode::Walk:
      return "walk";
    case Mode::Kick:
      return "kick";
    case Mode::Fall:
      return "fall";
    case Mode::Lying:
      return "lying";
    case Mode::GetUp:
      return "getup";
    case Mode::Safe:
      return "safe";
  }
  return "?";
}

MotionEngine::MotionEngine() : Module(kName, kDescription) {}

void MotionEngine::init() {
  const Services* services = environment().services;
  robot_ = services != nullptr ? services->find<const RobotDescription>() : nullptr;
  if (robot_ == nullptr)
    throw std::runtime_error(
        "MotionEngine needs the robot model (a RobotDescription service, which RobotController and "
        "provideModels read from the 'robot' section of the run's configuration)");
  const RobotDescription& robot = *robot_;
  robot.pose(safePose_());  // fails now, with the known poses, if the safe pose does not exist
  const BodyTraits* body = services->find<const BodyTraits>();
  bodyWalksByVelocity_ = body != nullptr && body->walksByVelocity;
  Eigen::VectorXf maxSpeed(static_cast<Eigen::Index>(kJointCount));
  for (std::size_t i = 0; i < kJointCount; ++i)
    maxSpeed(static_cast<Eigen::Index>(i)) = robot.joints[i].maxSpeed;
  pose_.setSpeedLimits(std::move(maxSpeed));
  if (!robot.links.empty()) {
    motion::WalkParameters p = walkParameters_();
    p.cycleTime = toSeconds(robot.cycleTime);
    p.minFootSeparation = std::min(p.minFootSeparation, p.footSeparation);
    // Both kicks share the kick engine's ball model.
    motion::InWalkKickParameters inWalk = walkKickParameters_();
    const motion::KickParameters& kick = kickParameters_();
    inWalk.launch = kick.launch;
    inWalk.ballRadius = kick.ballRadius, inWalk.ballMass = kick.ballMass,
    inWalk.restitution = kick.restitution;
    walk_.emplace(kinematicModel(robot), p, joints::toAngles(robot.pose("stand")), inWalk);
    kick_.emplace(kinematicModel(robot), kick, walk_->standAngles());
  }
  fall_.emplace(robot, fallSettings_());
  walkTo_.emplace(walkToParameters_());
  const bool hasHead = !robot.links.empty() && kinematicModel(robot).headYawLink >= 0;
  if (hasHead) headMotion_.emplace(robot, head_(), standingHeight_());
}

void MotionEngine::play(const std::string& pose, double duration, const JointArray<float>& from) {
  pose_.start(from, joints::toVector(robot_->pose(pose)), duration, now());
  playing_ = pose;
}

void MotionEngine::playTo(const motion::JointAngles& target, const std::string& name, double duration,
                          const JointArray<float>& from) {
  pose_.start(from, joints::toVector(target), duration, now());
  playing_ = name;
}

void MotionEngine::integrateBodyWalk() {
  // The body has moved at the velocity commanded last cycle since then (Euler, with the heading at the
  // start of the interval, as modules/sim/KinematicRobot moves); its noise and slip are what the odometry
  // does not know.
  if (!bodyWalking_) return;
  const double dt = toSeconds(now() - bodyWalkSince_);
  bodyWalkSince_ = now();
  if (!(dt > 0.0)) return;
  Eigen::Vector3f& pose = bodyOdometry_.pose;
  const double theta = pose.z(), c = std::cos(theta), s = std::sin(theta);
  const Eigen::Vector3d& v = bodyMoving_;
  pose.x() += static_cast<float>(dt * (c * v.x() - s * v.y()));
  pose.y() += static_cast<float>(dt * (s * v.x() + c * v.y()));
  pose.z() = static_cast<float>(std::remainder(theta + dt * v.z(), 2.0 * M_PI));
  ++bodyOdometry_.steps;  // one a body cycle integrated: a kinematic body takes no steps
  odometry_.set(bodyOdometry_);
}

void MotionEngine::stopBodyWalking() {
  if (!bodyWalking_) return;
  integrateBodyWalk();
  bodyWalk_.set(Eigen::Vector3f::Zero());
  bodyWalking_ = false;
  bodyWalkVelocity_.setZero();
  bodyMoving_.setZero();
}

void MotionEngine::fallCycle(const Cycle& c) {
  switch (fall_->update(c.sensed, c.from, c.t)) {
    case FallMotion::Event::Falling:
      log().warn("falling ({}): protective fall", motion::fallDirectionName(fall_->status().direction));
      stopBodyWalking();
      if (walk_) walk_->reset(c.from);
      if (kick_) kick_->stop();
      playing_ = fall_->playing();
      break;
    case FallMotion::Event::GettingUp:
      log().info("lying ({}): get-up attempt {} ({})", motion::lyingSideName(fall_->status().lying),
                 fall_->attempts(), fall_->playing());
      playing_ = fall_->playing();
      break;
    case FallMotion::Event::CaughtItself:
      mode_ = Mode::Pose;  // back to standing
      play("stand", 1.0, c.from);
      break;
    case FallMotion::Event::GotUp:
      mode_ = Mode::Pose;
      play("stand", 0.3, c.from);  // the get-up ends in the stand pose
      break;
    case FallMotion::Event::None:
      break;
  }
  switch (fall_->phase()) {
    case FallMotion::Phase::Fall:
      mode_ = Mode::Fall;
      break;
    case FallMotion::Phase::Lying:
      mode_ = Mode::Lying;
      break;
    case FallMotion::Phase::GetUp:
      mode_ = Mode::GetUp;
      break;
    case FallMotion::Phase::None:
      break;
  }
}

Eigen::Vector3d MotionEngine::correctedGyro(const SensorFrame& sensed) const {
  return sensed.gyroscope.cast<double>() - gyroBias_.bias();
}

double MotionEngine::secondsSinceWalking() const {
  return walkedAt_ < 0 ? std::numeric_limits<double>::infinity() : toSeconds(now() - walkedAt_);
}

void MotionEngine::learnGyroBias(const SensorFrame& sensed) {
  // The gyro's bias, learnt while the robot stands still (the walk integrates the rate of turn): in a
  // finished pose, upright, not in the seconds after a walk (the body still rocks from its stop).
  const Eigen::Vector3d gyro = sensed.gyroscope.cast<double>();
  if (mode_ == Mode::Pose && gyro.allFinite() && gyro.norm() < 0.05 &&
      fall_->status().state == motion::FallState::Upright && pose_.progress(now()) >= 1.0 &&
      secondsSinceWalking() >= kStillAfterWalk) {
    gyroBias_.addStill(gyro, lastCycle_ > 0 ? std::min(toSeconds(now() - lastCycle_), 0.1) : 0.0);
  }
  lastCycle_ = now();
}

void MotionEngine::safeCycle(const Cycle& c) {
  stopBodyWalking();
  if (mode_ == Mode::Safe) return;
  if (kick_) kick_->stop();
  log().warn("watchdog tripped: taking the safe pose '{}'", safePose_());
  if (mode_ == Mode::Walk && walk_) walk_->reset(c.from);
  mode_ = Mode::Safe;
  play(safePose_(), safeDuration_(), c.from);
}

motion::Pose2D MotionEngine::odometryPose() const {
  const motion::Odometry* o = odometry_.get().get();
  return o != nullptr ? motion::Pose2D(o->pose.x(), o->pose.y(), o->pose.z()) : motion::Pose2D();
}

void MotionEngine::requestCycle(const Cycle& c, const motion::MotionRequest* req) {
  if (mode_ == Mode::Safe) mode_ = Mode::Pose;
  motion::MotionRequest walkingTo;  // only a request that walks to a pose is copied and rewritten
  if (req != nullptr && req->walkTo.active) {
    walkingTo = walkTo_->apply(*req, odometryPose());
    req = &walkingTo;
  } else {
    walkTo_->clear();
  }
  if (kickCycle(c, req)) return;
  walkCycle(c, req);
  // While the walk engine walks it holds its own stand; a body that walks by velocity takes the pose.
  if (mode_ != Mode::Pose || req == nullptr || req->pose == playing_) return;
  if (robot_->poses.count(req->pose) == 0) {
    if (rejected_ != req->pose) log().error("unknown pose '{}' requested; keeping '{}'", req->pose, playing_);
    rejected_ = req->pose;
  } else {
    play(req->pose, req->duration, c.from);
  }
}

void MotionEngine::bodyWalkCycle(const motion::MotionRequest* req) {
  if (req != nullptr && req->walk) {
    integrateBodyWalk();
    if (!bodyWalking_) {
      bodyWalkSince_ = now();
      odometry_.set(bodyOdometry_);  // where the walk starts from
    }
    bodyWalk_.set(req->walkVelocity);
    bodyWalkVelocity_ = req->walkVelocity;
    bodyWalking_ = true;
    // The body ignores a non-finite velocity (keeps the last one) and clamps the rest.
    const Eigen::Vector3d v = req->walkVelocity.cast<double>();
    const Eigen::Vector3d limit(bodyMaxVx_(), bodyMaxVy_(), bodyMaxVtheta_());
    if (v.allFinite()) bodyMoving_ = v.cwiseMax(-limit).cwiseMin(limit);
  } else {
    stopBodyWalking();
  }
}

void MotionEngine::walkCycle(const Cycle& c, const motion::MotionRequest* req) {
  if (bodyWalksByVelocity_) return bodyWalkCycle(req);
  if (!walk_) return;
  const bool wantWalk = req != nullptr && req->walk;
  if (mode_ == Mode::Pose && wantWalk) {
    mode_ = Mode::ToWalk;
    playTo(walk_->standAngles(), kWalkStand, toWalkDuration_(), c.from);
  }
  if (mode_ == Mode::ToWalk) {
    if (!wantWalk) {
      mode_ = Mode::Pose;
      return;
    }
    if (!pose_.done(now())) return;
    mode_ = Mode::Walk;
    walk_->reset(c.from);
  }
  if (mode_ == Mode::Walk) walkStep(c, wantWalk, req);
}

void MotionEngine::walkStep(const Cycle& c, bool wantWalk, const motion::MotionRequest* req) {
  motion::WalkInput in;
  in.walk = wantWalk;
  if (wantWalk) in.request = req->walkVelocity.cast<double>();
  if (req != nullptr && req->kick.kick && req->kick.inWalk) {
    in.kick.active = true;
    in.kick.id = req->kick.id;
    in.kick.ball = req->kick.ball.cast<double>();
    in.kick.target = req->kick.target.cast<double>();
    in.kick.foot = req->kick.foot;
  }
  in.gyro = correctedGyro(c.sensed);
  in.torsoAngle = c.sensed.torsoAngle.cast<double>();
  in.fsrLeft = footLoad(c.sensed.fsrLeft);
  in.fsrRight = footLoad(c.sensed.fsrRight);
  const motion::WalkOutput& out = walk_->cycle(in);
  odometry_.set(walk_->odometry());
  ActuatorFrame& cmd = command_.edit();
  for (std::size_t i = 0; i < kJointCount; ++i) {
    cmd.position[i] = static_cast<float>(out.q[i]);
    cmd.stiffness[i] = joints::isLegJoint(i) ? walkStiffness_() : armStiffness_();
  }
  cmd.stiffness[static_cast<std::size_t>(Joint::HeadYaw)] = stiffness_();
  cmd.stiffness[static_cast<std::size_t>(Joint::HeadPitch)] = stiffness_();
  if (out.state == motion::WalkState::Standing && !wantWalk) {
    // Stopped: hold the walk's stand as a pose, from which the next request starts.
    mode_ = Mode::Pose;
    playTo(walk_->standAngles(), kWalkStand, 0.05, cmd.position);
  }
}

// A kick owns the joints while it plays. A new kick id waits for the walk to stop and the walk's stand to
// be reached, then is started or refused (once: the id is answered either way).
bool MotionEngine::kickCycle(const Cycle& c, const motion::MotionRequest* req) {
  if (mode_ == Mode::Kick) {
    kickStep(c);
    return true;
  }
  if (req == nullptr || !req->kick.kick || req->kick.id == answeredKick_ || !kick_) {
    if (kick_) kick_->unsettle();  // no stand kick waits: a later one settles afresh
    return false;
  }
  if (bodyWalksByVelocity_) {
    answeredKick_ = req->kick.id;
    log().warn("kick {} refused: this body walks by velocity and has no kick", req->kick.id);
    return false;
  }
  if (req->kick.inWalk) {  // the walk kicks it (walkStep), if asked to walk
    if (!req->walk && walk_ && walk_->output().kick.id != req->kick.id) {
      walk_->refuseKick(req->kick.id, "an in-walk kick needs a request to walk with it");
      log().info("in-walk kick {} refused: the request does not walk", req->kick.id);
    }
    return false;
  }
  if (!kickReady(c, *req)) return true;
  answeredKick_ = req->kick.id;
  KickMotion::Check check;
  check.upright = fall_->status().state == motion::FallState::Upright;
  check.tilt = c.sensed.torsoAngle.cast<double>().norm();
  check.rotation = correctedGyro(c.sensed).norm();
  if (!kick_->start(req->kick, check)) {
    motion::MotionStatus s;
    kick_->report(s);
    log().info("kick {} refused: {}", req->kick.id, s.kickRefusal);
    return false;
  }
  mode_ = Mode::Kick;
  playing_ = "kick";
  lastKickCycle_ = kickStarted_ = now();
  kickStep(c);
  return true;
}

// Brings the robot to the walk's stand and lets it settle there: true once it is still.
bool MotionEngine::kickReady(const Cycle& c, const motion::MotionRequest& req) {
  if (mode_ == Mode::Walk) {
    walkStep(c, false, &req);  // stops, then holds the stand as a pose
    return false;
  }
  if (mode_ == Mode::ToWalk) mode_ = Mode::Pose;
  if (playing_ != kWalkStand) {
    kick_->unsettle();
    playTo(walk_->standAngles(), kWalkStand, toWalkDuration_(), c.from);
    return false;
  }
  if (!pose_.done(now())) {
    kick_->unsettle();
    return false;
  }
  return kick_->settled(correctedGyro(c.sensed).norm(), c.t, secondsSinceWalking() < kStillAfterWalk);
}

void MotionEngine::kickStep(const Cycle&) {
  const double dt = std::min(toSeconds(now() - lastKickCycle_), 0.1);
  lastKickCycle_ = now();
  const motion::JointAngles q = kick_->cycle(dt);
  ActuatorFrame& cmd = command_.edit();
  for (std::size_t i = 0; i < kJointCount; ++i) {
    cmd.position[i] = static_cast<float>(q[i]);
    cmd.stiffness[i] = joints::isLegJoint(i) ? walkStiffness_() : armStiffness_();
  }
  if (!kick_->active()) {
    kick_->finished(toSeconds(now() - kickStarted_));
    mode_ = Mode::Pose;
    playTo(walk_->standAngles(), kWalkStand, 0.05, cmd.position);
  }
}

void MotionEngine::writePose() {
  if (!(mode_ == Mode::Pose || mode_ == Mode::ToWalk || mode_ == Mode::Safe) || !pose_.planned()) return;
  ActuatorFrame& cmd = command_.edit();
  const Eigen::VectorXf q = pose_.at(now());
  // Once in the safe pose the joints soften: a robot left alone by a stalled thread waits soft, so a push
  // or a fall meets no stiff joints (the NAO's own rest does the same).
  const bool resting = mode_ == Mode::Safe && pose_.progress(now()) >= 1.0;
  for (std::size_t i = 0; i < kJointCount; ++i) {
    cmd.position[i] = q(static_cast<Eigen::Index>(i));
    cmd.stiffness[i] = resting                                          ? static_cast<float>(safeStiffness_())
                       : mode_ == Mode::ToWalk && joints::isLegJoint(i) ? walkStiffness_()
                                                                        : stiffness_();
  }
}

void MotionEngine::writeStatus(double t) {
  motion::MotionStatus status;
  status.mode = modeName(mode_);
  status.pose = playing_;
  if (mode_ == Mode::Fall || mode_ == Mode::GetUp)
    status.progress = static_cast<float>(fall_->progress(t));
  else if (mode_ == Mode::Walk)
    status.progress = static_cast<float>(walk_->output().phase);
  else if (mode_ == Mode::Kick)
    status.progress = static_cast<float>(kick_->progress());
  else if (pose_.planned())
    status.progress = static_cast<float>(pose_.progress(now()));
  status.safeStance = mode_ == Mode::Safe;
  status.walking = mode_ == Mode::Walk || bodyWalking_;
  if (mode_ == Mode::Walk) {
    status.walkVelocity = walk_->output().speed.cast<float>();
    status.leftSupport = walk_->output().leftSupport;
  } else {
    status.walkVelocity = bodyWalkVelocity_;
  }
  status.falls = fall_->falls();
  status.fallState = motion::fallStateName(fall_->status().state);
  if (kick_) kick_->report(status);
  if (walk_) reportWalkKick(walk_->output().kick, status);
  walkTo_->report(status, !status.walking);
  status_.set(status);
}

void MotionEngine::cycle() {
  const SensorFrame* sensed = sensors_().get();
  if (sensed == nullptr) return;
  // Continue from what was last commanded, so a new request never makes the joints jump.
  const ActuatorFrame* last = command_.get().get();
  const Cycle c{*sensed, last != nullptr ? last->position : sensed->position, toSeconds(now())};

  fallCycle(c);
  learnGyroBias(*sensed);
  const WatchdogStatus* dog = watchdog_().get();
  if (fall_->busy()) {
    // The fall engine owns the joints (lying holds the last protective command).
    if (fall_->started()) fall_->command(c.t, command_.edit());
  } else if (dog != nullptr && dog->stalled) {
    safeCycle(c);
  } else {
    requestCycle(c, request_().get());
  }
  if (mode_ == Mode::Walk) walkedAt_ = now();
  writePose();
  const bool bodyBusy = fall_->busy() || mode_ == Mode::Safe || mode_ == Mode::Fall || mode_ == Mode::Lying ||
                        mode_ == Mode::GetUp;
  headCycle(c, request_().get(), bodyBusy);
  writeStatus(c.t);
}

void MotionEngine::headCycle(const Cycle& c, const motion::MotionRequest* req, bool bodyBusy) {
  const Time last = lastHeadCycle_;
  lastHeadCycle_ = now();
  if (!headMotion_) return;
  const ActuatorFrame* written = command_.get().get();
  if (bodyBusy || written == nullptr) return headMotion_->release();
  motion::HeadRequest wanted;
  if (req != nullptr && req->head.mode != motion::HeadRequest::Mode::Auto) {
    wanted = req->head;
  } else if (const motion::HeadRequest* standing = headRequest_().get()) {
    wanted = *standing;
  }
  if (wanted.mode == motion::HeadRequest::Mode::Auto && !headMotion_->active()) return;  // today's head
  const double dt = last > 0 ? std::min(toSeconds(now() - last), 0.1) : toSeconds(robot_->cycleTime);
  headMotion_->apply(wanted, c.sensed, c.from, dt, command_.edit());
}

}  // namespace splkit
