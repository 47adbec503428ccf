#pragma once
// A baseline allocator for bench allocation: pure ALLIANCE (Parker, "ALLIANCE: An Architecture for Fault
// Tolerant Multirobot Cooperation", IEEE TRA 1998), one agent per robot, one behaviour set per task. No
// auction, no cost exchange: robots only say "I am performing task j" and each decides for itself.
//
// For every task j, at each step t with dt since the last one:
//
//   others_j      = some teammate k sent "performing j" within (t - tau, t]
//   impatience_j  = slowRate * dt                 if others_j              (delta_slow)
//                   fastRate * fitness_j * dt     otherwise                (delta_fast)
//   m_j(t)        = [m_j(t - dt) + impatience_j] * sensory_feedback_j * activity_suppression_j
//                                                * impatience_reset_j * acquiescence_j
//   sensory_feedback_j     = 0 once the world reports j done
//   activity_suppression_j = 0 while another task is active on this robot
//   impatience_reset_j     = 0 on the first message from a teammate newly performing j (no message from it
//                            about j in the tau before)
//   acquiescence_j         = 0 once this robot has performed j for longer than psi_j and a teammate's
//                            "performing j" arrives (in this step's inbox), or it has performed j for
//                            longer than lambda
//
// The task with the highest m_j >= theta is activated (at most one active task); the robot announces it at
// once and every broadcastPeriod while performing (TeamMessage Heartbeat, TaskId{origin 1, serial j + 1},
// with progress = the fraction of the distance walked since activation).
//
// Fitness. ALLIANCE encodes how well a robot suits a task only in its parameters (Parker's delta_fast_ij and
// psi_ij are per robot and task), so the better-suited robot must get impatient first:
// fitness_j = 1 / max(scalarCost_j, costFloor), scalarCost_j being this robot's common-yardstick cost of j
// from where it stands now (mean-normalised, about 1 for an average pair). It activates
// theta * scalarCost_j / fastRate seconds after nobody is heard about j, so of two robots that start from
// zero together, the worse one hears the better one before its own threshold when their costs differ by
// more than fastRate * (radio delay) / theta. psi_j = psi * min(fitness_j, 4), fixed at activation: when two
// robots started together (two teammates of a stuck robot, reset by the same heartbeat, run out of patience
// in the same step) the worse-suited one yields first, and the better one keeps the task. Only if their
// psi_j differ by more than a broadcast period, though: both started in the same step, so their heartbeats
// arrive in the same steps, and two psi_j that run out between the same two heartbeats make both yield on
// the same one. The task is then free, and tau later the fast race gives it to the best-suited robot.
// delta_slow is one constant: scaled by fitness, a stuck robot (which still suits its task best from where
// it stands) would lose patience with its reliever soonest.
//
// Interpretations of the paper:
//  * Parker's acquiescence counts a teammate's message within (t - tau, t]. A robot that yields goes silent,
//    and over tau its last messages would still count: a robot whose psi ran out in that time would yield
//    to a teammate that has already gone, leaving the task to nobody. Here a teammate counts only when its
//    message arrives after psi ran out; loss then delays yielding (a duplicate lasts longer), never causes
//    it.
//  * impatience_reset zeroes the motivation of a behaviour set that is not active; an active one stays
//    active (at m = theta) until its sensory feedback or acquiescence drops it, else acquiescence could
//    never act.
//
// A robot that has performed for longer than its psi_j yields to a newcomer at its first heartbeat: that is
// how ALLIANCE hands a task over from a stuck robot. What pure ALLIANCE cannot do is tell a stuck robot from
// a slow one: a teammate relieves a robot that keeps talking after theta / slowRate whether it is stuck or
// just has far to go; and the stuck robot, which still suits the task best from where it stands, becomes
// impatient in turn and takes the task back (its reliever has performed for longer than psi_j and yields),
// so the task changes hands every theta / slowRate until a reliever arrives within one of its turns.

#include <Eigen/Core>
#include <span>
#include <vector>

#include "behaviour/allocation/TeamWorld.h"

namespace splkit::alloc {

struct AllianceParams {
  double broadcastPeriod = 0.5;  // s between "performing j" messages (the hybrid acknowledges as often)
  double tau = 2.2;              // s of silence after which a teammate no longer performs j (hybrid gamma)
  double theta = 1.0;            // motivation threshold
  // delta_fast base, per second: the average robot (scalar cost 1) activates 2 s after j is free.
  double fastRate = 0.5;
  // delta_slow, per second: patience with a teammate that performs j is theta / slowRate = 20 s. It must
  // exceed the longest time a healthy teammate needs for j (else healthy robots are relieved), and it is the
  // time a stuck robot keeps a task: a compromise set per scenario, as Parker does. Keep it above the
  // largest psi_j (4 psi), so that a relieved stuck robot has performed for longer than its psi_j and yields.
  double slowRate = 0.05;
  double psi = 2.0;      // s performing j before yielding to a teammate on it, times min(fitness, 4) (above)
  double lambda = 90.0;  // s performing j before giving it up regardless (the hybrid's beta)
  double costFloor = 0.05;  // scalar costs below this count as this (a robot standing on the target)
};

class AllianceAgent : public Agent {
 public:
  // criteriaWeights: the task nature's weights w; scales: criterionScales of the instance. Throws
  // std::invalid_argument on an index outside 0..robots-1, fewer than 3 weights, or a parameter or scale
  // that is not positive and finite. step() throws on more than 254 tasks (a heartbeat's serial is 8 bits).
  AllianceAgent(int index, int robots, Eigen::VectorXd criteriaWeights, Eigen::Vector3d scales,
                AllianceParams params = {});

  void step(const AgentSense& sense, std::span<const Delivery> inbox, std::vector<Payload>& out) override;
  int activeTask() const override { return active_; }
  // The highest motivation over the tasks (theta while a task is active): how close the robot is to acting.
  double subsumption() const override;

  double motivation(int task) const;
  double fitness(int task) const;  // as of the last step
  // The impatience rates per second for `task` as of the last step.
  double deltaFast(int task) const { return params_.fastRate * fitness(task); }
  double deltaSlow(int /*task*/) const { return params_.slowRate; }
  double activeSince() const { return activeSince_; }
  double activePsi() const { return activePsi_; }  // psi_j of the active task
  std::size_t messagesSent() const { return sent_; }
  const AllianceParams& params() const { return params_; }

  // The TaskId a heartbeat about world task `task` carries, and back (-1: not one of ours).
  static TaskId taskId(int task);
  static int taskIndex(const TaskId& id);

 private:
  void ensureTasks(std::size_t count);
  void deactivate();
  void hearHeartbeats(double now, std::span<const Delivery> inbox, std::vector<bool>& reset,
                      std::vector<bool>& arrived);
  std::vector<bool> othersPerforming(double now, std::size_t n) const;
  void updateMotivations(const AgentSense& sense, double dt, int wasActive, const std::vector<bool>& others,
                         const std::vector<bool>& reset);
  bool activateBest(double now, const Robot& robot, const std::vector<Task>& tasks);
  void broadcast(double now, const Robot& robot, const std::vector<Task>& tasks, std::vector<Payload>& out);

  int index_ = 0;
  int robots_ = 0;
  Eigen::VectorXd weights_;
  Eigen::Vector3d scales_;
  AllianceParams params_;

  std::vector<double> m_;                   // per task
  std::vector<double> fitness_;             // per task
  std::vector<std::vector<double>> heard_;  // [robot][task]: last "performing" message, -infinity = never
  int active_ = -1;
  double activeSince_ = 0;
  double activePsi_ = 0;
  double startDistance_ = 0;
  double lastStep_ = 0;
  double nextBroadcast_ = 0;
  bool started_ = false;
  std::size_t sent_ = 0;
};

}  // namespace splkit::alloc
