#include "motion/special/KeyframeMotion.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "motion/PoseInterpolator.h"

namespace splkit::motion {

namespace {

std::string where(const std::string& sequence, std::size_t frame) {
  return "keyframe sequence '" + sequence + "' frame " + std::to_string(frame + 1);
}

bool unitInterval(float v) {
  return std::isfinite(v) && v >= 0.0f && v <= 1.0f;
}

}  // namespace

void KeyframeSequence::validate() const {
  if (frames.empty()) throw std::invalid_argument("keyframe sequence '" + name + "' has no frames");
  for (std::size_t f = 0; f < frames.size(); ++f) {
    const Keyframe& k = frames[f];
    if (!(std::isfinite(k.duration) && k.duration >= 0.0))
      throw std::invalid_argument(where(name, f) + ": duration must be finite and >= 0");
    if (!unitInterval(k.stiffness))
      throw std::invalid_argument(where(name, f) + ": stiffness must be in 0..1");
    for (int j = 0; j < joint::Count; ++j) {
      const auto i = static_cast<std::size_t>(j);
      if (k.target[i] && !std::isfinite(*k.target[i]))
        throw std::invalid_argument(where(name, f) + ": joint " + std::to_string(j) +
                                    " target is not finite");
      if (k.jointStiffness[i] && !unitInterval(*k.jointStiffness[i]))
        throw std::invalid_argument(where(name, f) + ": joint " + std::to_string(j) +
                                    " stiffness must be in 0..1");
    }
  }
}

void KeyframeMotion::start(const KeyframeSequence& sequence, const KeyframeAngles& current,
                           const KeyframeAngles& maxSpeed, double time, double speedScale) {
  sequence.validate();
  if (!std::isfinite(time)) throw std::invalid_argument("KeyframeMotion: start time is not finite");
  if (!(std::isfinite(speedScale) && speedScale > 0.0 && speedScale <= 1.0))
    throw std::invalid_argument("KeyframeMotion: speedScale must be in (0, 1]");
  for (std::size_t j = 0; j < current.size(); ++j) {
    if (!std::isfinite(current[j]))
      throw std::invalid_argument("KeyframeMotion: current angle of joint " + std::to_string(j) +
                                  " is not finite");
    if (!(std::isfinite(maxSpeed[j]) && maxSpeed[j] > 0.0f))
      throw std::invalid_argument("KeyframeMotion: speed limit of joint " + std::to_string(j) +
                                  " must be > 0");
  }
  name_ = sequence.name;
  startTime_ = time;
  starts_.clear();
  ends_.clear();
  stiffness_.clear();
  durations_.clear();
  offsets_.clear();
  KeyframeAngles from = current;
  double offset = 0.0;
  for (const Keyframe& k : sequence.frames) {
    KeyframeAngles to = from;
    KeyframeAngles stiff{};
    double duration = k.duration;
    for (std::size_t j = 0; j < to.size(); ++j) {
      if (k.target[j]) to[j] = *k.target[j];
      stiff[j] = k.jointStiffness[j] ? *k.jointStiffness[j] : k.stiffness;
      // The smoothstep peaks at 15/8 of the mean speed: stretch the frame until that peak fits.
      const double speed = speedScale * maxSpeed[j];
      duration = std::max(duration, 15.0 / 8.0 * std::abs(double{to[j]} - double{from[j]}) / speed);
    }
    starts_.push_back(from);
    ends_.push_back(to);
    stiffness_.push_back(stiff);
    durations_.push_back(duration);
    offsets_.push_back(offset);
    offset += duration;
    from = to;
  }
  total_ = offset;
  planned_ = true;
}

std::size_t KeyframeMotion::frameAt(double t) const {
  if (!planned_) return 0;
  const double e = t - startTime_;
  for (std::size_t i = 0; i < durations_.size(); ++i) {
    if (e < offsets_[i] + durations_[i]) return i;
  }
  return durations_.size();
}

double KeyframeMotion::progress(double t) const {
  if (!planned_) return 0.0;
  if (total_ <= 0.0) return 1.0;
  return std::clamp((t - startTime_) / total_, 0.0, 1.0);
}

bool KeyframeMotion::done(double t) const {
  return planned_ && t - startTime_ >= total_;
}

JointCommand KeyframeMotion::at(double t) const {
  JointCommand c;
  if (!planned_) return c;
  const std::size_t i = frameAt(t);
  if (i >= durations_.size()) {
    c.position = ends_.back();
    c.stiffness = stiffness_.back();
    return c;
  }
  const double e = std::max(0.0, t - startTime_ - offsets_[i]);
  const double u = durations_[i] > 0.0 ? e / durations_[i] : 1.0;
  const auto s = static_cast<float>(smoothstep5(u));
  for (std::size_t j = 0; j < c.position.size(); ++j)
    c.position[j] = starts_[i][j] + (ends_[i][j] - starts_[i][j]) * s;
  c.stiffness = stiffness_[i];
  return c;
}

}  // namespace splkit::motion
