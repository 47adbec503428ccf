#pragma once

// The particle filter for global localisation and the kidnapped robot: Monte Carlo localisation with
// low-variance resampling, and Thrun's augmented MCL (Probabilistic Robotics, table 8.3) to say how many
// particles to replace by pose candidates when the likelihood collapses. Likelihoods come in as numbers
// (one log-likelihood per particle), so the filter knows nothing of the field. Every draw comes from the
// filter's own seeded generator; the particle buffers are allocated once, so a cycle allocates nothing.

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "framework/Fields.h"
#include "framework/Random.h"
#include "perception/localisation/OdometryMotionModel.h"
#include "perception/localisation/Pose2.h"

namespace splkit::localisation {

struct ParticleParameters {
  int count = 150;
  double resampleBelow = 0.5;                 // resample when the effective sample share falls below this
  double alphaSlow = 0.002, alphaFast = 0.1;  // the averages' rates (Thrun: 0 <= slow << fast)
  double maxInjection = 0.3;                  // injectionShare() at most
  double clusterRadius = 0.4, clusterAngle = 0.5;  // m, rad: how near a cluster's members are

  template <class V>
  void visit(V&& v) const {
    v("count", count, within(1, 10000, "particles"));
    v("resample_below", resampleBelow, within(0.0, 1.0, "resample when ESS / count falls below this"));
    v("alpha_slow", alphaSlow, within(0.0, 1.0, "rate of the slow average of the mean likelihood"));
    v("alpha_fast", alphaFast, within(0.0, 1.0, "rate of the fast average (above alpha_slow)"));
    v("max_injection", maxInjection, within(0.0, 1.0, "share of the particles injected at most"));
    v("cluster_radius", clusterRadius, within(0.01, 10.0, "m, a cluster's members lie this near its mean"));
    v("cluster_angle", clusterAngle, within(0.01, 3.2, "rad, ... and their heading this near its heading"));
  }
};

// A group of particles near one pose: the weighted mean (the heading a circular mean), the weighted
// covariance about it (heading differences wrapped), the weight it holds (of 1) and its member count.
struct PoseCluster {
  Pose2 mean;
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  double weight = 0;
  std::size_t size = 0;
};

class ParticleFilter {
 public:
  // `count` particles at the origin with equal weights until an init; the module checks the parameters'
  // ranges (outOfRange), and a count below 1 is taken as 1.
  ParticleFilter(const ParticleParameters& params, std::uint64_t seed);

  // Uniform over the regions (each drawn in proportion to its area) and their heading ranges; equal
  // weights; the likelihood averages start again. Empty regions: nothing changes.
  void initUniform(const std::vector<PoseRegion>& regions);
  // Round-robin over the poses, each with Gaussian noise of `spread` (field frame, x y theta; a spread
  // that is not positive semi-definite puts the particles on the poses). Empty poses: nothing changes.
  void initAround(const std::vector<Pose2>& poses, const Eigen::Matrix3d& spread);

  // Every particle moved by a sampled step (the step as OdometryMotionModel::step() gave it).
  void predict(const Pose2& step, const OdometryMotionModel& model, BodyState state);

  // Multiplies each weight by exp(logLikelihood[i]) and normalises (log-sum-exp), and feeds the weighted
  // mean likelihood into the slow and fast averages. false, and nothing changes, when the span's size is
  // not the particle count or a value is NaN or +inf; false with the weights kept when every particle
  // is impossible (-inf): the averages then see a mean likelihood of 0. For injection to mean anything
  // the likelihoods' scale must not depend on how many observations a frame holds (the caller's part).
  bool weigh(std::span<const double> logLikelihood);

  // 1 / sum(w^2) / count, in (0, 1].
  double effectiveSampleShare() const;
  // Low-variance resampling when effectiveSampleShare() < resampleBelow; equal weights after. true if so.
  bool resampleIfNeeded();

  // max(0, 1 - wFast / wSlow), at most maxInjection; 0 before the averages have seen a likelihood.
  double injectionShare() const;
  // Replaces the lightest share * count particles (ties: the lower index first) by the candidates,
  // round-robin, each with Gaussian noise of `spread`, at weight 1/count, then normalises. The share is
  // injectionShare() unless given (clamped to [0, 1]). With the default share the fast average is set
  // to the slow one, so one collapse injects once and a lasting one again once the fast average has
  // fallen again. Returns how many were replaced (0 without candidates).
  std::size_t inject(const std::vector<Pose2>& candidates, const Eigen::Matrix3d& spread,
                     std::optional<double> share = std::nullopt);

  // Every particle to its mirror pose (x, y, theta) -> (-x, -y, theta + pi).
  void mirror();
  // Greedy clusters, heaviest first (ties by the mean pose): seeds in order of the weight within
  // clusterRadius / clusterAngle of them (then weight, then pose), each re-centred twice on its
  // unassigned neighbours. Deterministic: no order depends on addresses or on the generator.
  std::vector<PoseCluster> clusters() const;

  const std::vector<Particle>& particles() const { return particles_; }
  const ParticleParameters& parameters() const { return params_; }
  double slowAverage() const { return wSlow_; }
  double fastAverage() const { return wFast_; }

 private:
  void normalise();
  // A draw from N(0, spread) through its Cholesky factor (zero when the factor failed).
  Eigen::Vector3d spreadNoise(const Eigen::Matrix3d& factor);

  ParticleParameters params_;
  Random random_;
  std::vector<Particle> particles_, scratch_;
  std::vector<double> weights_;
  std::vector<std::size_t> indices_;
  double wSlow_ = 0, wFast_ = 0;
};

}  // namespace splkit::localisation
