#include "perception/localisation/NisMonitor.h"

#include <algorithm>
#include <cmath>

namespace splkit::localisation {

NisMonitor::NisMonitor(int window, double bound)
    : values_(static_cast<std::size_t>(std::max(1, window)), 0.0), bound_(bound) {}

void NisMonitor::add(double nis, int dof) {
  if (!std::isfinite(nis) || nis < 0 || dof < 1) {
    ++ignored_;
    return;
  }
  const double value = nis / dof;
  if (count_ < values_.size()) ++count_;
  values_[next_] = value;
  next_ = (next_ + 1) % values_.size();
}

double NisMonitor::mean() const {
  if (count_ == 0) return 0.0;
  // Summed afresh (the window is short): a running sum would drift by rounding over a long game.
  double sum = 0;
  for (std::size_t i = 0; i < count_; ++i)
    sum += values_[i];
  return sum / static_cast<double>(count_);
}

bool NisMonitor::consistent() const {
  return count_ < minSamples() || !(mean() > bound_);
}

void NisMonitor::reset() {
  std::fill(values_.begin(), values_.end(), 0.0);
  next_ = count_ = 0;
}

}  // namespace splkit::localisation
