#include "behaviour/allocation/HybridAllocator.h"

#include "behaviour/allocation/Hungarian.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace splkit::alloc {

namespace {

double distance(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (a - b).norm();
}

// Fitness of every bidder: AHP (SPEC.md 7.1), or the ablation's weighted sum of costs normalised by
// their mean over the bidders (negated, so that higher is better in both).
std::vector<double> fitnessOf(const std::vector<std::pair<int, Costs>>& bids, const Eigen::VectorXd& weights,
                              const HybridParams& params) {
  const Eigen::Index n = static_cast<Eigen::Index>(bids.size());
  Eigen::MatrixXd costs(n, kCriteria);
  for (Eigen::Index i = 0; i < n; ++i) {
    for (int k = 0; k < kCriteria; ++k)
      costs(i, k) = bids[static_cast<std::size_t>(i)].second[k];
  }
  std::vector<double> fitness(bids.size(), 0.0);
  if (params.useAhp) {
    const ahp::Evaluation e = ahp::evaluate(weights, costs, params.ahp);
    for (Eigen::Index i = 0; i < n; ++i)
      fitness[static_cast<std::size_t>(i)] = e.fitness(i);
    return fitness;
  }
  for (int k = 0; k < kCriteria; ++k) {
    double sum = 0;
    int count = 0;
    for (Eigen::Index i = 0; i < n; ++i) {
      if (std::isfinite(costs(i, k))) sum += costs(i, k), ++count;
    }
    const double mean = count > 0 && sum > 0 ? sum / count : 1.0;
    for (Eigen::Index i = 0; i < n; ++i) {
      // A missing cost counts as the worst seen, never as zero.
      const double c = std::isfinite(costs(i, k)) ? costs(i, k) : costs.col(k).maxCoeff();
      fitness[static_cast<std::size_t>(i)] -= weights(k) * (std::isfinite(c) ? c : mean) / mean;
    }
  }
  return fitness;
}

// Players ordered by fitness, best first (lower player number first on a tie, so every robot that heard
// the same bids ranks them the same way).
std::vector<int> orderByFitness(const std::vector<std::pair<int, Costs>>& bids,
                                const std::vector<double>& f) {
  std::vector<std::size_t> idx(bids.size());
  std::iota(idx.begin(), idx.end(), std::size_t{0});
  std::stable_sort(idx.begin(), idx.end(), [&](std::size_t a, std::size_t b) {
    if (f[a] != f[b]) return f[a] > f[b];
    return bids[a].first < bids[b].first;
  });
  std::vector<int> players;
  players.reserve(idx.size());
  for (std::size_t i : idx)
    players.push_back(bids[i].first);
  return players;
}

void putBid(std::vector<std::pair<int, Costs>>& bids, int player, const Costs& c) {
  for (auto& b : bids) {
    if (b.first == player) {
      b.second = c;
      return;
    }
  }
  bids.emplace_back(player, c);
  // Sorted by player so that every robot evaluates the same matrix in the same order.
  std::sort(bids.begin(), bids.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
}

CostVector toWire(const Costs& c) {
  CostVector v;
  v.count = kCriteria;
  for (int k = 0; k < kCriteria; ++k)
    v.value[static_cast<std::size_t>(k)] = static_cast<float>(c[k]);
  return v;
}

Costs fromWire(const CostVector& v) {
  Costs c;
  for (int k = 0; k < kCriteria; ++k) {
    c[k] = k < v.count ? static_cast<double>(v.value[static_cast<std::size_t>(k)])
                       : std::numeric_limits<double>::quiet_NaN();
  }
  return c;
}

}  // namespace

const char* eventName(AllocationEventKind k) {
  switch (k) {
    case AllocationEventKind::Announce:
      return "announce";
    case AllocationEventKind::Bid:
      return "bid";
    case AllocationEventKind::Award:
      return "award";
    case AllocationEventKind::Take:
      return "take";
    case AllocationEventKind::Ack:
      return "ack";
    case AllocationEventKind::Failure:
      return "failure";
    case AllocationEventKind::Reaward:
      return "re-award";
    case AllocationEventKind::Yield:
      return "yield";
    case AllocationEventKind::GiveUp:
      return "give-up";
    case AllocationEventKind::Completion:
      return "completion";
  }
  return "?";
}

HybridAllocator::HybridAllocator(std::uint8_t player, HybridParams params, std::vector<TaskKind> kinds)
    : params_(std::move(params)), kinds_(std::move(kinds)), self_(player) {}

TaskId HybridAllocator::addTask(int kind, const Task& site) {
  Auction a;
  a.task = TaskId{self_, nextSerial_++};
  a.kind = kind;
  a.site = site;
  a.round = 0;
  a.closesAt = -1;  // announce at the next step
  auctions_.push_back(a);
  return a.task;
}

HybridAllocator::Known* HybridAllocator::findKnown(const TaskId& id) {
  for (auto& k : known_) {
    if (k.task == id) return &k;
  }
  return nullptr;
}

HybridAllocator::Known& HybridAllocator::known(const TaskId& id) {
  if (Known* k = findKnown(id)) return *k;
  known_.push_back(Known{});
  known_.back().task = id;
  return known_.back();
}

HybridAllocator::Auction* HybridAllocator::findAuction(const TaskId& id) {
  for (auto& a : auctions_) {
    if (a.task == id) return &a;
  }
  return nullptr;
}

int HybridAllocator::planIndex(const TaskId& id) const {
  for (std::size_t i = 0; i < plan_.size(); ++i) {
    if (plan_[i].task == id) return static_cast<int>(i);
  }
  return -1;
}

void HybridAllocator::send(std::vector<Outgoing>& out, TeamMessage m, double expires) {
  out.push_back(Outgoing{std::move(m), expires});
  ++sent_;
}

void HybridAllocator::log(double now, AllocationEventKind kind, const TaskId& task, int round, int robot,
                          std::string detail) {
  events_.push_back(AllocationEvent{now, kind, task, round, robot, std::move(detail)});
}

double HybridAllocator::subsumption() const {
  if (plan_.empty() || !(plan_.front().task == layerTask_) || layer_.taskCount() == 0) return 0.0;
  return layer_.motivation(0);
}

double HybridAllocator::activeProgress(const SelfState& self) const {
  if (plan_.empty() || !plan_.front().started) return 0.0;
  const PlanEntry& e = plan_.front();
  if (e.startDistance <= e.site.radius) return 1.0;
  const double d = distance(self.robot.position, e.site.target);
  return std::clamp(1.0 - (d - e.site.radius) / (e.startDistance - e.site.radius), 0.0, 1.0);
}

// Marginal costs of inserting the task at its best place in the plan: after the active task (which is
// never pre-empted), choosing the place that reaches the new task soonest. A task already in the plan
// costs what is left of it, less the holder's hysteresis, so that near-equal re-auctions do not flap.
std::optional<Costs> HybridAllocator::bidCosts(const SelfState& self, const TaskId& id,
                                               const Task& site) const {
  const Robot& r = self.robot;
  const double speed = std::max(r.speed, 1e-3);
  const int held = planIndex(id);
  if (held >= 0) {
    double busy = 0;
    Eigen::Vector2d from = r.position;
    for (int i = 0; i < held; ++i) {
      busy += distance(from, plan_[static_cast<std::size_t>(i)].site.target) / speed;
      from = plan_[static_cast<std::size_t>(i)].site.target;
    }
    Costs c = taskCosts(r, from, busy, site);
    for (double& v : c)
      v *= 1.0 - params_.hysteresis;
    return c;
  }
  std::optional<Costs> best;
  double busy = 0;
  Eigen::Vector2d from = r.position;
  const std::size_t first = plan_.empty() ? 0 : 1;
  for (std::size_t p = 0; p <= plan_.size(); ++p) {
    if (p > 0) {
      busy += distance(from, plan_[p - 1].site.target) / speed;
      from = plan_[p - 1].site.target;
    }
    if (p < first) continue;
    Costs c = taskCosts(r, from, busy, site);
    if (p < plan_.size()) {
      // Inserting delays every later task by the detour.
      const Eigen::Vector2d& next = plan_[p].site.target;
      const double detour = distance(from, site.target) + distance(site.target, next) - distance(from, next);
      c[0] += detour / speed * static_cast<double>(plan_.size() - p);
      c[1] = detour * r.energyPerMetre / std::max(r.battery, 0.05);
      c[2] = detour;
    }
    if (!best || c[0] < (*best)[0]) best = c;
  }
  return best;
}

std::vector<int> HybridAllocator::rank(const Known& k) const {
  if (k.bids.empty()) return {};
  const Eigen::VectorXd& w = kinds_.at(static_cast<std::size_t>(k.kind)).criteriaWeights;
  return orderByFitness(k.bids, fitnessOf(k.bids, w, params_));
}

void HybridAllocator::announce(double now, const SelfState& self, Auction& a, std::vector<Outgoing>& out) {
  a.open = true;
  a.closesAt = now + params_.biddingSeconds;
  a.bids.clear();
  a.winner = 0;
  TaskAnnouncement m;
  m.task = a.task;
  m.round = static_cast<std::uint8_t>(a.round & 15);
  m.taskType = static_cast<std::uint8_t>(a.kind);
  m.criteria = kCriteria;
  m.hasTarget = true;
  m.targetX = a.site.target.x();
  m.targetY = a.site.target.y();
  m.biddingSeconds = params_.biddingSeconds;
  send(out, m, params_.biddingSeconds);
  log(now, AllocationEventKind::Announce, a.task, a.round, self_);
  Known& k = known(a.task);
  k.kind = a.kind;
  k.site = a.site;
  k.auctioneer = self_;
  if (a.round > k.round || !k.auctionOpen) k.bids.clear();
  k.round = a.round;
  k.auctionOpen = true;
  k.openSince = now;
  // The auctioneer bids like everyone else, and says so: teammates rank every bidder for take-overs.
  const bool gaveUp = std::find(gaveUp_.begin(), gaveUp_.end(), a.task) != gaveUp_.end();
  if (((self.bidKinds >> a.kind) & 1u) == 0 || gaveUp) return;
  const std::optional<Costs> c = bidCosts(self, a.task, a.site);
  if (!c) return;
  putBid(a.bids, self_, *c);
  putBid(k.bids, self_, *c);
  Bid b;
  b.task = a.task;
  b.round = m.round;
  b.auctioneer = self_;
  b.costs = toWire(*c);
  send(out, b, params_.biddingSeconds);
}

void HybridAllocator::take(double now, const SelfState& self, const TaskId& id, int kind, const Task& site,
                           int round, const std::string& why) {
  Known& k = known(id);
  k.kind = kind;
  k.site = site;
  k.round = round;
  k.holder = self_;
  k.lastHeard = now;
  k.auctionOpen = false;
  const int held = planIndex(id);
  if (held >= 0) {
    plan_[static_cast<std::size_t>(held)].round = round;
    return;
  }
  PlanEntry e;
  e.task = id;
  e.kind = kind;
  e.site = site;
  e.round = round;
  e.since = now;
  // The same place the bid was computed for: the one that reaches the task soonest.
  std::size_t bestPos = plan_.size();
  double bestTime = std::numeric_limits<double>::infinity();
  double busy = 0;
  Eigen::Vector2d from = self.robot.position;
  const double speed = std::max(self.robot.speed, 1e-3);
  for (std::size_t p = 0; p <= plan_.size(); ++p) {
    if (p > 0) {
      busy += distance(from, plan_[p - 1].site.target) / speed;
      from = plan_[p - 1].site.target;
    }
    if (p == 0 && !plan_.empty()) continue;
    const double t = busy + distance(from, site.target) / speed;
    if (t < bestTime) bestTime = t, bestPos = p;
  }
  plan_.insert(plan_.begin() + static_cast<std::ptrdiff_t>(bestPos), e);
  log(now, AllocationEventKind::Take, id, round, self_, why);
}

void HybridAllocator::drop(const TaskId& id) {
  const int held = planIndex(id);
  if (held < 0) return;
  plan_.erase(plan_.begin() + held);
  if (held == 0) layerTask_ = TaskId{}, otherHolderHeard_ = -1e9;
}

void HybridAllocator::hear(double now, const SelfState& self, const Heard& h, std::vector<Outgoing>& out) {
  const int from = h.from;
  if (from == self_) return;
  if (const auto* a = std::get_if<TaskAnnouncement>(&h.message)) {
    hearAnnouncement(now, self, from, *a, out);
  } else if (const auto* b = std::get_if<Bid>(&h.message)) {
    hearBid(now, from, *b);
  } else if (const auto* w = std::get_if<Award>(&h.message)) {
    hearAward(now, self, from, *w, out);
  } else if (const auto* ack = std::get_if<Acknowledgement>(&h.message)) {
    hearProgress(now, from, ack->task, ack->round, ack->progress, false, out);
  } else if (const auto* hb = std::get_if<Heartbeat>(&h.message)) {
    hearProgress(now, from, hb->task, hb->round, hb->progress, true, out);
  } else if (const auto* c = std::get_if<Completion>(&h.message)) {
    hearCompletion(now, from, *c);
  }
}

void HybridAllocator::hearAnnouncement(double now, const SelfState& self, int from, const TaskAnnouncement& a,
                                       std::vector<Outgoing>& out) {
  Known& k = known(a.task);
  if (k.done || a.round < k.round) return;
  if (a.taskType >= kinds_.size()) return;  // a kind this robot has no nature for: it cannot bid
  // Bids may overtake their announcement on the radio: keep those of this round.
  if (a.round > k.round) k.bids.clear();
  k.round = a.round;
  k.kind = a.taskType;
  k.site.target = Eigen::Vector2d(a.targetX, a.targetY);
  k.auctioneer = from;
  k.auctionOpen = true;
  k.openSince = now;
  const bool allowed = ((self.bidKinds >> a.taskType) & 1u) != 0;
  const bool gaveUp = std::find(gaveUp_.begin(), gaveUp_.end(), a.task) != gaveUp_.end();
  if (!allowed || gaveUp) return;
  const std::optional<Costs> c = bidCosts(self, a.task, k.site);
  if (!c) return;
  putBid(k.bids, self_, *c);
  Bid b;
  b.task = a.task;
  b.round = a.round;
  b.auctioneer = static_cast<std::uint8_t>(from);
  b.costs = toWire(*c);
  send(out, b, std::max(0.05, a.biddingSeconds));
  log(now, AllocationEventKind::Bid, a.task, a.round, self_);
}

void HybridAllocator::hearBid(double now, int from, const Bid& b) {
  Known& k = known(b.task);
  if (k.done || b.round < k.round) return;
  if (b.round > k.round) {
    // A bid for a round whose announcement has not arrived (yet): the round is open.
    k.round = b.round;
    k.bids.clear();
    k.auctionOpen = true;
    k.openSince = now;
  }
  putBid(k.bids, from, fromWire(b.costs));
  if (Auction* a = findAuction(b.task); a && a->open && a->round == b.round) {
    putBid(a->bids, from, fromWire(b.costs));
  }
}

// A teammate still works on (or takes over) a task this robot knows is done: it missed every completion,
// so this robot says so, once.
void HybridAllocator::echoCompletion(Known& k, const TaskId& task, std::vector<Outgoing>& out) {
  if (!k.done || k.completionEchoed) return;
  k.completionEchoed = true;
  Completion c;
  c.task = task;
  c.round = static_cast<std::uint8_t>(k.round & 15);
  send(out, c, params_.ackPeriod);
}

void HybridAllocator::hearAward(double now, const SelfState& self, int from, const Award& w,
                                std::vector<Outgoing>& out) {
  Known& k = known(w.task);
  echoCompletion(k, w.task, out);
  if (k.done || w.round < k.round) return;
  if (w.round == k.round && k.holder != 0 && k.holder != w.winner && !k.auctionOpen) {
    // Two awards of one round (two robots took over at once): the lower player number keeps it.
    if (w.winner > k.holder) return;
  }
  if (k.holder != 0 && k.holder != w.winner && w.round > k.round) {
    log(now, AllocationEventKind::Reaward, w.task, w.round, w.winner);
  }
  const bool newRound = w.round > k.round;
  k.round = w.round;
  // The ranking is worked out when a take-over needs it (AHP over every bid of the round is not free).
  if (!k.bids.empty() && !newRound) k.rankedBids = k.bids, k.rankingStale = true;
  k.holder = w.winner;
  k.auctionOpen = false;
  k.lastHeard = now;
  k.progress = 0;
  k.progressAt = now;
  k.active = false;
  if (w.winner == self_) {
    take(now, self, w.task, k.kind, k.site, w.round, "awarded by " + std::to_string(from));
    lastAck_ = -1e9;  // acknowledge at once
  } else if (const int held = planIndex(w.task); held >= 0) {
    drop(w.task);
    log(now, AllocationEventKind::Yield, w.task, w.round, self_, "awarded to " + std::to_string(w.winner));
  }
  if (Auction* a = findAuction(w.task); a && w.round >= a->round && from != self_) {
    // A teammate took the task over (or won a round this robot did not run): monitor the new holder.
    a->round = w.round;
    a->open = false;
    a->winner = w.winner;
    a->awardedAt = now;
    a->lastAck = now;
    a->acknowledged = true;
  }
}

void HybridAllocator::hearCompletion(double now, int from, const Completion& c) {
  Known& k = known(c.task);
  if (!k.done) log(now, AllocationEventKind::Completion, c.task, c.round, from, c.success ? "" : "failed");
  k.done = true;
  drop(c.task);
  if (Auction* mine = findAuction(c.task)) mine->done = true;
}

// An acknowledgement or (active: true) a heartbeat: who holds the task, and how far it has got.
void HybridAllocator::hearProgress(double now, int from, const TaskId& task, int round, double progress,
                                   bool active, std::vector<Outgoing>& out) {
  Known& k = known(task);
  echoCompletion(k, task, out);
  if (k.done || round < k.round) return;
  const bool missedAward = k.auctionOpen && round == k.round && now - k.openSince > params_.biddingSeconds;
  if (round > k.round || k.holder == 0 || missedAward) {
    // An acknowledgement of an award this robot did not hear.
    k.round = round;
    k.holder = from;
    k.auctionOpen = false;
    k.progress = progress;
    k.progressAt = now;
  }
  if (k.holder == from) {
    k.lastHeard = now;
    k.active = active;
    if (progress > k.progress + params_.stallProgress || !active) {
      k.progress = std::max(k.progress, progress);
      k.progressAt = now;
    }
  } else if (from < k.holder && round == k.round) {
    k.holder = from;
    k.lastHeard = now;
    k.progressAt = now;
  }
  if (Auction* a = findAuction(task); a && !a->done && a->winner == from && round >= a->round) {
    a->acknowledged = true;
    a->lastAck = now;
  }
  if (const int held = planIndex(task); held >= 0) {
    const PlanEntry& mine = plan_[static_cast<std::size_t>(held)];
    if (round > mine.round) {
      drop(task);
      log(now, AllocationEventKind::Yield, task, round, self_,
          "round " + std::to_string(round) + " held by " + std::to_string(from));
    } else if (held == 0 && from < self_) {
      // Another robot performs this robot's active task in the same round: the behaviour layer's
      // inter_com (only a lower player number counts, so that exactly one of the two yields). A new stream
      // of such messages resets the subsumption (SPEC.md 7.4).
      otherHolderHeard_ = now;
      if (layerTask_ == task && layer_.taskCount() > 0) layer_.heard(0, from, now);
    }
  }
}

// The bidder that the best joint assignment of bidders to every open auction gives task `a`, or 0 when
// the assignment leaves it out (more tasks than bidders) or only this auction is open.
int HybridAllocator::jointWinner(const Auction& a, const std::vector<double>& fitness) const {
  // Every auctioneer must solve the very same problem, ties included: tasks in TaskId order, bidders in
  // player order.
  struct Column {
    TaskId task;
    const std::vector<std::pair<int, Costs>>* bids;
    int kind;
  };
  std::vector<Column> columns{{a.task, &a.bids, a.kind}};
  for (const Known& k : known_) {
    if (k.done || k.task == a.task || !k.auctionOpen || k.bids.empty()) continue;
    if (k.kind < 0 || static_cast<std::size_t>(k.kind) >= kinds_.size()) continue;
    columns.push_back({k.task, &k.bids, k.kind});
  }
  if (columns.size() == 1) return 0;
  std::sort(columns.begin(), columns.end(), [](const Column& x, const Column& y) {
    return x.task.origin != y.task.origin ? x.task.origin < y.task.origin : x.task.serial < y.task.serial;
  });
  std::vector<int> bidders;
  for (const Column& c : columns) {
    for (const auto& b : *c.bids) {
      if (std::find(bidders.begin(), bidders.end(), b.first) == bidders.end()) bidders.push_back(b.first);
    }
  }
  std::sort(bidders.begin(), bidders.end());
  auto row = [&](int player) {
    return static_cast<Eigen::Index>(std::lower_bound(bidders.begin(), bidders.end(), player) -
                                     bidders.begin());
  };
  // Cost = 1 - fitness; a bidder that did not bid for a task cannot get it (a cost above any real one).
  constexpr double kNoBid = 10.0;
  Eigen::MatrixXd cost = Eigen::MatrixXd::Constant(static_cast<Eigen::Index>(bidders.size()),
                                                   static_cast<Eigen::Index>(columns.size()), kNoBid);
  Eigen::Index mine = 0;
  for (std::size_t c = 0; c < columns.size(); ++c) {
    const auto col = static_cast<Eigen::Index>(c);
    const bool own = columns[c].task == a.task;
    if (own) mine = col;
    const std::vector<double> f =
        own ? fitness
            : fitnessOf(*columns[c].bids, kinds_[static_cast<std::size_t>(columns[c].kind)].criteriaWeights,
                        params_);
    for (std::size_t i = 0; i < columns[c].bids->size(); ++i)
      cost(row((*columns[c].bids)[i].first), col) = 1.0 - f[i];
  }
  const Solution s = hungarian(cost);
  const int r = s.assignment[static_cast<std::size_t>(mine)];
  if (r < 0 || cost(r, mine) >= kNoBid) return 0;
  return bidders[static_cast<std::size_t>(r)];
}

void HybridAllocator::closeAuction(double now, const SelfState& self, Auction& a,
                                   std::vector<Outgoing>& out) {
  a.open = false;
  Known& k = known(a.task);
  // A robot seen failing at this task (silent, stalled, never acknowledging) does not get it back: a
  // stuck robot still bids, and would otherwise win its task again and again.
  if (!k.failed.empty()) {
    std::vector<std::pair<int, Costs>> kept;
    for (const auto& b : a.bids) {
      if (std::find(k.failed.begin(), k.failed.end(), b.first) == k.failed.end()) kept.push_back(b);
    }
    if (!kept.empty()) a.bids = std::move(kept);
  }
  if (a.bids.empty()) {
    // Nobody could bid (or every bid was lost): try again in the next round.
    a.round = std::min(a.round + 1, 15);
    announce(now, self, a, out);
    return;
  }
  const Eigen::VectorXd& w = kinds_.at(static_cast<std::size_t>(a.kind)).criteriaWeights;
  const std::vector<double> f = fitnessOf(a.bids, w, params_);
  const std::vector<int> order = orderByFitness(a.bids, f);
  int winner = order.front();
  if (params_.jointAward) {
    if (const int joint = jointWinner(a, f); joint > 0) winner = joint;
  }
  Decision d;
  d.task = a.task;
  d.round = a.round;
  for (std::size_t i = 0; i < a.bids.size(); ++i)
    d.bidders.push_back(a.bids[i].first), d.fitness.push_back(f[i]);
  d.winner = winner;
  decisions_.push_back(d);
  a.winner = winner;
  a.awardedAt = now;
  a.lastAck = now;
  a.acknowledged = a.winner == self_;
  a.awardRepeated = false;
  k.ranking = order;
  k.rankingStale = false;
  k.bids = a.bids;
  k.auctionOpen = false;
  k.round = a.round;
  const int previous = k.holder;
  k.holder = a.winner;
  k.lastHeard = now;
  k.progress = 0;
  k.progressAt = now;
  Award m;
  m.task = a.task;
  m.round = static_cast<std::uint8_t>(a.round & 15);
  m.winner = static_cast<std::uint8_t>(a.winner);
  send(out, m, params_.ackTimeout);
  log(now,
      a.round > 0 && previous != 0 && previous != a.winner ? AllocationEventKind::Reaward
                                                           : AllocationEventKind::Award,
      a.task, a.round, a.winner);
  if (a.winner == self_) {
    take(now, self, a.task, a.kind, a.site, a.round, "own auction");
  } else if (planIndex(a.task) >= 0) {
    drop(a.task);
    log(now, AllocationEventKind::Yield, a.task, a.round, self_,
        "re-auctioned to " + std::to_string(a.winner));
  }
}

// How long a holder may stay silent before it counts as failed: gamma, or as many heartbeat periods as
// make that many losses in a row less likely than 1 in 1000 at the loss this robot has seen from it.
double HybridAllocator::silenceAllowed(int player) const {
  const double loss = player >= 0 && static_cast<std::size_t>(player) < lossEstimate_.size()
                          ? lossEstimate_[static_cast<std::size_t>(player)]
                          : 0.0;
  if (loss < 0.01) return params_.gamma;
  const double inARow = std::ceil(std::log(1e-3) / std::log(std::min(loss, 0.9)));
  return std::max(params_.gamma, (inARow + 1.0) * params_.ackPeriod);
}

void HybridAllocator::monitor(double now, const SelfState& self, std::vector<Outgoing>& out) {
  for (Auction& a : auctions_) {
    if (a.done || a.open || a.winner == 0 || a.winner == self_) continue;
    if (!a.acknowledged && !a.awardRepeated && now - a.awardedAt > params_.awardRepeat) {
      Award m;
      m.task = a.task;
      m.round = static_cast<std::uint8_t>(a.round & 15);
      m.winner = static_cast<std::uint8_t>(a.winner);
      send(out, m, params_.ackTimeout);
      a.awardRepeated = true;
    }
    if (now - a.lastAck > std::max(params_.ackTimeout, silenceAllowed(a.winner) + params_.ackPeriod) &&
        a.round < 15) {
      log(now, AllocationEventKind::Failure, a.task, a.round, a.winner, "no acknowledgement");
      if (Known* k = findKnown(a.task)) k->failed.push_back(a.winner);
      ++a.round;
      announce(now, self, a, out);
    }
  }
  if (!params_.useBehaviourLayer) return;
  for (Known& k : known_) {
    if (k.done || k.holder == 0 || k.holder == self_ || k.round >= 15) continue;
    if (((self.bidKinds >> k.kind) & 1u) == 0) continue;
    if (std::find(gaveUp_.begin(), gaveUp_.end(), k.task) != gaveUp_.end()) continue;
    if (k.auctionOpen && now - k.openSince < params_.biddingSeconds + params_.gamma) continue;
    // Cheap test first: nothing can be due before gamma of silence or stallSeconds without progress.
    if (now - k.lastHeard <= std::max(params_.gamma, silenceAllowed(k.holder)) &&
        !(k.active && now - k.progressAt > params_.stallSeconds) && !k.auctionOpen)
      continue;
    if (k.rankingStale) {
      Known tmp;
      tmp.kind = k.kind;
      tmp.bids = k.rankedBids;
      k.ranking = rank(tmp);
      k.rankingStale = false;
    }
    // This robot's place among the teammates that could take over: the auction's ranking without the
    // holder and without robots that have been silent for gamma.
    std::size_t pos = 0;
    bool ranked = false;
    for (int p : k.ranking) {
      if (p == k.holder) continue;
      if (p == self_) {
        ranked = true;
        break;
      }
      if (p >= 0 && p < static_cast<int>(lastFrom_.size()) &&
          now - lastFrom_[static_cast<std::size_t>(p)] > params_.gamma)
        continue;
      ++pos;
    }
    if (!ranked) pos = k.ranking.size();
    const double allowed = silenceAllowed(k.holder);
    const double wait = allowed + params_.gamma * static_cast<double>(pos);
    const bool silent = now - k.lastHeard > wait;
    const bool stalled =
        k.active && now - k.progressAt > params_.stallSeconds + params_.gamma * static_cast<double>(pos);
    const bool dead = k.auctionOpen;  // the auction was announced and never closed
    if (!silent && !stalled && !dead) continue;
    const int failed = k.holder;
    k.failed.push_back(failed);
    log(now, AllocationEventKind::Failure, k.task, k.round, failed,
        dead     ? "auction never closed"
        : silent ? "holder silent"
                 : "holder makes no progress");
    const int round = k.round + 1;
    Award m;
    m.task = k.task;
    m.round = static_cast<std::uint8_t>(round);
    m.winner = self_;
    send(out, m, params_.ackTimeout);
    log(now, AllocationEventKind::Reaward, k.task, round, self_, "take-over");
    k.round = round;
    take(now, self, k.task, k.kind, k.site, round, "take-over from " + std::to_string(failed));
    lastAck_ = -1e9;
  }
}

void HybridAllocator::executeActive(double now, const SelfState& self, std::vector<Outgoing>& out) {
  if (plan_.empty()) return;
  PlanEntry& e = plan_.front();
  beginActive(now, self, e);
  const double d = distance(self.robot.position, e.site.target);
  if (d <= e.site.radius) {
    completeActive(now, e, out);
    return;
  }
  if (now - lastAck_ >= params_.ackPeriod) {
    lastAck_ = now;
    acknowledgePlan(now, self, d, out);
  }
  if (params_.reauctionQueued) reauctionQueued(now, self, out);
  if (!params_.useBehaviourLayer) return;
  applySubsumption(now, self, e, out);
}

// The first cycle of a task at the front of the plan: its progress starts here, and the behaviour layer
// watches it from now on.
void HybridAllocator::beginActive(double now, const SelfState& self, PlanEntry& e) {
  if (!e.started) {
    e.started = true;
    e.since = now;
    e.startDistance = distance(self.robot.position, e.site.target);
  }
  if (!(layerTask_ == e.task)) {
    BehaviourParams bp = params_.behaviour;
    bp.gamma = params_.gamma;
    layer_.configure({bp}, now);
    layer_.setActive(0, now);
    layerTask_ = e.task;
  }
}

void HybridAllocator::completeActive(double now, const PlanEntry& e, std::vector<Outgoing>& out) {
  Completion c;
  c.task = e.task;
  c.round = static_cast<std::uint8_t>(e.round & 15);
  send(out, c, params_.ackPeriod);
  // The repeats go in later packets (one packet lost must not hide the completion).
  for (int i = 1; i < params_.completionRepeats; ++i)
    completions_.push_back({now + i * params_.ackPeriod, c});
  log(now, AllocationEventKind::Completion, e.task, e.round, self_);
  Known& k = known(e.task);
  k.done = true;
  if (Auction* a = findAuction(e.task)) a->done = true;
  const TaskId id = e.task;
  drop(id);
}

// A heartbeat for the active task (distanceToGo to its target), an acknowledgement for every queued one.
void HybridAllocator::acknowledgePlan(double now, const SelfState& self, double distanceToGo,
                                      std::vector<Outgoing>& out) {
  for (std::size_t i = 0; i < plan_.size(); ++i) {
    const PlanEntry& p = plan_[i];
    if (i == 0) {
      Heartbeat hb;
      hb.task = p.task;
      hb.round = static_cast<std::uint8_t>(p.round & 15);
      hb.progress = activeProgress(self);
      hb.remainingCost = static_cast<float>(distanceToGo / std::max(self.robot.speed, 1e-3));
      send(out, hb, params_.ackPeriod);
    } else {
      Acknowledgement a;
      a.task = p.task;
      a.round = static_cast<std::uint8_t>(p.round & 15);
      a.progress = 0;
      send(out, a, params_.ackPeriod);
    }
    log(now, AllocationEventKind::Ack, p.task, p.round, self_);
  }
}

HybridAllocator::Auction& HybridAllocator::auctionFor(const TaskId& id, int kind, const Task& site) {
  if (Auction* a = findAuction(id)) return *a;
  auctions_.push_back(Auction{});
  Auction& a = auctions_.back();
  a.task = id;
  a.kind = kind;
  a.site = site;
  return a;
}

// Plan repair: a won task that has waited behind the active one for a while goes back to the team once.
void HybridAllocator::reauctionQueued(double now, const SelfState& self, std::vector<Outgoing>& out) {
  for (std::size_t i = 1; i < plan_.size(); ++i) {
    PlanEntry& q = plan_[i];
    if (q.reauctioned || now - q.since < params_.queuedReauctionDelay) continue;
    q.reauctioned = true;
    Auction& a = auctionFor(q.task, q.kind, q.site);
    a.round = std::min(q.round + 1, 15);
    a.done = false;
    q.round = a.round;
    announce(now, self, a, out);
  }
}

// Subsumption of the active task (SPEC.md 7.4), kept by the behaviour layer.
void HybridAllocator::applySubsumption(double now, const SelfState& self, const PlanEntry& e,
                                       std::vector<Outgoing>& out) {
  const BehaviourUpdate u = layer_.step(now);
  if (!u.has(EventKind::KilledAtThreshold, 0)) return;
  const double activeFor = now - e.since;
  const bool otherDoesIt = now - otherHolderHeard_ < params_.gamma;
  const TaskId id = e.task;
  const int round = e.round;
  const int kind = e.kind;
  const Task site = e.site;
  drop(id);
  if (otherDoesIt) {
    log(now, AllocationEventKind::Yield, id, round, self_, "a teammate performs it");
    return;
  }
  // Held too long: give it up and let the team have it (this robot no longer bids for it).
  log(now, AllocationEventKind::GiveUp, id, round, self_, "active for " + std::to_string(activeFor) + " s");
  gaveUp_.push_back(id);
  Auction& a = auctionFor(id, kind, site);
  a.done = false;
  a.round = std::min(round + 1, 15);
  announce(now, self, a, out);
}

void HybridAllocator::step(double now, const SelfState& self, std::span<const Heard> inbox,
                           std::vector<Outgoing>& out) {
  for (auto it = completions_.begin(); it != completions_.end();) {
    if (it->first <= now) {
      send(out, it->second, params_.ackPeriod);
      it = completions_.erase(it);
    } else {
      ++it;
    }
  }
  for (const Heard& h : inbox) {
    if (h.from < lastFrom_.size()) lastFrom_[h.from] = now;
    if (std::holds_alternative<Heartbeat>(h.message) && h.from < lastHeartbeat_.size()) {
      const double gap = now - lastHeartbeat_[h.from];
      if (gap > 0.5 * params_.ackPeriod && gap < 20.0 * params_.ackPeriod) {
        const double missed = std::max(0.0, std::round(gap / params_.ackPeriod) - 1.0);
        lossEstimate_[h.from] = 0.9 * lossEstimate_[h.from] + 0.1 * (missed / (missed + 1.0));
      }
      lastHeartbeat_[h.from] = now;
    }
    hear(now, self, h, out);
  }
  for (Auction& a : auctions_) {
    if (a.done) continue;
    if (a.closesAt < 0) {
      announce(now, self, a, out);
    } else if (a.open && now >= a.closesAt) {
      closeAuction(now, self, a, out);
    }
  }
  monitor(now, self, out);
  executeActive(now, self, out);
}

}  // namespace splkit::alloc
