#pragma once

// Whether the Kalman filter still believes its own covariance: the normalised innovation squared (NIS)
// of a consistent filter, divided by the measurement's degrees of freedom, averages 1. A sliding window
// of NIS / dof whose mean exceeds the bound says the filter is overconfident or its model is wrong (a
// kidnap, a slipping walk it does not model), and the localiser hands back to the particle filter.

#include <cstddef>
#include <vector>

namespace splkit::localisation {

class NisMonitor {
 public:
  // A window below 1 is taken as 1.
  NisMonitor(int window, double bound);

  // One accepted measurement's NIS and its degrees of freedom; a non-finite or negative NIS or a dof
  // below 1 is ignored (counted in ignored()).
  void add(double nis, int dof);
  // false when the window holds at least minSamples() values and their mean exceeds the bound.
  bool consistent() const;
  // The windowed mean of NIS / dof (0 when empty).
  double mean() const;
  std::size_t size() const { return count_; }
  // Five values, or the whole window when it is shorter: fewer say nothing about the mean.
  std::size_t minSamples() const { return values_.size() < 5 ? values_.size() : 5; }
  std::size_t ignored() const { return ignored_; }
  void reset();

 private:
  std::vector<double> values_;  // ring buffer
  std::size_t next_ = 0, count_ = 0, ignored_ = 0;
  double bound_;
};

}  // namespace splkit::localisation
