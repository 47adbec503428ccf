// ParticleFilter::clusters(): greedy clustering of the particle cloud, deterministic by construction.

#include <algorithm>
#include <cmath>
#include <tuple>

#include "perception/localisation/ParticleFilter.h"

namespace splkit::localisation {

namespace {

constexpr double kClusterTwoPi = 6.283185307179586;

// theta - centre for two wrapped angles, into [-pi, pi] without fmod (the pair loop runs n^2 times).
double clusterHeadingGap(double theta, double centre) {
  double d = theta - centre;
  if (d > kClusterTwoPi / 2) d -= kClusterTwoPi;
  if (d < -kClusterTwoPi / 2) d += kClusterTwoPi;
  return d;
}

struct ClusterNear {
  double radius2, angle;
  bool operator()(const Pose2& a, const Pose2& b) const {
    const double dx = a.x - b.x, dy = a.y - b.y;
    return dx * dx + dy * dy <= radius2 && std::abs(clusterHeadingGap(a.theta, b.theta)) <= angle;
  }
};

bool clusterPoseBefore(const Pose2& a, const Pose2& b) {
  return std::tie(a.x, a.y, a.theta) < std::tie(b.x, b.y, b.theta);
}

// The weighted mean (circular for the heading) of the members, equal weights if all of theirs are zero.
Pose2 clusterMean(const std::vector<Particle>& particles, const std::vector<std::size_t>& members,
                  double& weight) {
  weight = 0;
  for (const std::size_t i : members)
    weight += particles[i].weight;
  const bool equal = !(weight > 0);
  double x = 0, y = 0, s = 0, c = 0, total = 0;
  for (const std::size_t i : members) {
    const Particle& p = particles[i];
    const double w = equal ? 1.0 : p.weight;
    x += w * p.pose.x, y += w * p.pose.y, s += w * std::sin(p.pose.theta), c += w * std::cos(p.pose.theta);
    total += w;
  }
  return {x / total, y / total, std::atan2(s, c)};
}

PoseCluster clusterOf(const std::vector<Particle>& particles, const std::vector<std::size_t>& members) {
  PoseCluster cluster;
  cluster.mean = clusterMean(particles, members, cluster.weight);
  cluster.size = members.size();
  const bool equal = !(cluster.weight > 0);
  double total = 0;
  for (const std::size_t i : members) {
    const Particle& p = particles[i];
    const double w = equal ? 1.0 : p.weight;
    const Eigen::Vector3d d(p.pose.x - cluster.mean.x, p.pose.y - cluster.mean.y,
                            clusterHeadingGap(p.pose.theta, cluster.mean.theta));
    cluster.covariance += w * d * d.transpose();
    total += w;
  }
  cluster.covariance /= total;
  return cluster;
}

}  // namespace

std::vector<PoseCluster> ParticleFilter::clusters() const {
  const std::size_t n = particles_.size();
  const ClusterNear near{params_.clusterRadius * params_.clusterRadius, params_.clusterAngle};
  // Seeds where the most weight lies within reach, so that a seed sits inside a mode rather than on
  // its edge (after resampling every weight is equal and the weight alone orders nothing).
  std::vector<double> density(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    density[i] += particles_[i].weight;
    for (std::size_t j = i + 1; j < n; ++j)
      if (near(particles_[i].pose, particles_[j].pose)) {
        density[i] += particles_[j].weight;
        density[j] += particles_[i].weight;
      }
  }
  std::vector<std::size_t> order(n);
  for (std::size_t i = 0; i < n; ++i)
    order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    if (density[a] != density[b]) return density[a] > density[b];
    if (particles_[a].weight != particles_[b].weight) return particles_[a].weight > particles_[b].weight;
    if (clusterPoseBefore(particles_[a].pose, particles_[b].pose)) return true;
    if (clusterPoseBefore(particles_[b].pose, particles_[a].pose)) return false;
    return a < b;
  });
  std::vector<bool> assigned(n, false);
  std::vector<std::size_t> members;
  members.reserve(n);
  std::vector<PoseCluster> result;
  const auto gather = [&](const Pose2& centre, std::size_t seed) {
    members.clear();
    members.push_back(seed);
    for (std::size_t j = 0; j < n; ++j)
      if (j != seed && !assigned[j] && near(centre, particles_[j].pose)) members.push_back(j);
  };
  for (const std::size_t seed : order) {
    if (assigned[seed]) continue;
    Pose2 centre = particles_[seed].pose;
    double weight = 0;
    for (int pass = 0; pass < 2; ++pass) {
      gather(centre, seed);
      centre = clusterMean(particles_, members, weight);
    }
    gather(centre, seed);
    for (const std::size_t j : members)
      assigned[j] = true;
    result.push_back(clusterOf(particles_, members));
  }
  std::sort(result.begin(), result.end(), [](const PoseCluster& a, const PoseCluster& b) {
    if (a.weight != b.weight) return a.weight > b.weight;
    return clusterPoseBefore(a.mean, b.mean);
  });
  return result;
}

}  // namespace splkit::localisation
