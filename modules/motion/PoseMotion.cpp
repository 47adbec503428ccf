#include "modules/motion/PoseMotion.h"

#include "framework/Logging.h"

namespace splkit {

namespace {
Eigen::VectorXf toVector(const JointArray<float>& a) {
  return Eigen::Map<const Eigen::VectorXf>(a.data(), static_cast<Eigen::Index>(a.size()));
}
}  // namespace

PoseMotion::PoseMotion()
    : Module("PoseMotion", "Plays named key poses within joint speed limits; safe stance on watchdog") {}

void PoseMotion::init() {
  const Config* config = environment().config;
  if (config == nullptr)
    throw std::runtime_error("PoseMotion needs the robot description in the run's configuration");
  robot_ = RobotDescription::fromConfig(config->root()["robot"]);
  robot_.pose(safePose_());  // fails now, with the known poses, if the safe pose does not exist
  maxSpeed_.resize(static_cast<Eigen::Index>(kJointCount));
  for (std::size_t i = 0; i < kJointCount; ++i)
    maxSpeed_(static_cast<Eigen::Index>(i)) = robot_.joints[i].maxSpeed;
}

void PoseMotion::play(const std::string& pose, double duration, const JointArray<float>& from) {
  move_.plan(toVector(from), toVector(robot_.pose(pose)), duration, maxSpeed_);
  pose_ = pose;
  moveStart_ = now();
}

void PoseMotion::stopWalking() {
  if (!isWalking_) return;
  if (Body* body = environment().body) body->walkVelocity(Eigen::Vector3f::Zero());
  isWalking_ = false;
  walking_.setZero();
}

void PoseMotion::cycle() {
  const SensorFrame* sensed = sensors_().get();
  if (sensed == nullptr) return;
  // Continue from what was last commanded, so a new request never makes the joints jump.
  const ActuatorFrame* last = command_.get().get();
  const JointArray<float>& from = last != nullptr ? last->position : sensed->position;

  const WatchdogStatus* dog = watchdog_().get();
  if (dog != nullptr && dog->stalled) {
    stopWalking();
    if (!safe_) {
      log().warn("watchdog tripped: taking the safe pose '{}'", safePose_());
      safe_ = true;
      play(safePose_(), safeDuration_(), from);
    }
  } else {
    safe_ = false;
    const motion::MotionRequest* req = request_().get();
    Body* body = environment().body;
    if (req != nullptr && req->walk && body != nullptr && body->walksByVelocity()) {
      body->walkVelocity(req->walkVelocity);
      walking_ = req->walkVelocity;
      isWalking_ = true;
    } else {
      stopWalking();
    }
    if (req != nullptr && req->walk && (body == nullptr || !body->walksByVelocity()) && !walkRefused_) {
      log().warn("walk requested, but this body walks only by its joints and there is no walk engine yet");
      walkRefused_ = true;
    }
    if (req != nullptr && req->pose != pose_) {
      if (robot_.poses.count(req->pose) == 0) {
        if (rejected_ != req->pose)
          log().error("unknown pose '{}' requested; keeping '{}'", req->pose, pose_);
        rejected_ = req->pose;
      } else {
        play(req->pose, req->duration, from);
      }
    }
  }
  if (!move_.planned()) return;
  const double elapsed = toSeconds(now() - moveStart_);
  ActuatorFrame& cmd = command_.edit();
  const Eigen::VectorXf q = move_.at(elapsed);
  for (std::size_t i = 0; i < kJointCount; ++i) {
    cmd.position[i] = q(static_cast<Eigen::Index>(i));
    cmd.stiffness[i] = stiffness_();
  }
  status_.set({pose_, static_cast<float>(move_.progress(elapsed)), safe_, isWalking_, walking_});
}

}  // namespace splkit
