#pragma once

// When and what the simulated robots' cameras see: one renderer for the run (built from its field), and
// the schedule that keeps the frames in lockstep with the perception thread. A frame is taken at the
// last body instant before each perception tick (the world only exists at body instants), so the tick
// finds a frame at most one body cycle old, and the frame rate is the perception thread's on average
// (30 Hz: frames 24 or 36 ms apart on the 12 ms body clock). Both cameras are taken together. A frame is
// a pure function of the world, the head pose and the seed (run seed, robot, frame number), so rendering
// leaves the run's determinism alone.

#include <cstdint>
#include <vector>

#include "framework/ControllerSpec.h"
#include "modules/sim/CameraRenderer.h"
#include "modules/sim/SimBody.h"
#include "modules/sim/SimWorld.h"

namespace splkit {

struct SimCameraRobot {
  SimBody* body = nullptr;
  vision::JerseyColour jersey = vision::JerseyColour::Blue;
};

class SimCameras {
 public:
  // `ticks` paces the frames: the thread that processes them (its due times); `seed` is the run's.
  // `threads`: how many OS threads render the robots' cameras (each robot's frames are its own, and a
  // frame does not depend on which thread drew it, so any number gives the same bits).
  SimCameras(const FieldDescription& field, const SimCameraSettings& settings, const ThreadSpec& ticks,
             std::uint64_t seed, int threads = 1);

  // At body instant t, after the controllers stepped to t (and at t = 0 before they step): if a tick of
  // the pacing thread falls in (t, t + cycle] ([0, cycle] at the start), every robot's cameras are
  // rendered now. Returns whether frames were taken.
  bool update(Time t, Time cycle, const std::vector<SimCameraRobot>& robots, const BallState& ball);
  std::uint64_t captures() const { return captures_; }
  const SimCameraSettings& settings() const { return settings_; }

 private:
  const FieldDescription& field_;
  CameraRenderer renderer_;
  SimCameraSettings settings_;
  ThreadSpec ticks_;
  std::uint64_t seed_;
  int threads_;
  std::int64_t nextTick_ = 0;
  std::uint64_t captures_ = 0;
};

}  // namespace splkit
