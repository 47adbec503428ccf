#include "modules/sim/StepWorkers.h"

#include <algorithm>
#include <stdexcept>
#include <utility>

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#endif

namespace splkit {

namespace {

void relax() {
#if defined(__x86_64__) || defined(__i386__)
  _mm_pause();
#else
  std::this_thread::yield();
#endif
}

// Some hundred microseconds of pause instructions: longer than the serial parts of a step (collision
// detection, integration), shorter than the time robots' controllers take between body cycles.
constexpr int kSpins = 20000;

constexpr std::uint32_t batchOf(std::uint64_t t) {
  return static_cast<std::uint32_t>(t >> 32);
}
constexpr int countOf(std::uint64_t t) {
  return static_cast<int>(t & 0xffffffffU);
}

}  // namespace

StepWorkers::StepWorkers(int threads)
    : claims_(std::make_unique<std::atomic<std::uint64_t>[]>(kMaxJobs)),
      lanes_(std::make_unique<std::atomic<int>[]>(kMaxJobs)) {
  if (threads < 1 || threads > 64) throw std::invalid_argument("StepWorkers: threads must be within 1..64");
  for (int i = 0; i < kMaxJobs; ++i)
    claims_[static_cast<std::size_t>(i)].store(1, std::memory_order_relaxed);  // batch 0: none on offer
  for (int w = 1; w < threads; ++w)
    helpers_.emplace_back([this, w] { helperLoop(w); });
}

StepWorkers::~StepWorkers() {
  stop_.store(true, std::memory_order_release);
  const std::uint32_t batch = batchOf(ticket_.load(std::memory_order_relaxed)) + 1;
  ticket_.store(static_cast<std::uint64_t>(batch) << 32, std::memory_order_release);
  publish(batch);
  for (auto& h : helpers_)
    h.join();
}

void StepWorkers::work(std::uint32_t batch, int worker) {
  const std::uint64_t t = ticket_.load(std::memory_order_acquire);
  if (batchOf(t) != batch) return;
  const int count = countOf(t);
  const std::uint64_t offered = static_cast<std::uint64_t>(batch) * 2;
  auto attempt = [&](int i) {
    std::uint64_t expected = offered;
    // Acquire on success: the job and what the caller wrote before offering it.
    if (!claims_[static_cast<std::size_t>(i)].compare_exchange_strong(
            expected, offered + 1, std::memory_order_acq_rel, std::memory_order_relaxed))
      return;
    const int index = first_ + i;
    try {
      (*job_)(index, worker);
    } catch (...) {
      const std::lock_guard lock(errorMutex_);
      if (!error_ || index < errorIndex_) {
        error_ = std::current_exception();
        errorIndex_ = index;
      }
    }
    done_.fetch_add(1, std::memory_order_release);
  };
  auto ownLane = [&](int i) {
    return lanes_[static_cast<std::size_t>(i)].load(std::memory_order_relaxed) == worker;
  };
  for (int i = 0; i < count; ++i) {
    if (ownLane(i)) attempt(i);
  }
  for (int i = 0; i < count; ++i) {
    if (!ownLane(i)) attempt(i);
  }
}

void StepWorkers::run(int count, const std::function<void(int, int)>& job, const int* lanes) {
  for (int first = 0; first < count; first += kMaxJobs)
    runBatch(first, std::min(kMaxJobs, count - first), job, lanes != nullptr ? lanes + first : nullptr);
}

void StepWorkers::runBatch(int first, int count, const std::function<void(int, int)>& job, const int* lanes) {
  if (helpers_.empty() || count == 1) {
    for (int i = 0; i < count; ++i)
      job(first + i, 0);
    return;
  }
  job_ = &job;
  first_ = first;
  const int threads = this->threads();
  for (int i = 0; i < count; ++i) {
    const int lane = lanes != nullptr ? lanes[i] : first + i;
    lanes_[static_cast<std::size_t>(i)].store(((lane % threads) + threads) % threads,
                                              std::memory_order_relaxed);
  }
  error_ = nullptr;
  done_.store(0, std::memory_order_relaxed);
  const std::uint32_t batch = batchOf(ticket_.load(std::memory_order_relaxed)) + 1;
  for (int i = 0; i < count; ++i)
    claims_[static_cast<std::size_t>(i)].store(static_cast<std::uint64_t>(batch) * 2,
                                               std::memory_order_release);
  ticket_.store((static_cast<std::uint64_t>(batch) << 32) | static_cast<std::uint64_t>(count),
                std::memory_order_release);
  publish(batch);
  work(batch, 0);
  // Acquire: what the helpers wrote in their jobs is visible once each job has counted itself done.
  while (done_.load(std::memory_order_acquire) != count)
    relax();
  job_ = nullptr;
  if (error_) std::rethrow_exception(std::exchange(error_, nullptr));
}

void StepWorkers::publish(std::uint32_t batch) {
  // Sequentially consistent with the helper's sleepers_ increment and wake_ check: either this sees
  // the sleeper, or the sleeper sees this batch.
  wake_.store(batch, std::memory_order_seq_cst);
  if (sleepers_.load(std::memory_order_seq_cst) > 0) {
    { const std::lock_guard lock(sleepMutex_); }
    sleep_.notify_all();
  }
}

void StepWorkers::helperLoop(int worker) {
  // Not wake_'s value now: a helper that starts late must still see the batches (and the stop) that
  // came before it. Batch numbers start at 1.
  std::uint32_t seen = 0;
  for (;;) {
    std::uint32_t now = wake_.load(std::memory_order_acquire);
    for (int spin = 0; now == seen && spin < kSpins; ++spin) {
      relax();
      now = wake_.load(std::memory_order_acquire);
    }
    if (now == seen) {
      std::unique_lock lock(sleepMutex_);
      sleepers_.fetch_add(1, std::memory_order_seq_cst);
      while ((now = wake_.load(std::memory_order_seq_cst)) == seen)
        sleep_.wait(lock);
      sleepers_.fetch_sub(1, std::memory_order_relaxed);
    }
    if (stop_.load(std::memory_order_acquire)) return;
    seen = now;
    work(seen, worker);
  }
}

}  // namespace splkit
