#include "behaviour/allocation/Ahp.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace splkit::ahp {
namespace {

constexpr double kQuietNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();
// "Reproduced to 4 decimals": the value rounds to the printed one.
constexpr double kFourDecimals = 5e-5;

Eigen::MatrixXd matrix3(double a01, double a02, double a12) {
  Eigen::MatrixXd a(3, 3);
  a << 1, a01, a02, 1 / a01, 1, a12, 1 / a02, 1 / a12, 1;
  return a;
}

// SPEC.md 7.1's worked example.
Eigen::MatrixXd specCriteria() {
  return matrix3(5, 9, 3);
}
Eigen::MatrixXd specTime() {
  return matrix3(1.0 / 3, 1.0 / 9, 1.0 / 7);
}
Eigen::MatrixXd specEnergy() {
  return matrix3(1.0 / 3, 5, 7);
}

// Costs (lower is better) whose ratios fall into the table's cells that give exactly B^t, B^e and
// B^d = A: time 12/6 = 2 -> 3, 12/1 -> 9, 6/1 -> 7; energy 3/2 -> 3, 12/3 = 4 -> 5, 12/2 = 6 -> 7;
// distance 4/1 -> 5, 8/1 -> 9, 8/4 = 2 -> 3. Columns: time, energy, distance; rows: robots A, B, C.
Eigen::MatrixXd specCosts() {
  Eigen::MatrixXd c(3, 3);
  c << 12, 3, 1,  //
      6, 2, 4,    //
      1, 12, 8;
  return c;
}

void expectVector(const Eigen::VectorXd& actual, std::vector<double> expected, double tolerance) {
  ASSERT_EQ(actual.size(), static_cast<Eigen::Index>(expected.size()));
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_NEAR(actual(static_cast<Eigen::Index>(i)), expected[i], tolerance) << "element " << i;
  }
}

std::string errorOf(auto&& f) {
  try {
    f();
  } catch (const AhpError& e) {
    return e.what();
  }
  return "(no AhpError)";
}

TEST(Ahp, WorkedExampleCriteriaWeights) {
  const Priorities p = priorities(specCriteria(), WeightMethod::ColumnMean);
  expectVector(p.weights, {0.7482, 0.1804, 0.0714}, kFourDecimals);
  EXPECT_NEAR(p.weights.sum(), 1.0, 1e-12);
  EXPECT_EQ(p.method, WeightMethod::ColumnMean);
  EXPECT_GT(p.lambdaMax, 3.0);
  EXPECT_NEAR(p.ci, (p.lambdaMax - 3) / 2, 1e-15);
  EXPECT_NEAR(p.cr, p.ci / 0.58, 1e-15);
  EXPECT_LT(p.cr, 0.1);
}

TEST(Ahp, WorkedExampleOptionWeightsFromTheSpecMatrices) {
  expectVector(priorities(specTime(), WeightMethod::ColumnMean).weights, {0.0685, 0.1549, 0.7766},
               kFourDecimals);
  expectVector(priorities(specEnergy(), WeightMethod::ColumnMean).weights, {0.2828, 0.6434, 0.0738},
               kFourDecimals);
  expectVector(priorities(specCriteria(), WeightMethod::ColumnMean).weights, {0.7482, 0.1804, 0.0714},
               kFourDecimals);
}

TEST(Ahp, WorkedExampleCostsGiveTheSpecMatricesThroughTheLookupTable) {
  const Eigen::MatrixXd c = specCosts();
  const Eigen::MatrixXd expected[] = {specTime(), specEnergy(), specCriteria()};
  for (int j = 0; j < 3; ++j) {
    const Eigen::MatrixXd b = optionMatrix(c.col(j), RatioMode::Lookup);
    EXPECT_TRUE(b.isApprox(expected[j], 1e-15)) << "criterion " << j << ":\n" << b;
  }
  // Written out once, so a mistake shared by specTime() and the code cannot hide.
  const Eigen::MatrixXd t = optionMatrix(c.col(0), RatioMode::Lookup);
  EXPECT_EQ(t(1, 0), 3);
  EXPECT_EQ(t(2, 0), 9);
  EXPECT_EQ(t(2, 1), 7);
  EXPECT_DOUBLE_EQ(t(0, 2), 1.0 / 9);
}

TEST(Ahp, WorkedExampleFitnessAndWinner) {
  const Priorities w = priorities(specCriteria(), WeightMethod::ColumnMean);
  const Evaluation e = evaluate(w.weights, specCosts(), Settings{});
  ASSERT_EQ(e.options.size(), 3u);
  expectVector(e.options[0].weights, {0.0685, 0.1549, 0.7766}, kFourDecimals);
  expectVector(e.options[1].weights, {0.2828, 0.6434, 0.0738}, kFourDecimals);
  expectVector(e.options[2].weights, {0.7482, 0.1804, 0.0714}, kFourDecimals);
  EXPECT_TRUE(e.scores.col(1).isApprox(e.options[1].weights));
  // SPEC.md's v = (0.1557, 0.2448, 0.5995) is the product of the rounded S and w; unrounded, C's fitness
  // is 0.59943, so the SPEC figures hold to 1e-4 and the exact ones to 5e-6.
  expectVector(e.fitness, {0.1557, 0.2448, 0.5995}, 1e-4);
  expectVector(e.fitness, {0.155726, 0.244844, 0.599430}, 5e-6);
  EXPECT_EQ(e.winner, 2);
  EXPECT_EQ(e.missing, (std::vector<std::size_t>{0, 0, 0}));
}

TEST(Ahp, EnergyFirstNatureMakesRobotBWin) {
  // Energy over time 3, over distance 5; time over distance 3.
  Eigen::MatrixXd energyFirst(3, 3);
  energyFirst << 1, 1.0 / 3, 3,  //
      3, 1, 5,                   //
      1.0 / 3, 1.0 / 5, 1;
  const Nature nature = makeNature("reach", {"time", "energy", "distance"}, energyFirst, Settings{});
  EXPECT_GT(nature.priorities.weights(1), nature.priorities.weights(0));
  EXPECT_GT(nature.priorities.weights(1), nature.priorities.weights(2));
  const Evaluation e = evaluate(nature.priorities.weights, specCosts(), Settings{});
  EXPECT_EQ(e.winner, 1);
}

TEST(Ahp, MakeNatureKeepsNamesAndNamesUnnamedCriteria) {
  const Nature named = makeNature("reach", {"time", "energy", "distance"}, specCriteria(), Settings{});
  EXPECT_EQ(named.criteria, (std::vector<std::string>{"time", "energy", "distance"}));
  EXPECT_TRUE(named.matrix.isApprox(specCriteria()));
  expectVector(named.priorities.weights, {0.7482, 0.1804, 0.0714}, kFourDecimals);
  const Nature unnamed = makeNature("", {}, specCriteria(), Settings{});
  EXPECT_EQ(unnamed.criteria, (std::vector<std::string>{"c1", "c2", "c3"}));
  EXPECT_NE(errorOf([] {
              makeNature("t", {"a", "b"}, specCriteria(), Settings{});
            }).find("2 criterion names"),
            std::string::npos);
  EXPECT_NE(errorOf([] {
              makeNature("t", {"a", "b", "a"}, specCriteria(), Settings{});
            }).find("criterion 'a' appears twice"),
            std::string::npos);
}

TEST(Ahp, InconsistentNatureIsRejectedWithItsCr) {
  // A prefers B strongly, B prefers C strongly, yet C prefers A strongly: a cycle.
  const Eigen::MatrixXd cyclic = matrix3(5, 1.0 / 5, 5);
  const double cr = priorities(cyclic, WeightMethod::ColumnMean).cr;
  ASSERT_GT(cr, 0.1);
  const std::string message = errorOf([&] { makeNature("reach", {}, cyclic, Settings{}); });
  EXPECT_NE(message.find("task 'reach': criteria matrix is inconsistent"), std::string::npos) << message;
  // "... CR = <value> > 0.1" at the end (no <regex>: GCC 12 warns inside it under ASan).
  const std::string tail = " > 0.1";
  ASSERT_GE(message.size(), tail.size());
  EXPECT_EQ(message.substr(message.size() - tail.size()), tail) << message;
  const auto at = message.rfind("CR = ");
  ASSERT_NE(at, std::string::npos) << message;
  const std::string value = message.substr(at + 5, message.size() - tail.size() - at - 5);
  EXPECT_FALSE(value.empty());
  EXPECT_EQ(value.find_first_not_of("0123456789."), std::string::npos) << value;
  EXPECT_NEAR(std::stod(value), cr, 5e-4);

  // The limit is the caller's: a looser one accepts the same matrix, a stricter one rejects SPEC's.
  Settings loose;
  loose.maxCr = cr + 0.01;
  EXPECT_NO_THROW(makeNature("reach", {}, cyclic, loose));
  Settings strict;
  strict.maxCr = 0.01;
  EXPECT_NE(errorOf([&] { makeNature("reach", {}, specCriteria(), strict); }).find("inconsistent: CR = 0.04"),
            std::string::npos);
  EXPECT_NO_THROW(makeNature("reach", {}, specCriteria(), Settings{}));
}

TEST(Ahp, ReciprocityErrorsNameTheEntry) {
  Eigen::MatrixXd a = specCriteria();
  a(1, 0) = 0.5;
  EXPECT_EQ(errorOf([&] { checkPairwise(a, "criteria matrix"); }),
            "criteria matrix: a(1,2) = 5 but a(2,1) = 0.5, expected 0.2 (reciprocal)");
  EXPECT_EQ(errorOf([&] { makeNature("reach", {}, a, Settings{}); }),
            "task 'reach': criteria matrix: a(1,2) = 5 but a(2,1) = 0.5, expected 0.2 (reciprocal)");
  try {
    checkPairwise(a, "m");
    FAIL() << "no AhpError";
  } catch (const AhpError& e) {
    EXPECT_EQ(e.row(), 1);
    EXPECT_EQ(e.col(), 0);
  }
  // Rounded reciprocals as people write them pass; a wrong third digit does not.
  Eigen::MatrixXd rounded = specCriteria();
  rounded(2, 0) = 0.111;
  rounded(2, 1) = 0.333;
  EXPECT_NO_THROW(checkPairwise(rounded, "m"));
  rounded(2, 1) = 0.34;
  EXPECT_NE(errorOf([&] { checkPairwise(rounded, "m"); }).find("a(2,3) = 3 but a(3,2) = 0.34"),
            std::string::npos);
}

TEST(Ahp, MalformedMatricesAreRejectedClearly) {
  EXPECT_EQ(errorOf([] { checkPairwise(Eigen::MatrixXd(), "m"); }), "m: the matrix is empty");
  EXPECT_EQ(errorOf([] { checkPairwise(Eigen::MatrixXd::Ones(2, 3), "m"); }),
            "m: the matrix is not square (2 x 3)");
  Eigen::MatrixXd a = specCriteria();
  a(0, 2) = kQuietNaN;
  EXPECT_EQ(errorOf([&] { checkPairwise(a, "m"); }), "m: a(1,3) = nan is not finite");
  a(0, 2) = kInf;
  EXPECT_EQ(errorOf([&] { checkPairwise(a, "m"); }), "m: a(1,3) = inf is not finite");
  a(0, 2) = 0;
  EXPECT_EQ(errorOf([&] { checkPairwise(a, "m"); }), "m: a(1,3) = 0 is not positive");
  a(0, 2) = -9;
  EXPECT_EQ(errorOf([&] { checkPairwise(a, "m"); }), "m: a(1,3) = -9 is not positive");
  a = specCriteria();
  a(1, 1) = 2;
  EXPECT_EQ(errorOf([&] { checkPairwise(a, "m"); }), "m: a(2,2) = 2, expected 1 on the diagonal");
  // priorities() checks before it computes.
  EXPECT_EQ(errorOf([&] { priorities(a, WeightMethod::Eigenvector, "time"); }),
            "time: a(2,2) = 2, expected 1 on the diagonal");
}

TEST(Ahp, LookupTableBoundariesBelongToTheLowerCell) {
  struct Case {
    double ratio, intensity;
  };
  const Case cases[] = {{1, 1},        {1 + 1e-6, 3}, {2, 3},         {3, 3},
                        {3 + 1e-6, 5}, {4, 5},        {5, 5},         {5 + 1e-6, 7},
                        {6, 7},        {7, 7},        {7 + 1e-6, 9},  {8, 9},
                        {1e6, 9},      {kInf, 9},     {1 + 1e-12, 1}, {3 * (1 + 1e-12), 3}};
  for (const Case& c : cases)
    EXPECT_EQ(lookupIntensity(c.ratio), c.intensity) << "ratio " << c.ratio;
  EXPECT_THROW(lookupIntensity(0.5), AhpError);
  EXPECT_THROW(lookupIntensity(kQuietNaN), AhpError);
}

TEST(Ahp, LookupBoundariesThroughCosts) {
  for (const double boundary : {1.0, 3.0, 5.0, 7.0}) {
    Eigen::Vector2d c(1, boundary);
    EXPECT_EQ(optionMatrix(c, RatioMode::Lookup)(0, 1), boundary);
    c(1) = boundary + 1e-6;
    const Eigen::MatrixXd b = optionMatrix(c, RatioMode::Lookup);
    EXPECT_EQ(b(0, 1), boundary + 2) << "just above " << boundary;
    EXPECT_DOUBLE_EQ(b(1, 0), 1 / (boundary + 2));
  }
  // 0.3 / 0.1 is 2.9999999999999996 and 0.1 * 3 / 0.1 is 3.0000000000000004: both meant as 3.
  EXPECT_EQ(optionMatrix(Eigen::Vector2d(0.1, 0.3), RatioMode::Lookup)(0, 1), 3);
  EXPECT_EQ(optionMatrix(Eigen::Vector2d(0.1, 0.1 * 3), RatioMode::Lookup)(0, 1), 3);
  // The cheaper option gets the intensity wherever it sits.
  EXPECT_EQ(optionMatrix(Eigen::Vector2d(4, 1), RatioMode::Lookup)(1, 0), 5);
  EXPECT_EQ(optionMatrix(Eigen::Vector2d(4, 1), RatioMode::Lookup)(0, 1), 0.2);
}

TEST(Ahp, ZeroCostIsComparedThroughAFloor) {
  const Eigen::MatrixXd b = optionMatrix(Eigen::Vector3d(0, 1, 0), RatioMode::Lookup);
  EXPECT_EQ(b(0, 1), 9);
  EXPECT_EQ(b(0, 2), 1);
  EXPECT_TRUE(b.allFinite());
  EXPECT_TRUE(optionMatrix(Eigen::Vector2d(0, 1), RatioMode::Exact).allFinite());
  EXPECT_GT(optionMatrix(Eigen::Vector2d(0, 1), RatioMode::Exact)(0, 1), 1e8);
}

TEST(Ahp, ExactRatioMode) {
  const Eigen::Vector3d c(2, 4, 8);
  const Eigen::MatrixXd b = optionMatrix(c, RatioMode::Exact);
  Eigen::MatrixXd expected(3, 3);
  expected << 1, 2, 4,  //
      0.5, 1, 2,        //
      0.25, 0.5, 1;
  EXPECT_TRUE(b.isApprox(expected, 1e-15)) << b;
  // Exact ratios are perfectly consistent: weights proportional to 1 / cost, CR 0.
  Settings exact;
  exact.ratios = RatioMode::Exact;
  const Evaluation e = evaluate(Eigen::VectorXd::Ones(1), Eigen::MatrixXd(c), exact);
  expectVector(e.options[0].weights, {4.0 / 7, 2.0 / 7, 1.0 / 7}, 1e-12);
  EXPECT_NEAR(e.options[0].cr, 0, 1e-12);
  // The same costs through the table are not (2 -> 3, 4 -> 5, 2 -> 3).
  const Evaluation lookup = evaluate(Eigen::VectorXd::Ones(1), Eigen::MatrixXd(c), Settings{});
  EXPECT_GT(lookup.options[0].weights(0), 4.0 / 7 + 0.01);
}

TEST(Ahp, EigenvectorMatchesColumnMeanOnAConsistentMatrix) {
  const Eigen::Vector4d w(0.4, 0.3, 0.2, 0.1);
  const Eigen::MatrixXd a = w * w.cwiseInverse().transpose();  // a_ij = w_i / w_j
  const Priorities cm = priorities(a, WeightMethod::ColumnMean);
  const Priorities ev = priorities(a, WeightMethod::Eigenvector);
  EXPECT_EQ(ev.method, WeightMethod::Eigenvector);
  expectVector(cm.weights, {0.4, 0.3, 0.2, 0.1}, 1e-14);
  expectVector(ev.weights, {0.4, 0.3, 0.2, 0.1}, 1e-14);
  EXPECT_NEAR(ev.lambdaMax, 4, 1e-12);
  EXPECT_NEAR(cm.lambdaMax, 4, 1e-12);
  EXPECT_EQ(cm.cr, 0);
  EXPECT_EQ(ev.cr, 0);
  EXPECT_LE(ev.iterations, 2);
}

TEST(Ahp, EigenvectorIsThePrincipalEigenvector) {
  const Eigen::MatrixXd a = specCriteria();
  const Priorities ev = priorities(a, WeightMethod::Eigenvector);
  // Reference from a general eigensolver, independent of the power iteration.
  const Eigen::EigenSolver<Eigen::MatrixXd> solver(a);
  Eigen::Index k = 0;
  solver.eigenvalues().real().maxCoeff(&k);
  Eigen::VectorXd v = solver.eigenvectors().col(k).real();
  v /= v.sum();
  expectVector(ev.weights, {v(0), v(1), v(2)}, 1e-10);
  expectVector(ev.weights, {0.7514, 0.1782, 0.0704}, kFourDecimals);
  EXPECT_NEAR(ev.lambdaMax, solver.eigenvalues()(k).real(), 1e-9);
  EXPECT_NEAR(ev.cr, (ev.lambdaMax - 3) / 2 / 0.58, 1e-12);
  EXPECT_GT(ev.iterations, 2);
  EXPECT_LT(ev.iterations, 1000);
  // It is a different method: on an inconsistent matrix the weights differ from the column means.
  EXPECT_GT(std::abs(ev.weights(0) - priorities(a, WeightMethod::ColumnMean).weights(0)), 1e-3);
}

TEST(Ahp, EvaluateWithTheEigenvectorMethod) {
  Settings s;
  s.weights = WeightMethod::Eigenvector;
  const Evaluation e = evaluate(priorities(specCriteria(), s.weights).weights, specCosts(), s);
  for (const Priorities& p : e.options)
    EXPECT_EQ(p.method, WeightMethod::Eigenvector);
  const Priorities reference = priorities(specTime(), WeightMethod::Eigenvector);
  EXPECT_TRUE(e.options[0].weights.isApprox(reference.weights, 1e-12));
  EXPECT_EQ(e.winner, 2);
}

TEST(Ahp, RandomIndexTable) {
  const double expected[] = {0,    0,    0,    0.58, 0.90, 1.12, 1.24, 1.32,
                             1.41, 1.45, 1.49, 1.51, 1.48, 1.56, 1.57, 1.59};
  for (std::size_t m = 0; m < std::size(expected); ++m)
    EXPECT_EQ(randomIndex(m), expected[m]) << "m = " << m;
  EXPECT_EQ(randomIndex(16), 1.59);
  EXPECT_EQ(randomIndex(1000), 1.59);
}

TEST(Ahp, CrOfSmallMatricesIsZero) {
  Eigen::MatrixXd two(2, 2);
  two << 1, 7, 1.0 / 7, 1;
  const Priorities p = priorities(two, WeightMethod::ColumnMean);
  expectVector(p.weights, {0.875, 0.125}, 1e-15);
  EXPECT_EQ(p.cr, 0);
  const Priorities one = priorities(Eigen::MatrixXd::Ones(1, 1), WeightMethod::Eigenvector);
  expectVector(one.weights, {1}, 0);
  EXPECT_EQ(one.ci, 0);
  EXPECT_EQ(one.cr, 0);
}

TEST(Ahp, MissingCostIsLeastPreferredNeverZero) {
  const Eigen::MatrixXd b = optionMatrix(Eigen::Vector3d(kQuietNaN, 5, kQuietNaN), RatioMode::Lookup);
  EXPECT_DOUBLE_EQ(b(0, 1), 1.0 / 9);
  EXPECT_EQ(b(1, 0), 9);
  EXPECT_EQ(b(0, 2), 1);
  EXPECT_EQ(b(2, 1), 1.0 / 9);
  EXPECT_NO_THROW(checkPairwise(b, "b"));

  // Bidder 0 has no time estimate; bidder 1's time is awful (as a zero would be best). On time alone
  // bidder 1 must still win, in both ratio modes.
  Eigen::MatrixXd costs(2, 1);
  costs << kQuietNaN, 1e6;
  for (const RatioMode mode : {RatioMode::Lookup, RatioMode::Exact}) {
    Settings s;
    s.ratios = mode;
    const Evaluation e = evaluate(Eigen::VectorXd::Ones(1), costs, s);
    EXPECT_EQ(e.winner, 1) << name(mode);
    EXPECT_LT(e.scores(0, 0), e.scores(1, 0)) << name(mode);
    EXPECT_EQ(e.missing, std::vector<std::size_t>{1});
  }
  // A true zero wins over a missing cost.
  costs << kQuietNaN, 0;
  EXPECT_EQ(evaluate(Eigen::VectorXd::Ones(1), costs, Settings{}).winner, 1);
}

TEST(Ahp, MissingCostOnlyCountsOnItsCriterion) {
  Eigen::MatrixXd costs = specCosts();
  costs(2, 1) = kQuietNaN;  // C cannot estimate energy; it was already the worst there
  const Evaluation e =
      evaluate(priorities(specCriteria(), WeightMethod::ColumnMean).weights, costs, Settings{});
  EXPECT_EQ(e.missing, (std::vector<std::size_t>{0, 1, 0}));
  expectVector(e.options[0].weights, {0.0685, 0.1549, 0.7766}, kFourDecimals);
  EXPECT_EQ(e.winner, 2);
  // All missing: no information, equal weights.
  costs.col(0).setConstant(kQuietNaN);
  const Evaluation none = evaluate(Eigen::Vector3d(1, 0, 0), costs, Settings{});
  expectVector(none.options[0].weights, {1.0 / 3, 1.0 / 3, 1.0 / 3}, 1e-15);
  EXPECT_EQ(none.winner, 0);
}

TEST(Ahp, BadCostsNameBidderAndCriterion) {
  Eigen::MatrixXd costs = specCosts();
  costs(1, 2) = -3;
  EXPECT_NE(errorOf([&] {
              evaluate(Eigen::Vector3d(0.5, 0.3, 0.2), costs, Settings{});
            }).find("cost of bidder 1, criterion 2 (0-based) is -3"),
            std::string::npos);
  costs(1, 2) = kInf;
  EXPECT_NE(errorOf([&] {
              evaluate(Eigen::Vector3d(0.5, 0.3, 0.2), costs, Settings{});
            }).find("cost of bidder 1, criterion 2 (0-based) is inf"),
            std::string::npos);
  EXPECT_NE(errorOf([] { optionMatrix(Eigen::Vector2d(1, -1), RatioMode::Lookup); }).find("bidder 1"),
            std::string::npos);
}

TEST(Ahp, SizeMismatchesAreErrors) {
  EXPECT_EQ(
      errorOf([] { evaluate(Eigen::Vector3d(0.5, 0.3, 0.2), Eigen::MatrixXd::Ones(4, 2), Settings{}); }),
      "evaluate: costs have 2 criteria (columns) but there are 3 criteria weights");
  EXPECT_THROW(evaluate(Eigen::VectorXd(), Eigen::MatrixXd::Ones(4, 2), Settings{}), AhpError);
  EXPECT_THROW(evaluate(Eigen::Vector2d(kQuietNaN, 1), Eigen::MatrixXd::Ones(4, 2), Settings{}), AhpError);
  const Eigen::Vector3d w(0.5, 0.3, 0.2);
  EXPECT_EQ(errorOf([&] {
              evaluateMatrices(w, {specTime(), specEnergy()}, WeightMethod::ColumnMean);
            }),
            "evaluate: 2 option matrices but there are 3 criteria weights");
  EXPECT_EQ(errorOf([&] {
              evaluateMatrices(w, {specTime(), specEnergy(), Eigen::MatrixXd::Ones(2, 2)},
                               WeightMethod::ColumnMean);
            }),
            "option matrix of criterion 3: 2 options, criterion 1 has 3");
  Eigen::MatrixXd bad = specEnergy();
  bad(0, 1) = 2;
  EXPECT_NE(errorOf([&] {
              evaluateMatrices(w, {specTime(), bad, specCriteria()}, WeightMethod::ColumnMean);
            }).find("option matrix of criterion 2: a(1,2) = 2"),
            std::string::npos);
}

TEST(Ahp, EvaluateMatricesEqualsEvaluateOnCosts) {
  const Eigen::VectorXd w = priorities(specCriteria(), WeightMethod::ColumnMean).weights;
  const Evaluation fromMatrices =
      evaluateMatrices(w, {specTime(), specEnergy(), specCriteria()}, WeightMethod::ColumnMean);
  const Evaluation fromCosts = evaluate(w, specCosts(), Settings{});
  EXPECT_TRUE(fromMatrices.fitness.isApprox(fromCosts.fitness, 1e-14));
  EXPECT_EQ(fromMatrices.winner, 2);
  EXPECT_EQ(fromMatrices.missing, (std::vector<std::size_t>{0, 0, 0}));
}

TEST(Ahp, NoBiddersAndOneBidder) {
  const Evaluation none = evaluate(Eigen::Vector3d(0.5, 0.3, 0.2), Eigen::MatrixXd(0, 3), Settings{});
  EXPECT_EQ(none.winner, -1);
  EXPECT_EQ(none.fitness.size(), 0);
  EXPECT_EQ(none.scores.rows(), 0);
  ASSERT_EQ(none.options.size(), 3u);
  EXPECT_EQ(none.options[0].weights.size(), 0);
  EXPECT_EQ(evaluate(Eigen::Vector3d(0.5, 0.3, 0.2), Eigen::MatrixXd(), Settings{}).winner, -1);

  Eigen::MatrixXd one(1, 3);
  one << 4, kQuietNaN, 0;
  const Evaluation single = evaluate(Eigen::Vector3d(0.5, 0.3, 0.2), one, Settings{});
  EXPECT_EQ(single.winner, 0);
  for (const Priorities& p : single.options)
    expectVector(p.weights, {1}, 0);
  EXPECT_NEAR(single.fitness(0), 1, 1e-15);
}

TEST(Ahp, TiesGoToTheLowestIndex) {
  EXPECT_EQ(evaluate(Eigen::Vector2d(0.5, 0.5), Eigen::MatrixXd::Constant(4, 2, 3.0), Settings{}).winner, 0);
  Eigen::MatrixXd costs(3, 1);
  costs << 5, 1, 1;
  EXPECT_EQ(evaluate(Eigen::VectorXd::Ones(1), costs, Settings{}).winner, 1);
}

TEST(Ahp, MethodAndModeNames) {
  for (const WeightMethod m : {WeightMethod::ColumnMean, WeightMethod::Eigenvector}) {
    EXPECT_EQ(parseWeightMethod(name(m)), m);
  }
  for (const RatioMode m : {RatioMode::Lookup, RatioMode::Exact})
    EXPECT_EQ(parseRatioMode(name(m)), m);
  EXPECT_STREQ(name(WeightMethod::ColumnMean), "column-mean");
  EXPECT_STREQ(name(RatioMode::Exact), "exact");
  EXPECT_EQ(parseWeightMethod("eigen"), std::nullopt);
  EXPECT_EQ(parseRatioMode("Lookup"), std::nullopt);
}

}  // namespace
}  // namespace splkit::ahp
