#include "perception/localisation/Resampling.h"

#include <cmath>

namespace splkit::localisation {

namespace {

double resamplingWeight(double w) {
  return std::isfinite(w) && w > 0 ? w : 0.0;
}

}  // namespace

void lowVarianceResample(std::span<const double> weights, double u0, std::span<std::size_t> out) {
  const std::size_t n = out.size(), m = weights.size();
  if (n == 0 || m == 0) {
    for (std::size_t& o : out)
      o = 0;
    return;
  }
  double total = 0;
  std::size_t lastPositive = 0;
  for (std::size_t i = 0; i < m; ++i) {
    const double w = resamplingWeight(weights[i]);
    total += w;
    if (w > 0) lastPositive = i;
  }
  if (!(total > 0) || !std::isfinite(total)) {
    for (std::size_t k = 0; k < n; ++k)
      out[k] = k * m / n;
    return;
  }
  // Clamped into [0, 1): the largest double below 1 keeps every pointer inside the total.
  if (!(u0 >= 0)) u0 = 0;
  if (u0 >= 1) u0 = std::nextafter(1.0, 0.0);
  // Pointer k sits at (u0 + k) / n of the total. It is compared as u0 against (cumulative share * n) - k
  // rather than u0 + k against the cumulative share: u0 + k rounds up onto the next boundary when u0 is
  // just below 1, and the difference is exact when the weights are multiples of total / n that double
  // holds exactly (small integers, k / 8).
  const double perTotal = static_cast<double>(n) / total;
  std::size_t i = 0;
  double cumulative = resamplingWeight(weights[0]);
  for (std::size_t k = 0; k < n; ++k) {
    // A pointer exactly on a boundary belongs to the next particle, so that weights of k/n give exact
    // counts for u0 = 0; the last positive weight catches what rounding leaves past the total.
    while (u0 >= cumulative * perTotal - static_cast<double>(k) && i < lastPositive)
      cumulative += resamplingWeight(weights[++i]);
    out[k] = i;
  }
}

std::vector<std::size_t> lowVarianceResample(std::span<const double> weights, std::size_t n, double u0) {
  std::vector<std::size_t> out(n);
  lowVarianceResample(weights, u0, out);
  return out;
}

}  // namespace splkit::localisation
