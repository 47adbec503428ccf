#include "modules/behaviour/MotionScript.h"

namespace splkit {

MotionScript::MotionScript() : Module("MotionScript", "Requests key poses at scripted times") {
  bindMethod("stepCount", "Number of scripted steps", {}, &MotionScript::stepCount);
}

void MotionScript::configureExtra(const ConfigNode& section) {
  steps_.clear();
  if (!section.isDefined() || !section.has("steps")) return;
  const ConfigNode steps = section["steps"];
  if (!steps.isSequence()) steps.fail("expected a list of {at, pose, duration}");
  double previous = -1.0;
  for (const auto& s : steps.elements()) {
    s.checkKeys({"at", "pose", "duration"});
    Step step;
    step.at = s["at"].asInRange<double>(0.0, 1e6);
    if (step.at < previous) s["at"].fail("steps must be in time order");
    previous = step.at;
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
