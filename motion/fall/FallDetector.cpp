#include "motion/fall/FallDetector.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace splkit::motion {

const char* fallStateName(FallState s) {
  switch (s) {
    case FallState::Upright:
      return "upright";
    case FallState::Unstable:
      return "unstable";
    case FallState::Falling:
      return "falling";
    case FallState::Lying:
      return "lying";
    case FallState::Recovering:
      return "recovering";
  }
  return "?";
}

const char* fallDirectionName(FallDirection d) {
  switch (d) {
    case FallDirection::None:
      return "none";
    case FallDirection::Front:
      return "front";
    case FallDirection::Back:
      return "back";
    case FallDirection::Left:
      return "left";
    case FallDirection::Right:
      return "right";
  }
  return "?";
}

const char* lyingSideName(LyingSide s) {
  switch (s) {
    case LyingSide::None:
      return "none";
    case LyingSide::Front:
      return "front";
    case LyingSide::Back:
      return "back";
    case LyingSide::Side:
      return "side";
  }
  return "?";
}

void FallDetectorParams::validate() const {
  auto positive = [](double v, const char* name) {
    if (!(std::isfinite(v) && v > 0.0))
      throw std::invalid_argument(std::string("FallDetectorParams.") + name + " must be finite and > 0");
  };
  auto nonNegative = [](double v, const char* name) {
    if (!(std::isfinite(v) && v >= 0.0))
      throw std::invalid_argument(std::string("FallDetectorParams.") + name + " must be finite and >= 0");
  };
  auto angle = [&](double v, const char* name) {
    positive(v, name);
    if (v >= M_PI) throw std::invalid_argument(std::string("FallDetectorParams.") + name + " must be < pi");
  };
  angle(unstableAngle, "unstableAngle");
  positive(unstableRate, "unstableRate");
  angle(uprightAngle, "uprightAngle");
  positive(uprightRate, "uprightRate");
  nonNegative(uprightTime, "uprightTime");
  angle(fallingAngle, "fallingAngle");
  nonNegative(minFallingRate, "minFallingRate");
  angle(criticalAngle, "criticalAngle");
  nonNegative(predictionHorizon, "predictionHorizon");
  angle(fallenAngle, "fallenAngle");
  positive(restGyro, "restGyro");
  positive(restAccel, "restAccel");
  nonNegative(restTime, "restTime");
  angle(lyingTilt, "lyingTilt");
  nonNegative(lyingHysteresis, "lyingHysteresis");
  nonNegative(minStandingLoad, "minStandingLoad");
  positive(gravity, "gravity");
  nonNegative(accelFilterTime, "accelFilterTime");
  if (confirmSamples < 1) throw std::invalid_argument("FallDetectorParams.confirmSamples must be >= 1");
  // The hysteresis bands must not be empty, or noise at one threshold would flip the state.
  if (!(uprightAngle < unstableAngle))
    throw std::invalid_argument("FallDetectorParams.uprightAngle must be below unstableAngle");
  if (!(uprightRate < unstableRate))
    throw std::invalid_argument("FallDetectorParams.uprightRate must be below unstableRate");
  if (!(fallingAngle <= criticalAngle))
    throw std::invalid_argument("FallDetectorParams.fallingAngle must not exceed criticalAngle");
  if (!(fallingAngle <= fallenAngle))
    throw std::invalid_argument("FallDetectorParams.fallingAngle must not exceed fallenAngle");
  if (!(lyingHysteresis < lyingTilt - uprightAngle))
    throw std::invalid_argument("FallDetectorParams.lyingHysteresis must leave lyingTilt above uprightAngle");
}

FallDetector::FallDetector(const FallDetectorParams& params) : params_(params) {
  params_.validate();
}

void FallDetector::reset() {
  status_ = FallStatus{};
  started_ = false;
  restSince_ = calmSince_ = -1.0;
  pendingCount_ = 0;
  pending_ = FallState::Upright;
}

void FallDetector::enter(FallState s, double t) {
  status_.state = s;
  status_.since = t;
  pendingCount_ = 0;
  calmSince_ = -1.0;
  if (s == FallState::Upright) status_.direction = FallDirection::None;
  if (s != FallState::Lying && s != FallState::Recovering) status_.lying = LyingSide::None;
}

bool FallDetector::confirm(bool condition, FallState target) {
  if (!condition) {
    if (pending_ == target) pendingCount_ = 0;
    return false;
  }
  if (pending_ != target) {
    pending_ = target;
    pendingCount_ = 0;
  }
  return ++pendingCount_ >= params_.confirmSamples;
}

double FallDetector::gravityTilt() const {
  const double n = accel_.norm();
  if (n < 1e-6) return 0.0;
  return std::acos(std::clamp(accel_.z() / n, -1.0, 1.0));
}

LyingSide FallDetector::lyingSideFromGravity() const {
  // At rest the accelerometer points up: on the belly the torso's x axis points down, so "up" is -x.
  const double ax = accel_.x(), ay = accel_.y();
  if (std::abs(ay) > std::abs(ax)) return LyingSide::Side;
  return ax < 0.0 ? LyingSide::Front : LyingSide::Back;
}

// What one sample says about the torso's motion.
struct FallDetector::Motion {
  double tilt = 0.0;          // rad from upright
  Eigen::Vector2d lean;       // the torso's z axis in the ground plane (forward, right)
  Eigen::Vector2d rate;       // tilt rates (forward, right)
  double tiltRate = 0.0;      // how fast the tilt grows
  Eigen::Vector2d predicted;  // lean direction times tilt, predictionHorizon ahead
  double load = 0.0;          // kg on both feet
};

const FallStatus& FallDetector::update(const FallInput& in) {
  // Non-finite samples are dropped before they touch any state (see the header).
  if (!std::isfinite(in.time) || !in.torsoAngle.allFinite() || !in.gyro.allFinite() ||
      !in.accelerometer.allFinite() || !std::isfinite(in.leftFootLoad) || !std::isfinite(in.rightFootLoad)) {
    return status_;
  }
  if (started_ && !(in.time > lastTime_)) return status_;
  const double t = in.time;
  filterAccelerometer(in);
  const Motion m = measure(in);
  status_.tilt = m.tilt;
  const bool rested = updateRest(in, t);
  const bool calmLongEnough = updateCalm(m, t);
  switch (status_.state) {
    case FallState::Upright:
    case FallState::Unstable:
      fromUprightOrUnstable(m, t, calmLongEnough);
      break;
    case FallState::Falling:
      fromFalling(t, rested);
      break;
    case FallState::Lying:
      fromLying(m, t, rested, calmLongEnough);
      break;
    case FallState::Recovering:
      fromRecovering(t, rested, calmLongEnough);
      break;
  }
  return status_;
}

void FallDetector::filterAccelerometer(const FallInput& in) {
  const double t = in.time;
  const double dt = started_ ? t - lastTime_ : 0.0;
  if (!started_) {
    accel_ = in.accelerometer;
    status_.since = t;
    started_ = true;
  } else {
    const double a = params_.accelFilterTime > 0.0 ? dt / (params_.accelFilterTime + dt) : 1.0;
    accel_ += a * (in.accelerometer - accel_);
  }
  lastTime_ = t;
}

FallDetector::Motion FallDetector::measure(const FallInput& in) const {
  Motion m;
  const double roll = in.torsoAngle.x(), pitch = in.torsoAngle.y();
  // The torso's z axis in the ground plane: how far it leans forward and to the right.
  m.lean = Eigen::Vector2d(std::cos(roll) * std::sin(pitch), std::sin(roll));
  m.tilt = std::acos(std::clamp(std::cos(roll) * std::cos(pitch), -1.0, 1.0));
  // A positive pitch rate tips the torso forward, a positive roll rate to the right.
  m.rate = Eigen::Vector2d(in.gyro.y(), in.gyro.x());
  const double leanNorm = m.lean.norm();
  const Eigen::Vector2d leanDir =
      leanNorm > 1e-6 ? Eigen::Vector2d(m.lean / leanNorm) : Eigen::Vector2d::Zero();
  m.tiltRate = leanNorm > 1e-6 ? leanDir.dot(m.rate) : m.rate.norm();
  m.predicted = m.tilt * leanDir + params_.predictionHorizon * m.rate;
  m.load = in.leftFootLoad + in.rightFootLoad;
  return m;
}

// At rest (gyro and |accelerometer| - g small) for restTime.
bool FallDetector::updateRest(const FallInput& in, double t) {
  const bool resting = in.gyro.norm() < params_.restGyro &&
                       std::abs(in.accelerometer.norm() - params_.gravity) < params_.restAccel;
  if (!resting) {
    restSince_ = -1.0;
  } else if (restSince_ < 0.0) {
    restSince_ = t;
  }
  return restSince_ >= 0.0 && t - restSince_ >= params_.restTime;
}

// Upright and calm (and, after lying, standing on the feet) for uprightTime.
bool FallDetector::updateCalm(const Motion& m, double t) {
  const FallState s = status_.state;
  const bool afterLying = s == FallState::Lying || s == FallState::Recovering;
  const bool calm = m.tilt < params_.uprightAngle && m.rate.norm() < params_.uprightRate &&
                    (!afterLying || m.load >= params_.minStandingLoad);
  if (!calm) {
    calmSince_ = -1.0;
  } else if (calmSince_ < 0.0) {
    calmSince_ = t;
  }
  return calmSince_ >= 0.0 && t - calmSince_ >= params_.uprightTime;
}

void FallDetector::fromUprightOrUnstable(const Motion& m, double t, bool calmLongEnough) {
  const FallState s = status_.state;
  const bool falling = (m.tilt > params_.fallingAngle && m.tiltRate > params_.minFallingRate &&
                        m.predicted.norm() > params_.criticalAngle) ||
                       m.tilt > params_.fallenAngle;
  if (confirm(falling, FallState::Falling)) {
    const Eigen::Vector2d d = m.predicted.norm() > 1e-9 ? m.predicted : m.lean;
    status_.direction = std::abs(d.x()) >= std::abs(d.y())
                            ? (d.x() > 0.0 ? FallDirection::Front : FallDirection::Back)
                            : (d.y() > 0.0 ? FallDirection::Right : FallDirection::Left);
    status_.detectedAt = t;
    enter(FallState::Falling, t);
    restSince_ = -1.0;  // the rest that ends a fall must come after it
  } else if (s == FallState::Upright) {
    const bool shaky = m.tilt > params_.unstableAngle || m.rate.norm() > params_.unstableRate;
    if (!falling && confirm(shaky, FallState::Unstable)) enter(FallState::Unstable, t);
  } else if (calmLongEnough) {
    enter(FallState::Upright, t);
  }
}

void FallDetector::fromFalling(double t, bool rested) {
  if (!rested) return;
  if (gravityTilt() > params_.lyingTilt) {
    const LyingSide side = lyingSideFromGravity();
    enter(FallState::Lying, t);
    status_.lying = side;
  } else {
    enter(FallState::Unstable, t);
  }
}

void FallDetector::fromLying(const Motion& m, double t, bool rested, bool calmLongEnough) {
  if (calmLongEnough) {
    enter(FallState::Upright, t);
  } else if (confirm(m.tilt < params_.lyingTilt - params_.lyingHysteresis, FallState::Recovering)) {
    const LyingSide side = status_.lying;
    enter(FallState::Recovering, t);
    status_.lying = side;
  } else if (rested && gravityTilt() > params_.lyingTilt) {
    status_.lying = lyingSideFromGravity();  // rolled over while lying
  }
}

void FallDetector::fromRecovering(double t, bool rested, bool calmLongEnough) {
  if (calmLongEnough) {
    enter(FallState::Upright, t);
  } else if (rested && gravityTilt() > params_.lyingTilt) {
    enter(FallState::Lying, t);
    status_.lying = lyingSideFromGravity();
  }
}

}  // namespace splkit::motion
