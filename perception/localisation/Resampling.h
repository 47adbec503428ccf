#pragma once

// Low-variance (systematic) resampling (Thrun, Burgard and Fox, Probabilistic Robotics, table 4.4): one
// random offset and n evenly spaced pointers over the cumulative weights, so a particle of weight w is
// drawn floor(n w) or ceil(n w) times, never more or fewer, and the draw costs O(n + m).

#include <cstddef>
#include <span>
#include <vector>

namespace splkit::localisation {

// The indices of the n particles drawn from `weights` (not necessarily normalised; negative or non-finite
// weights count as zero) with pointers at (u0 + i) / n of the total, u0 in [0, 1) (clamped into it).
// When no weight is positive, the draw spreads evenly over the indices.
std::vector<std::size_t> lowVarianceResample(std::span<const double> weights, std::size_t n, double u0);

// The same into `out` (out.size() draws), for callers that keep the buffer (no allocation).
void lowVarianceResample(std::span<const double> weights, double u0, std::span<std::size_t> out);

}  // namespace splkit::localisation
