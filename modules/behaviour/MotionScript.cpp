#include "modules/behaviour/MotionScript.h"

namespace splkit {

MotionScript::MotionScript() : Module(kName, kDescription) {
  bindMethod("stepCount", "Number of scripted steps", {}, &MotionScript::stepCount);
}

namespace {

Eigen::Vector2f scriptPoint(const ConfigNode& n, const char* what) {
  if (!n.isSequence() || n.elements().size() != 2) n.fail(std::string(what) + " is [x, y] (m, robot frame)");
  return {n.elements()[0].asInRange<float>(-20.0f, 20.0f), n.elements()[1].asInRange<float>(-20.0f, 20.0f)};
}

Eigen::Vector3f scriptVelocity(const ConfigNode& w) {
  if (!w.isSequence() || w.elements().size() != 3) w.fail("walk is [vx, vy, vtheta] (m/s, m/s, rad/s)");
  Eigen::Vector3f v;
  for (int i = 0; i < 3; ++i)
    v[i] = w.elements()[static_cast<std::size_t>(i)].asInRange<float>(-2.0f, 2.0f);
  return v;
}

}  // namespace

// {kick: {ball: [x, y], target: [x, y], foot: auto|left|right, walk: [vx, vy, vtheta]}}: one kick, its
// id the step's number; with `walk`, kicked inside the walk while walking at that velocity.
motion::MotionRequest MotionScript::kickStep(const ConfigNode& k, std::uint32_t id) {
  k.checkKeys({"ball", "target", "foot", "walk"});
  motion::MotionRequest r;
  r.pose = "stand";
  if (k.has("walk")) {
    r.walk = r.kick.inWalk = true;
    r.walkVelocity = scriptVelocity(k["walk"]);
  }
  r.kick.kick = true;
  r.kick.id = id;
  r.kick.ball = scriptPoint(k["ball"], "ball");
  r.kick.target = scriptPoint(k["target"], "target");
  const std::string foot = k.has("foot") ? k["foot"].as<std::string>() : "auto";
  if (foot != "auto" && foot != "left" && foot != "right") k["foot"].fail("foot is auto, left or right");
  r.kick.foot = foot == "left" ? 1 : foot == "right" ? 2 : 0;
  return r;
}

// {walk_to: [x, y, theta]}: walk to that pose (m, m, rad; robot frame when the step starts), then stand.
motion::MotionRequest MotionScript::walkToStep(const ConfigNode& w, std::uint32_t id) {
  if (!w.isSequence() || w.elements().size() != 3)
    w.fail("walk_to is [x, y, theta] (m, m, rad, robot frame)");
  motion::MotionRequest r;
  r.pose = "stand";
  r.walkTo.active = true;
  r.walkTo.id = id;
  for (int i = 0; i < 3; ++i)
    r.walkTo.pose[i] = w.elements()[static_cast<std::size_t>(i)].asInRange<float>(i < 2 ? -20.0f : -3.2f,
                                                                                  i < 2 ? 20.0f : 3.2f);
  return r;
}

void MotionScript::configureExtra(const ConfigNode& section) {
  steps_.clear();
  if (!section.isDefined() || !section.has("steps")) return;
  const ConfigNode steps = section["steps"];
  if (!steps.isSequence())
    steps.fail("expected a list of {at, pose, duration} or {at, walk: [vx, vy, vtheta]}");
  double previous = -1.0;
  for (const auto& s : steps.elements()) {
    s.checkKeys({"at", "pose", "duration", "walk", "kick", "walk_to"});
    Step step;
    step.at = s["at"].asInRange<double>(0.0, 1e6);
    if (step.at < previous) s["at"].fail("steps must be in time order");
    previous = step.at;
    if (int(s.has("walk")) + int(s.has("pose")) + int(s.has("kick")) + int(s.has("walk_to")) != 1)
      s.fail("a step needs exactly one of 'pose', 'walk', 'walk_to' or 'kick'");
    if (s.has("walk_to")) {
      step.request = walkToStep(s["walk_to"], static_cast<std::uint32_t>(steps_.size() + 1));
      steps_.push_back(step);
      continue;
    }
    if (s.has("kick")) {
      step.request = kickStep(s["kick"], static_cast<std::uint32_t>(steps_.size() + 1));
      steps_.push_back(step);
      continue;
    }
    if (s.has("walk")) {
      step.request.walk = true;
      step.request.walkVelocity = scriptVelocity(s["walk"]);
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
