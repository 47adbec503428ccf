#pragma once
// A baseline allocator for bench allocation: the Consensus-Based Bundle Algorithm (Choi, Brunet, How,
// "Consensus-Based Decentralized Auctions for Robust Task Allocation", IEEE T-RO 2009), one agent per robot.
//
// Each robot i keeps, per task j, the winning bid y_j and winner z_j it believes in, per robot k the time
// s_k of the newest information from k, a bundle b (tasks in the order it won them) and a path p (the
// same tasks in the order it will do them). Every step:
//
//  1. consensus, per received BundleMessage from k: the paper's table of update / reset / leave rules on
//     (y, z) using the timestamps s; then s_k := newest stamp of k, s_m := max(s_m, k's s_m). If a task of
//     the bundle is now won by someone else, that task and every task added after it are released; those
//     after it still marked as this robot's get y = 0, z = none (their bids assumed the path through the
//     lost one; a claim the same message gave to a teammate is kept).
//  2. bundle construction, while |b| < bundleSize: for every task not in b, the best path insertion and
//     its marginal score; the robot bids on the task with the highest score it can win (higher than y_j,
//     by outbidMargin when a teammate holds it) and sets y_j = that score, z_j = i. In the consensus rules
//     equal bids go to the lower robot index.
//  3. broadcast (y, z, s) every broadcastPeriod, and at once when the bundle or the winners changed or a
//     teammate's message claimed a task this robot holds.
//
// Score of a path p = sum over its tasks of scoreOffset - scalarCost(taskCosts(robot, from, busy, task)),
// from = the previous task's target (the robot's position for the first), busy = the previous task's
// finishing time: the bench's common yardstick, so the time criterion charges waiting for earlier tasks.
// With insertion into a path this score need not have diminishing marginal gain, so a bid is capped by the
// last bid in the bundle (the "bid warping" of Johnson, Choi, Ponda, How 2012); the bids in a bundle never
// increase, which is what the consensus proof needs. With bundleSize 1 the cap never applies.
//
// Deviations from the paper, all because the team moves and fails while it allocates:
//  * Timestamps are the senders' clocks (BundleMessage::sentAt), not the receive time: the world has one
//    clock and a stamp then says when the information was true, whatever the radio delay.
//  * Staleness (an extension, not in the paper): a winner m whose newest stamp, heard directly or relayed
//    by anyone, is older than staleTimeout is taken for dead: its tasks get y = 0, z = none, in this
//    robot's table and in every claim it receives, so the team re-bids them. A live robot whose messages
//    were all lost for that long loses its tasks too, and wins them back with its next message when its
//    bid is still the best.
//  * The bid on the task being executed (the head of the path) is raised, never lowered, to its current
//    marginal score as the robot walks towards it (capped by the previous bid in the bundle). The paper's
//    scores are static; here a challenger bids from where it stands now, and against the holder's score
//    from where it stood when it bid a challenger that has come closer would win, lose the task back to
//    the holder's re-bid from nearer still, and the two would leapfrog. The rules carry a winner's new
//    bid like any other (sender claims itself, receiver believes the sender: update). The other bids of
//    the bundle stay as made.
//  * A task the world reports done is dropped from the bundle without releasing the tasks after it.
// What it does not do: notice that a robot which keeps talking makes no progress. A stuck robot keeps its
// bids and its tasks; CBBA has no progress monitoring and none is added here.

#include <Eigen/Core>
#include <span>
#include <vector>

#include "behaviour/allocation/TeamWorld.h"

namespace splkit::alloc {

struct CbbaParams {
  int bundleSize = 1;            // L_t: tasks a robot may hold at once; 1 = one task per robot
  double broadcastPeriod = 0.5;  // s between periodic broadcasts (the hybrid acknowledges as often)
  // Added to minus the scalar cost so every useful bid is positive (y = 0 means "no bid"). With the
  // instance's mean-normalised scales a single task's scalar cost is about the sum of the weights (1), so
  // 10 leaves room for the accumulated time of a several-task path; a task whose score would be <= 0 is
  // never bid on.
  double scoreOffset = 10.0;
  // s: a winner not heard of for this long is dropped (the extension above); the hybrid's gamma (2.2 s),
  // so both notice a silent robot after the same silence.
  double staleTimeout = 2.2;
  // A robot bids on a task a teammate holds only when its score beats the standing bid by this much (in
  // scalar-cost units; an average robot-task pair costs about 1). Scores of moving robots grow while the
  // messages that carry them are a step old, so two robots nearly as good as each other would otherwise
  // take the task from each other step after step. The epsilon of Bertsekas' auction, for the same reason:
  // the assignment is within outbidMargin per task of what exact bidding would give. 0: exact CBBA.
  double outbidMargin = 0.01;
};

class CbbaAgent : public Agent {
 public:
  // criteriaWeights: the task nature's weights w; scales: criterionScales of the instance. Throws
  // std::invalid_argument on an index outside 0..robots-1, a bundle size below 1, fewer than 3 weights,
  // or a non-positive or non-finite period, timeout or scale.
  CbbaAgent(int index, int robots, Eigen::VectorXd criteriaWeights, Eigen::Vector3d scales,
            CbbaParams params = {});

  void step(const AgentSense& sense, std::span<const Delivery> inbox, std::vector<Payload>& out) override;
  // The first task of the path (every task in the path is one this robot still wins).
  int activeTask() const override;
  std::vector<int> plan() const override { return path_; }

  // Phase 2 for one message from robot `from` received at `now`: the consensus rules, the timestamps, and
  // releasing the outbid part of the bundle. step() calls it for every BundleMessage in its inbox; public
  // so the rules can be checked one message at a time.
  void receive(int from, const BundleMessage& message, double now);

  const std::vector<int>& bundle() const { return bundle_; }
  const std::vector<double>& winningBids() const { return y_; }  // y_j, 0 = none
  const std::vector<int>& winners() const { return z_; }         // z_j, -1 = none
  const std::vector<double>& timestamps() const { return s_; }   // s_k, -infinity = never heard
  std::size_t messagesSent() const { return sent_; }
  const CbbaParams& params() const { return params_; }

 private:
  struct Insertion {
    double score = 0;  // marginal score of inserting the task
    std::size_t position = 0;
  };

  void ensureTasks(std::size_t count);
  void dropDone(const AgentSense& sense);
  void dropStale(double now);
  bool isStale(int robot, double stamp, double now) const;
  void applyConsensusRules(std::size_t j, double yk, int zk, int from, const BundleMessage& message);
  void release();
  void refreshActiveBid(const Robot& robot, const std::vector<Task>& tasks);
  bool buildBundle(const AgentSense& sense);
  double pathScore(const Robot& robot, const std::vector<int>& path, const std::vector<Task>& tasks) const;
  Insertion bestInsertion(const Robot& robot, int task, const std::vector<Task>& tasks) const;
  void removeFromPath(int task);

  int index_ = 0;
  int robots_ = 0;
  Eigen::VectorXd weights_;
  Eigen::Vector3d scales_;
  CbbaParams params_;

  std::vector<double> y_;
  std::vector<int> z_;
  std::vector<double> s_;
  std::vector<double> lastDirect_;  // per robot, sentAt of its newest message received directly
  std::vector<bool> done_;
  std::vector<int> bundle_;
  std::vector<int> path_;
  double nextBroadcast_ = 0;
  bool started_ = false;
  bool contradicted_ = false;  // a message this step claimed a task of this robot's bundle for another
  std::size_t sent_ = 0;
};

}  // namespace splkit::alloc
