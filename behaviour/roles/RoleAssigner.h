#pragma once
// Soccer roles as tasks (striker, supporter, defender, goalkeeper) given out by the hybrid allocator's
// decision rule: every robot shares its cost vector for every role (roleCosts in SoccerRoles.h), every
// robot evaluates the same AHP problem per role (each role's nature weighs time, energy and distance its
// own way) and takes the assignment of robots to roles with the highest total fitness. The robot that
// holds a role bids for it at (1 - hysteresis) of its costs, so near-equal costs do not make roles flap.
//
// Roles differ from the auctioned tasks in HybridAllocator: they never complete, every robot always holds
// one, and the best holder changes as the ball moves. So they are decided continuously from the latest
// shared costs (implicit coordination, the way SPL teams assign roles) instead of announce / bid / award
// rounds; the decision itself is the hybrid's joint AHP award. A teammate not heard from for
// staleSeconds is left out, so its role passes to the others (the behaviour layer's gamma).

#include <Eigen/Core>
#include <array>
#include <map>
#include <vector>

#include "behaviour/allocation/Ahp.h"
#include "behaviour/allocation/Problem.h"
#include "behaviour/roles/SoccerRoles.h"

namespace splkit::roles {

inline constexpr int kRoleCount = 4;

struct RoleParams {
  double hysteresis = 0.15;
  double staleSeconds = 3.0;
  ahp::Settings ahp;
  // Criteria weights per role (index = SoccerRole), from each role's nature (defaultNature).
  std::array<Eigen::Vector3d, kRoleCount> weights{
      defaultCriteriaWeights(SoccerRole::Goalkeeper), defaultCriteriaWeights(SoccerRole::Striker),
      defaultCriteriaWeights(SoccerRole::Supporter), defaultCriteriaWeights(SoccerRole::Defender)};
  // Which roles are filled first when there are fewer robots than roles.
  std::array<SoccerRole, kRoleCount> priority{SoccerRole::Goalkeeper, SoccerRole::Striker,
                                              SoccerRole::Defender, SoccerRole::Supporter};
};

struct RoleBid {
  int player = 0;
  double time = 0;                               // when it was heard (s)
  std::array<alloc::Costs, kRoleCount> costs{};  // by SoccerRole
};

class RoleAssigner {
 public:
  explicit RoleAssigner(RoleParams params = {});
  // The latest costs of a robot (this one's included).
  void update(const RoleBid& bid);
  // Decides every robot's role from the bids heard within staleSeconds of `now`. Robots beyond the
  // number of roles become supporters.
  const std::map<int, SoccerRole>& assign(double now);
  const std::map<int, SoccerRole>& roles() const { return roles_; }
  // How many times some robot's role changed so far.
  int changes() const { return changes_; }

 private:
  RoleParams params_;
  std::map<int, RoleBid> bids_;
  std::map<int, SoccerRole> roles_;
  int changes_ = 0;
};

}  // namespace splkit::roles
