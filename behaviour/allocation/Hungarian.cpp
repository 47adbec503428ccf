#include "behaviour/allocation/Hungarian.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace splkit::alloc {
namespace {

// rowToCol for an n x m matrix with n <= m: every row gets a distinct column.
//
// Rows are added one at a time; each addition grows a Dijkstra-like tree over columns on reduced costs
// a(i, j) - u(i) - v(j) >= 0 until it reaches a free column, then flips the path. Index 0 is a virtual
// column that holds the row being added, which keeps the loop free of special cases.
std::vector<int> solveWide(const Eigen::MatrixXd& a) {
  const auto n = static_cast<int>(a.rows());
  const auto m = static_cast<int>(a.cols());
  constexpr double kInf = std::numeric_limits<double>::infinity();
  std::vector<double> u(static_cast<std::size_t>(n + 1), 0.0);
  std::vector<double> v(static_cast<std::size_t>(m + 1), 0.0);
  std::vector<int> rowOf(static_cast<std::size_t>(m + 1), 0);  // 1-based row holding column j, 0 = free
  std::vector<int> way(static_cast<std::size_t>(m + 1), 0);
  std::vector<double> minv(static_cast<std::size_t>(m + 1));
  std::vector<char> used(static_cast<std::size_t>(m + 1));

  for (int i = 1; i <= n; ++i) {
    rowOf[0] = i;
    int j0 = 0;
    std::fill(minv.begin(), minv.end(), kInf);
    std::fill(used.begin(), used.end(), 0);
    do {
      used[static_cast<std::size_t>(j0)] = 1;
      const int i0 = rowOf[static_cast<std::size_t>(j0)];
      double delta = kInf;
      int j1 = 0;
      for (int j = 1; j <= m; ++j) {
        const auto ju = static_cast<std::size_t>(j);
        if (used[ju]) continue;
        const double reduced = a(i0 - 1, j - 1) - u[static_cast<std::size_t>(i0)] - v[ju];
        if (reduced < minv[ju]) {
          minv[ju] = reduced;
          way[ju] = j0;
        }
        if (minv[ju] < delta) {
          delta = minv[ju];
          j1 = j;
        }
      }
      for (int j = 0; j <= m; ++j) {
        const auto ju = static_cast<std::size_t>(j);
        if (used[ju]) {
          u[static_cast<std::size_t>(rowOf[ju])] += delta;
          v[ju] -= delta;
        } else {
          minv[ju] -= delta;
        }
      }
      j0 = j1;
    } while (rowOf[static_cast<std::size_t>(j0)] != 0);
    do {
      const int j1 = way[static_cast<std::size_t>(j0)];
      rowOf[static_cast<std::size_t>(j0)] = rowOf[static_cast<std::size_t>(j1)];
      j0 = j1;
    } while (j0 != 0);
  }

  std::vector<int> rowToCol(static_cast<std::size_t>(n), -1);
  for (int j = 1; j <= m; ++j) {
    const int row = rowOf[static_cast<std::size_t>(j)];
    if (row != 0) rowToCol[static_cast<std::size_t>(row - 1)] = j - 1;
  }
  return rowToCol;
}

}  // namespace

Solution hungarian(const Eigen::MatrixXd& cost) {
  for (Eigen::Index j = 0; j < cost.cols(); ++j) {
    for (Eigen::Index i = 0; i < cost.rows(); ++i) {
      if (!std::isfinite(cost(i, j))) {
        throw std::invalid_argument("hungarian: cost at row " + std::to_string(i) + ", col " +
                                    std::to_string(j) + " is not finite (" + std::to_string(cost(i, j)) +
                                    ")");
      }
    }
  }
  Solution s;
  s.assignment.assign(static_cast<std::size_t>(cost.cols()), -1);
  if (cost.rows() == 0 || cost.cols() == 0) return s;

  if (cost.rows() <= cost.cols()) {
    const std::vector<int> taskOf = solveWide(cost);
    for (std::size_t robot = 0; robot < taskOf.size(); ++robot) {
      s.assignment[static_cast<std::size_t>(taskOf[robot])] = static_cast<int>(robot);
    }
  } else {
    // More robots than tasks: solve the transpose, where every task (now a row) gets a robot.
    const Eigen::MatrixXd transposed = cost.transpose();
    s.assignment = solveWide(transposed);
  }
  // Summed from the entries rather than read off the potentials, so the cost is exactly what
  // assignmentCost would report for the same assignment.
  for (std::size_t j = 0; j < s.assignment.size(); ++j) {
    if (s.assignment[j] >= 0) s.cost += cost(s.assignment[j], static_cast<Eigen::Index>(j));
  }
  return s;
}

}  // namespace splkit::alloc
