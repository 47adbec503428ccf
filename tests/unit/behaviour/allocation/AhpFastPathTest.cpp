// columnMeanFromCosts (the sorted-cost path evaluate() takes for column means of many bidders) against the
// option-matrix path it replaces, which stays the reference.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "behaviour/allocation/Ahp.h"

namespace splkit::ahp {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// The brief for the fast path: identical to the matrix path up to this relative difference.
constexpr double kRelative = 1e-12;

Priorities reference(const Eigen::VectorXd& costs, RatioMode mode) {
  return priorities(optionMatrix(costs, mode), WeightMethod::ColumnMean);
}

double relativeError(double actual, double expected) {
  return std::abs(actual - expected) / std::max(std::abs(expected), std::numeric_limits<double>::min());
}

// Weights and lambdaMax relative; CI and CR are differences lambda - n, so relative to lambda (their own
// relative error is unbounded for a consistent matrix, whose CI is rounding noise around 0).
void expectSame(const Priorities& fast, const Priorities& ref, const std::string& what) {
  ASSERT_EQ(fast.weights.size(), ref.weights.size()) << what;
  EXPECT_EQ(fast.method, WeightMethod::ColumnMean) << what;
  EXPECT_EQ(fast.iterations, 0) << what;
  double worst = 0;
  Eigen::Index at = 0;
  for (Eigen::Index i = 0; i < ref.weights.size(); ++i) {
    const double e = relativeError(fast.weights(i), ref.weights(i));
    if (e > worst) worst = e, at = i;
  }
  EXPECT_LE(worst, kRelative) << what << ": weight " << at << " is " << fast.weights(at) << ", matrix path "
                              << ref.weights(at);
  EXPECT_LE(relativeError(fast.lambdaMax, ref.lambdaMax), kRelative)
      << what << ": lambdaMax " << fast.lambdaMax << " vs " << ref.lambdaMax;
  const auto n = static_cast<double>(ref.weights.size());
  const double scale = std::max(1.0, ref.lambdaMax) / std::max(1.0, n - 1);
  EXPECT_NEAR(fast.ci, ref.ci, kRelative * scale) << what;
  EXPECT_NEAR(fast.cr, ref.cr, kRelative * scale) << what;
}

void expectSame(const Eigen::VectorXd& costs, const std::string& what) {
  for (const RatioMode mode : {RatioMode::Lookup, RatioMode::Exact}) {
    const std::string label = what + " (" + name(mode) + ", n = " + std::to_string(costs.size()) + ")";
    expectSame(columnMeanFromCosts(costs, mode), reference(costs, mode), label);
  }
}

// Costs built to sit on the table's edges: a base cost, then multiples of it at each boundary ratio exactly,
// 1e-12 either side (inside the tolerance), at the tolerance's edge and one ulp beyond it, plus ties, zeros
// (the floor) and missing costs, in random order.
Eigen::VectorXd boundaryCosts(std::mt19937_64& rng, Eigen::Index n, double missingShare, double zeroShare) {
  std::uniform_real_distribution<double> unit(0, 1);
  std::uniform_int_distribution<int> pick(0, 7);
  const double bounds[] = {1.0, 3.0, 5.0, 7.0};
  const double t = 1.0 + 1e-9;
  std::vector<double> pool;
  Eigen::VectorXd c(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double u = unit(rng);
    if (u < missingShare) {
      c(i) = kNaN;
      continue;
    }
    if (u < missingShare + zeroShare) {
      c(i) = 0;
      continue;
    }
    const double base = pool.empty() || unit(rng) < 0.3
                            ? std::exp(std::uniform_real_distribution<double>(-3, 4)(rng))
                            : pool[std::uniform_int_distribution<std::size_t>(0, pool.size() - 1)(rng)];
    const double k = bounds[std::uniform_int_distribution<int>(0, 3)(rng)];
    double x = base;
    switch (pick(rng)) {
      case 0:  // a tie
        break;
      case 1:
        x = base * k;
        break;
      case 2:
        x = base * k * (1 + 1e-12);
        break;
      case 3:
        x = base * k * (1 - 1e-12);
        break;
      case 4:  // the upper end of the cell as fillOptionMatrix compares, and one ulp either side
      {
        const double edge = base * (k * t);
        const int side = std::uniform_int_distribution<int>(-1, 1)(rng);
        x = side == 0 ? edge : std::nextafter(edge, side < 0 ? 0.0 : 1e300);
        break;
      }
      case 5:
        x = base / k;
        break;
      case 6:
        x = base / (k * t);
        break;
      default:
        x = std::exp(std::uniform_real_distribution<double>(-3, 4)(rng));
    }
    pool.push_back(x);
    c(i) = x;
  }
  return c;
}

TEST(AhpFastPath, MatchesTheMatrixPathOnBoundaryHeavyCosts) {
  std::mt19937_64 rng(20240611);
  for (Eigen::Index n = 1; n <= 200; ++n) {
    const int trials = n <= 40 ? 6 : 2;
    for (int trial = 0; trial < trials; ++trial) {
      const double missingShare = trial % 3 == 0 ? 0.0 : 0.15;
      const double zeroShare = trial % 2 == 0 ? 0.0 : 0.05;
      const Eigen::VectorXd c = boundaryCosts(rng, n, missingShare, zeroShare);
      expectSame(c, "boundary-heavy trial " + std::to_string(trial));
      if (HasFailure()) return;
    }
  }
}

TEST(AhpFastPath, MatchesTheMatrixPathOnSmoothRandomCosts) {
  std::mt19937_64 rng(7);
  for (Eigen::Index n = 1; n <= 200; n += (n < 30 ? 1 : 7)) {
    Eigen::VectorXd c(n);
    for (Eigen::Index i = 0; i < n; ++i)
      c(i) = std::uniform_real_distribution<double>(0.5, 30)(rng);
    expectSame(c, "uniform costs");
    // Decimal costs whose ratios round just off 3 and 5 (0.3 / 0.1 = 2.9999999999999996).
    for (Eigen::Index i = 0; i < n; ++i)
      c(i) = 0.1 * static_cast<double>(1 + std::uniform_int_distribution<int>(0, 9)(rng));
    expectSame(c, "decimal costs");
    // Ratios far beyond the table and the floor: lookup saturates at 9, exact spans 1e15.
    for (Eigen::Index i = 0; i < n; ++i)
      c(i) = std::pow(10.0, std::uniform_real_distribution<double>(-12, 6)(rng));
    expectSame(c, "costs over 18 decades");
    if (HasFailure()) return;
  }
}

TEST(AhpFastPath, DegenerateCostVectors) {
  for (Eigen::Index n = 1; n <= 60; ++n) {
    const std::string size = std::to_string(n);
    expectSame(Eigen::VectorXd::Constant(n, kNaN), "all missing");
    expectSame(Eigen::VectorXd::Zero(n), "all zero");
    expectSame(Eigen::VectorXd::Constant(n, 2.5), "all equal");
    Eigen::VectorXd c = Eigen::VectorXd::Constant(n, kNaN);
    c(n / 2) = 4;
    expectSame(c, "one cost among missing");
    c.setZero();
    c(0) = kNaN;
    expectSame(c, "zeros and one missing");
    // Geometric progressions landing exactly on each boundary ratio between neighbours.
    for (const double k : {3.0, 5.0, 7.0}) {
      for (Eigen::Index i = 0; i < n; ++i)
        c(i) = std::pow(k, static_cast<double>(i % 12));
      expectSame(c, "powers of " + std::to_string(k));
    }
    if (HasFailure()) return;
  }
}

TEST(AhpFastPath, CostsNearTheLargestDouble) {
  // 1 / cost is subnormal in the exact closed form, and 7 (1 + tol) * cost would overflow if the lookup
  // sweep ever compared by multiplying; ratios stay small, so the matrix path is well defined.
  std::mt19937_64 rng(3);
  for (const Eigen::Index n : {2, 7, 30, 90}) {
    Eigen::VectorXd c(n);
    for (Eigen::Index i = 0; i < n; ++i)
      c(i) = std::numeric_limits<double>::max() / std::uniform_real_distribution<double>(1, 200)(rng);
    c(0) = std::numeric_limits<double>::max();
    c(n - 1) = std::numeric_limits<double>::max() / 3;
    expectSame(c, "huge costs");
  }
}

TEST(AhpFastPath, WeightsAreAsAccurateAsTheMatrixAllows) {
  // Lookup weights are differences of prefix sums; without compensation they drift to ~1e-14 at this
  // size, while the matrix path stays near 1e-15. Judged against the option matrix's column mean in
  // extended precision, where the platform has one.
  if constexpr (std::numeric_limits<long double>::digits <= std::numeric_limits<double>::digits) {
    GTEST_SKIP() << "long double is no wider than double here";
  } else {
    std::mt19937_64 rng(11);
    const Eigen::Index n = 500;
    Eigen::VectorXd c(n);
    for (Eigen::Index i = 0; i < n; ++i)
      c(i) = std::pow(10.0, std::uniform_real_distribution<double>(-2, 2)(rng));
    const Eigen::MatrixXd b = optionMatrix(c, RatioMode::Lookup);
    std::vector<long double> colsum(static_cast<std::size_t>(n), 0);
    for (Eigen::Index h = 0; h < n; ++h) {
      for (Eigen::Index i = 0; i < n; ++i)
        colsum[static_cast<std::size_t>(h)] += b(i, h);
    }
    const Priorities fast = columnMeanFromCosts(c, RatioMode::Lookup);
    for (Eigen::Index i = 0; i < n; ++i) {
      long double w = 0;
      for (Eigen::Index h = 0; h < n; ++h)
        w += b(i, h) / colsum[static_cast<std::size_t>(h)];
      w /= static_cast<long double>(n);
      EXPECT_LE(std::abs(static_cast<long double>(fast.weights(i)) - w) / w, 2e-15L) << "bidder " << i;
    }
  }
}

TEST(AhpFastPath, EqualCostsGetBitIdenticalWeights) {
  // A tie on every criterion must stay a tie in the fitness, so the winner rule (lowest index) holds.
  Eigen::VectorXd c(80);
  for (Eigen::Index i = 0; i < c.size(); ++i)
    c(i) = 1.0 + static_cast<double>(i % 9) * 0.7;
  for (const RatioMode mode : {RatioMode::Lookup, RatioMode::Exact}) {
    const Priorities p = columnMeanFromCosts(c, mode);
    for (Eigen::Index i = 9; i < c.size(); ++i)
      EXPECT_EQ(p.weights(i), p.weights(i % 9)) << name(mode) << " bidder " << i;
  }
}

TEST(AhpFastPath, EvaluateAgreesWithTheMatrixPathForEverySize) {
  std::mt19937_64 rng(99);
  const Eigen::VectorXd w = Eigen::Vector3d(0.7482, 0.1804, 0.0714);
  for (Eigen::Index n = 0; n <= 120; ++n) {
    Eigen::MatrixXd costs(n, 3);
    for (int j = 0; j < 3; ++j)
      costs.col(j) = boundaryCosts(rng, n, j == 1 ? 0.1 : 0.0, j == 2 ? 0.1 : 0.0);
    for (const RatioMode mode : {RatioMode::Lookup, RatioMode::Exact}) {
      Settings s;
      s.ratios = mode;
      const Evaluation e = evaluate(w, costs, s);
      std::vector<Eigen::MatrixXd> matrices;
      for (int j = 0; j < 3; ++j)
        matrices.push_back(optionMatrix(costs.col(j), mode));
      const std::string what = std::string(name(mode)) + ", n = " + std::to_string(n);
      ASSERT_EQ(e.options.size(), 3u) << what;
      ASSERT_EQ(e.fitness.size(), n) << what;
      if (n == 0) {
        EXPECT_EQ(e.winner, -1);
        continue;
      }
      const Evaluation ref = evaluateMatrices(w, matrices, WeightMethod::ColumnMean);
      for (int j = 0; j < 3; ++j) {
        expectSame(e.options[static_cast<std::size_t>(j)], ref.options[static_cast<std::size_t>(j)],
                   what + ", criterion " + std::to_string(j));
        EXPECT_EQ(e.missing[static_cast<std::size_t>(j)],
                  static_cast<std::size_t>(costs.col(j).array().isNaN().count()));
      }
      EXPECT_TRUE(e.scores.isApprox(ref.scores, 1e-12)) << what;
      for (Eigen::Index i = 0; i < n; ++i)
        EXPECT_LE(relativeError(e.fitness(i), ref.fitness(i)), kRelative) << what << ", bidder " << i;
      // The winners agree unless the reference's top two are within rounding of each other.
      if (e.winner != ref.winner) {
        EXPECT_NEAR(ref.fitness(e.winner), ref.fitness(ref.winner), 1e-12 * ref.fitness(ref.winner)) << what;
      }
    }
    if (HasFailure()) return;
  }
}

TEST(AhpFastPath, RejectsBadCostsLikeOptionMatrix) {
  EXPECT_THROW(columnMeanFromCosts(Eigen::Vector3d(1, -1, 2), RatioMode::Lookup), AhpError);
  EXPECT_THROW(
      columnMeanFromCosts(Eigen::Vector2d(1, std::numeric_limits<double>::infinity()), RatioMode::Exact),
      AhpError);
  EXPECT_EQ(columnMeanFromCosts(Eigen::VectorXd(), RatioMode::Lookup).weights.size(), 0);
}

}  // namespace
}  // namespace splkit::ahp
