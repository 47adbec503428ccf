#include "modules/behaviour/AuctionTraffic.h"

#include <algorithm>
#include <cmath>

namespace splkit {

AuctionTraffic::AuctionTraffic() : Module(kName, kDescription) {}

void AuctionTraffic::init() {
  identity_ = requireIdentity(environment().services, "AuctionTraffic");
  if (taskMax_() < taskMin_())
    throw std::runtime_error("AuctionTraffic: task_max_seconds < task_min_seconds");
  random_ = Random(static_cast<std::uint64_t>(seed_()) * 1000003ULL + identity_.teamNumber * 101ULL +
                   identity_.playerNumber);
}

void AuctionTraffic::post(const TeamMessage& m, double expiresIn, double dueIn) {
  pending_.messages.push_back({m, dueIn, expiresIn});
}

CostVector AuctionTraffic::costsFor(const TaskAnnouncement& a) {
  // Time, energy, distance: from the robot's position when it knows it, otherwise a guess; one in ten
  // bidders cannot estimate the energy (a missing cost, SPEC.md 7.1).
  CostVector c;
  c.count = 3;
  double distance = random_.uniform(0.5, 6.0);
  if (const RobotStateMessage* s = self_().get(); s && a.hasTarget)
    distance = std::hypot(a.targetX - s->x, a.targetY - s->y);
  c.value[0] = static_cast<float>(distance / 0.2 + random_.uniform(0.0, 5.0));
  c.value[1] = random_.uniform() < 0.1 ? std::nanf("") : static_cast<float>(random_.uniform(1.0, 50.0));
  c.value[2] = static_cast<float>(distance);
  return c;
}

void AuctionTraffic::cycle() {
  const double t = toSeconds(now());
  const double dt = std::max(0.0, t - lastCycle_);
  lastCycle_ = t;
  pending_.messages.clear();
  const GameControlData* game = game_().get();
  const bool playing = game && game->state == GameState::Playing;
  const RobotStateMessage* self = self_().get();
  const bool fallen = self && self->fallen;

  if (const TeamInbox* in = inbox_().get(); in && inbox_().writeTime() == now()) {
    for (const InboxEntry& e : in->messages)
      receive(e, t, fallen);
  }
  if (playing && !fallen && random_.uniform() < dt / (announceInterval_() * teamSize_())) announce(t);
  for (auto& [serial, au] : auctions_)
    runAuction(au, t);
  progressHeld(t);
  counts_.tasksHeld = held_.size();
  if (!pending_.messages.empty()) outbox_.set(pending_);
  status_.set(counts_);
}

void AuctionTraffic::receive(const InboxEntry& e, double t, bool fallen) {
  if (const auto* a = std::get_if<TaskAnnouncement>(&e.message)) {
    if (fallen) return;  // a robot that cannot act does not bid
    Bid b;
    b.task = a->task;
    b.round = a->round;
    b.auctioneer = a->task.origin;
    b.costs = costsFor(*a);
    post(b, std::max(0.1, a->biddingSeconds));
    ++counts_.bids;
  } else if (const auto* b = std::get_if<Bid>(&e.message)) {
    if (b->auctioneer != identity_.playerNumber) return;
    auto it = auctions_.find(b->task.serial);
    if (it == auctions_.end() || it->second.awarded || it->second.announcement.round != b->round) return;
    it->second.bids.push_back({static_cast<std::uint8_t>(e.player), summedCost(b->costs)});
  } else if (const auto* w = std::get_if<Award>(&e.message)) {
    if (w->winner != identity_.playerNumber) return;
    ++counts_.awardsReceived;
    held_.push_back({w->task, w->round, t, random_.uniform(taskMin_(), taskMax_()), -1e9});
  } else if (const auto* k = std::get_if<Acknowledgement>(&e.message)) {
    if (k->task.origin != identity_.playerNumber) return;
    auto it = auctions_.find(k->task.serial);
    if (it != auctions_.end()) it->second.lastAck = t;
  } else if (const auto* c = std::get_if<Completion>(&e.message)) {
    if (c->task.origin == identity_.playerNumber) auctions_.erase(c->task.serial);
  }
}

float AuctionTraffic::summedCost(const CostVector& costs) {
  // A missing cost counts as a high one.
  float sum = 0.0f;
  for (std::size_t k = 0; k < costs.count; ++k)
    sum += std::isnan(costs.value[k]) ? 100.0f : costs.value[k];
  return sum;
}

void AuctionTraffic::announce(double t) {
  TaskAnnouncement a;
  a.task = {identity_.playerNumber, serial_++};
  a.taskType = static_cast<std::uint8_t>(random_.next() % 4);
  a.criteria = 3;
  a.hasTarget = true;
  a.targetX = random_.uniform(-4.5, 4.5);
  a.targetY = random_.uniform(-3.0, 3.0);
  a.biddingSeconds = bidding_();
  auctions_[a.task.serial] = {a, t + bidding_() + 0.5, {}, false, t, 0};  // a little slack for delivery
  post(a, bidding_());
  ++counts_.announced;
}

void AuctionTraffic::runAuction(Auction& au, double t) {
  if (!au.awarded && t >= au.closes) {
    // The auctioneer bids too, with its own costs.
    au.bids.push_back({identity_.playerNumber, summedCost(costsFor(au.announcement))});
    const auto best = std::min_element(au.bids.begin(), au.bids.end(),
                                       [](const auto& a, const auto& b) { return a.second < b.second; });
    au.winner = best->first;
    au.awarded = true;
    au.lastAck = t;
    ++counts_.awards;
    if (au.winner == identity_.playerNumber) {
      held_.push_back(
          {au.announcement.task, au.announcement.round, t, random_.uniform(taskMin_(), taskMax_()), -1e9});
    } else {
      Award w;
      w.task = au.announcement.task;
      w.round = au.announcement.round;
      w.winner = au.winner;
      post(w, 2.0);
    }
  } else if (au.awarded && au.winner != identity_.playerNumber && t - au.lastAck > ackTimeout_()) {
    // Monitoring: no acknowledgement in time, so the task is announced again.
    au.announcement.round = static_cast<std::uint8_t>((au.announcement.round + 1) & 15);
    au.bids.clear();
    au.awarded = false;
    au.closes = t + bidding_() + 0.5;
    post(au.announcement, bidding_());
    ++counts_.reauctions;
    ++counts_.announced;
  }
}

void AuctionTraffic::progressHeld(double t) {
  for (auto h = held_.begin(); h != held_.end();) {
    const double progress = std::clamp((t - h->started) / h->duration, 0.0, 1.0);
    if (progress >= 1.0) {
      Completion c;
      c.task = h->task;
      c.round = h->round;
      post(c, 5.0, 1.0);
      ++counts_.completions;
      if (h->task.origin == identity_.playerNumber) auctions_.erase(h->task.serial);
      h = held_.erase(h);
      continue;
    }
    if (t - h->lastAck >= ackInterval_()) {
      h->lastAck = t;
      if (h->task.origin != identity_.playerNumber) {
        Acknowledgement k;
        k.task = h->task;
        k.round = h->round;
        k.progress = progress;
        post(k, ackInterval_(), ackInterval_() / 2);
        ++counts_.acks;
      }
      Heartbeat b;
      b.task = h->task;
      b.progress = progress;
      b.remainingCost = static_cast<float>((1.0 - progress) * h->duration);
      post(b, ackInterval_(), ackInterval_() / 2);
    }
    ++h;
  }
}

}  // namespace splkit
