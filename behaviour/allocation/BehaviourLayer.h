#pragma once
// The behaviour layer of one robot r_i (SPEC.md 7.4, after ALLIANCE): per task t_j a motivation S_ij that
// says how ready r_i is to let go of t_j, so a robot notices a stuck or duplicated task without waiting
// for the auctioneer's monitoring.
//
// Active: the task r_i is executing now (the one its plan runs). At most one task is active at a time;
// the caller says which with setActive, the layer never changes it. Each step at time t, for every task j:
//
//   task_sup   = 0 if another task k != j is active, else 1
//   impatience = fast * dt if  (j active for longer than alpha  and  some robot sent a message about j
//                               within (t - gamma, t])
//                           or (j active for longer than beta)
//                slow * dt otherwise (also for every task that is not active)
//   S(t)       = [S(t - dt) + impatience] * task_sup,  S = 0 at the start time
//   reset      S(t) := 0 if a teammate k started a new stream of messages about j since the last step:
//              its first message ever about j, or the first after more than gamma of silence from k
//   killed     at threshold: S reaches the threshold (reported on the step it gets there)
//              suppressed:   S is 0 while another task is active (reported on the step that starts)
//
// Killing is reported, not acted on: the caller drops the task (setActive(-1), re-auction, ...).
// All times are this robot's own clock in seconds; dt is the difference of successive step times, there
// is no wall clock and the same calls give the same results. Intervals are half-open, (t1, t2]: a message
// received at the instant of a step belongs to that step.

#include <cstdint>
#include <deque>
#include <vector>

namespace splkit::alloc {

// Per task; the defaults are placeholders, a scenario sets its own.
struct BehaviourParams {
  double alpha = 5;       // s active before yielding t_j to a teammate who is also on it
  double beta = 20;       // s active before giving t_j up to try another task
  double gamma = 2;       // s without a message before a teammate counts as having stopped
  double fastRate = 1;    // impatience per second on the fast path
  double slowRate = 0.1;  // impatience per second otherwise
  double threshold = 10;  // S at which the task is killed
};

enum class Rate : std::uint8_t { Slow, Fast };
enum class EventKind : std::uint8_t { Reset, KilledAtThreshold, KilledSuppressed };
const char* name(EventKind kind);  // "reset", "killed-threshold", "killed-suppressed"

struct BehaviourEvent {
  EventKind kind = EventKind::Reset;
  int task = -1;
  int sender = -1;  // the teammate whose new stream caused a Reset, else -1
  friend bool operator==(const BehaviourEvent&, const BehaviourEvent&) = default;
};

struct TaskState {
  double motivation = 0;  // S_ij after this step
  double impatience = 0;  // the increment used this step (rate * dt)
  Rate rate = Rate::Slow;
  bool active = false;
  bool suppressed = false;  // task_sup == 0
};

struct BehaviourUpdate {
  double time = 0;
  double dt = 0;
  std::vector<TaskState> tasks;        // by task index
  std::vector<BehaviourEvent> events;  // by task index; for one task Reset comes before a kill
  bool has(EventKind kind, int task) const;
};

class BehaviourLayer {
 public:
  BehaviourLayer() = default;
  // historySeconds: how far back interCom can answer (at least the largest gamma is kept anyway).
  explicit BehaviourLayer(std::vector<BehaviourParams> tasks, double startTime = 0,
                          double historySeconds = 30);

  // Starts over: S = 0 for every task, no task active, no messages. Throws std::invalid_argument naming the
  // task and field of a negative or non-finite parameter, or a threshold that is not positive.
  void configure(std::vector<BehaviourParams> tasks, double startTime = 0, double historySeconds = 30);

  // r_i received, at `time`, a message from teammate `sender` (>= 0) saying it performs task `task`. For
  // one (task, sender) the times must not decrease. It takes effect at the first step at or after `time`.
  void heard(int task, int sender, double time);
  // The task r_i executes from `time` on, or -1 for none. Setting the task that is already active keeps
  // its start time.
  void setActive(int task, double time);
  // Advances to `time` (>= the last step's time); the second form reuses `out`'s storage.
  BehaviourUpdate step(double time);
  void step(double time, BehaviourUpdate& out);

  // inter_com(i, sender, task, t1, t2): r_i heard `sender` about `task` within (t1, t2]. Exact while
  // t1 >= time() - history; older messages are forgotten.
  bool interCom(int sender, int task, double t1, double t2) const;
  // The same for any sender.
  bool interComAny(int task, double t1, double t2) const;

  // Sets S of one task to 0, e.g. when the auction awards it to this robot again after a kill.
  void clearMotivation(int task);

  int taskCount() const { return static_cast<int>(tasks_.size()); }
  const BehaviourParams& params(int task) const;
  double motivation(int task) const;
  int active() const { return active_; }
  double activeSince() const { return activeSince_; }
  double time() const { return now_; }

 private:
  struct Stream {
    int sender = -1;
    double last = 0;           // the newest message, kept even when the history is pruned
    std::deque<double> times;  // non-decreasing
  };
  struct PendingStart {
    double time;
    int sender;
  };
  struct TaskData {
    BehaviourParams params;
    double s = 0;
    bool atThreshold = false;       // S >= threshold after the last step
    bool killedSuppressed = false;  // S == 0 with another task active after the last step
    std::vector<Stream> streams;
    std::vector<PendingStart> pending;  // new streams not yet seen by a step
  };

  TaskData& task(int index, const char* what);
  const TaskData& task(int index, const char* what) const;
  static bool heardWithin(const Stream& stream, double t1, double t2);

  std::vector<TaskData> tasks_;
  int active_ = -1;
  double activeSince_ = 0;
  double now_ = 0;
  double history_ = 30;
};

}  // namespace splkit::alloc
