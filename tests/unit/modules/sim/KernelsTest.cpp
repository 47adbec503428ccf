#include "modules/sim/Kernels.h"

#include <gtest/gtest.h>

#include <cstring>
#include <vector>

#include "framework/Random.h"

namespace splkit {
namespace {

std::vector<double> randomValues(Random& r, int n) {
  std::vector<double> v(static_cast<std::size_t>(n));
  for (double& x : v)
    x = r.normal() * (r.uniform() < 0.1 ? 1e6 : 1.0);  // some large values, to expose any rounding change
  return v;
}

bool sameBits(const std::vector<double>& a, const std::vector<double>& b) {
  // memcmp must not see the null data() of an empty vector
  return a.size() == b.size() &&
         (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0);
}

// The copy the loader picked (AVX2 where the machine has it) gives the baseline's bits, for lengths
// around the vector widths and the NAO's 30.
TEST(Kernels, PickedCopyMatchesTheBaselineBitForBit) {
  Random r(11);
  for (int n : {0, 1, 2, 3, 4, 5, 7, 8, 29, 30, 31, 64}) {
    const std::vector<double> x = randomValues(r, n), y0 = randomValues(r, n);
    const double a = r.normal();
    std::vector<double> y = y0, yBaseline = y0;
    addScaled(n, a, x.data(), y.data());
    addScaledBaseline(n, a, x.data(), yBaseline.data());
    EXPECT_TRUE(sameBits(y, yBaseline)) << "addScaled, n = " << n;
    for (int i = 0; i < n; ++i)
      EXPECT_EQ(y[static_cast<std::size_t>(i)],
                y0[static_cast<std::size_t>(i)] + x[static_cast<std::size_t>(i)] * a);

    const std::vector<double> b = randomValues(r, 6 * n), w = randomValues(r, 6);
    std::vector<double> out(static_cast<std::size_t>(n)), outBaseline(static_cast<std::size_t>(n));
    combineSix(n, b.data(), w.data(), out.data());
    combineSixBaseline(n, b.data(), w.data(), outBaseline.data());
    EXPECT_TRUE(sameBits(out, outBaseline)) << "combineSix, n = " << n;
    for (int i = 0; i < n; ++i) {
      const auto at = [n, i](int k) { return static_cast<std::size_t>(k * n + i); };
      double expected = b[at(0)] * w[0];
      for (int k = 1; k < 6; ++k)
        expected += b[at(k)] * w[static_cast<std::size_t>(k)];
      EXPECT_EQ(out[static_cast<std::size_t>(i)], expected) << "combineSix, n = " << n << ", i = " << i;
    }
  }
}

}  // namespace
}  // namespace splkit
