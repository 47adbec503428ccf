#include "modules/sim/StepWorkers.h"

#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <vector>

using namespace splkit;

TEST(StepWorkers, RunsEveryJobOnceOnAValidThread) {
  for (int threads : {1, 2, 3}) {
    StepWorkers workers(threads);
    EXPECT_EQ(workers.threads(), threads);
    for (int count : {0, 1, 2, 5, 14, 1023, 1024, 1025, 3000}) {
      std::vector<std::atomic<int>> runs(static_cast<std::size_t>(count));
      std::atomic<int> badWorker{0};
      workers.run(count, [&](int i, int worker) {
        runs[static_cast<std::size_t>(i)].fetch_add(1);
        if (worker < 0 || worker >= threads) badWorker.fetch_add(1);
      });
      for (int i = 0; i < count; ++i)
        ASSERT_EQ(runs[static_cast<std::size_t>(i)].load(), 1)
            << threads << " threads, job " << i << " of " << count;
      EXPECT_EQ(badWorker.load(), 0);
    }
  }
}

TEST(StepWorkers, JobsOfAnyLaneAllRunOnce) {
  // All on one lane, negative lanes, lanes far beyond the thread count: the lane only orders the
  // taking, every job still runs exactly once.
  StepWorkers workers(2);
  for (const std::vector<int>& lanes : {std::vector<int>(14, 1), std::vector<int>(14, -3),
                                        std::vector<int>{0, 5, 9, 2, 2, 2, 7, 1, 100, -1, 4, 3, 8, 6}}) {
    std::vector<std::atomic<int>> runs(lanes.size());
    for (int repeat = 0; repeat < 200; ++repeat) {
      workers.run(
          static_cast<int>(lanes.size()), [&](int i, int) { runs[static_cast<std::size_t>(i)].fetch_add(1); },
          lanes.data());
    }
    for (auto& r : runs)
      EXPECT_EQ(r.load(), 200);
  }
}

TEST(StepWorkers, ManyBatchesInARowSeeEachOthersWrites) {
  // Each batch reads what the previous one wrote, on whichever thread: a missing barrier shows here as
  // a stale value (and to the thread sanitizer as a race).
  StepWorkers workers(2);
  std::vector<long> previous(14, 0), next(14, 0);
  std::atomic<int> stale{0};
  for (long batch = 1; batch <= 20000; ++batch) {
    workers.run(14, [&](int i, int) {
      const long neighbour = previous[static_cast<std::size_t>((i + 1) % 14)];
      if (neighbour != batch - 1) stale.fetch_add(1);
      next[static_cast<std::size_t>(i)] = neighbour + 1;
    });
    previous.swap(next);  // a serial part between batches, as in a physics step
  }
  EXPECT_EQ(stale.load(), 0);
  for (long v : previous)
    EXPECT_EQ(v, 20000);
}

TEST(StepWorkers, TheLowestFailingJobsExceptionReachesTheCallerAndTheOthersStillRun) {
  StepWorkers workers(2);
  std::vector<std::atomic<int>> runs(40);
  try {
    workers.run(40, [&](int i, int) {
      runs[static_cast<std::size_t>(i)].fetch_add(1);
      if (i == 7 || i == 30) throw std::runtime_error("job " + std::to_string(i));
    });
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "job 7");
  }
  for (auto& r : runs)
    EXPECT_EQ(r.load(), 1);
  // The workers are still usable afterwards.
  std::atomic<int> total{0};
  workers.run(10, [&](int, int) { total.fetch_add(1); });
  EXPECT_EQ(total.load(), 10);
}

TEST(StepWorkers, BadThreadCountsAreRefused) {
  EXPECT_THROW(StepWorkers(0), std::invalid_argument);
  EXPECT_THROW(StepWorkers(65), std::invalid_argument);
}
