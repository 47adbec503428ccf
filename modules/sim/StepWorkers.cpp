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

// How long a helper spins before it sleeps, in pause instructions (tens to hundreds of microseconds,
// by the CPU): meant to outlast the serial parts between a step's parallel sections (collision
// detection, island building), so that the helper is awake for the next one.
constexpr int kSpins = 20000;

constexpr std::uint32_t batchOf(std::uint64_t t) {
  return static_cast<std::uint32_t>(t >> 32);
}

}  // namespace

StepWorkers::StepWorkers(int threads) {
  if (threads < 1 || threads > 64) throw std::invalid_argument("StepWorkers: threads must be within 1..64");
  lanes_ = std::make_unique<Lane[]>(static_cast<std::size_t>(threads));
  for (int w = 0; w < threads; ++w)
    lanes_[static_cast<std::size_t>(w)].jobs.resize(kMaxJobs);
  for (int w = 1; w < threads; ++w)
    helpers_.emplace_back([this, w] { helperLoop(w); });
}

StepWorkers::~StepWorkers() {
  stop_.store(true, std::memory_order_release);
  publish(++batch_);
  for (auto& h : helpers_)
    h.join();
}

bool StepWorkers::take(int l, std::uint32_t batch, int& job) {
  Lane& lane = lanes_[static_cast<std::size_t>(l)];
  std::uint64_t w = lane.word.load(std::memory_order_acquire);
  for (;;) {
    if (batchOf(w) != batch || (w & 0xffff) >= ((w >> 16) & 0xffff)) return false;
    // Acquire on success: the lane's job list and the job, written before the batch was offered.
    if (lane.word.compare_exchange_weak(w, w + 1, std::memory_order_acq_rel, std::memory_order_acquire)) {
      job = lane.jobs[static_cast<std::size_t>(w & 0xffff)];
      return true;
    }
  }
}

void StepWorkers::work(std::uint32_t batch, int worker) {
  const int threads = this->threads();
  for (int k = 0; k < threads; ++k) {
    const int l = (worker + k) % threads;
    int i = 0;
    while (take(l, batch, i)) {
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
      lanes_[static_cast<std::size_t>(l)].done.fetch_add(1, std::memory_order_release);
    }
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
  error_ = nullptr;
  const int threads = this->threads();
  std::vector<int>& sizes = sizes_;  // per lane
  sizes.assign(static_cast<std::size_t>(threads), 0);
  for (int i = 0; i < count; ++i) {
    const int lane = lanes != nullptr ? lanes[i] : first + i;
    const int l = ((lane % threads) + threads) % threads;
    lanes_[static_cast<std::size_t>(l)].jobs[static_cast<std::size_t>(sizes[static_cast<std::size_t>(l)]++)] =
        i;
  }
  const std::uint32_t batch = ++batch_;
  for (int l = 0; l < threads; ++l) {
    Lane& lane = lanes_[static_cast<std::size_t>(l)];
    lane.done.store(0, std::memory_order_relaxed);
    lane.word.store((static_cast<std::uint64_t>(batch) << 32) |
                        (static_cast<std::uint64_t>(sizes[static_cast<std::size_t>(l)]) << 16),
                    std::memory_order_release);
  }
  publish(batch);
  work(batch, 0);
  // Acquire: what the helpers wrote in their jobs is visible once each job has counted itself done.
  for (int l = 0; l < threads; ++l) {
    const Lane& lane = lanes_[static_cast<std::size_t>(l)];
    while (lane.done.load(std::memory_order_acquire) != sizes[static_cast<std::size_t>(l)])
      relax();
  }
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
