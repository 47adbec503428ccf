#include "behaviour/allocation/CbbaAgent.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <variant>

namespace splkit::alloc {
namespace {

constexpr double kCbbaNever = -std::numeric_limits<double>::infinity();
// Steps land on multiples of dt that are not exact in binary; a broadcast due "now" must not slip a step.
constexpr double kCbbaTimeSlack = 1e-9;

// (yA, zA) beats (yB, zB): the higher bid, and between equal bids the lower robot index, so every robot
// breaks a tie the same way. "No winner" (z = -1, y = 0) loses to any positive bid and to nothing else.
bool beats(double yA, int zA, double yB, int zB) {
  if (yA > yB) return true;
  if (yA < yB) return false;
  return zA >= 0 && zB >= 0 && zA < zB;
}

// The newest stamp the sender of `message` has of robot m (of itself: when it sent the message).
double senderStamp(const BundleMessage& message, int from, int m) {
  const auto mm = static_cast<std::size_t>(m);
  double stamp = mm < message.timestamps.size() ? message.timestamps[mm] : kCbbaNever;
  if (m == from) stamp = std::max(stamp, message.sentAt);
  return stamp;
}

void requireCbbaPositive(double value, const char* what) {
  if (!(value > 0) || !std::isfinite(value)) {
    throw std::invalid_argument(std::string("CbbaAgent: ") + what + " must be positive and finite, got " +
                                std::to_string(value));
  }
}

}  // namespace

CbbaAgent::CbbaAgent(int index, int robots, Eigen::VectorXd criteriaWeights, Eigen::Vector3d scales,
                     CbbaParams params)
    : index_(index), robots_(robots), weights_(std::move(criteriaWeights)), scales_(scales), params_(params) {
  if (robots < 1 || index < 0 || index >= robots) {
    throw std::invalid_argument("CbbaAgent: index " + std::to_string(index) + " outside 0.." +
                                std::to_string(robots - 1));
  }
  if (params_.bundleSize < 1) {
    throw std::invalid_argument("CbbaAgent: bundleSize must be at least 1, got " +
                                std::to_string(params_.bundleSize));
  }
  if (weights_.size() < kCriteria) {
    throw std::invalid_argument("CbbaAgent: " + std::to_string(weights_.size()) +
                                " criteria weights, expected " + std::to_string(kCriteria));
  }
  requireCbbaPositive(params_.broadcastPeriod, "broadcastPeriod");
  requireCbbaPositive(params_.staleTimeout, "staleTimeout");
  if (!std::isfinite(params_.scoreOffset))
    throw std::invalid_argument("CbbaAgent: scoreOffset is not finite");
  for (int k = 0; k < kCriteria; ++k)
    requireCbbaPositive(scales_(k), "scale");
  s_.assign(static_cast<std::size_t>(robots), kCbbaNever);
  lastDirect_.assign(static_cast<std::size_t>(robots), kCbbaNever);
}

void CbbaAgent::ensureTasks(std::size_t count) {
  if (count <= y_.size()) return;
  y_.resize(count, 0.0);
  z_.resize(count, -1);
  done_.resize(count, false);
}

int CbbaAgent::activeTask() const {
  for (int j : path_) {
    if (z_[static_cast<std::size_t>(j)] == index_) return j;
  }
  return -1;
}

bool CbbaAgent::isStale(int robot, double stamp, double now) const {
  return robot != index_ && stamp < now - params_.staleTimeout;
}

void CbbaAgent::removeFromPath(int task) {
  std::erase(path_, task);
}

void CbbaAgent::dropDone(const AgentSense& sense) {
  if (sense.done == nullptr) return;
  const std::vector<bool>& done = *sense.done;
  ensureTasks(done.size());
  for (std::size_t j = 0; j < done.size(); ++j) {
    if (!done[j]) continue;
    done_[j] = true;
    y_[j] = 0;
    z_[j] = -1;
    const int task = static_cast<int>(j);
    std::erase(bundle_, task);
    removeFromPath(task);
  }
}

void CbbaAgent::dropStale(double now) {
  for (std::size_t j = 0; j < z_.size(); ++j) {
    const int m = z_[j];
    if (m >= 0 && isStale(m, s_[static_cast<std::size_t>(m)], now)) {
      y_[j] = 0;
      z_[j] = -1;
    }
  }
}

void CbbaAgent::receive(int from, const BundleMessage& message, double now) {
  if (from < 0 || from >= robots_ || from == index_) return;
  const auto k = static_cast<std::size_t>(from);
  // A message overtaken by a newer one from the same sender would roll its claims back.
  if (message.sentAt < lastDirect_[k]) return;
  lastDirect_[k] = message.sentAt;

  const std::size_t n = std::min(message.winningBids.size(), message.winners.size());
  ensureTasks(n);
  const int i = index_;
  for (std::size_t j = 0; j < n; ++j) {
    if (done_[j]) continue;
    double yk = message.winningBids[j];
    int zk = message.winners[j];
    if (zk < -1 || zk >= robots_ || !std::isfinite(yk)) continue;  // not a claim any robot could make
    // The staleness extension: a claim for a robot nobody has heard of for staleTimeout is no claim.
    if (zk >= 0 && zk != i && zk != from &&
        isStale(zk, std::max(s_[static_cast<std::size_t>(zk)], senderStamp(message, from, zk)), now)) {
      yk = 0;
      zk = -1;
    }
    if (z_[j] == i && zk >= 0 && zk != i) contradicted_ = true;
    applyConsensusRules(j, yk, zk, from, message);
  }

  // Timestamps only after the rules: the rules compare what k knew with what i knew before this message.
  for (int m = 0; m < robots_; ++m) {
    if (m == i) continue;
    double& mine = s_[static_cast<std::size_t>(m)];
    mine = std::max(mine, senderStamp(message, from, m));
  }
  release();
}

// Choi, Brunet, How 2009, Table 1, for task j and the claim (yk, zk) of sender k (`from`): receiver i, m
// and n third robots; "leave" is no action.
void CbbaAgent::applyConsensusRules(std::size_t j, double yk, int zk, int from,
                                    const BundleMessage& message) {
  const int i = index_;
  const double yi = y_[j];
  const int zi = z_[j];
  const bool higher = beats(yk, zk, yi, zi);
  auto mine = [&](int m) { return s_[static_cast<std::size_t>(m)]; };
  // "k's information about m is newer than mine".
  auto fresher = [&](int m) { return senderStamp(message, from, m) > mine(m); };
  auto update = [&] {
    y_[j] = yk;
    z_[j] = zk;
  };
  auto reset = [&] {
    y_[j] = 0;
    z_[j] = -1;
  };

  if (zk == from) {
    if (zi == i) {
      if (higher) update();
    } else if (zi == from || zi == -1) {
      update();
    } else if (fresher(zi) || higher) {
      update();
    }
  } else if (zk == i) {
    if (zi == from) {
      reset();
    } else if (zi != i && zi != -1 && fresher(zi)) {
      reset();
    }
  } else if (zk >= 0) {
    const int m = zk;
    if (zi == i) {
      if (higher) update();
    } else if (zi == from) {
      if (fresher(m)) {
        update();
      } else {
        reset();
      }
    } else if (zi == m || zi == -1) {
      if (fresher(m)) update();
    } else {
      const int other = zi;
      if (fresher(m) && fresher(other)) {
        update();
      } else if (fresher(m) && higher) {
        update();
      } else if (fresher(other) && mine(m) > senderStamp(message, from, m)) {
        reset();
      }
    }
  } else {  // k knows no winner
    if (zi == from) {
      update();
    } else if (zi != i && zi != -1 && fresher(zi)) {
      update();
    }
  }
}

void CbbaAgent::release() {
  const auto lost = std::find_if(bundle_.begin(), bundle_.end(),
                                 [&](int j) { return z_[static_cast<std::size_t>(j)] != index_; });
  if (lost == bundle_.end()) return;
  // Bids after the lost task were marginal scores of a path through it: they are void, and the team must
  // not keep believing them. One the same message gave to another robot keeps that robot's claim, which is
  // information, not a bid of ours.
  for (auto it = lost + 1; it != bundle_.end(); ++it) {
    const auto j = static_cast<std::size_t>(*it);
    if (z_[j] != index_) continue;
    y_[j] = 0;
    z_[j] = -1;
  }
  for (auto it = lost; it != bundle_.end(); ++it)
    removeFromPath(*it);
  bundle_.erase(lost, bundle_.end());
}

double CbbaAgent::pathScore(const Robot& robot, const std::vector<int>& path,
                            const std::vector<Task>& tasks) const {
  double score = 0;
  Eigen::Vector2d from = robot.position;
  double busy = 0;
  for (int j : path) {
    const Task& task = tasks[static_cast<std::size_t>(j)];
    const Costs c = taskCosts(robot, from, busy, task);
    score += params_.scoreOffset - scalarCost(c, weights_, scales_);
    busy = c[0];
    from = task.target;
  }
  return score;
}

CbbaAgent::Insertion CbbaAgent::bestInsertion(const Robot& robot, int task,
                                              const std::vector<Task>& tasks) const {
  const double base = pathScore(robot, path_, tasks);
  Insertion best{-std::numeric_limits<double>::infinity(), 0};
  std::vector<int> candidate;
  for (std::size_t position = 0; position <= path_.size(); ++position) {
    candidate = path_;
    candidate.insert(candidate.begin() + static_cast<std::ptrdiff_t>(position), task);
    const double marginal = pathScore(robot, candidate, tasks) - base;
    if (marginal > best.score) best = {marginal, position};
  }
  return best;
}

void CbbaAgent::refreshActiveBid(const Robot& robot, const std::vector<Task>& tasks) {
  if (path_.empty()) return;
  const int active = path_.front();
  const auto where = std::find(bundle_.begin(), bundle_.end(), active);
  if (where == bundle_.end()) return;
  const std::vector<int> rest(path_.begin() + 1, path_.end());
  double score = pathScore(robot, path_, tasks) - pathScore(robot, rest, tasks);
  // Bids must not increase along the bundle (bid warping, above).
  if (where != bundle_.begin()) score = std::min(score, y_[static_cast<std::size_t>(*(where - 1))]);
  double& bid = y_[static_cast<std::size_t>(active)];
  bid = std::max(bid, score);
}

bool CbbaAgent::buildBundle(const AgentSense& sense) {
  if (sense.tasks == nullptr) return false;
  const std::vector<Task>& tasks = *sense.tasks;
  ensureTasks(tasks.size());
  // A claim on this robot's behalf that is not in its bundle can only be an echo of one it released.
  for (std::size_t j = 0; j < z_.size(); ++j) {
    if (z_[j] == index_ && std::find(bundle_.begin(), bundle_.end(), static_cast<int>(j)) == bundle_.end()) {
      y_[j] = 0;
      z_[j] = -1;
    }
  }

  refreshActiveBid(sense.robot, tasks);

  bool changed = false;
  while (static_cast<int>(bundle_.size()) < params_.bundleSize) {
    int bestTask = -1;
    double bestBid = 0;
    std::size_t bestPosition = 0;
    for (std::size_t j = 0; j < tasks.size(); ++j) {
      const int task = static_cast<int>(j);
      if (done_[j] || std::find(bundle_.begin(), bundle_.end(), task) != bundle_.end()) continue;
      const Insertion ins = bestInsertion(sense.robot, task, tasks);
      double bid = ins.score;
      if (!bundle_.empty()) bid = std::min(bid, y_[static_cast<std::size_t>(bundle_.back())]);
      // A standing bid of a teammate must be beaten by outbidMargin (see CbbaParams).
      const bool wins = z_[j] < 0 ? bid > y_[j] : bid > y_[j] + params_.outbidMargin;
      if (!wins) continue;
      if (bestTask < 0 || bid > bestBid) {
        bestTask = task;
        bestBid = bid;
        bestPosition = ins.position;
      }
    }
    if (bestTask < 0) break;
    bundle_.push_back(bestTask);
    path_.insert(path_.begin() + static_cast<std::ptrdiff_t>(bestPosition), bestTask);
    y_[static_cast<std::size_t>(bestTask)] = bestBid;
    z_[static_cast<std::size_t>(bestTask)] = index_;
    changed = true;
  }
  return changed;
}

void CbbaAgent::step(const AgentSense& sense, std::span<const Delivery> inbox, std::vector<Payload>& out) {
  const double now = sense.now;
  if (!started_) {
    started_ = true;
    nextBroadcast_ = now;
  }
  if (sense.tasks != nullptr) ensureTasks(sense.tasks->size());
  s_[static_cast<std::size_t>(index_)] = now;
  dropDone(sense);
  dropStale(now);

  const std::vector<int> before = bundle_;
  const std::vector<int> winnersBefore = z_;
  contradicted_ = false;
  for (const Delivery& d : inbox) {
    if (const auto* m = std::get_if<BundleMessage>(&d.payload)) receive(d.from, *m, now);
  }
  buildBundle(sense);

  // Periodic, and at once when what this robot tells the team has changed or a teammate has it wrong about
  // this robot's own tasks: waiting a period there leaves two robots walking to one task.
  const bool urgent = bundle_ != before || z_ != winnersBefore || contradicted_;
  if (urgent || now >= nextBroadcast_ - kCbbaTimeSlack) {
    out.emplace_back(BundleMessage{y_, z_, s_, now});
    ++sent_;
    nextBroadcast_ = now + params_.broadcastPeriod;
  }
}

}  // namespace splkit::alloc
