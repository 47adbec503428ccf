// Low-variance resampling: exact counts for weights that are multiples of 1/n, the pointer offset at its
// edges, and weights it must not trust.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "framework/Random.h"
#include "perception/localisation/Resampling.h"

namespace splkit::localisation {
namespace {

std::vector<int> resampleCounts(const std::vector<double>& weights, std::size_t n, double u0) {
  std::vector<int> counts(weights.size(), 0);
  for (const std::size_t i : lowVarianceResample(weights, n, u0))
    ++counts.at(i);
  return counts;
}

TEST(LowVarianceResampleTest, ExactCountsForWeightsOfKOverN) {
  // Weights 1/8, 2/8, 0, 5/8 (unnormalised: the sum is the scale), for offsets across [0, 1).
  const std::vector<double> weights{1, 2, 0, 5};
  for (const double u0 : {0.0, 0.25, 0.5, 0.999, std::nextafter(1.0, 0.0)}) {
    EXPECT_EQ(resampleCounts(weights, 8, u0), (std::vector<int>{1, 2, 0, 5})) << "u0 = " << u0;
    const std::vector<double> normalised{0.125, 0.25, 0, 0.625};
    EXPECT_EQ(resampleCounts(normalised, 8, u0), (std::vector<int>{1, 2, 0, 5})) << "u0 = " << u0;
  }
  // Indices come out in order.
  EXPECT_EQ(lowVarianceResample(weights, 8, 0.0), (std::vector<std::size_t>{0, 1, 1, 3, 3, 3, 3, 3}));
}

TEST(LowVarianceResampleTest, OffsetAtItsEdges) {
  const std::vector<double> halves{0.5, 0.5};
  // One draw: the pointer sits at u0 of the total.
  EXPECT_EQ(lowVarianceResample(halves, 1, 0.0), (std::vector<std::size_t>{0}));
  EXPECT_EQ(lowVarianceResample(halves, 1, 0.4999), (std::vector<std::size_t>{0}));
  EXPECT_EQ(lowVarianceResample(halves, 1, 0.5), (std::vector<std::size_t>{1}));
  EXPECT_EQ(lowVarianceResample(halves, 1, std::nextafter(1.0, 0.0)), (std::vector<std::size_t>{1}));
  // Out of range offsets are clamped into [0, 1).
  EXPECT_EQ(lowVarianceResample(halves, 1, 1.0), (std::vector<std::size_t>{1}));
  EXPECT_EQ(lowVarianceResample(halves, 1, 7.0), (std::vector<std::size_t>{1}));
  EXPECT_EQ(lowVarianceResample(halves, 1, -3.0), (std::vector<std::size_t>{0}));
  EXPECT_EQ(lowVarianceResample(halves, 1, std::nan("")), (std::vector<std::size_t>{0}));
}

TEST(LowVarianceResampleTest, CountsAreFloorOrCeilOfTheExpected) {
  Random random(3);
  std::vector<double> weights(37);
  for (double& w : weights)
    w = random.uniform();
  double total = 0;
  for (const double w : weights)
    total += w;
  for (int trial = 0; trial < 50; ++trial) {
    const std::vector<int> counts = resampleCounts(weights, 150, random.uniform());
    int sum = 0;
    for (std::size_t i = 0; i < weights.size(); ++i) {
      const double expected = 150 * weights[i] / total;
      EXPECT_GE(counts[i], std::floor(expected) - 1e-9);
      EXPECT_LE(counts[i], std::ceil(expected) + 1e-9);
      sum += counts[i];
    }
    EXPECT_EQ(sum, 150);
  }
}

TEST(LowVarianceResampleTest, UntrustedWeights) {
  // Negative and non-finite weights count as zero; zero weights at either end are never drawn.
  const std::vector<double> weights{0, std::nan(""), 1, -5, 1, 0, std::numeric_limits<double>::infinity()};
  for (const double u0 : {0.0, 0.5, std::nextafter(1.0, 0.0)}) {
    const std::vector<int> counts = resampleCounts(weights, 4, u0);
    EXPECT_EQ(counts, (std::vector<int>{0, 0, 2, 0, 2, 0, 0})) << "u0 = " << u0;
  }
  // Nothing positive: evenly over the indices.
  EXPECT_EQ(lowVarianceResample(std::vector<double>{0, 0, 0, 0}, 2, 0.3), (std::vector<std::size_t>{0, 2}));
  EXPECT_EQ(lowVarianceResample(std::vector<double>{}, 3, 0.3), (std::vector<std::size_t>{0, 0, 0}));
  EXPECT_TRUE(lowVarianceResample(std::vector<double>{1, 2}, 0, 0.3).empty());
}

}  // namespace
}  // namespace splkit::localisation
