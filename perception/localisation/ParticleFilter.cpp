#include "perception/localisation/ParticleFilter.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>

#include "perception/localisation/Resampling.h"

namespace splkit::localisation {

namespace {

constexpr double kParticlePi = 3.14159265358979323846;

bool particleRegionUsable(const PoseRegion& r) {
  return r.min.allFinite() && r.max.allFinite() && std::isfinite(r.theta) && std::isfinite(r.thetaSpread);
}

double particleRegionArea(const PoseRegion& r) {
  return std::max(0.0, r.max.x() - r.min.x()) * std::max(0.0, r.max.y() - r.min.y());
}

// A square root of a positive semi-definite spread (factor * factor^T = spread), or zero if it is not one.
Eigen::Matrix3d particleSpreadFactor(const Eigen::Matrix3d& spread) {
  if (!spread.allFinite()) return Eigen::Matrix3d::Zero();
  const Eigen::Matrix3d symmetric = 0.5 * (spread + spread.transpose());
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(symmetric);
  if (eig.info() != Eigen::Success) return Eigen::Matrix3d::Zero();
  const Eigen::Vector3d values = eig.eigenvalues();
  const double tolerance = 1e-12 * std::max(1.0, values.cwiseAbs().maxCoeff());
  if (values.minCoeff() < -tolerance) return Eigen::Matrix3d::Zero();
  return eig.eigenvectors() * values.cwiseMax(0.0).cwiseSqrt().asDiagonal();
}

}  // namespace

ParticleFilter::ParticleFilter(const ParticleParameters& params, std::uint64_t seed)
    : params_(params), random_(seed) {
  const auto n = static_cast<std::size_t>(std::max(1, params_.count));
  params_.count = static_cast<int>(n);
  particles_.assign(n, Particle{Pose2{}, 1.0 / static_cast<double>(n)});
  scratch_.resize(n);
  weights_.resize(n);
  indices_.resize(n);
}

void ParticleFilter::initUniform(const std::vector<PoseRegion>& regions) {
  double total = 0;
  std::size_t usable = 0;
  for (const PoseRegion& r : regions)
    if (particleRegionUsable(r)) total += particleRegionArea(r), ++usable;
  if (usable == 0) return;
  const double weight = 1.0 / static_cast<double>(particles_.size());
  for (Particle& p : particles_) {
    // A region in proportion to its area; by count when every region is a point or a segment.
    double pick = random_.uniform() * (total > 0 ? total : static_cast<double>(usable));
    const PoseRegion* chosen = nullptr;
    for (const PoseRegion& r : regions) {
      if (!particleRegionUsable(r)) continue;
      chosen = &r;
      const double measure = total > 0 ? particleRegionArea(r) : 1.0;
      if (pick < measure) break;
      pick -= measure;
    }
    const double spread = std::clamp(chosen->thetaSpread, 0.0, kParticlePi);
    const double x = random_.uniform(chosen->min.x(), std::max(chosen->min.x(), chosen->max.x()));
    const double y = random_.uniform(chosen->min.y(), std::max(chosen->min.y(), chosen->max.y()));
    p.pose = Pose2{x, y, wrapAngle(chosen->theta + random_.uniform(-spread, spread))};
    p.weight = weight;
  }
  wSlow_ = wFast_ = 0;
}

Eigen::Vector3d ParticleFilter::spreadNoise(const Eigen::Matrix3d& factor) {
  const double a = random_.normal(), b = random_.normal(), c = random_.normal();
  return factor * Eigen::Vector3d(a, b, c);
}

void ParticleFilter::initAround(const std::vector<Pose2>& poses, const Eigen::Matrix3d& spread) {
  if (poses.empty()) return;
  const Eigen::Matrix3d factor = particleSpreadFactor(spread);
  const double weight = 1.0 / static_cast<double>(particles_.size());
  for (std::size_t i = 0; i < particles_.size(); ++i) {
    const Pose2& centre = poses[i % poses.size()];
    const Eigen::Vector3d noise = spreadNoise(factor);
    particles_[i].pose = Pose2::from(centre.vector() + noise);
    particles_[i].weight = weight;
  }
  wSlow_ = wFast_ = 0;
}

void ParticleFilter::predict(const Pose2& step, const OdometryMotionModel& model, BodyState state) {
  if (!step.finite()) return;
  for (Particle& p : particles_)
    p.pose = model.sample(p.pose, step, state, random_);
}

bool ParticleFilter::weigh(std::span<const double> logLikelihood) {
  if (logLikelihood.size() != particles_.size()) return false;
  for (const double l : logLikelihood)
    if (std::isnan(l) || l == std::numeric_limits<double>::infinity()) return false;
  // log(w_i) + l_i in weights_, and its maximum for the log-sum-exp.
  double top = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < particles_.size(); ++i) {
    const double w = particles_[i].weight;
    weights_[i] = w > 0 ? std::log(w) + logLikelihood[i] : -std::numeric_limits<double>::infinity();
    top = std::max(top, weights_[i]);
  }
  double mean = 0;  // sum_i w_i exp(l_i): the mean likelihood under the current weights
  bool usable = std::isfinite(top);
  if (usable) {
    double sum = 0;
    for (std::size_t i = 0; i < particles_.size(); ++i)
      sum += (weights_[i] = std::exp(weights_[i] - top));
    for (std::size_t i = 0; i < particles_.size(); ++i)
      particles_[i].weight = weights_[i] / sum;
    // exp() of the log mean, kept inside double's range: the averages only compare it with itself.
    mean = std::exp(std::clamp(top + std::log(sum), -700.0, 700.0));
  }
  if (wSlow_ <= 0 && wFast_ <= 0) {
    // Starting both averages at the first mean (Thrun starts them at 0) lets injection work from the
    // first frames rather than after 1 / alphaSlow of them.
    wSlow_ = wFast_ = mean;
  } else {
    wSlow_ += params_.alphaSlow * (mean - wSlow_);
    wFast_ += params_.alphaFast * (mean - wFast_);
  }
  return usable;
}

double ParticleFilter::effectiveSampleShare() const {
  double sum2 = 0;
  for (const Particle& p : particles_)
    sum2 += p.weight * p.weight;
  if (!(sum2 > 0)) return 1.0;
  return std::min(1.0, 1.0 / sum2 / static_cast<double>(particles_.size()));
}

bool ParticleFilter::resampleIfNeeded() {
  if (effectiveSampleShare() >= params_.resampleBelow) return false;
  for (std::size_t i = 0; i < particles_.size(); ++i)
    weights_[i] = particles_[i].weight;
  lowVarianceResample(weights_, random_.uniform(), indices_);
  const double weight = 1.0 / static_cast<double>(particles_.size());
  for (std::size_t k = 0; k < particles_.size(); ++k)
    scratch_[k] = {particles_[indices_[k]].pose, weight};
  particles_.swap(scratch_);
  return true;
}

double ParticleFilter::injectionShare() const {
  if (!(wSlow_ > 0)) return 0.0;
  return std::clamp(1.0 - wFast_ / wSlow_, 0.0, params_.maxInjection);
}

std::size_t ParticleFilter::inject(const std::vector<Pose2>& candidates, const Eigen::Matrix3d& spread,
                                   std::optional<double> share) {
  const double s = std::clamp(share.value_or(injectionShare()), 0.0, 1.0);
  const std::size_t n = particles_.size();
  const auto count = std::min(n, static_cast<std::size_t>(std::lround(s * static_cast<double>(n))));
  if (count == 0 || candidates.empty()) return 0;
  for (std::size_t i = 0; i < n; ++i)
    indices_[i] = i;
  std::sort(indices_.begin(), indices_.end(), [&](std::size_t a, std::size_t b) {
    const double wa = particles_[a].weight, wb = particles_[b].weight;
    return wa != wb ? wa < wb : a < b;
  });
  const Eigen::Matrix3d factor = particleSpreadFactor(spread);
  const double weight = 1.0 / static_cast<double>(n);
  for (std::size_t k = 0; k < count; ++k) {
    const Eigen::Vector3d noise = spreadNoise(factor);
    particles_[indices_[k]] = {Pose2::from(candidates[k % candidates.size()].vector() + noise), weight};
  }
  normalise();
  if (!share) wFast_ = wSlow_;
  return count;
}

void ParticleFilter::normalise() {
  double sum = 0;
  for (const Particle& p : particles_)
    sum += p.weight;
  const double n = static_cast<double>(particles_.size());
  for (Particle& p : particles_)
    p.weight = sum > 0 ? p.weight / sum : 1.0 / n;
}

void ParticleFilter::mirror() {
  for (Particle& p : particles_)
    p.pose = mirrored(p.pose);
}

}  // namespace splkit::localisation
