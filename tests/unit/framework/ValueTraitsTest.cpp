#include "framework/ValueTraits.h"

#include <gtest/gtest.h>

#include "framework/CycleStats.h"
#include "framework/Random.h"

using namespace splkit;

namespace {
struct Inner {
  int a = 1;
  template <class V>
  void visit(V&& v) const {
    v("a", a);
  }
};
struct Outer {
  Inner inner;
  std::vector<double> list{1.5};
  std::optional<int> maybe;
  template <class V>
  void visit(V&& v) const {
    v("inner", inner), v("list", list), v("maybe", maybe);
  }
};
std::uint64_t digestOf(const Outer& o) {
  Hasher h;
  hashValue(h, o);
  return h.digest();
}
}  // namespace

TEST(ValueTraits, NestedStructsBecomeJsonObjects) {
  Outer o;
  EXPECT_EQ(valueToJson(o), nlohmann::json({{"inner", {{"a", 1}}}, {"list", {1.5}}, {"maybe", nullptr}}));
}

TEST(ValueTraits, HashSeesEveryFieldAndNothingElse) {
  Outer a, b;
  EXPECT_EQ(digestOf(a), digestOf(b));
  b.inner.a = 2;
  EXPECT_NE(digestOf(a), digestOf(b));
  b = a;
  b.maybe = 0;
  EXPECT_NE(digestOf(a), digestOf(b));
  b = a;
  b.list.push_back(0.0);
  EXPECT_NE(digestOf(a), digestOf(b));
}

TEST(Hasher, ByteStreamsOfDifferentLengthDiffer) {
  Hasher a, b;
  const char zeros[9] = {};
  a.bytes(zeros, 8);
  b.bytes(zeros, 9);
  EXPECT_NE(a.digest(), b.digest());
  EXPECT_EQ(toHex(0x1234abcdULL), "000000001234abcd");
}

TEST(Hasher, WordOrderAndLanePositionsMatter) {
  // Words go to four lanes round-robin: swapping neighbours (different lanes) and swapping words four
  // apart (the same lane) must both change the digest, as must a word moved to the end.
  auto digest = [](std::initializer_list<std::uint64_t> words) {
    Hasher h;
    for (std::uint64_t w : words)
      h.u64(w);
    return h.digest();
  };
  const std::uint64_t base = digest({1, 2, 3, 4, 5, 6, 7, 8});
  EXPECT_NE(base, digest({2, 1, 3, 4, 5, 6, 7, 8}));
  EXPECT_NE(base, digest({5, 2, 3, 4, 1, 6, 7, 8}));
  EXPECT_NE(base, digest({1, 2, 3, 4, 5, 6, 7, 8, 0}));
  EXPECT_NE(digest({}), digest({0}));
  EXPECT_EQ(base, digest({1, 2, 3, 4, 5, 6, 7, 8}));
}

TEST(LatencyHistogram, PercentilesAreWithinABucketOfTheTruth) {
  LatencyHistogram h;
  for (int i = 1; i <= 1000; ++i)
    h.record(i * 1000);  // 1..1000 us
  EXPECT_EQ(h.count(), 1000u);
  EXPECT_NEAR(h.meanMicros(), 500.5, 1e-9);
  EXPECT_DOUBLE_EQ(h.maxMicros(), 1000.0);
  const double p99 = h.percentileMicros(0.99);
  EXPECT_GE(p99, 990.0);
  EXPECT_LE(p99, 990.0 * 1.13);
  const double p50 = h.percentileMicros(0.5);
  EXPECT_GE(p50, 500.0);
  EXPECT_LE(p50, 500.0 * 1.13);
}

TEST(Random, SameSeedSameSequenceAndSaneMoments) {
  Random a(7), b(7), c(8);
  EXPECT_EQ(a.next(), b.next());
  EXPECT_NE(a.next(), c.next());
  Random r(1);
  double sum = 0, sq = 0;
  const int n = 100000;
  for (int i = 0; i < n; ++i) {
    const double x = r.normal();
    sum += x;
    sq += x * x;
  }
  EXPECT_NEAR(sum / n, 0.0, 0.02);
  EXPECT_NEAR(sq / n, 1.0, 0.02);
}

TEST(Random, NormalPairsAreUncorrelated) {
  // normal() hands out both values of each Box-Muller pair: consecutive values must not be correlated.
  Random r(3);
  double product = 0;
  const int n = 100000;
  for (int i = 0; i < n; ++i)
    product += r.normal() * r.normal();
  EXPECT_NEAR(product / n, 0.0, 0.02);
  Random a(5), b(5);
  for (int i = 0; i < 7; ++i)
    EXPECT_EQ(a.normal(), b.normal());
}
