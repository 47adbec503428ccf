#include "framework/TripleBuffer.h"

#include <gtest/gtest.h>

#include <array>
#include <atomic>
#include <thread>

using namespace splkit;

TEST(TripleBuffer, ReaderSeesNothingNewUntilPublished) {
  TripleBuffer<int> tb;
  tb.back() = 5;
  EXPECT_FALSE(tb.acquire());
  tb.publish();
  EXPECT_TRUE(tb.acquire());
  EXPECT_EQ(tb.front(), 5);
  EXPECT_FALSE(tb.acquire());
  EXPECT_EQ(tb.front(), 5);
}

TEST(TripleBuffer, ReaderGetsTheNewestOfSeveralPublishes) {
  TripleBuffer<int> tb;
  for (int i = 1; i <= 3; ++i) {
    tb.back() = i;
    tb.publish();
  }
  EXPECT_TRUE(tb.acquire());
  EXPECT_EQ(tb.front(), 3);
}

TEST(TripleBuffer, ConcurrentWriterAndReaderNeverTearAValue) {
  // Each value is an array filled with one number: a torn read would show two numbers.
  TripleBuffer<std::array<std::uint64_t, 64>> tb;
  std::atomic<bool> done{false};
  std::thread reader([&] {
    std::uint64_t last = 0;
    while (!done.load(std::memory_order_relaxed)) {
      if (!tb.acquire()) continue;
      const auto& v = tb.front();
      for (auto x : v)
        ASSERT_EQ(x, v[0]);
      ASSERT_GE(v[0], last);
      last = v[0];
    }
  });
  for (std::uint64_t i = 1; i <= 100000; ++i) {
    tb.back().fill(i);
    tb.publish();
  }
  done = true;
  reader.join();
}
