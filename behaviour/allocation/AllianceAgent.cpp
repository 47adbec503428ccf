#include "behaviour/allocation/AllianceAgent.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <variant>

namespace splkit::alloc {
namespace {

constexpr double kNever = -std::numeric_limits<double>::infinity();
// Steps land on multiples of dt that are not exact in binary; a broadcast due "now" must not slip a step.
constexpr double kTimeSlack = 1e-9;
// The heartbeat's TaskId: origin 1 marks "world task index + 1" in the serial.
constexpr std::uint8_t kOrigin = 1;
constexpr std::size_t kMaxTasks = 254;
// A robot standing on the target (fitness up to 1 / costFloor) must not become nearly unable to yield.
constexpr double kPsiFitnessMax = 4.0;

bool reportedDone(const AgentSense& sense, std::size_t j) {
  return sense.done != nullptr && j < sense.done->size() && (*sense.done)[j];
}

void requirePositive(double value, const char* what) {
  if (!(value > 0) || !std::isfinite(value)) {
    throw std::invalid_argument(std::string("AllianceAgent: ") + what + " must be positive and finite, got " +
                                std::to_string(value));
  }
}

}  // namespace

TaskId AllianceAgent::taskId(int task) {
  return TaskId{kOrigin, static_cast<std::uint8_t>(task + 1)};
}

int AllianceAgent::taskIndex(const TaskId& id) {
  if (id.origin != kOrigin || id.serial == 0) return -1;
  return static_cast<int>(id.serial) - 1;
}

AllianceAgent::AllianceAgent(int index, int robots, Eigen::VectorXd criteriaWeights, Eigen::Vector3d scales,
                             AllianceParams params)
    : index_(index), robots_(robots), weights_(std::move(criteriaWeights)), scales_(scales), params_(params) {
  if (robots < 1 || index < 0 || index >= robots) {
    throw std::invalid_argument("AllianceAgent: index " + std::to_string(index) + " outside 0.." +
                                std::to_string(robots - 1));
  }
  if (weights_.size() < kCriteria) {
    throw std::invalid_argument("AllianceAgent: " + std::to_string(weights_.size()) +
                                " criteria weights, expected " + std::to_string(kCriteria));
  }
  requirePositive(params_.broadcastPeriod, "broadcastPeriod");
  requirePositive(params_.tau, "tau");
  requirePositive(params_.theta, "theta");
  requirePositive(params_.fastRate, "fastRate");
  requirePositive(params_.slowRate, "slowRate");
  requirePositive(params_.psi, "psi");
  requirePositive(params_.lambda, "lambda");
  requirePositive(params_.costFloor, "costFloor");
  for (int k = 0; k < kCriteria; ++k)
    requirePositive(scales_(k), "scale");
  heard_.resize(static_cast<std::size_t>(robots));
}

void AllianceAgent::ensureTasks(std::size_t count) {
  if (count > kMaxTasks) {
    throw std::invalid_argument("AllianceAgent: " + std::to_string(count) + " tasks, at most " +
                                std::to_string(kMaxTasks) + " fit a heartbeat's serial");
  }
  if (count <= m_.size()) return;
  m_.resize(count, 0.0);
  fitness_.resize(count, 0.0);
  for (auto& row : heard_)
    row.resize(count, kNever);
}

double AllianceAgent::motivation(int task) const {
  return task >= 0 && static_cast<std::size_t>(task) < m_.size() ? m_[static_cast<std::size_t>(task)] : 0.0;
}

double AllianceAgent::fitness(int task) const {
  return task >= 0 && static_cast<std::size_t>(task) < fitness_.size()
             ? fitness_[static_cast<std::size_t>(task)]
             : 0.0;
}

double AllianceAgent::subsumption() const {
  double best = 0;
  for (double m : m_)
    best = std::max(best, m);
  return best;
}

void AllianceAgent::deactivate() {
  if (active_ >= 0) m_[static_cast<std::size_t>(active_)] = 0;
  active_ = -1;
}

void AllianceAgent::step(const AgentSense& sense, std::span<const Delivery> inbox,
                         std::vector<Payload>& out) {
  const double now = sense.now;
  const double dt = started_ ? std::max(0.0, now - lastStep_) : 0.0;
  started_ = true;
  lastStep_ = now;
  if (sense.tasks == nullptr) return;
  const std::vector<Task>& tasks = *sense.tasks;
  ensureTasks(tasks.size());
  const std::size_t n = tasks.size();

  for (std::size_t j = 0; j < n; ++j) {
    const double cost = scalarCost(taskCosts(sense.robot, tasks[j]), weights_, scales_);
    fitness_[j] = 1.0 / std::max(cost, params_.costFloor);
  }
  std::vector<bool> reset(n, false), arrived(n, false);
  hearHeartbeats(now, inbox, reset, arrived);
  const std::vector<bool> others = othersPerforming(now, n);

  // Acquiescence and sensory feedback of the active behaviour set come first: a task given up in this step
  // must not suppress the others for the rest of it.
  const int wasActive = active_;
  if (active_ >= 0) {
    const auto j = static_cast<std::size_t>(active_);
    const double performed = now - activeSince_;
    if (reportedDone(sense, j) || (arrived[j] && performed > activePsi_) || performed > params_.lambda)
      deactivate();
  }
  updateMotivations(sense, dt, wasActive, others, reset);
  const bool announce = active_ < 0 && activateBest(now, sense.robot, tasks);
  if (active_ >= 0 && (announce || now >= nextBroadcast_ - kTimeSlack))
    broadcast(now, sense.robot, tasks, out);
}

// The heartbeats in this step's inbox: per task, whether a teammate newly performs it (reset) and whether
// any teammate's heartbeat about it arrived now.
void AllianceAgent::hearHeartbeats(double now, std::span<const Delivery> inbox, std::vector<bool>& reset,
                                   std::vector<bool>& arrived) {
  const std::size_t n = reset.size();
  for (const Delivery& d : inbox) {
    if (d.from < 0 || d.from >= robots_ || d.from == index_) continue;
    const auto* message = std::get_if<TeamMessage>(&d.payload);
    const auto* heartbeat = message != nullptr ? std::get_if<Heartbeat>(message) : nullptr;
    if (heartbeat == nullptr) continue;
    const int task = taskIndex(heartbeat->task);
    if (task < 0 || static_cast<std::size_t>(task) >= n) continue;
    const auto j = static_cast<std::size_t>(task);
    double& last = heard_[static_cast<std::size_t>(d.from)][j];
    if (last <= now - params_.tau) reset[j] = true;  // a teammate newly performing j
    arrived[j] = true;
    last = std::max(last, now);
  }
}

// others_j: some teammate said it performs j within (now - tau, now].
std::vector<bool> AllianceAgent::othersPerforming(double now, std::size_t n) const {
  std::vector<bool> others(n, false);
  for (int k = 0; k < robots_; ++k) {
    if (k == index_) continue;
    for (std::size_t j = 0; j < n; ++j) {
      if (heard_[static_cast<std::size_t>(k)][j] > now - params_.tau) others[j] = true;
    }
  }
  return others;
}

void AllianceAgent::updateMotivations(const AgentSense& sense, double dt, int wasActive,
                                      const std::vector<bool>& others, const std::vector<bool>& reset) {
  for (std::size_t j = 0; j < others.size(); ++j) {
    const int task = static_cast<int>(j);
    if (task == active_) {
      m_[j] = params_.theta;
      continue;
    }
    if (task == wasActive) continue;  // acquiescence = 0 in this step
    const double rate = others[j] ? deltaSlow(task) : deltaFast(task);
    const bool zero = reportedDone(sense, j) || active_ >= 0 || reset[j];
    m_[j] = zero ? 0.0 : m_[j] + rate * dt;
  }
}

// The task with the highest motivation at or above theta becomes active; true when one did.
bool AllianceAgent::activateBest(double now, const Robot& robot, const std::vector<Task>& tasks) {
  const std::size_t n = tasks.size();
  int best = -1;
  for (std::size_t j = 0; j < n; ++j) {
    if (m_[j] >= params_.theta && (best < 0 || m_[j] > m_[static_cast<std::size_t>(best)])) {
      best = static_cast<int>(j);
    }
  }
  if (best < 0) return false;
  const auto j = static_cast<std::size_t>(best);
  active_ = best;
  activeSince_ = now;
  activePsi_ = params_.psi * std::min(fitness_[j], kPsiFitnessMax);
  startDistance_ = (tasks[j].target - robot.position).norm();
  m_[j] = params_.theta;
  // The other behaviour sets are suppressed from the moment this one is active.
  for (std::size_t k = 0; k < n; ++k) {
    if (k != j) m_[k] = 0;
  }
  return true;
}

// "Performing the active task", with the progress since activation.
void AllianceAgent::broadcast(double now, const Robot& robot, const std::vector<Task>& tasks,
                              std::vector<Payload>& out) {
  const auto j = static_cast<std::size_t>(active_);
  const double distance = (tasks[j].target - robot.position).norm();
  Heartbeat hb;
  hb.task = taskId(active_);
  hb.progress = startDistance_ > 0 ? std::clamp(1.0 - distance / startDistance_, 0.0, 1.0) : 1.0;
  hb.remainingCost = static_cast<float>(scalarCost(taskCosts(robot, tasks[j]), weights_, scales_));
  out.emplace_back(TeamMessage{hb});
  ++sent_;
  nextBroadcast_ = now + params_.broadcastPeriod;
}

}  // namespace splkit::alloc
