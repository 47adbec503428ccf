#pragma once
// Allocators as TeamWorld agents: the hybrid (HybridAllocator over the radio) and the implicit-
// coordination baselines (every robot broadcasts its state and computes the same assignment from what
// it knows: nearest-robot greedy, global greedy, the Hungarian optimum). CBBA and ALLIANCE have their
// own agents (CbbaAgent.h, AllianceAgent.h).

#include <functional>
#include <map>
#include <memory>

#include "behaviour/allocation/HybridAllocator.h"
#include "behaviour/allocation/TeamWorld.h"

namespace splkit::alloc {

// Which task index a TaskId names: the world's tasks are put into auctioneers' task lists at the start,
// and every robot's agent reports what it performs as the world's task index (for measurement only).
using TaskIndex = std::map<std::pair<int, int>, int>;

class HybridAgent final : public Agent {
 public:
  HybridAgent(int index, HybridParams params, std::vector<TaskKind> kinds, std::shared_ptr<TaskIndex> tasks);
  // Makes this robot the auctioneer of world task `task` (call before the run).
  void auction(int task, const Task& site, int kind = 0);
  void step(const AgentSense& sense, std::span<const Delivery> inbox, std::vector<Payload>& out) override;
  int activeTask() const override;
  std::vector<int> plan() const override;
  double subsumption() const override { return allocator_.subsumption(); }
  std::vector<int> completedTasks() const override;
  HybridAllocator& allocator() { return allocator_; }
  const HybridAllocator& allocator() const { return allocator_; }
  // Task kinds this robot may bid for (the capability matrix's verdict), all by default.
  void setBidKinds(std::uint32_t kinds) { bidKinds_ = kinds; }

 private:
  int indexOf(const TaskId& id) const;
  HybridAllocator allocator_;
  std::shared_ptr<TaskIndex> tasks_;
  std::uint32_t bidKinds_ = ~0u;
  std::vector<Heard> heard_;
  std::vector<Outgoing> outgoing_;
};

// rows = robots (the ones listed in `robots`, in that order), cols = tasks still to do.
using Solver = std::function<Assignment(const Instance& instance, const Eigen::MatrixXd& utility)>;

struct ImplicitParams {
  double broadcastPeriod = 0.5;  // s between state messages
  double timeout = 2.0;          // s of silence after which a teammate is left out
  // A robot keeps its task unless the new assignment's total utility cost is lower by this fraction
  // (without it, assignments computed from slightly stale states flap).
  double hysteresis = 0.05;
};

class ImplicitAgent final : public Agent {
 public:
  ImplicitAgent(int index, int robots, Eigen::VectorXd criteriaWeights, Eigen::Vector3d scales, Solver solver,
                ImplicitParams params = {});
  void step(const AgentSense& sense, std::span<const Delivery> inbox, std::vector<Payload>& out) override;
  int activeTask() const override { return task_; }

 private:
  int index_;
  Eigen::VectorXd weights_;
  Eigen::Vector3d scales_;
  Solver solver_;
  ImplicitParams params_;
  std::vector<StateMessage> known_;
  std::vector<double> heardAt_;
  double lastSent_ = -1e9;
  int task_ = -1;
};

}  // namespace splkit::alloc
