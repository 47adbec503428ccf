#include "behaviour/allocation/Ahp.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <set>
#include <utility>

namespace splkit::ahp {

namespace {

// A zero cost is legitimate (a robot already at the goal) but has no ratio; it is compared as this.
constexpr double kCostFloor = 1e-9;
// What a bidder without a cost loses by against one with a cost: the strongest judgement of the scale.
constexpr double kMissingIntensity = 9.0;
constexpr double kPowerTolerance = 1e-12;
constexpr int kPowerIterations = 1000;
constexpr double kBoundaryTolerance = 1e-9;
// From this many bidders on, evaluate() takes column-mean priorities from the sorted costs rather than
// from the option matrix. Measured with 3 criteria: in lookup mode the two break even at about 26 bidders
// (the sort and nine range sums per bidder against n / 2 table look-ups); the exact closed form is faster
// from 2 on, and a single bidder keeps the matrix path's weight of exactly 1.
constexpr Eigen::Index kLookupFromCostsMinBidders = 28;
constexpr Eigen::Index kExactFromCostsMinBidders = 2;

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.6g", v);
  return buf;
}

// 1-based, as people count rows and columns of a matrix on paper.
std::string entry(Eigen::Index i, Eigen::Index j) {
  return "a(" + std::to_string(i + 1) + "," + std::to_string(j + 1) + ")";
}

// Rounded for reading, unless the rounding would make a rejected CR look like it equals the limit.
std::string crText(double cr, double limit) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.3f", cr);
  if (std::strtod(buf, nullptr) <= limit) std::snprintf(buf, sizeof(buf), "%.6g", cr);
  return buf;
}

// lambdaMax, CI and CR from the column sums of the matrix whose priorities p.weights holds.
void setConsistency(Priorities& p, const Eigen::VectorXd& colsum) {
  const Eigen::Index m = colsum.size();
  p.lambdaMax = colsum.dot(p.weights);
  p.ci = 0;
  if (m > 1) {
    // The estimate is >= m in exact arithmetic (each pair of off-diagonal terms contributes x + 1/x >= 2),
    // so anything below is rounding of a consistent matrix and would print as a confusing -0.
    p.ci = std::max(0.0, (p.lambdaMax - static_cast<double>(m)) / static_cast<double>(m - 1));
  }
  const double ri = randomIndex(static_cast<std::size_t>(m));
  p.cr = ri > 0 ? p.ci / ri : 0.0;
}

// colsum and tmp are scratch so evaluate() can reuse them across criteria. `a` must already have passed
// checkPairwise or be reciprocal by construction.
void computePriorities(const Eigen::Ref<const Eigen::MatrixXd>& a, WeightMethod method, Priorities& p,
                       Eigen::VectorXd& colsum, Eigen::VectorXd& tmp) {
  const Eigen::Index m = a.rows();
  p.method = method;
  p.iterations = 0;
  colsum.resize(m);
  tmp.resize(m);
  p.weights.resize(m);
  colsum.noalias() = a.colwise().sum().transpose();
  if (method == WeightMethod::ColumnMean) {
    // w = A * (1 / colsum) / m is the row average of the column-normalised matrix without forming it.
    tmp = colsum.cwiseInverse();
    p.weights.noalias() = a * tmp;
    p.weights /= static_cast<double>(m);
  } else {
    // A positive matrix has a strictly dominant real eigenvalue (Perron), so power iteration converges
    // from any positive start; the uniform start makes a perfectly consistent matrix converge at once.
    p.weights.setConstant(1.0 / static_cast<double>(m));
    for (int it = 1; it <= kPowerIterations; ++it) {
      tmp.noalias() = a * p.weights;
      tmp /= tmp.sum();
      // Both vectors sum to 1, so the L1 difference is already the relative change.
      const double change = (tmp - p.weights).cwiseAbs().sum();
      p.weights.swap(tmp);
      p.iterations = it;
      if (change <= kPowerTolerance) break;
    }
  }
  setConsistency(p, colsum);
}

void checkCosts(const Eigen::Ref<const Eigen::MatrixXd>& costs) {
  for (Eigen::Index j = 0; j < costs.cols(); ++j) {
    for (Eigen::Index i = 0; i < costs.rows(); ++i) {
      const double c = costs(i, j);
      if (std::isnan(c)) continue;
      if (std::isinf(c) || c < 0) {
        throw AhpError("cost of bidder " + std::to_string(i) + ", criterion " + std::to_string(j) +
                           " (0-based) is " + num(c) +
                           ": costs must be finite and >= 0 (NaN marks a missing cost)",
                       i, j);
      }
    }
  }
}

void fillOptionMatrix(const Eigen::Ref<const Eigen::VectorXd>& costs, RatioMode mode, Eigen::MatrixXd& b) {
  const Eigen::Index n = costs.size();
  b.resize(n, n);
  for (Eigen::Index i = 0; i < n; ++i) {
    b(i, i) = 1.0;
    for (Eigen::Index h = i + 1; h < n; ++h) {
      const bool missingI = std::isnan(costs(i));
      const bool missingH = std::isnan(costs(h));
      if (missingI && missingH) {
        b(i, h) = b(h, i) = 1.0;
        continue;
      }
      if (missingI || missingH) {
        b(i, h) = missingI ? 1.0 / kMissingIntensity : kMissingIntensity;
        b(h, i) = missingI ? kMissingIntensity : 1.0 / kMissingIntensity;
        continue;
      }
      const double ci = std::max(costs(i), kCostFloor);
      const double ch = std::max(costs(h), kCostFloor);
      if (mode == RatioMode::Exact) {
        b(i, h) = ch / ci;
        b(h, i) = ci / ch;
      } else if (ci == ch) {
        b(i, h) = b(h, i) = 1.0;
      } else {
        // The cheaper option carries the intensity; setting both from it keeps them exact reciprocals.
        // (lookupIntensity inlined: this loop is the auction's hot path, n^2 per criterion.)
        const double r = std::max(ci, ch) / std::min(ci, ch);
        constexpr double t = 1.0 + kBoundaryTolerance;
        const double k = r <= t ? 1.0 : r <= 3.0 * t ? 3.0 : r <= 5.0 * t ? 5.0 : r <= 7.0 * t ? 7.0 : 9.0;
        b(i, h) = ci < ch ? k : 1.0 / k;
        b(h, i) = ci < ch ? 1.0 / k : k;
      }
    }
  }
}

// Scratch for the column-mean priorities taken straight from the costs, reused across the criteria of
// one evaluate().
struct CostScratch {
  // Floored cost and bidder of each bidder with a cost, sorted by cost, then an infinite sentinel.
  std::vector<std::pair<double, Eigen::Index>> order;
  // One entry per run of equal costs [lo, hi) in that order: the run's column sum and the edges of the
  // nine ranges of the order that share one table entry against it, cheapest first.
  struct Run {
    Eigen::Index lo = 0, hi = 0;
    double colsum = 0;
    std::array<Eigen::Index, 10> edge{};
  };
  std::vector<Run> runs;
  // counts[k][j]: how many bidders' cheaper[j] edge (see findRuns) is at most k.
  std::vector<std::array<Eigen::Index, 4>> counts;
  // Prefix sums of 1 / colsum in sorted order, compensated (hi, lo): a bidder's weight is a difference
  // of two of them, and plain prefix sums would lose there what they had rounded away on the way.
  std::vector<std::array<double, 2>> prefix;
  Eigen::VectorXd colsum;
};

// The bidders with a cost, floored and sorted by cost, into s.order, then an infinite sentinel that ends
// the runs of equal costs without a bounds check. Returns how many bidders have a cost.
Eigen::Index sortCosts(const Eigen::Ref<const Eigen::VectorXd>& costs, CostScratch& s) {
  const Eigen::Index n = costs.size();
  s.order.clear();
  s.order.reserve(static_cast<std::size_t>(n) + 1);
  for (Eigen::Index i = 0; i < n; ++i) {
    if (!std::isnan(costs(i))) s.order.emplace_back(std::max(costs(i), kCostFloor), i);
  }
  std::sort(s.order.begin(), s.order.end());
  const auto present = static_cast<Eigen::Index>(s.order.size());
  s.order.emplace_back(std::numeric_limits<double>::infinity(), -1);
  return present;
}

// The runs of equal costs, each with the edges of its cheaper side (edge[1..4]).
void findRuns(Eigen::Index present, CostScratch& s) {
  const auto cost = [&](Eigen::Index k) { return s.order[static_cast<std::size_t>(k)].first; };
  constexpr double t = 1.0 + kBoundaryTolerance;
  // Upper ends of the cells 1, 3, 5, 7, as fillOptionMatrix writes them.
  constexpr std::array<double, 4> kUpper = {t, 3.0 * t, 5.0 * t, 7.0 * t};

  // cheaper[j]: the first index whose ratio to the run's cost is within kUpper[j], by the same division
  // and comparison as fillOptionMatrix's. It only moves right as the run's cost grows (a correctly rounded
  // division is monotone in each operand), so one sweep finds it for every run, and the run's own cost
  // (ratio 1) stops it.
  std::array<Eigen::Index, 4> cheaper{};
  s.runs.clear();
  for (Eigen::Index lo = 0, hi = 0; lo < present; lo = hi) {
    const double y = cost(lo);
    hi = lo + 1;
    while (cost(hi) == y)
      ++hi;
    CostScratch::Run& run = s.runs.emplace_back();
    run.lo = lo;
    run.hi = hi;
    for (std::size_t j = 0; j < 4; ++j) {
      while (!(y / cost(cheaper[j]) <= kUpper[j]))
        ++cheaper[j];
      run.edge[4 - j] = cheaper[j];
    }
  }
}

// The edges on the dearer side come from the same comparisons seen from the other end: x above the run
// y is within kUpper[j] of it exactly when cheaper[j] of x's run is at most y's index. So the first
// index beyond the cell is the number of bidders whose cheaper[j] is at most that index: a counting
// pass, no further divisions.
void countDearerEdges(Eigen::Index present, CostScratch& s) {
  s.counts.assign(static_cast<std::size_t>(present) + 1, {});
  for (const CostScratch::Run& run : s.runs) {
    for (std::size_t j = 0; j < 4; ++j)
      s.counts[static_cast<std::size_t>(run.edge[4 - j])][j] += run.hi - run.lo;
  }
  for (std::size_t k = 1; k < s.counts.size(); ++k) {
    for (std::size_t j = 0; j < 4; ++j)
      s.counts[k][j] += s.counts[k - 1][j];
  }
}

// Every run's remaining edges, its column sum, and the compensated prefix sums of 1 / colsum.
void sumColumns(Eigen::Index present, Eigen::Index missing, CostScratch& s) {
  s.prefix.resize(static_cast<std::size_t>(present) + 1);
  s.prefix[0] = {0, 0};
  for (CostScratch::Run& run : s.runs) {
    const std::array<Eigen::Index, 4>& within = s.counts[static_cast<std::size_t>(run.lo)];
    run.edge[0] = 0;
    for (std::size_t j = 0; j < 4; ++j)
      run.edge[5 + j] = within[j];
    run.edge[9] = present;
    const auto count = [&](std::size_t r) { return run.edge[r + 1] - run.edge[r]; };
    // b_ih for i in each range: the cheaper ones carry the intensity, so their part is a whole number.
    const Eigen::Index whole = 9 * count(0) + 7 * count(1) + 5 * count(2) + 3 * count(3) + count(4);
    run.colsum =
        static_cast<double>(whole) +
        ((static_cast<double>(count(5)) * (1.0 / 3) + static_cast<double>(count(6)) * (1.0 / 5)) +
         (static_cast<double>(count(7)) * (1.0 / 7) + static_cast<double>(count(8) + missing) * (1.0 / 9)));
    const double inv = 1.0 / run.colsum;
    for (auto k = static_cast<std::size_t>(run.lo); k < static_cast<std::size_t>(run.hi); ++k) {
      // Knuth's two-sum: the rounding error of this addition, exactly.
      const double sum = s.prefix[k][0] + inv;
      const double back = sum - s.prefix[k][0];
      const double err = (s.prefix[k][0] - (sum - back)) + (inv - back);
      s.prefix[k + 1] = {sum, s.prefix[k][1] + err};
    }
  }
}

// The sum of 1 / colsum over the sorted bidders [a, b).
inline double rangeSum(const CostScratch& s, Eigen::Index a, Eigen::Index b) {
  const std::array<double, 2>& pa = s.prefix[static_cast<std::size_t>(a)];
  const std::array<double, 2>& pb = s.prefix[static_cast<std::size_t>(b)];
  return (pb[0] - pa[0]) + (pb[1] - pa[1]);
}

// Every bidder's weight and column sum from the runs' ranges (the bidders without a cost last).
void assignWeights(const Eigen::Ref<const Eigen::VectorXd>& costs, Eigen::Index present, Eigen::Index missing,
                   Priorities& p, CostScratch& s) {
  const Eigen::Index n = costs.size();
  // b_hi the run gives each range back.
  constexpr std::array<double, 9> kFor = {1.0 / 9, 1.0 / 7, 1.0 / 5, 1.0 / 3, 1, 3, 5, 7, 9};
  const double nd = static_cast<double>(n);
  const double missingColsum =
      kMissingIntensity * static_cast<double>(present) + static_cast<double>(missing);
  const double invMissing = missing > 0 ? 1.0 / missingColsum : 0.0;
  const double againstMissing = kMissingIntensity * static_cast<double>(missing) * invMissing;
  p.method = WeightMethod::ColumnMean;
  p.iterations = 0;
  p.weights.resize(n);
  s.colsum.resize(n);
  for (const CostScratch::Run& run : s.runs) {
    // Two chains of additions rather than one long one; an empty range adds an exact 0.
    double even = againstMissing, odd = 0;
    for (std::size_t r = 0; r < 9; r += 2)
      even += rangeSum(s, run.edge[r], run.edge[r + 1]) * kFor[r];
    for (std::size_t r = 1; r < 9; r += 2)
      odd += rangeSum(s, run.edge[r], run.edge[r + 1]) * kFor[r];
    const double w = (even + odd) / nd;
    for (auto k = static_cast<std::size_t>(run.lo); k < static_cast<std::size_t>(run.hi); ++k) {
      p.weights(s.order[k].second) = w;
      s.colsum(s.order[k].second) = run.colsum;
    }
  }
  if (missing > 0) {
    const double w =
        (rangeSum(s, 0, present) / kMissingIntensity + static_cast<double>(missing) * invMissing) / nd;
    for (Eigen::Index i = 0; i < n; ++i) {
      if (std::isnan(costs(i))) {
        p.weights(i) = w;
        s.colsum(i) = missingColsum;
      }
    }
  }
}

// Column mean of the lookup-mode option matrix in O(n log n). b_ih depends only on which table cell
// c_h / c_i falls in, so with the costs sorted every column sum is a weighted count of nine contiguous
// ranges, and every weight sum_h b_ih / colsum_h is a weighted sum of 1 / colsum over the same ranges.
// The cells are decided by the very comparisons fillOptionMatrix makes (fl(max / min) against
// 3 (1 + tol) and so on), never by an algebraically equal rewrite, so a ratio on a boundary lands in the
// same cell.
void columnMeanLookup(const Eigen::Ref<const Eigen::VectorXd>& costs, Priorities& p, CostScratch& s) {
  const Eigen::Index present = sortCosts(costs, s);
  const Eigen::Index missing = costs.size() - present;
  findRuns(present, s);
  countDearerEdges(present, s);
  sumColumns(present, missing, s);
  assignWeights(costs, present, missing, p, s);
  setConsistency(p, s.colsum);
}

// Column mean of the exact-ratio option matrix in O(n): b_ih = c_h / c_i makes column h's sum
// c_h * sum_i 1 / c_i (plus the missing bidders' 1/9 each), and row i's weight (1 / c_i) times one sum
// shared by all rows.
void columnMeanExact(const Eigen::Ref<const Eigen::VectorXd>& costs, Priorities& p, CostScratch& s) {
  const Eigen::Index n = costs.size();
  double inverseCosts = 0;
  Eigen::Index present = 0;
  for (Eigen::Index i = 0; i < n; ++i) {
    if (std::isnan(costs(i))) continue;
    inverseCosts += 1.0 / std::max(costs(i), kCostFloor);
    ++present;
  }
  const Eigen::Index missing = n - present;
  const double missingColsum =
      kMissingIntensity * static_cast<double>(present) + static_cast<double>(missing);
  const double fromMissing = static_cast<double>(missing) / kMissingIntensity;
  s.colsum.resize(n);
  double costOverColsum = 0, inverseColsum = 0;
  for (Eigen::Index i = 0; i < n; ++i) {
    if (std::isnan(costs(i))) {
      s.colsum(i) = missingColsum;
      continue;
    }
    const double c = std::max(costs(i), kCostFloor);
    s.colsum(i) = c * inverseCosts + fromMissing;
    const double inv = 1.0 / s.colsum(i);
    costOverColsum += c * inv;
    inverseColsum += inv;
  }
  const double nd = static_cast<double>(n);
  const double invMissing = missing > 0 ? 1.0 / missingColsum : 0.0;
  const double againstMissing = kMissingIntensity * static_cast<double>(missing) * invMissing;
  const double missingWeight =
      (inverseColsum / kMissingIntensity + static_cast<double>(missing) * invMissing) / nd;
  p.method = WeightMethod::ColumnMean;
  p.iterations = 0;
  p.weights.resize(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    p.weights(i) = std::isnan(costs(i))
                       ? missingWeight
                       : (costOverColsum / std::max(costs(i), kCostFloor) + againstMissing) / nd;
  }
  setConsistency(p, s.colsum);
}

void columnMeanInto(const Eigen::Ref<const Eigen::VectorXd>& costs, RatioMode mode, Priorities& p,
                    CostScratch& s) {
  if (mode == RatioMode::Lookup) {
    columnMeanLookup(costs, p, s);
  } else {
    columnMeanExact(costs, p, s);
  }
}

int argmax(const Eigen::VectorXd& v) {
  int best = -1;
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    if (best < 0 || v(i) > v(best)) best = static_cast<int>(i);
  }
  return best;
}

// evaluate() for column means of many bidders, arguments already checked.
Evaluation evaluateFromCosts(const Eigen::VectorXd& criteriaWeights, const Eigen::MatrixXd& costs,
                             RatioMode mode) {
  const Eigen::Index n = costs.rows(), m = costs.cols();
  Evaluation e;
  e.options.resize(static_cast<std::size_t>(m));
  e.missing.assign(static_cast<std::size_t>(m), 0);
  e.scores.resize(n, m);
  CostScratch scratch;
  for (Eigen::Index j = 0; j < m; ++j) {
    Priorities& p = e.options[static_cast<std::size_t>(j)];
    e.missing[static_cast<std::size_t>(j)] = static_cast<std::size_t>(costs.col(j).array().isNaN().count());
    columnMeanInto(costs.col(j), mode, p, scratch);
    e.scores.col(j) = p.weights;
  }
  e.fitness.resize(n);
  e.fitness.noalias() = e.scores * criteriaWeights;
  e.winner = argmax(e.fitness);
  return e;
}

}  // namespace

const char* name(WeightMethod m) {
  return m == WeightMethod::ColumnMean ? "column-mean" : "eigenvector";
}
const char* name(RatioMode m) {
  return m == RatioMode::Lookup ? "lookup" : "exact";
}

std::optional<WeightMethod> parseWeightMethod(std::string_view s) {
  if (s == "column-mean") return WeightMethod::ColumnMean;
  if (s == "eigenvector") return WeightMethod::Eigenvector;
  return std::nullopt;
}

std::optional<RatioMode> parseRatioMode(std::string_view s) {
  if (s == "lookup") return RatioMode::Lookup;
  if (s == "exact") return RatioMode::Exact;
  return std::nullopt;
}

double randomIndex(std::size_t m) {
  // Saaty's values for 3..11, then the published extensions for 12..15 (including their dip at 12).
  static constexpr double kRi[] = {0,    0,    0,    0.58, 0.90, 1.12, 1.24, 1.32,
                                   1.41, 1.45, 1.49, 1.51, 1.48, 1.56, 1.57, 1.59};
  constexpr std::size_t kCount = sizeof(kRi) / sizeof(kRi[0]);
  return m < kCount ? kRi[m] : kRi[kCount - 1];
}

void checkPairwise(const Eigen::MatrixXd& a, std::string_view what, double tolerance) {
  const std::string w(what);
  if (a.size() == 0) throw AhpError(w + ": the matrix is empty");
  if (a.rows() != a.cols()) {
    throw AhpError(w + ": the matrix is not square (" + std::to_string(a.rows()) + " x " +
                   std::to_string(a.cols()) + ")");
  }
  const Eigen::Index m = a.rows();
  for (Eigen::Index i = 0; i < m; ++i) {
    for (Eigen::Index j = 0; j < m; ++j) {
      const double v = a(i, j);
      if (!std::isfinite(v)) throw AhpError(w + ": " + entry(i, j) + " = " + num(v) + " is not finite", i, j);
      if (v <= 0) throw AhpError(w + ": " + entry(i, j) + " = " + num(v) + " is not positive", i, j);
    }
  }
  for (Eigen::Index i = 0; i < m; ++i) {
    if (std::abs(a(i, i) - 1.0) > tolerance) {
      throw AhpError(w + ": " + entry(i, i) + " = " + num(a(i, i)) + ", expected 1 on the diagonal", i, i);
    }
  }
  for (Eigen::Index i = 0; i < m; ++i) {
    for (Eigen::Index j = i + 1; j < m; ++j) {
      // |a_ji - 1/a_ij| relative to 1/a_ij, written without the division.
      if (std::abs(a(i, j) * a(j, i) - 1.0) > tolerance) {
        throw AhpError(w + ": " + entry(i, j) + " = " + num(a(i, j)) + " but " + entry(j, i) + " = " +
                           num(a(j, i)) + ", expected " + num(1.0 / a(i, j)) + " (reciprocal)",
                       j, i);
      }
    }
  }
}

Priorities priorities(const Eigen::MatrixXd& a, WeightMethod method, std::string_view what) {
  checkPairwise(a, what);
  Priorities p;
  Eigen::VectorXd colsum, tmp;
  computePriorities(a, method, p, colsum, tmp);
  return p;
}

double lookupIntensity(double ratio) {
  if (!(ratio >= 1.0 - kBoundaryTolerance)) {
    throw AhpError("cost ratio " + num(ratio) + " is below 1 (expected max / min)");
  }
  for (const double bound : {1.0, 3.0, 5.0, 7.0}) {
    if (ratio <= bound * (1.0 + kBoundaryTolerance)) return bound;
  }
  return 9.0;
}

Eigen::MatrixXd optionMatrix(const Eigen::Ref<const Eigen::VectorXd>& costs, RatioMode mode) {
  checkCosts(costs);
  Eigen::MatrixXd b;
  fillOptionMatrix(costs, mode, b);
  return b;
}

Priorities columnMeanFromCosts(const Eigen::Ref<const Eigen::VectorXd>& costs, RatioMode mode) {
  checkCosts(costs);
  Priorities p;
  if (costs.size() == 0) return p;
  CostScratch scratch;
  columnMeanInto(costs, mode, p, scratch);
  return p;
}

Nature makeNature(std::string_view task, std::vector<std::string> names, const Eigen::MatrixXd& matrix,
                  const Settings& settings) {
  const std::string what =
      task.empty() ? std::string("criteria matrix") : "task '" + std::string(task) + "': criteria matrix";
  if (!(settings.maxCr >= 0)) throw AhpError(what + ": the CR limit " + num(settings.maxCr) + " is not >= 0");
  Nature nature;
  nature.priorities = priorities(matrix, settings.weights, what);
  const auto m = static_cast<std::size_t>(matrix.rows());
  if (names.empty()) {
    for (std::size_t i = 0; i < m; ++i)
      names.push_back("c" + std::to_string(i + 1));
  } else if (names.size() != m) {
    throw AhpError(what + ": " + std::to_string(names.size()) + " criterion names for a " +
                   std::to_string(m) + " x " + std::to_string(m) + " matrix");
  }
  std::set<std::string_view> seen;
  for (const auto& n : names) {
    if (n.empty()) throw AhpError(what + ": a criterion name is empty");
    if (!seen.insert(n).second) throw AhpError(what + ": criterion '" + n + "' appears twice");
  }
  if (nature.priorities.cr > settings.maxCr) {
    throw AhpError(what + " is inconsistent: CR = " + crText(nature.priorities.cr, settings.maxCr) + " > " +
                   num(settings.maxCr));
  }
  nature.criteria = std::move(names);
  nature.matrix = matrix;
  return nature;
}

Evaluation evaluate(const Eigen::VectorXd& criteriaWeights, const Eigen::MatrixXd& costs,
                    const Settings& settings) {
  const Eigen::Index m = criteriaWeights.size();
  if (m == 0) throw AhpError("evaluate: no criteria weights");
  // A default-constructed (0 x 0) cost matrix is an auction without bidders, not a size mismatch.
  const bool noBidders = costs.rows() == 0 && costs.cols() == 0;
  if (costs.cols() != m && !noBidders) {
    throw AhpError("evaluate: costs have " + std::to_string(costs.cols()) +
                   " criteria (columns) but there are " + std::to_string(m) + " criteria weights");
  }
  if (!criteriaWeights.allFinite()) throw AhpError("evaluate: the criteria weights are not finite");
  checkCosts(costs);

  const Eigen::Index n = costs.rows();
  if (settings.weights == WeightMethod::ColumnMean &&
      n >= (settings.ratios == RatioMode::Lookup ? kLookupFromCostsMinBidders : kExactFromCostsMinBidders)) {
    return evaluateFromCosts(criteriaWeights, costs, settings.ratios);
  }
  Evaluation e;
  e.options.resize(static_cast<std::size_t>(m));
  e.missing.assign(static_cast<std::size_t>(m), 0);
  e.scores.resize(n, m);
  Eigen::MatrixXd b(n, n);
  Eigen::VectorXd colsum(n), tmp(n);
  for (Eigen::Index j = 0; j < m; ++j) {
    Priorities& p = e.options[static_cast<std::size_t>(j)];
    if (n == 0) {
      p.method = settings.weights;
      continue;
    }
    e.missing[static_cast<std::size_t>(j)] = static_cast<std::size_t>(costs.col(j).array().isNaN().count());
    fillOptionMatrix(costs.col(j), settings.ratios, b);
    computePriorities(b, settings.weights, p, colsum, tmp);
    e.scores.col(j) = p.weights;
  }
  e.fitness.resize(n);
  e.fitness.noalias() = e.scores * criteriaWeights;
  e.winner = argmax(e.fitness);
  return e;
}

Evaluation evaluateMatrices(const Eigen::VectorXd& criteriaWeights,
                            const std::vector<Eigen::MatrixXd>& options, WeightMethod method) {
  const auto m = static_cast<std::size_t>(criteriaWeights.size());
  if (m == 0) throw AhpError("evaluate: no criteria weights");
  if (options.size() != m) {
    throw AhpError("evaluate: " + std::to_string(options.size()) + " option matrices but there are " +
                   std::to_string(m) + " criteria weights");
  }
  if (!criteriaWeights.allFinite()) throw AhpError("evaluate: the criteria weights are not finite");
  const Eigen::Index n = options[0].rows();
  Evaluation e;
  e.missing.assign(m, 0);
  e.scores.resize(n, static_cast<Eigen::Index>(m));
  for (std::size_t j = 0; j < m; ++j) {
    const std::string what = "option matrix of criterion " + std::to_string(j + 1);
    e.options.push_back(priorities(options[j], method, what));
    if (options[j].rows() != n) {
      throw AhpError(what + ": " + std::to_string(options[j].rows()) + " options, criterion 1 has " +
                     std::to_string(n));
    }
    e.scores.col(static_cast<Eigen::Index>(j)) = e.options.back().weights;
  }
  e.fitness.noalias() = e.scores * criteriaWeights;
  e.winner = argmax(e.fitness);
  return e;
}

}  // namespace splkit::ahp
