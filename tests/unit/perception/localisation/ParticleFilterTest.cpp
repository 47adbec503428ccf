// The particle filter: weighing and normalising, the effective sample size, resampling, injection when
// the likelihood collapses, clusters of a bimodal cloud, NaN likelihoods and determinism.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "perception/localisation/ParticleFilter.h"

namespace splkit::localisation {
namespace {

constexpr double kFilterTestPi = 3.14159265358979323846;

ParticleParameters filterParameters(int n) {
  ParticleParameters p;
  p.count = n;
  return p;
}

std::vector<double> filterWeights(const ParticleFilter& f) {
  std::vector<double> w;
  for (const Particle& p : f.particles())
    w.push_back(p.weight);
  return w;
}

TEST(ParticleFilterTest, WeighMultipliesAndNormalises) {
  ParticleFilter filter(filterParameters(4), 1);
  EXPECT_TRUE(filter.weigh(std::vector<double>{std::log(1), std::log(2), std::log(3), std::log(4)}));
  std::vector<double> w = filterWeights(filter);
  for (int i = 0; i < 4; ++i)
    EXPECT_NEAR(w[i], (i + 1) / 10.0, 1e-12);
  // Again, far below exp()'s range: the log-sum-exp keeps it exact. Weights go as i^2 / 30.
  const double offset = -2000;
  EXPECT_TRUE(filter.weigh(std::vector<double>{offset + std::log(1), offset + std::log(2),
                                               offset + std::log(3), offset + std::log(4)}));
  w = filterWeights(filter);
  for (int i = 0; i < 4; ++i)
    EXPECT_NEAR(w[i], (i + 1) * (i + 1) / 30.0, 1e-12);
}

TEST(ParticleFilterTest, EffectiveSampleShare) {
  ParticleFilter filter(filterParameters(100), 1);
  EXPECT_DOUBLE_EQ(filter.effectiveSampleShare(), 1.0);
  // Half the particles impossible: ESS = 50 of 100.
  std::vector<double> l(100, 0.0);
  for (int i = 50; i < 100; ++i)
    l[i] = -std::numeric_limits<double>::infinity();
  EXPECT_TRUE(filter.weigh(l));
  EXPECT_NEAR(filter.effectiveSampleShare(), 0.5, 1e-12);
  // One particle left: ESS = 1.
  for (int i = 1; i < 50; ++i)
    l[i] = -std::numeric_limits<double>::infinity();
  EXPECT_TRUE(filter.weigh(l));
  EXPECT_NEAR(filter.effectiveSampleShare(), 0.01, 1e-12);
}

TEST(ParticleFilterTest, NaNOrWrongSizeChangesNothing) {
  ParticleFilter filter(filterParameters(4), 1);
  ASSERT_TRUE(filter.weigh(std::vector<double>{0, -1, -2, -3}));
  const std::vector<double> before = filterWeights(filter);
  const double slow = filter.slowAverage(), fast = filter.fastAverage();
  EXPECT_FALSE(filter.weigh(std::vector<double>{0, std::nan(""), -2, -3}));
  EXPECT_FALSE(filter.weigh(std::vector<double>{0, std::numeric_limits<double>::infinity(), -2, -3}));
  EXPECT_FALSE(filter.weigh(std::vector<double>{0, -1, -2}));
  EXPECT_EQ(filterWeights(filter), before);
  EXPECT_EQ(filter.slowAverage(), slow);
  EXPECT_EQ(filter.fastAverage(), fast);
  // Every particle impossible: the weights stay, but the averages learn that nothing fitted.
  const double ninf = -std::numeric_limits<double>::infinity();
  EXPECT_FALSE(filter.weigh(std::vector<double>{ninf, ninf, ninf, ninf}));
  EXPECT_EQ(filterWeights(filter), before);
  EXPECT_LT(filter.fastAverage(), fast);
}

TEST(ParticleFilterTest, ResamplesOnlyBelowTheShare) {
  ParticleFilter filter(filterParameters(10), 1);
  filter.initAround({Pose2{0, 0, 0}}, Eigen::Vector3d(1, 1, 0.5).asDiagonal());
  EXPECT_FALSE(filter.resampleIfNeeded());  // ESS share 1
  // Particle 3 holds (nearly) everything.
  std::vector<double> l(10, -30.0);
  l[3] = 0;
  const Pose2 heavy = filter.particles()[3].pose;
  ASSERT_TRUE(filter.weigh(l));
  EXPECT_TRUE(filter.resampleIfNeeded());
  for (const Particle& p : filter.particles()) {
    EXPECT_DOUBLE_EQ(p.weight, 0.1);
    EXPECT_EQ(p.pose.x, heavy.x);
    EXPECT_EQ(p.pose.theta, heavy.theta);
  }
  EXPECT_DOUBLE_EQ(filter.effectiveSampleShare(), 1.0);
}

TEST(ParticleFilterTest, InjectsWhenTheLikelihoodCollapses) {
  ParticleFilter filter(filterParameters(100), 5);
  filter.initAround({Pose2{1, 1, 0}}, Eigen::Vector3d(0.01, 0.01, 0.01).asDiagonal());
  const std::vector<double> fits(100, -1.0), collapsed(100, -6.0);
  for (int i = 0; i < 50; ++i)
    ASSERT_TRUE(filter.weigh(fits));
  EXPECT_EQ(filter.injectionShare(), 0.0);
  EXPECT_EQ(filter.inject({Pose2{-3, 2, 1}}, Eigen::Matrix3d::Zero()), 0u);
  // Kidnapped: every particle explains the view e^5 times worse. The fast average falls within a few
  // frames, the slow one hardly: the share rises to its cap.
  filter.weigh(collapsed);
  const double first = filter.injectionShare();
  EXPECT_GT(first, 0.0);
  for (int i = 0; i < 10; ++i)
    filter.weigh(collapsed);
  EXPECT_GT(filter.injectionShare(), first);
  EXPECT_DOUBLE_EQ(filter.injectionShare(), 0.3);  // maxInjection
  const Pose2 candidate{-3, 2, 1};
  EXPECT_EQ(filter.inject({candidate}, Eigen::Matrix3d::Zero()), 30u);
  int atCandidate = 0;
  double sum = 0;
  for (const Particle& p : filter.particles()) {
    atCandidate += std::abs(p.pose.x - candidate.x) + std::abs(p.pose.y - candidate.y) +
                       std::abs(p.pose.theta - candidate.theta) <
                   1e-12;
    sum += p.weight;
  }
  EXPECT_EQ(atCandidate, 30);
  EXPECT_NEAR(sum, 1.0, 1e-12);
  // The fast average was set to the slow one: no second injection until it falls again.
  EXPECT_EQ(filter.injectionShare(), 0.0);
  filter.weigh(collapsed);
  filter.weigh(collapsed);
  EXPECT_GT(filter.injectionShare(), 0.0);
}

TEST(ParticleFilterTest, InjectionReplacesTheLightest) {
  ParticleFilter filter(filterParameters(10), 5);
  filter.initAround({Pose2{0, 0, 0}}, Eigen::Matrix3d::Zero());
  std::vector<double> l(10, 0.0);
  l[2] = l[7] = -3;  // the two lightest
  ASSERT_TRUE(filter.weigh(l));
  const Pose2 candidate{2, 2, 2};
  EXPECT_EQ(filter.inject({candidate}, Eigen::Matrix3d::Zero(), 0.2), 2u);
  for (int i = 0; i < 10; ++i)
    EXPECT_EQ(filter.particles()[i].pose.x, i == 2 || i == 7 ? 2.0 : 0.0) << i;
  // An explicit share leaves the averages alone; no candidates, nothing injected.
  EXPECT_EQ(filter.inject({}, Eigen::Matrix3d::Zero(), 0.5), 0u);
}

TEST(ParticleFilterTest, ClustersOfABimodalCloud) {
  ParticleFilter filter(filterParameters(200), 11);
  // Round-robin: even particles round the first pose, odd round the second, whose heading straddles pi.
  const Eigen::Matrix3d spread = Eigen::Vector3d(0.01, 0.01, 0.01).asDiagonal();
  filter.initAround({Pose2{-2, 0, 0.3}, Pose2{2, 1, kFilterTestPi}}, spread);
  std::vector<double> l(200);
  for (int i = 0; i < 200; ++i)
    l[i] = std::log(i % 2 == 0 ? 0.7 : 0.3);
  ASSERT_TRUE(filter.weigh(l));
  const std::vector<PoseCluster> clusters = filter.clusters();
  ASSERT_EQ(clusters.size(), 2u);
  EXPECT_NEAR(clusters[0].weight, 0.7, 1e-9);
  EXPECT_EQ(clusters[0].size, 100u);
  EXPECT_NEAR(clusters[0].mean.x, -2, 0.05);
  EXPECT_NEAR(clusters[0].mean.y, 0, 0.05);
  EXPECT_NEAR(clusters[0].mean.theta, 0.3, 0.05);
  EXPECT_NEAR(clusters[1].weight, 0.3, 1e-9);
  EXPECT_EQ(clusters[1].size, 100u);
  EXPECT_NEAR(clusters[1].mean.x, 2, 0.05);
  EXPECT_NEAR(std::abs(wrapAngle(clusters[1].mean.theta - kFilterTestPi)), 0, 0.05);
  // The covariances are the spread (sigma 0.1), the heading's too despite the seam at pi.
  for (const PoseCluster& c : clusters)
    for (int k = 0; k < 3; ++k)
      EXPECT_NEAR(c.covariance(k, k), 0.01, 0.004) << k;
  // Deterministic: the same seed gives the same clusters, bit for bit.
  ParticleFilter again(filterParameters(200), 11);
  again.initAround({Pose2{-2, 0, 0.3}, Pose2{2, 1, kFilterTestPi}}, spread);
  ASSERT_TRUE(again.weigh(l));
  const std::vector<PoseCluster> repeat = again.clusters();
  ASSERT_EQ(repeat.size(), 2u);
  for (int c = 0; c < 2; ++c) {
    EXPECT_EQ(repeat[c].mean.x, clusters[c].mean.x);
    EXPECT_EQ(repeat[c].mean.theta, clusters[c].mean.theta);
    EXPECT_EQ(repeat[c].weight, clusters[c].weight);
  }
}

TEST(ParticleFilterTest, OneModeAfterResamplingIsOneCluster) {
  // Equal weights after resampling: seeds by density keep a compact cloud in one cluster.
  ParticleFilter filter(filterParameters(150), 2);
  filter.initAround({Pose2{0.5, -1, -2}}, Eigen::Vector3d(0.01, 0.01, 0.01).asDiagonal());
  const std::vector<PoseCluster> clusters = filter.clusters();
  ASSERT_FALSE(clusters.empty());
  EXPECT_GT(clusters[0].weight, 0.95);
  EXPECT_NEAR(clusters[0].mean.x, 0.5, 0.05);
  EXPECT_NEAR(clusters[0].mean.theta, -2, 0.05);
}

TEST(ParticleFilterTest, InitUniformFillsTheRegionsByArea) {
  ParticleFilter filter(filterParameters(4000), 3);
  PoseRegion small, large;
  small.min = {-4, -3}, small.max = {-3, -2}, small.theta = 0, small.thetaSpread = 0.1;  // area 1
  large.min = {1, 0}, large.max = {4, 1}, large.theta = kFilterTestPi / 2,
  large.thetaSpread = kFilterTestPi;  // area 3
  filter.initUniform({small, large});
  int inSmall = 0;
  for (const Particle& p : filter.particles()) {
    const bool s = p.pose.x >= -4 && p.pose.x <= -3 && p.pose.y >= -3 && p.pose.y <= -2;
    const bool l = p.pose.x >= 1 && p.pose.x <= 4 && p.pose.y >= 0 && p.pose.y <= 1;
    ASSERT_TRUE(s || l) << p.pose.x << " " << p.pose.y;
    if (s) {
      EXPECT_LE(std::abs(p.pose.theta), 0.1);
    }
    inSmall += s;
    EXPECT_DOUBLE_EQ(p.weight, 1.0 / 4000);
  }
  EXPECT_NEAR(inSmall / 4000.0, 0.25, 0.03);
  // Nothing usable: the particles stay.
  PoseRegion bad;
  bad.min = {std::nan(""), 0};
  const Pose2 first = filter.particles()[0].pose;
  filter.initUniform({bad});
  EXPECT_EQ(filter.particles()[0].pose.x, first.x);
}

TEST(ParticleFilterTest, PredictMovesEveryParticleAndSeedsRepeat) {
  const OdometryMotionModel model{MotionNoiseParameters{}};
  ParticleFilter a(filterParameters(50), 9), b(filterParameters(50), 9), c(filterParameters(50), 10);
  for (ParticleFilter* f : {&a, &b, &c}) {
    f->initAround({Pose2{0, 0, kFilterTestPi / 2}}, Eigen::Matrix3d::Zero());
    for (int i = 0; i < 10; ++i)
      f->predict(Pose2{0.1, 0, 0}, model, BodyState::Upright);
  }
  double meanY = 0;
  for (const Particle& p : a.particles())
    meanY += p.pose.y / 50;
  EXPECT_NEAR(meanY, 1.0, 0.05);  // ten steps of 0.1 m facing +y
  EXPECT_EQ(a.particles()[17].pose.x, b.particles()[17].pose.x);
  EXPECT_NE(a.particles()[17].pose.x, c.particles()[17].pose.x);
  // A non-finite step moves nothing.
  const Pose2 before = a.particles()[0].pose;
  a.predict(Pose2{std::nan(""), 0, 0}, model, BodyState::Upright);
  EXPECT_EQ(a.particles()[0].pose.x, before.x);
}

TEST(ParticleFilterTest, MirrorIsTheFieldSymmetry) {
  ParticleFilter filter(filterParameters(20), 4);
  filter.initAround({Pose2{1, 2, 0.5}}, Eigen::Vector3d(0.1, 0.1, 0.1).asDiagonal());
  const std::vector<Particle> before = filter.particles();
  filter.mirror();
  for (std::size_t i = 0; i < before.size(); ++i) {
    EXPECT_EQ(filter.particles()[i].pose.x, -before[i].pose.x);
    EXPECT_NEAR(wrapAngle(filter.particles()[i].pose.theta - before[i].pose.theta - kFilterTestPi), 0, 1e-12);
  }
  filter.mirror();
  for (std::size_t i = 0; i < before.size(); ++i)
    EXPECT_NEAR(wrapAngle(filter.particles()[i].pose.theta - before[i].pose.theta), 0, 1e-12);
}

}  // namespace
}  // namespace splkit::localisation
