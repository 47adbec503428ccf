#pragma once

// Helper threads for the parts of a physics step that are one independent job per robot (its mass
// matrix and servos, its free motion, its constraint island's solve). The calling thread works too;
// jobs are taken in any order by whichever thread is free, so a job must not depend on the others or
// on which thread runs it: then a run is bit-identical whatever the number of threads (a test checks
// this).
//
// Each thread first takes the jobs of its own lanes (lane l on thread l mod threads(); a job's lane is
// the robot it works on), so that a robot's data stays in one core's cache from one parallel section
// to the next, then any left over. Between batches the helpers spin for a while (a step's parallel
// sections follow each other closely) and then sleep on a condition variable, so an idle world costs
// no CPU. The caller never waits for a helper to wake
// up: it takes whatever jobs are left itself, and waits only for jobs already taken.

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <functional>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

namespace splkit {

class StepWorkers {
 public:
  // threads: how many threads run jobs, the caller included (1: no helpers, everything inline).
  explicit StepWorkers(int threads);
  ~StepWorkers();
  StepWorkers(const StepWorkers&) = delete;
  StepWorkers& operator=(const StepWorkers&) = delete;

  int threads() const { return static_cast<int>(helpers_.size()) + 1; }
  // Runs job(i, worker) for i in [0, count), worker in [0, threads()) naming the
  // thread that runs it (0: the caller), and returns when all have finished. If jobs throw, the others
  // still run and the exception of the lowest-numbered one is rethrown here.
  // lanes: count values, job i's lane (nullptr: lane i).
  void run(int count, const std::function<void(int, int)>& job, const int* lanes = nullptr);

 private:
  void helperLoop(int worker);
  // Takes and runs jobs of `batch` while there are any, its own lane's first.
  void work(std::uint32_t batch, int worker);
  // Takes the next job of lane l in `batch`; false if there is none.
  bool take(int l, std::uint32_t batch, int& job);

  std::vector<std::thread> helpers_;
  static constexpr int kMaxJobs = 1024;  // per batch; run() splits larger counts
  void runBatch(int first, int count, const std::function<void(int, int)>& job, const int* lanes);

  std::uint32_t batch_ = 0;  // the caller's count of batches; numbers start at 1
  // The current batch's number, which the helpers watch; a helper that has spun long enough sleeps on the
  // condition variable, counted in sleepers_ so that the caller only locks and notifies when someone
  // sleeps.
  std::atomic<std::uint32_t> wake_{0};
  std::atomic<int> sleepers_{0};
  std::mutex sleepMutex_;
  std::condition_variable sleep_;
  void publish(std::uint32_t batch);
  // Per thread, the jobs of its lanes: the batch number (high 32 bits), how many (16 bits) and the next
  // to take (low 16 bits) in one word, so that a thread can only take a job of the batch it read, and
  // how many of them are done. One cache line each: a thread working through its own lane writes only
  // its own line (a shared counter cost a transfer between the cores per job).
  struct alignas(64) Lane {
    std::atomic<std::uint64_t> word{0};
    std::atomic<int> done{0};
    std::vector<int> jobs;  // written by the caller before the batch is offered
  };
  std::unique_ptr<Lane[]> lanes_;
  int first_ = 0;           // the current batch's first job number
  std::vector<int> sizes_;  // the caller's scratch: jobs per lane
  const std::function<void(int, int)>* job_ = nullptr;
  std::atomic<bool> stop_{false};
  std::mutex errorMutex_;
  std::exception_ptr error_;
  int errorIndex_ = 0;
};

}  // namespace splkit
