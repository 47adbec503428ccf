#include "modules/motion/FallMotion.h"

#include <stdexcept>

#include "modules/motion/SensorInputs.h"

namespace splkit {

FallMotion::FallMotion(const RobotDescription& robot, const FallSettings& settings)
    : robot_(robot), settings_(settings) {
  for (std::size_t i = 0; i < kJointCount; ++i)
    maxSpeed_[i] = robot.joints[i].maxSpeed;
  for (const char* name : {"fall_front", "fall_back", "getup_front", "getup_back"})
    if (settings_.protection && robot.motions.count(name) == 0)
      throw std::runtime_error(std::string("MotionEngine: fall.protection needs the motion '") + name +
                               "' in the robot description");
}

void FallMotion::play(const char* name, const JointArray<float>& from, double t) {
  sequence_.start(robot_.motions.at(name), from, maxSpeed_, t);
}

// On a side the robot first rolls onto its back (getup_side, where the robot has one), and the next
// attempt gets up from there.
const char* FallMotion::getUpFor(motion::LyingSide side) const {
  if (side == motion::LyingSide::Back) return "getup_back";
  if (side == motion::LyingSide::Side && robot_.motions.count("getup_side") != 0) return "getup_side";
  return "getup_front";
}

FallMotion::Event FallMotion::startFalling(const motion::FallStatus& fall, const JointArray<float>& from,
                                           double t) {
  ++falls_;
  phase_ = Phase::Fall;
  play(fall.direction == motion::FallDirection::Back ? "fall_back" : "fall_front", from, t);
  attempts_ = 0;
  return Event::Falling;
}

FallMotion::Event FallMotion::update(const SensorFrame& sensed, const JointArray<float>& from, double t) {
  const motion::FallStatus& fall = detector_.update(fallInput(sensed, t));
  if (!settings_.protection) return Event::None;
  if (phase_ == Phase::None) {
    return fall.state == motion::FallState::Falling ? startFalling(fall, from, t) : Event::None;
  }
  if (phase_ == Phase::Fall) {
    if (fall.state == motion::FallState::Lying) {
      phase_ = Phase::Lying;
      lyingSince_ = t;
    } else if (fall.state == motion::FallState::Upright && sequence_.done(t)) {
      phase_ = Phase::None;
      return Event::CaughtItself;
    }
  } else if (phase_ == Phase::Lying) {
    if (t - lyingSince_ >= settings_.getUpDelay && attempts_ < settings_.getUpAttempts) {
      ++attempts_;
      phase_ = Phase::GetUp;
      play(getUpFor(fall.lying), from, t);
      return Event::GettingUp;
    }
  } else if (sequence_.done(t)) {
    if (fall.state == motion::FallState::Lying) {
      phase_ = Phase::Lying;  // it did not work: lie still, then try again
      lyingSince_ = t;
    } else {
      phase_ = Phase::None;
      return Event::GotUp;
    }
  }
  return Event::None;
}

void FallMotion::command(double t, ActuatorFrame& out) const {
  const motion::JointCommand c = sequence_.at(t);
  out.position = c.position;
  out.stiffness = c.stiffness;
}

}  // namespace splkit
