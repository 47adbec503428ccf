#include "behaviour/allocation/TeamWorld.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace splkit::alloc {

std::size_t payloadCount(const Payload&) {
  return 1;
}

double planCost(const Instance& instance, const std::vector<std::vector<int>>& plans,
                const Eigen::Vector3d& scales, double unassignedPenalty) {
  std::vector<bool> counted(instance.tasks.size(), false);
  double total = 0;
  for (std::size_t r = 0; r < plans.size() && r < instance.robots.size(); ++r) {
    const Robot& robot = instance.robots[r];
    Eigen::Vector2d from = robot.position;
    double busy = 0;
    for (int j : plans[r]) {
      if (j < 0 || static_cast<std::size_t>(j) >= instance.tasks.size() ||
          counted[static_cast<std::size_t>(j)])
        continue;
      const Task& t = instance.tasks[static_cast<std::size_t>(j)];
      const Costs c = taskCosts(robot, from, busy, t);
      total += scalarCost(c, instance.criteriaWeights, scales);
      counted[static_cast<std::size_t>(j)] = true;
      busy = c[0];
      from = t.target;
    }
  }
  for (bool c : counted) {
    if (!c) total += unassignedPenalty;
  }
  return total;
}

std::vector<int> Agent::plan() const {
  const int a = activeTask();
  if (a < 0) return {};
  return {a};
}

TeamWorld::TeamWorld(Instance instance, WorldConfig config)
    : instance_(std::move(instance)), config_(std::move(config)) {
  if (!(config_.dt > 0) || !std::isfinite(config_.dt))
    throw std::invalid_argument("TeamWorld: dt must be > 0");
  if (config_.network.loss < 0 || config_.network.loss > 1)
    throw std::invalid_argument("TeamWorld: loss must be in [0, 1]");
  const std::size_t n = instance_.robots.size();
  robots_ = instance_.robots;
  silent_.assign(n, false);
  stuck_.assign(n, false);
  energy_.assign(n, 0.0);
  inbox_.resize(n);
  done_.assign(instance_.tasks.size(), false);
  completedBy_.assign(instance_.tasks.size(), -1);
  firstHeld_.assign(instance_.tasks.size(), -1.0);
  std::sort(config_.failures.begin(), config_.failures.end(),
            [](const Failure& a, const Failure& b) { return a.at < b.at; });
  for (const Failure& f : config_.failures) {
    if (f.robot < -1 || (f.robot >= 0 && static_cast<std::size_t>(f.robot) >= n) ||
        (f.robot == -1 && (f.task < 0 || static_cast<std::size_t>(f.task) >= instance_.tasks.size())))
      throw std::invalid_argument("TeamWorld: failure of robot " + std::to_string(f.robot) +
                                  ", which does not exist");
  }
  rng_ = Random(streamSeed(config_.seed, 0x632BE59BD9B4E019ull));
}

void TeamWorld::addAgent(std::unique_ptr<Agent> agent) {
  if (agents_.size() >= robots_.size()) throw std::invalid_argument("TeamWorld: more agents than robots");
  agents_.push_back(std::move(agent));
}

// The same sequence on every platform (framework/Random.h).
double TeamWorld::uniform() {
  return rng_.uniform();
}

void TeamWorld::stepOnce() {
  applyFailures();
  deliverDue();
  moveRobots();
  stepAgents();
  measure();
  if (now_ + 1e-12 >= nextTrace_) recordTrace();
  now_ += config_.dt;
}

// Failures due by now: the robot goes silent or stuck, and the task it held is to be recovered.
void TeamWorld::applyFailures() {
  while (nextFailure_ < config_.failures.size() && config_.failures[nextFailure_].at <= now_ + 1e-12) {
    const Failure& f = config_.failures[nextFailure_++];
    int robot = f.robot;
    if (robot < 0) {
      for (std::size_t i = 0; i < agents_.size() && robot < 0; ++i) {
        if (!silent_[i] && !stuck_[i] && agents_[i]->activeTask() == f.task) robot = static_cast<int>(i);
      }
      if (robot < 0) continue;
    }
    const auto r = static_cast<std::size_t>(robot);
    (f.kind == Failure::Kind::Silent ? silent_ : stuck_)[r] = true;
    const int task = agents_[r]->activeTask();
    double expected = 0;
    if (task >= 0) {
      expected = (instance_.tasks[static_cast<std::size_t>(task)].target - robots_[r].position).norm() /
                 std::max(robots_[r].speed, 1e-3);
    }
    recoveries_.push_back(Recovery{task, now_, -1.0, robot, expected});
  }
}

// Deliver what is due, in the order it was sent.
void TeamWorld::deliverDue() {
  std::stable_sort(inFlight_.begin(), inFlight_.end(), [](const InFlight& a, const InFlight& b) {
    return a.at != b.at ? a.at < b.at : a.order < b.order;
  });
  std::size_t delivered = 0;
  while (delivered < inFlight_.size() && inFlight_[delivered].at <= now_ + 1e-12) {
    InFlight& m = inFlight_[delivered++];
    if (!silent_[static_cast<std::size_t>(m.to)]) {
      inbox_[static_cast<std::size_t>(m.to)].push_back(Delivery{m.from, std::move(m.payload)});
    }
  }
  inFlight_.erase(inFlight_.begin(), inFlight_.begin() + static_cast<std::ptrdiff_t>(delivered));
}

// Robots walk toward the task they chose in the last step; reaching it completes it.
void TeamWorld::moveRobots() {
  for (std::size_t i = 0; i < agents_.size(); ++i) {
    if (silent_[i] || (stuck_[i] && config_.move)) continue;
    const int j = agents_[i]->activeTask();
    if (j < 0 || static_cast<std::size_t>(j) >= done_.size() || done_[static_cast<std::size_t>(j)]) continue;
    const Task& t = instance_.tasks[static_cast<std::size_t>(j)];
    Robot& r = robots_[i];
    const Eigen::Vector2d d = t.target - r.position;
    const double dist = d.norm();
    const double stepLen = config_.move ? std::min(dist, r.speed * config_.dt) : 0.0;
    if (dist > 1e-12) r.position += d / dist * stepLen;
    energy_[i] += stepLen * r.energyPerMetre / std::max(r.battery, 0.05);
    if ((t.target - r.position).norm() <= t.radius) {
      done_[static_cast<std::size_t>(j)] = true;
      completedBy_[static_cast<std::size_t>(j)] = static_cast<int>(i);
    }
  }
}

// Every robot that still talks runs its allocator; what it sends goes on the radio to every other robot.
void TeamWorld::stepAgents() {
  const std::size_t n = robots_.size();
  std::vector<Payload> out;
  for (std::size_t i = 0; i < agents_.size(); ++i) {
    if (silent_[i]) continue;
    AgentSense sense;
    sense.now = now_;
    sense.index = static_cast<int>(i);
    sense.robot = robots_[i];
    sense.tasks = &instance_.tasks;
    sense.done = &done_;
    out.clear();
    agents_[i]->step(sense, inbox_[i], out);
    inbox_[i].clear();
    for (Payload& p : out) {
      messages_ += payloadCount(p);
      for (std::size_t to = 0; to < n; ++to) {
        if (to == i) continue;
        if (uniform() < config_.network.loss) continue;
        const double at = now_ + config_.network.delay + config_.network.jitter * uniform();
        inFlight_.push_back(InFlight{at, static_cast<int>(to), static_cast<int>(i), order_++, p});
      }
    }
  }
}

// Measurements: a task performed by two robots that are still talking is a conflict.
void TeamWorld::measure() {
  ++steps_;
  std::vector<int> holders(done_.size(), 0);
  for (std::size_t i = 0; i < agents_.size(); ++i) {
    if (silent_[i]) continue;
    const int j = agents_[i]->activeTask();
    if (j < 0 || static_cast<std::size_t>(j) >= done_.size()) continue;
    ++holders[static_cast<std::size_t>(j)];
    if (firstHeld_[static_cast<std::size_t>(j)] < 0) firstHeld_[static_cast<std::size_t>(j)] = now_;
  }
  for (Recovery& rec : recoveries_) {
    if (rec.recoveredAt >= 0 || rec.task < 0) continue;
    for (std::size_t i = 0; i < agents_.size() && rec.recoveredAt < 0; ++i) {
      if (silent_[i] || stuck_[i] || static_cast<int>(i) == rec.robot) continue;
      const std::vector<int> p = agents_[i]->plan();
      if (std::find(p.begin(), p.end(), rec.task) != p.end() ||
          completedBy_[static_cast<std::size_t>(rec.task)] == static_cast<int>(i))
        rec.recoveredAt = now_;
    }
  }
  for (std::size_t j = 0; j < holders.size(); ++j) {
    if (!done_[j] && holders[j] > 1) {
      ++conflictSteps_;
      break;
    }
  }
}

void TeamWorld::recordTrace() {
  nextTrace_ += config_.traceEvery;
  TraceSample s;
  s.t = now_;
  for (std::size_t i = 0; i < agents_.size(); ++i) {
    const int j = silent_[i] ? -1 : agents_[i]->activeTask();
    s.active.push_back(j);
    double togo = 0;
    if (j >= 0 && static_cast<std::size_t>(j) < done_.size()) {
      togo = (instance_.tasks[static_cast<std::size_t>(j)].target - robots_[i].position).norm();
    }
    s.distanceToGo.push_back(togo);
    s.timeLeft.push_back(togo / std::max(robots_[i].speed, 1e-3));
    s.energySpent.push_back(energy_[i]);
    s.subsumption.push_back(silent_[i] ? 0.0 : agents_[i]->subsumption());
  }
  trace_.push_back(std::move(s));
}

void TeamWorld::runUntil(double t) {
  if (agents_.size() != robots_.size()) throw std::logic_error("TeamWorld: one agent per robot is needed");
  while (now_ < t - 1e-9)
    stepOnce();
}

void TeamWorld::run() {
  if (agents_.size() != robots_.size()) throw std::logic_error("TeamWorld: one agent per robot is needed");
  while (now_ < config_.duration - 1e-9) {
    stepOnce();
    if (config_.move && std::all_of(done_.begin(), done_.end(), [](bool d) { return d; })) break;
  }
}

std::vector<std::vector<int>> TeamWorld::decidedPlans() const {
  std::vector<std::vector<int>> plans(agents_.size());
  for (std::size_t j = 0; j < completedBy_.size(); ++j) {
    if (completedBy_[j] >= 0) plans[static_cast<std::size_t>(completedBy_[j])].push_back(static_cast<int>(j));
  }
  for (std::size_t i = 0; i < agents_.size(); ++i) {
    for (int j : agents_[i]->completedTasks()) {
      if (j >= 0 && static_cast<std::size_t>(j) < done_.size() &&
          completedBy_[static_cast<std::size_t>(j)] < 0)
        plans[i].push_back(j);
    }
  }
  for (std::size_t i = 0; i < agents_.size(); ++i) {
    for (int j : agents_[i]->plan()) {
      if (j >= 0 && static_cast<std::size_t>(j) < done_.size() && !done_[static_cast<std::size_t>(j)])
        plans[i].push_back(j);
    }
  }
  return plans;
}

std::vector<std::pair<int, int>> TeamWorld::failures() const {
  std::vector<std::pair<int, int>> r;
  for (const Recovery& rec : recoveries_)
    r.emplace_back(rec.robot, rec.task);
  return r;
}

std::vector<double> TeamWorld::expectedDurations() const {
  std::vector<double> r;
  for (const Recovery& rec : recoveries_)
    r.push_back(rec.expected);
  return r;
}

std::vector<double> TeamWorld::recoveries() const {
  std::vector<double> r;
  for (const Recovery& rec : recoveries_) {
    if (rec.task < 0 || rec.recoveredAt < 0) {
      r.push_back(-1.0);
    } else {
      r.push_back(rec.recoveredAt - rec.at);
    }
  }
  return r;
}

}  // namespace splkit::alloc
