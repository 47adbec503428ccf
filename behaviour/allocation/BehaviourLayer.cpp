#include "behaviour/allocation/BehaviourLayer.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <stdexcept>
#include <string>
#include <utility>

namespace splkit::alloc {
namespace {

void requireFinite(double value, const std::string& what) {
  if (!std::isfinite(value)) throw std::invalid_argument("BehaviourLayer: " + what + " is not finite");
}

void checkParams(const BehaviourParams& p, std::size_t index) {
  const std::string prefix = "task " + std::to_string(index) + " ";
  const std::pair<const char*, double> fields[] = {{"alpha", p.alpha},        {"beta", p.beta},
                                                   {"gamma", p.gamma},        {"fast_rate", p.fastRate},
                                                   {"slow_rate", p.slowRate}, {"threshold", p.threshold}};
  for (const auto& [field, value] : fields) {
    requireFinite(value, prefix + field);
    if (value < 0) {
      throw std::invalid_argument("BehaviourLayer: " + prefix + field + " is negative (" +
                                  std::to_string(value) + ")");
    }
  }
  // With a threshold of 0 every task would be killed before it could run.
  if (!(p.threshold > 0))
    throw std::invalid_argument("BehaviourLayer: " + prefix + "threshold must be positive");
}

}  // namespace

const char* name(EventKind kind) {
  switch (kind) {
    case EventKind::Reset:
      return "reset";
    case EventKind::KilledAtThreshold:
      return "killed-threshold";
    case EventKind::KilledSuppressed:
      return "killed-suppressed";
  }
  return "unknown";
}

bool BehaviourUpdate::has(EventKind kind, int task) const {
  return std::any_of(events.begin(), events.end(),
                     [&](const BehaviourEvent& e) { return e.kind == kind && e.task == task; });
}

BehaviourLayer::BehaviourLayer(std::vector<BehaviourParams> tasks, double startTime, double historySeconds) {
  configure(std::move(tasks), startTime, historySeconds);
}

void BehaviourLayer::configure(std::vector<BehaviourParams> tasks, double startTime, double historySeconds) {
  requireFinite(startTime, "start time");
  requireFinite(historySeconds, "history seconds");
  for (std::size_t j = 0; j < tasks.size(); ++j)
    checkParams(tasks[j], j);
  tasks_.clear();
  tasks_.resize(tasks.size());
  double history = std::max(historySeconds, 0.0);
  for (std::size_t j = 0; j < tasks.size(); ++j) {
    tasks_[j].params = tasks[j];
    // The fast path looks gamma back; forgetting sooner would change the result.
    history = std::max(history, tasks[j].gamma);
  }
  history_ = history;
  active_ = -1;
  activeSince_ = startTime;
  now_ = startTime;
}

BehaviourLayer::TaskData& BehaviourLayer::task(int index, const char* what) {
  return const_cast<TaskData&>(std::as_const(*this).task(index, what));
}

const BehaviourLayer::TaskData& BehaviourLayer::task(int index, const char* what) const {
  if (index < 0 || index >= taskCount()) {
    throw std::invalid_argument(std::string("BehaviourLayer::") + what + ": task " + std::to_string(index) +
                                " out of range (" + std::to_string(taskCount()) + " tasks)");
  }
  return tasks_[static_cast<std::size_t>(index)];
}

void BehaviourLayer::heard(int taskIndex, int sender, double time) {
  TaskData& t = task(taskIndex, "heard");
  if (sender < 0) throw std::invalid_argument("BehaviourLayer::heard: sender " + std::to_string(sender));
  requireFinite(time, "message time");
  auto it =
      std::find_if(t.streams.begin(), t.streams.end(), [&](const Stream& s) { return s.sender == sender; });
  bool newStream = false;
  if (it == t.streams.end()) {
    t.streams.push_back(Stream{sender, time, {}});
    it = std::prev(t.streams.end());
    newStream = true;
  } else {
    if (time < it->last) {
      throw std::invalid_argument("BehaviourLayer::heard: task " + std::to_string(taskIndex) + " sender " +
                                  std::to_string(sender) + " time " + std::to_string(time) +
                                  " is before its previous message at " + std::to_string(it->last));
    }
    newStream = time - it->last > t.params.gamma;
    it->last = time;
  }
  it->times.push_back(time);
  if (newStream) t.pending.push_back(PendingStart{time, sender});
}

void BehaviourLayer::setActive(int taskIndex, double time) {
  if (taskIndex != -1) task(taskIndex, "setActive");
  requireFinite(time, "activation time");
  if (taskIndex == active_) return;
  active_ = taskIndex;
  activeSince_ = time;
}

BehaviourUpdate BehaviourLayer::step(double time) {
  BehaviourUpdate out;
  step(time, out);
  return out;
}

void BehaviourLayer::step(double time, BehaviourUpdate& out) {
  requireFinite(time, "step time");
  if (time < now_) {
    throw std::invalid_argument("BehaviourLayer::step: time " + std::to_string(time) +
                                " is before the last step " + std::to_string(now_));
  }
  const double dt = time - now_;
  out.time = time;
  out.dt = dt;
  out.tasks.resize(tasks_.size());
  out.events.clear();

  for (std::size_t jj = 0; jj < tasks_.size(); ++jj) {
    const int j = static_cast<int>(jj);
    TaskData& t = tasks_[jj];
    const BehaviourParams& p = t.params;
    TaskState& state = out.tasks[jj];

    const bool active = active_ == j;
    const bool otherActive = active_ != -1 && !active;
    bool fast = false;
    if (active) {
      const double activeFor = time - activeSince_;
      fast = (activeFor > p.alpha && interComAny(j, time - p.gamma, time)) || activeFor > p.beta;
    }
    const double impatience = (fast ? p.fastRate : p.slowRate) * dt;
    t.s = otherActive ? 0.0 : t.s + impatience;

    // New streams up to now; later ones (heard ahead of the step) wait for their step.
    const auto started = std::stable_partition(t.pending.begin(), t.pending.end(),
                                               [&](const PendingStart& s) { return s.time > time; });
    if (started != t.pending.end()) {
      t.s = 0;
      for (auto it = started; it != t.pending.end(); ++it) {
        out.events.push_back(BehaviourEvent{EventKind::Reset, j, it->sender});
      }
      t.pending.erase(started, t.pending.end());
    }

    const bool atThreshold = t.s >= p.threshold;
    if (atThreshold && !t.atThreshold) {
      out.events.push_back(BehaviourEvent{EventKind::KilledAtThreshold, j, -1});
    }
    t.atThreshold = atThreshold;
    const bool killedSuppressed = otherActive && t.s == 0;
    if (killedSuppressed && !t.killedSuppressed) {
      out.events.push_back(BehaviourEvent{EventKind::KilledSuppressed, j, -1});
    }
    t.killedSuppressed = killedSuppressed;

    state.motivation = t.s;
    state.impatience = impatience;
    state.rate = fast ? Rate::Fast : Rate::Slow;
    state.active = active;
    state.suppressed = otherActive;
  }

  now_ = time;
  const double forgetBefore = now_ - history_;
  for (TaskData& t : tasks_) {
    for (Stream& s : t.streams) {
      while (!s.times.empty() && s.times.front() <= forgetBefore)
        s.times.pop_front();
    }
  }
}

bool BehaviourLayer::heardWithin(const Stream& stream, double t1, double t2) {
  const auto first = std::upper_bound(stream.times.begin(), stream.times.end(), t1);
  return first != stream.times.end() && *first <= t2;
}

bool BehaviourLayer::interCom(int sender, int taskIndex, double t1, double t2) const {
  const TaskData& t = task(taskIndex, "interCom");
  return std::any_of(t.streams.begin(), t.streams.end(),
                     [&](const Stream& s) { return s.sender == sender && heardWithin(s, t1, t2); });
}

bool BehaviourLayer::interComAny(int taskIndex, double t1, double t2) const {
  const TaskData& t = task(taskIndex, "interComAny");
  return std::any_of(t.streams.begin(), t.streams.end(),
                     [&](const Stream& s) { return heardWithin(s, t1, t2); });
}

void BehaviourLayer::clearMotivation(int taskIndex) {
  TaskData& t = task(taskIndex, "clearMotivation");
  t.s = 0;
  t.atThreshold = false;
}

const BehaviourParams& BehaviourLayer::params(int taskIndex) const {
  return task(taskIndex, "params").params;
}

double BehaviourLayer::motivation(int taskIndex) const {
  return task(taskIndex, "motivation").s;
}

}  // namespace splkit::alloc
