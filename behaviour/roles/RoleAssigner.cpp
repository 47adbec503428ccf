#include "behaviour/roles/RoleAssigner.h"

#include <algorithm>

#include "behaviour/allocation/Hungarian.h"

namespace splkit::roles {

RoleAssigner::RoleAssigner(RoleParams params) : params_(std::move(params)) {}

void RoleAssigner::update(const RoleBid& bid) {
  bids_[bid.player] = bid;
}

const std::map<int, SoccerRole>& RoleAssigner::assign(double now) {
  std::vector<const RoleBid*> live;
  for (const auto& [player, bid] : bids_) {
    if (now - bid.time <= params_.staleSeconds) live.push_back(&bid);
  }
  std::map<int, SoccerRole> next;
  if (live.empty()) {
    roles_.clear();
    return roles_;
  }
  const auto n = static_cast<Eigen::Index>(live.size());
  const std::size_t filled = std::min<std::size_t>(live.size(), kRoleCount);
  // Robots x roles cost of 1 - AHP fitness: the joint assignment maximises the total fitness.
  Eigen::MatrixXd cost(n, static_cast<Eigen::Index>(filled));
  for (std::size_t c = 0; c < filled; ++c) {
    const SoccerRole role = params_.priority[c];
    const auto r = static_cast<std::size_t>(role);
    Eigen::MatrixXd costs(n, alloc::kCriteria);
    for (Eigen::Index i = 0; i < n; ++i) {
      const RoleBid& b = *live[static_cast<std::size_t>(i)];
      const auto held = roles_.find(b.player);
      const double discount = held != roles_.end() && held->second == role ? 1.0 - params_.hysteresis : 1.0;
      for (int k = 0; k < alloc::kCriteria; ++k)
        costs(i, k) = b.costs[r][static_cast<std::size_t>(k)] * discount;
    }
    const ahp::Evaluation e = ahp::evaluate(params_.weights[r], costs, params_.ahp);
    for (Eigen::Index i = 0; i < n; ++i)
      cost(i, static_cast<Eigen::Index>(c)) = 1.0 - e.fitness(i);
  }
  // With fewer robots than roles the columns are the first roles by priority; Hungarian fills each.
  const alloc::Solution s = alloc::hungarian(cost);
  for (std::size_t c = 0; c < filled; ++c) {
    const int row = s.assignment[c];
    if (row >= 0) next[live[static_cast<std::size_t>(row)]->player] = params_.priority[c];
  }
  for (const RoleBid* b : live) {
    if (!next.count(b->player)) next[b->player] = SoccerRole::Supporter;
  }
  for (const auto& [player, role] : next) {
    const auto old = roles_.find(player);
    if (old != roles_.end() && old->second != role) ++changes_;
  }
  roles_ = std::move(next);
  return roles_;
}

}  // namespace splkit::roles
