#include "modules/motion/MotionEngine.h"

#include <algorithm>
#include <cmath>

#include "framework/Logging.h"
#include "modules/motion/SensorInputs.h"
#include "modules/robot/KinematicModel.h"

namespace splkit {

namespace {
Eigen::VectorXf toVector(const JointArray<float>& a) {
  return Eigen::Map<const Eigen::VectorXf>(a.data(), static_cast<Eigen::Index>(a.size()));
}
Eigen::VectorXf toVector(const motion::JointAngles& a) {
  Eigen::VectorXf v(static_cast<Eigen::Index>(a.size()));
  for (std::size_t i = 0; i < a.size(); ++i)
    v(static_cast<Eigen::Index>(i)) = static_cast<float>(a[i]);
  return v;
}
motion::JointAngles toAngles(const JointArray<float>& a) {
  motion::JointAngles q{};
  for (std::size_t i = 0; i < a.size(); ++i)
    q[i] = a[i];
  return q;
}
bool isLegJoint(std::size_t j) {
  return j >= static_cast<std::size_t>(Joint::LHipYawPitch) &&
         j <= static_cast<std::size_t>(Joint::RAnkleRoll);
}
constexpr const char* kWalkStand = "walk_stand";
}  // namespace

const char* MotionEngine::modeName(Mode m) {
  switch (m) {
    case Mode::Pose:
      return "pose";
    case Mode::ToWalk:
      return "to_walk";
    case Mode::Walk:
      return "walk";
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
  const Config* config = environment().config;
  if (config == nullptr)
    throw std::runtime_error("MotionEngine needs the robot description in the run's configuration");
  robot_ = RobotDescription::fromConfig(config->root()["robot"]);
  robot_.pose(safePose_());  // fails now, with the known poses, if the safe pose does not exist
  maxSpeed_.resize(static_cast<Eigen::Index>(kJointCount));
  for (std::size_t i = 0; i < kJointCount; ++i) {
    maxSpeed_(static_cast<Eigen::Index>(i)) = robot_.joints[i].maxSpeed;
    maxSpeedArray_[i] = robot_.joints[i].maxSpeed;
  }
  if (!robot_.links.empty()) {
    model_ = kinematicModel(robot_);
    motion::WalkParameters p;
    p.cycleTime = toSeconds(robot_.cycleTime);
    p.stepDuration = stepDuration_();
    p.stepHeight = stepHeight_();
    p.maxForward = maxForward_();
    p.maxBackward = maxBackward_();
    p.maxSideways = maxSideways_();
    p.maxTurn = maxTurn_();
    p.maxAcceleration = maxAcceleration_();
    p.zmpFraction = zmpFraction_();
    p.comOffsetX = comOffsetX_();
    p.torsoPitch = torsoPitch_();
    p.gyroPitchGain = gyroPitchGain_();
    p.gyroRollGain = gyroRollGain_();
    p.footSeparation = footSeparation_();
    p.minFootSeparation = std::min(p.minFootSeparation, p.footSeparation);
    walk_.emplace(model_, p, toAngles(robot_.pose("stand")));
  }
  for (const char* name : {"fall_front", "fall_back", "getup_front", "getup_back"})
    if (fallProtection_() && robot_.motions.count(name) == 0)
      throw std::runtime_error(std::string("MotionEngine: fall_protection needs the motion '") + name +
                               "' in the robot description");
}

void MotionEngine::play(const std::string& pose, double duration, const JointArray<float>& from) {
  move_.plan(toVector(from), toVector(robot_.pose(pose)), duration, maxSpeed_);
  pose_ = pose;
  moveStart_ = now();
}

void MotionEngine::playTo(const motion::JointAngles& target, const std::string& name, double duration,
                          const JointArray<float>& from) {
  move_.plan(toVector(from), toVector(target), duration, maxSpeed_);
  pose_ = name;
  moveStart_ = now();
}

bool MotionEngine::playSequence(const std::string& name, const JointArray<float>& from, double t) {
  const auto it = robot_.motions.find(name);
  if (it == robot_.motions.end()) return false;
  sequence_.start(it->second, from, maxSpeedArray_, t);
  pose_ = name;
  return true;
}

void MotionEngine::stopBodyWalking() {
  if (!bodyWalking_) return;
  if (Body* body = environment().body) body->walkVelocity(Eigen::Vector3f::Zero());
  bodyWalking_ = false;
  bodyWalk_.setZero();
}

void MotionEngine::writeOdometry(const motion::Pose2D& enginePose) {
  // The engine restarts its frame when it is reset; the module keeps the sum.
  odometryPose_ = odometryPose_ * (lastEnginePose_.inverse() * enginePose);
  lastEnginePose_ = enginePose;
  odometry_.set({Eigen::Vector3f(static_cast<float>(odometryPose_.x), static_cast<float>(odometryPose_.y),
                                 static_cast<float>(odometryPose_.theta)),
                 steps_});
}

void MotionEngine::fallCycle(const SensorFrame& sensed, const JointArray<float>& from, double t) {
  const motion::FallStatus& fall = fall_.update(fallInput(sensed, t));
  if (!fallProtection_()) return;

  const bool busy = mode_ == Mode::Fall || mode_ == Mode::Lying || mode_ == Mode::GetUp;
  if (!busy && fall.state == motion::FallState::Falling) {
    ++falls_;
    const bool back = fall.direction == motion::FallDirection::Back;
    log().warn("falling ({}): protective fall", motion::fallDirectionName(fall.direction));
    mode_ = Mode::Fall;
    stopBodyWalking();
    if (walk_) walk_->reset(toAngles(from));
    lastEnginePose_ = walk_ ? walk_->output().odometry : motion::Pose2D();
    playSequence(back ? "fall_back" : "fall_front", from, t);
    attempts_ = 0;
    return;
  }
  if (mode_ == Mode::Fall) {
    if (fall.state == motion::FallState::Lying) {
      mode_ = Mode::Lying;
      lyingSince_ = t;
    } else if (fall.state == motion::FallState::Upright && sequence_.done(t)) {
      mode_ = Mode::Pose;  // caught itself: back to standing
      play("stand", 1.0, from);
    }
  } else if (mode_ == Mode::Lying) {
    if (t - lyingSince_ >= getUpDelay_() && attempts_ < getUpAttempts_()) {
      const bool back = fall.lying == motion::LyingSide::Back;
      ++attempts_;
      log().info("lying on the {}: get-up attempt {}", back ? "back" : "front", attempts_);
      mode_ = Mode::GetUp;
      playSequence(back ? "getup_back" : "getup_front", from, t);
    }
  } else if (mode_ == Mode::GetUp && sequence_.done(t)) {
    if (fall.state == motion::FallState::Lying) {
      mode_ = Mode::Lying;  // it did not work: lie still, then try again
      lyingSince_ = t;
    } else {
      mode_ = Mode::Pose;
      play("stand", 0.3, from);  // the get-up ends in the stand pose
    }
  }
}

void MotionEngine::walkCycle(const SensorFrame& sensed, const motion::MotionRequest* req,
                             const JointArray<float>& from) {
  Body* body = environment().body;
  const bool wantWalk = req != nullptr && req->walk;
  if (body != nullptr && body->walksByVelocity()) {
    if (wantWalk) {
      body->walkVelocity(req->walkVelocity);
      bodyWalk_ = req->walkVelocity;
      bodyWalking_ = true;
    } else {
      stopBodyWalking();
    }
    return;
  }
  if (!walk_) return;
  if (mode_ == Mode::Pose && wantWalk) {
    mode_ = Mode::ToWalk;
    playTo(walk_->standAngles(), kWalkStand, toWalkDuration_(), from);
  }
  if (mode_ == Mode::ToWalk) {
    if (!wantWalk) {
      mode_ = Mode::Pose;
      return;
    }
    if (move_.progress(toSeconds(now() - moveStart_)) < 1.0) return;
    mode_ = Mode::Walk;
    walk_->reset(toAngles(from));
    lastEnginePose_ = walk_->output().odometry;
  }
  if (mode_ != Mode::Walk) return;
  motion::WalkInput in;
  in.walk = wantWalk;
  if (wantWalk) in.request = req->walkVelocity.cast<double>();
  in.gyro = sensed.gyroscope.cast<double>() - gyroBias_;
  in.torsoAngle = sensed.torsoAngle.cast<double>();
  in.fsrLeft = footLoad(sensed.fsrLeft);
  in.fsrRight = footLoad(sensed.fsrRight);
  const int before = walk_->output().steps;
  const motion::WalkOutput& out = walk_->cycle(in);
  steps_ += static_cast<std::uint64_t>(std::max(0, out.steps - before));
  writeOdometry(out.odometry);
  ActuatorFrame& cmd = command_.edit();
  for (std::size_t i = 0; i < kJointCount; ++i) {
    cmd.position[i] = static_cast<float>(out.q[i]);
    cmd.stiffness[i] = isLegJoint(i) ? walkStiffness_() : armStiffness_();
  }
  cmd.stiffness[static_cast<std::size_t>(Joint::HeadYaw)] = stiffness_();
  cmd.stiffness[static_cast<std::size_t>(Joint::HeadPitch)] = stiffness_();
  if (out.state == motion::WalkState::Standing && !wantWalk) {
    // Stopped: hold the walk's stand as a pose, from which the next request starts.
    mode_ = Mode::Pose;
    playTo(walk_->standAngles(), kWalkStand, 0.05, cmd.position);
  }
}

void MotionEngine::cycle() {
  const SensorFrame* sensed = sensors_().get();
  if (sensed == nullptr) return;
  // Continue from what was last commanded, so a new request never makes the joints jump.
  const ActuatorFrame* last = command_.get().get();
  const JointArray<float> from = last != nullptr ? last->position : sensed->position;
  const double t = toSeconds(now());

  fallCycle(*sensed, from, t);
  // The gyro's bias, learnt while the robot stands still (the walk integrates the rate of turn).
  const Eigen::Vector3d gyro = sensed->gyroscope.cast<double>();
  if (mode_ == Mode::Pose && gyro.allFinite() && gyro.norm() < 0.05 &&
      fall_.state() == motion::FallState::Upright && move_.progress(toSeconds(now() - moveStart_)) >= 1.0) {
    const double dt = lastCycle_ > 0 ? std::min(toSeconds(now() - lastCycle_), 0.1) : 0.0;
    gyroBias_ += (dt / 2.0) * (gyro - gyroBias_);
  }
  lastCycle_ = now();
  const bool fallen = mode_ == Mode::Fall || mode_ == Mode::Lying || mode_ == Mode::GetUp;
  const WatchdogStatus* dog = watchdog_().get();
  const motion::MotionRequest* req = request_().get();
  if (fallen) {
    // The fall motions own the joints (Lying holds the last protective command).
    if (sequence_.started()) {
      const motion::JointCommand c = sequence_.at(t);
      ActuatorFrame& cmd = command_.edit();
      cmd.position = c.position;
      cmd.stiffness = c.stiffness;
    }
  } else if (dog != nullptr && dog->stalled) {
    stopBodyWalking();
    if (mode_ != Mode::Safe) {
      log().warn("watchdog tripped: taking the safe pose '{}'", safePose_());
      if (mode_ == Mode::Walk && walk_) walk_->reset(toAngles(from));
      mode_ = Mode::Safe;
      play(safePose_(), safeDuration_(), from);
    }
  } else {
    if (mode_ == Mode::Safe) mode_ = Mode::Pose;
    walkCycle(*sensed, req, from);
    if (mode_ == Mode::Pose && req != nullptr && req->pose != pose_ &&
        !(req->walk && environment().body != nullptr && !environment().body->walksByVelocity())) {
      if (robot_.poses.count(req->pose) == 0) {
        if (rejected_ != req->pose)
          log().error("unknown pose '{}' requested; keeping '{}'", req->pose, pose_);
        rejected_ = req->pose;
      } else {
        play(req->pose, req->duration, from);
      }
    }
  }
  if ((mode_ == Mode::Pose || mode_ == Mode::ToWalk || mode_ == Mode::Safe) && move_.planned()) {
    const double elapsed = toSeconds(now() - moveStart_);
    ActuatorFrame& cmd = command_.edit();
    const Eigen::VectorXf q = move_.at(elapsed);
    for (std::size_t i = 0; i < kJointCount; ++i) {
      cmd.position[i] = q(static_cast<Eigen::Index>(i));
      cmd.stiffness[i] = mode_ == Mode::ToWalk && isLegJoint(i) ? walkStiffness_() : stiffness_();
    }
  }
  motion::MotionStatus status;
  status.mode = modeName(mode_);
  status.pose = pose_;
  if (mode_ == Mode::Fall || mode_ == Mode::GetUp)
    status.progress = static_cast<float>(sequence_.progress(t));
  else if (mode_ == Mode::Walk)
    status.progress = static_cast<float>(walk_->output().phase);
  else if (move_.planned())
    status.progress = static_cast<float>(move_.progress(toSeconds(now() - moveStart_)));
  status.safeStance = mode_ == Mode::Safe;
  status.walking = mode_ == Mode::Walk || bodyWalking_;
  if (mode_ == Mode::Walk) {
    status.walkVelocity = walk_->output().speed.cast<float>();
    status.leftSupport = walk_->output().leftSupport;
  } else {
    status.walkVelocity = bodyWalk_;
  }
  status.falls = falls_;
  status.fallState = motion::fallStateName(fall_.state());
  status_.set(status);
}

}  // namespace splkit
