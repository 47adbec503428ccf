#include "behaviour/allocation/Hungarian.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>
#include <vector>

namespace splkit::alloc {
namespace {

// The test's own generator, so the matrices are the same on every platform.
struct TestRng {
  std::uint64_t state;
  std::uint64_t next() {
    std::uint64_t z = (state += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
  }
  double uniform(double lo, double hi) {
    return lo + (hi - lo) * static_cast<double>(next() >> 11) * 0x1.0p-53;
  }
  int below(int n) { return static_cast<int>(next() % static_cast<std::uint64_t>(n)); }
};

Eigen::MatrixXd randomMatrix(TestRng& rng, int rows, int cols, bool fewValues) {
  Eigen::MatrixXd m(rows, cols);
  for (int i = 0; i < rows; ++i) {
    for (int j = 0; j < cols; ++j)
      m(i, j) = fewValues ? rng.below(4) : rng.uniform(-10, 10);
  }
  return m;
}

// Every injection of the smaller side into the larger: permutations of the larger side, of which the first
// min(rows, cols) entries are used.
double bruteForce(const Eigen::MatrixXd& c) {
  const int n = static_cast<int>(c.rows());
  const int m = static_cast<int>(c.cols());
  const int k = std::min(n, m);
  std::vector<int> perm(static_cast<std::size_t>(std::max(n, m)));
  std::iota(perm.begin(), perm.end(), 0);
  double best = std::numeric_limits<double>::infinity();
  do {
    double total = 0;
    for (int x = 0; x < k; ++x)
      total += n <= m ? c(x, perm[static_cast<std::size_t>(x)]) : c(perm[static_cast<std::size_t>(x)], x);
    best = std::min(best, total);
  } while (std::next_permutation(perm.begin(), perm.end()));
  return best;
}

void expectValid(const Eigen::MatrixXd& c, const Solution& s) {
  ASSERT_EQ(static_cast<Eigen::Index>(s.assignment.size()), c.cols());
  std::vector<int> used(static_cast<std::size_t>(c.rows()), 0);
  int assigned = 0;
  double total = 0;
  for (std::size_t j = 0; j < s.assignment.size(); ++j) {
    const int r = s.assignment[j];
    if (r < 0) {
      EXPECT_EQ(r, -1);
      continue;
    }
    ASSERT_LT(r, c.rows());
    EXPECT_EQ(used[static_cast<std::size_t>(r)]++, 0) << "robot " << r << " assigned twice";
    ++assigned;
    total += c(r, static_cast<Eigen::Index>(j));
  }
  EXPECT_EQ(assigned, std::min(c.rows(), c.cols()));
  EXPECT_DOUBLE_EQ(s.cost, total);
}

TEST(Hungarian, HandSquareCase) {
  Eigen::MatrixXd c(3, 3);
  c << 4, 1, 3,  //
      2, 0, 5,   //
      3, 2, 2;
  const Solution s = hungarian(c);
  // Robot 0 -> task 1, robot 1 -> task 0, robot 2 -> task 2: 1 + 2 + 2.
  EXPECT_EQ(s.assignment, (Assignment{1, 0, 2}));
  EXPECT_DOUBLE_EQ(s.cost, 5);
}

TEST(Hungarian, HandRectangularCases) {
  Eigen::MatrixXd wide(3, 5);  // more tasks than robots: two tasks stay -1
  wide << 9, 2, 7, 8, 6,       //
      6, 4, 3, 7, 5,           //
      5, 8, 1, 8, 9;
  const Solution sw = hungarian(wide);
  // Robot 0 -> 1 (2), robot 2 -> 2 (1), robot 1 -> 4 (5): 8; robot 1 -> 0 would be 6.
  EXPECT_EQ(sw.assignment, (Assignment{-1, 0, 2, -1, 1}));
  EXPECT_DOUBLE_EQ(sw.cost, 8);

  const Eigen::MatrixXd tall = wide.transpose();  // more robots than tasks: every task served
  const Solution st = hungarian(tall);
  EXPECT_EQ(st.assignment, (Assignment{1, 4, 2}));
  EXPECT_DOUBLE_EQ(st.cost, 8);
}

TEST(Hungarian, MatchesBruteForceOnEveryShapeUpTo7) {
  TestRng rng{20240611};
  for (int rows = 1; rows <= 7; ++rows) {
    for (int cols = 1; cols <= 7; ++cols) {
      for (int trial = 0; trial < 25; ++trial) {
        const bool ties = trial % 3 == 2;
        const Eigen::MatrixXd c = randomMatrix(rng, rows, cols, ties);
        SCOPED_TRACE(std::to_string(rows) + "x" + std::to_string(cols) + " trial " + std::to_string(trial));
        const Solution s = hungarian(c);
        expectValid(c, s);
        EXPECT_NEAR(s.cost, bruteForce(c), 1e-9);
      }
    }
  }
}

TEST(Hungarian, ManyRandom3x5And5x3) {
  TestRng rng{7};
  for (int trial = 0; trial < 300; ++trial) {
    const Eigen::MatrixXd wide = randomMatrix(rng, 3, 5, trial % 4 == 0);
    const Eigen::MatrixXd tall = randomMatrix(rng, 5, 3, trial % 4 == 1);
    SCOPED_TRACE("trial " + std::to_string(trial));
    const Solution sw = hungarian(wide);
    const Solution st = hungarian(tall);
    expectValid(wide, sw);
    expectValid(tall, st);
    EXPECT_NEAR(sw.cost, bruteForce(wide), 1e-9);
    EXPECT_NEAR(st.cost, bruteForce(tall), 1e-9);
    // A matrix and its transpose have the same optimum.
    EXPECT_NEAR(hungarian(wide.transpose()).cost, sw.cost, 1e-9);
  }
}

TEST(Hungarian, LargeAndNegativeEntries) {
  Eigen::MatrixXd c(2, 2);
  c << -1e9, 1e9,  //
      1e9, -1e9;
  const Solution s = hungarian(c);
  EXPECT_EQ(s.assignment, (Assignment{0, 1}));
  EXPECT_DOUBLE_EQ(s.cost, -2e9);
}

TEST(Hungarian, EmptyMatrices) {
  const Solution noRobots = hungarian(Eigen::MatrixXd(0, 3));
  EXPECT_EQ(noRobots.assignment, (Assignment{-1, -1, -1}));
  EXPECT_EQ(noRobots.cost, 0.0);
  const Solution noTasks = hungarian(Eigen::MatrixXd(4, 0));
  EXPECT_TRUE(noTasks.assignment.empty());
  EXPECT_EQ(noTasks.cost, 0.0);
}

TEST(Hungarian, NonFiniteEntryNamesRowAndColumn) {
  Eigen::MatrixXd c = Eigen::MatrixXd::Ones(4, 3);
  c(2, 1) = std::numeric_limits<double>::quiet_NaN();
  try {
    hungarian(c);
    FAIL() << "NaN accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("row 2, col 1"), std::string::npos) << e.what();
  }
  c(2, 1) = 1;
  c(3, 0) = std::numeric_limits<double>::infinity();
  try {
    hungarian(c);
    FAIL() << "infinity accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("row 3, col 0"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace splkit::alloc
