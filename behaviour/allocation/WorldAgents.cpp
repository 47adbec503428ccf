#include "behaviour/allocation/WorldAgents.h"

#include <algorithm>
#include <cmath>

namespace splkit::alloc {

HybridAgent::HybridAgent(int index, HybridParams params, std::vector<TaskKind> kinds,
                         std::shared_ptr<TaskIndex> tasks)
    : allocator_(static_cast<std::uint8_t>(index + 1), std::move(params), std::move(kinds)),
      tasks_(std::move(tasks)) {}

void HybridAgent::auction(int task, const Task& site, int kind) {
  const TaskId id = allocator_.addTask(kind, site);
  (*tasks_)[{id.origin, id.serial}] = task;
}

int HybridAgent::indexOf(const TaskId& id) const {
  const auto it = tasks_->find({id.origin, id.serial});
  return it == tasks_->end() ? -1 : it->second;
}

void HybridAgent::step(const AgentSense& sense, std::span<const Delivery> inbox, std::vector<Payload>& out) {
  heard_.clear();
  for (const Delivery& d : inbox) {
    if (const auto* m = std::get_if<TeamMessage>(&d.payload)) {
      heard_.push_back(Heard{static_cast<std::uint8_t>(d.from + 1), *m});
    }
  }
  SelfState self;
  self.player = allocator_.player();
  self.robot = sense.robot;
  self.bidKinds = bidKinds_;
  outgoing_.clear();
  allocator_.step(sense.now, self, heard_, outgoing_);
  for (Outgoing& o : outgoing_)
    out.emplace_back(std::move(o.message));
}

int HybridAgent::activeTask() const {
  const PlanEntry* a = allocator_.active();
  return a == nullptr ? -1 : indexOf(a->task);
}

std::vector<int> HybridAgent::completedTasks() const {
  std::vector<int> done;
  for (const AllocationEvent& e : allocator_.events()) {
    if (e.kind == AllocationEventKind::Completion && e.robot == allocator_.player())
      done.push_back(indexOf(e.task));
  }
  return done;
}

std::vector<int> HybridAgent::plan() const {
  std::vector<int> p;
  for (const PlanEntry& e : allocator_.plan())
    p.push_back(indexOf(e.task));
  return p;
}

ImplicitAgent::ImplicitAgent(int index, int robots, Eigen::VectorXd criteriaWeights, Eigen::Vector3d scales,
                             Solver solver, ImplicitParams params)
    : index_(index),
      weights_(std::move(criteriaWeights)),
      scales_(std::move(scales)),
      solver_(std::move(solver)),
      params_(params),
      known_(static_cast<std::size_t>(robots)),
      heardAt_(static_cast<std::size_t>(robots), -1e9) {}

void ImplicitAgent::step(const AgentSense& sense, std::span<const Delivery> inbox,
                         std::vector<Payload>& out) {
  for (const Delivery& d : inbox) {
    const auto* m = std::get_if<StateMessage>(&d.payload);
    if (m == nullptr || d.from < 0 || static_cast<std::size_t>(d.from) >= known_.size()) continue;
    known_[static_cast<std::size_t>(d.from)] = *m;
    heardAt_[static_cast<std::size_t>(d.from)] = sense.now;
  }
  const std::vector<Task>& tasks = *sense.tasks;
  const std::vector<bool>& done = *sense.done;
  if (task_ >= 0 && done[static_cast<std::size_t>(task_)]) task_ = -1;

  // The robots this one believes are working, and the tasks left.
  std::vector<int> rows;
  Instance local;
  for (std::size_t r = 0; r < known_.size(); ++r) {
    if (static_cast<int>(r) == index_) {
      rows.push_back(index_);
      local.robots.push_back(sense.robot);
    } else if (sense.now - heardAt_[r] <= params_.timeout) {
      rows.push_back(static_cast<int>(r));
      local.robots.push_back(known_[r].robot);
    }
  }
  std::vector<int> cols;
  for (std::size_t j = 0; j < tasks.size(); ++j) {
    if (!done[j]) cols.push_back(static_cast<int>(j)), local.tasks.push_back(tasks[j]);
  }
  local.criteriaWeights = weights_;
  Eigen::MatrixXd utility(static_cast<Eigen::Index>(rows.size()), static_cast<Eigen::Index>(cols.size()));
  for (std::size_t r = 0; r < rows.size(); ++r) {
    for (std::size_t j = 0; j < cols.size(); ++j) {
      utility(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(j)) =
          scalarCost(taskCosts(local.robots[r], local.tasks[j]), weights_, scales_);
    }
  }
  if (!cols.empty()) {
    const Assignment next = solver_(local, utility);
    int mine = -1;
    for (std::size_t j = 0; j < next.size(); ++j) {
      if (next[j] >= 0 && rows[static_cast<std::size_t>(next[j])] == index_) mine = cols[j];
    }
    // The assignment everyone reports now, where it is consistent; keep it unless the new one is
    // clearly better.
    Assignment current(cols.size(), -1);
    bool consistent = true;
    for (std::size_t r = 0; r < rows.size() && consistent; ++r) {
      const int t = rows[r] == index_ ? task_ : known_[static_cast<std::size_t>(rows[r])].task;
      if (t < 0) continue;
      const auto it = std::find(cols.begin(), cols.end(), t);
      if (it == cols.end()) continue;
      const auto j = static_cast<std::size_t>(it - cols.begin());
      if (current[j] >= 0) consistent = false;
      current[j] = static_cast<int>(r);
    }
    const double penalty = utility.size() > 0 ? 2.0 * utility.maxCoeff() + 1.0 : 1.0;
    const double nextCost = assignmentCost(utility, next, penalty);
    const double currentCost = consistent ? assignmentCost(utility, current, penalty) : 1e300;
    if (task_ < 0 || nextCost < currentCost * (1.0 - params_.hysteresis)) task_ = mine;
  } else {
    task_ = -1;
  }
  if (sense.now - lastSent_ >= params_.broadcastPeriod) {
    lastSent_ = sense.now;
    out.emplace_back(StateMessage{sense.robot, task_});
  }
}

}  // namespace splkit::alloc
