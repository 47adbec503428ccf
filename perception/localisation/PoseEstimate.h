#pragma once

// What localisation publishes ("localisation.pose"): the robot's pose in its own team's field frame (+x
// toward the opponent goal), its covariance, the filter that made it and the counters that say what was
// thrown away. visit() lets memory hash and show it.

#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace splkit::localisation {

enum class FilterMode : std::uint8_t { Particles, Kalman };
const char* filterModeName(FilterMode m);

struct PoseHypothesis {
  Eigen::Vector3d pose = Eigen::Vector3d::Zero();
  double weight = 0;

  template <class V>
  void visit(V&& v) const {
    v("pose", pose), v("weight", weight);
  }
};

struct PoseEstimate {
  bool valid = false;
  Eigen::Vector3d pose = Eigen::Vector3d::Zero();  // x, y m, theta rad
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Identity();
  double confidence = 0;  // 0..1
  FilterMode mode = FilterMode::Particles;
  std::vector<PoseHypothesis> hypotheses;  // at most 4, heaviest first
  double odometryScale = 1, slip = 0;      // the Kalman filter's estimates
  std::int64_t time = 0;                   // ns, run clock: the newest input taken in
  std::uint64_t perceptsUsed = 0, perceptsRejected = 0, odometryRejected = 0;
  std::uint64_t injections = 0, toKalman = 0, toParticles = 0, symmetryFlips = 0;

  template <class V>
  void visit(V&& v) const {
    v("valid", valid), v("pose", pose), v("covariance", covariance), v("confidence", confidence);
    v("mode", mode), v("hypotheses", hypotheses), v("odometryScale", odometryScale), v("slip", slip);
    v("time", time), v("perceptsUsed", perceptsUsed), v("perceptsRejected", perceptsRejected);
    v("odometryRejected", odometryRejected), v("injections", injections), v("toKalman", toKalman);
    v("toParticles", toParticles), v("symmetryFlips", symmetryFlips);
  }
};

inline const char* filterModeName(FilterMode m) {
  return m == FilterMode::Kalman ? "kalman" : "particles";
}

}  // namespace splkit::localisation
