#pragma once

// A player for key frame sequences (get-ups, protective fall poses, cheering): each frame names target
// angles for some of the 25 LoLA joints (motion/kinematics/Joints.h), how long the move to them takes and
// at which stiffness. Joints a frame leaves out hold where the previous frame put them (the first frame
// starts from the measured angles, so a sequence never jumps). Every move follows the quintic smoothstep
// (zero velocity and acceleration at both ends) and is stretched where a joint would otherwise exceed its
// speed limit (the smoothstep's peak speed is 15/8 of the mean).

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "motion/kinematics/Joints.h"

namespace splkit::motion {

// Single precision, as the body interface carries joints (BodyModel.h has the double JointAngles).
using KeyframeAngles = std::array<float, joint::Count>;

struct Keyframe {
  std::array<std::optional<float>, joint::Count> target{};  // rad; nullopt: hold the previous target
  double duration = 0.0;                                    // s, at least (stretched for speed limits)
  float stiffness = 1.0f;                                   // 0..1 for every joint during this frame ...
  std::array<std::optional<float>, joint::Count> jointStiffness{};  // ... unless given here
};

struct KeyframeSequence {
  std::string name;
  std::vector<Keyframe> frames;
  // Throws std::invalid_argument (naming the sequence, frame and joint) for no frames, a non-finite
  // target, a negative or non-finite duration or a stiffness outside 0..1.
  void validate() const;
};

struct JointCommand {
  KeyframeAngles position{};
  KeyframeAngles stiffness{};
};

class KeyframeMotion {
 public:
  KeyframeMotion() = default;

  // Plans the sequence from the measured joint angles `current`, starting at `time` (s). maxSpeed in
  // rad/s per joint (> 0); speedScale (0, 1] uses only that fraction of it (the servos lag under load).
  // Throws std::invalid_argument for an invalid sequence, speed or angle.
  void start(const KeyframeSequence& sequence, const KeyframeAngles& current, const KeyframeAngles& maxSpeed,
             double time, double speedScale = 1.0);
  bool started() const { return planned_; }

  // The command at time t (clamped to the sequence: before the start the start pose, after the end the
  // last frame's targets at its stiffness).
  JointCommand at(double t) const;
  double startTime() const { return startTime_; }
  double duration() const { return total_; }  // s, after stretching
  double frameDuration(std::size_t i) const { return durations_.at(i); }
  std::size_t frameCount() const { return durations_.size(); }
  // Index of the frame playing at t (frameCount() once done).
  std::size_t frameAt(double t) const;
  double progress(double t) const;  // 0..1 over the whole sequence
  bool done(double t) const;
  const std::string& name() const { return name_; }

 private:
  std::string name_;
  bool planned_ = false;
  double startTime_ = 0.0;
  double total_ = 0.0;
  std::vector<KeyframeAngles> starts_;  // per frame: every joint's angle when the frame begins ...
  std::vector<KeyframeAngles> ends_;    // ... and when it ends
  std::vector<KeyframeAngles> stiffness_;
  std::vector<double> durations_;
  std::vector<double> offsets_;  // frame start, s after startTime_
};

}  // namespace splkit::motion
