#include "modules/behaviour/MotionScript.h"

namespace splkit {

MotionScript::MotionScript() : Module(kName, kDescription) {
  bindMethod("stepCount", "Number of scripted steps", {}, &MotionScript::stepCount);
}

void MotionScript::configureExtra(const ConfigNode& section) {
  steps_.clear();
  if (!section.isDefined() || !section.has("steps")) return;
  const ConfigNode steps = section["steps"];
  if (!steps.isSequence())
    steps.fail("expected a list of {at, pose, duration} or {at, walk: [vx, vy, vtheta]}");
  double previous = -1.0;
  for (const auto& s : steps.elements()) {
    s.checkKeys({"at", "pose", "duration", "walk"});
    Step step;
    step.at = s["at"].asInRange<double>(0.0, 1e6);
    if (step.at < previous) s["at"].fail("steps must be in time order");
    previous = step.at;
    if (s.has("walk") == s.has("pose")) s.fail("a step needs exactly one of 'pose' or 'walk'");
    if (s.has("walk")) {
      const ConfigNode w = s["walk"];
      if (!w.isSequence() || w.elements().size() != 3) w.fail("walk is [vx, vy, vtheta] (m/s, m/s, rad/s)");
      step.request.walk = true;
      for (int i = 0; i < 3; ++i)
        step.request.walkVelocity[i] =
            w.elements()[static_cast<std::size_t>(i)].asInRange<float>(-2.0f, 2.0f);
      step.request.pose = "stand";
      steps_.push_back(step);
      continue;
    }
    step.request.pose = s.required<std::string>("pose");
    step.request.duration = s.has("duration") ? s["duration"].asInRange<double>(0.0, 60.0) : 1.0;
    steps_.push_back(step);
  }
}

void MotionScript::cycle() {
  const double t = toSeconds(now());
  bool changed = false;
  while (next_ < steps_.size() && steps_[next_].at <= t) {
    ++next_;
    changed = true;
  }
  if (changed) request_.set(steps_[next_ - 1].request);
}

}  // namespace splkit
