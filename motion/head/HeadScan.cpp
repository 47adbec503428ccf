#include "motion/head/HeadScan.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace splkit::motion {

std::vector<HeadAngles> fieldScan(double maxYaw, double nearPitch, double farPitch) {
  if (!(std::isfinite(maxYaw) && maxYaw > 0.0)) return {{0.0, std::isfinite(farPitch) ? farPitch : 0.0}};
  const int intervals = static_cast<int>(std::ceil(2.0 * maxYaw / kFieldScanStep - 1e-9));
  std::vector<HeadAngles> scan;
  for (int i = 0; i <= intervals; ++i)
    scan.push_back({-maxYaw + 2.0 * maxYaw * i / intervals, farPitch});
  for (int i = intervals; i >= 0; --i)
    scan.push_back({-maxYaw + 2.0 * maxYaw * i / intervals, nearPitch});
  return scan;
}

double yawCoverage(const std::vector<HeadAngles>& scan, double hfov, double fromYaw, double toYaw) {
  if (!(std::isfinite(hfov) && std::isfinite(fromYaw) && std::isfinite(toYaw) && toYaw > fromYaw)) return 0.0;
  std::vector<std::pair<double, double>> seen;
  for (const HeadAngles& w : scan)
    if (std::isfinite(w.yaw))
      seen.emplace_back(std::max(fromYaw, w.yaw - hfov / 2), std::min(toYaw, w.yaw + hfov / 2));
  std::sort(seen.begin(), seen.end());
  double covered = 0.0, reach = fromYaw;
  for (const auto& [lo, hi] : seen) {
    const double start = std::max(lo, reach);
    if (hi > start) covered += hi - start, reach = hi;
  }
  return covered / (toYaw - fromYaw);
}

}  // namespace splkit::motion
