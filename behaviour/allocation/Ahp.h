#pragma once
// The Analytic Hierarchy Process (SPEC.md 7.1): a task's nature is a pairwise comparison matrix over
// criteria; bidders' cost vectors become one option matrix per criterion; fitness = S w.
//
// Everything here is a pure function of its arguments. The hot path of an auction (evaluate with a
// known criteria weighting) allocates only its result and a few scratch buffers shared by all
// criteria: about 1 us for 7 bidders x 3 criteria with column means, a few us with the eigenvector.

#include <Eigen/Core>
#include <cstddef>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace splkit::ahp {

// How priorities come from a pairwise matrix: SPEC.md's column-normalise-and-average, or the principal
// eigenvector (power iteration).
enum class WeightMethod { ColumnMean, Eigenvector };
// How a pair of costs becomes a comparison: SPEC.md's 1/3/5/7/9 lookup table or the exact ratio.
enum class RatioMode { Lookup, Exact };

const char* name(WeightMethod m);  // "column-mean", "eigenvector"
const char* name(RatioMode m);     // "lookup", "exact"
std::optional<WeightMethod> parseWeightMethod(std::string_view s);
std::optional<RatioMode> parseRatioMode(std::string_view s);

// Bad matrices, inconsistent task natures, mismatched sizes. The message says what and where.
class AhpError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
  // For errors about one matrix entry, so a caller that knows where the entry came from (a file's line)
  // can point there.
  AhpError(const std::string& message, Eigen::Index row, Eigen::Index col)
      : std::runtime_error(message), row_(row), col_(col) {}

  // The offending entry, 0-based; -1 when the error is not about a single entry.
  Eigen::Index row() const { return row_; }
  Eigen::Index col() const { return col_; }

 private:
  Eigen::Index row_ = -1;
  Eigen::Index col_ = -1;
};

// Saaty's random index RI(m): 0 for m <= 2, SPEC.md's table for 3..11, published extensions up to 15,
// and 1.59 beyond (the values level off there).
double randomIndex(std::size_t m);

// Throws AhpError unless `a` is a non-empty square matrix of finite positive numbers with a_ii = 1 and
// a_ji = 1 / a_ij (relative tolerance `tolerance`, so rounded entries such as 0.333 pass). The message
// names `what`, the first offending entry (1-based row and column) and its values; the AhpError carries
// that entry 0-based (row(), col()).
void checkPairwise(const Eigen::MatrixXd& a, std::string_view what, double tolerance = 2e-3);

struct Priorities {
  Eigen::VectorXd weights;  // sums to 1
  double lambdaMax = 0;     // principal eigenvalue estimate: sum_j colsum_j * w_j
  double ci = 0;            // (lambda - m) / (m - 1); 0 for m = 1
  double cr = 0;            // ci / RI(m); 0 for m <= 2
  WeightMethod method = WeightMethod::ColumnMean;
  int iterations = 0;  // power iterations used (Eigenvector); 0 for ColumnMean
};

// Priorities of a pairwise matrix (checked with checkPairwise first).
Priorities priorities(const Eigen::MatrixXd& a, WeightMethod method, std::string_view what = "matrix");

// SPEC.md's table for a cost ratio r = max / min >= 1: 1 -> 1; (1, 3] -> 3; (3, 5] -> 5; (5, 7] -> 7;
// above 7 -> 9. A ratio within 1e-9 (relative) of 1, 3, 5 or 7 counts as that boundary, so decimal costs
// such as 0.1 and 0.3 (ratio 2.9999999999999996 or 3.0000000000000004) land where they were meant to.
// Throws AhpError for a ratio below 1 or NaN.
double lookupIntensity(double ratio);

// The n x n option matrix of one criterion from the bidders' costs (lower is better). NaN is a missing
// cost: that bidder is taken as the least preferred on this criterion (9 to 1 against every bidder with a
// cost, 1 against other missing ones), never as zero; this holds in both ratio modes. Costs must otherwise
// be finite and >= 0 (AhpError naming the bidder's 0-based index otherwise); a cost of 0 is compared
// against others through a floor of 1e-9 so ratios stay finite.
Eigen::MatrixXd optionMatrix(const Eigen::Ref<const Eigen::VectorXd>& costs, RatioMode mode);

// The column-mean priorities of optionMatrix(costs, mode), with its lambdaMax, CI and CR, computed from
// the sorted costs without forming the matrix: O(n log n) in lookup mode, O(n) with exact ratios, and equal
// to priorities(optionMatrix(costs, mode), ColumnMean) up to rounding (about 1e-15 relative). evaluate()
// uses it for column means of many bidders. Costs as for optionMatrix; empty costs give empty weights.
Priorities columnMeanFromCosts(const Eigen::Ref<const Eigen::VectorXd>& costs, RatioMode mode);

struct Settings {
  WeightMethod weights = WeightMethod::ColumnMean;
  RatioMode ratios = RatioMode::Lookup;
  double maxCr = 0.1;  // a task nature above this is rejected
};

// A validated task nature: the criteria matrix, its names and its priorities.
struct Nature {
  std::vector<std::string> criteria;
  Eigen::MatrixXd matrix;
  Priorities priorities;
};

// Checks reciprocity, computes the priorities and rejects CR > settings.maxCr with an AhpError whose
// message contains "inconsistent" and the CR (e.g. "task 'reach': criteria matrix is inconsistent:
// CR = 0.253 > 0.1"). `names` may be empty (criteria are then called c1..cm) or one per row.
Nature makeNature(std::string_view task, std::vector<std::string> names, const Eigen::MatrixXd& matrix,
                  const Settings& settings);

struct Evaluation {
  std::vector<Priorities> options;   // one per criterion (each with n weights, also for n == 0)
  Eigen::MatrixXd scores;            // n x m, column j = option weights of criterion j
  Eigen::VectorXd fitness;           // n: scores * criteria weights
  std::vector<std::size_t> missing;  // per criterion: how many bidders had no cost
  int winner = -1;                   // highest fitness (lowest index on a tie); -1 if n == 0
};

// costs: n bidders x m criteria (NaN: missing). Throws AhpError when costs.cols() != criteria weights'
// size or a cost is negative or infinite. Option matrices are not rejected for inconsistency (the
// lookup table makes them so by construction); their CR is reported.
Evaluation evaluate(const Eigen::VectorXd& criteriaWeights, const Eigen::MatrixXd& costs,
                    const Settings& settings);

// The same from option matrices given directly (one n x n matrix per criterion, each checked with
// checkPairwise as "option matrix of criterion j" (1-based)); `missing` is all zeros. For hand-written
// judgements that did not come from costs.
Evaluation evaluateMatrices(const Eigen::VectorXd& criteriaWeights,
                            const std::vector<Eigen::MatrixXd>& options, WeightMethod method);

}  // namespace splkit::ahp
