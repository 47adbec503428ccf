#include "perception/worldmodel/TeamBall.h"

#include <algorithm>
#include <cmath>
#include <tuple>
#include <utility>
#include <vector>

namespace splkit::worldmodel {
namespace {

// Farther from the centre than this is no ball on any SPL field (9 x 6 m, with its surround).
constexpr double kTeamBallFieldLimit = 20.0;

struct WeightedReport {
  bool own = false;
  int player = 0;
  Eigen::Vector2d onField, velocity;
  double age = 0, weight = 0, confidence = 0;
};

std::optional<WeightedReport> weighTeamReport(const TeammateBall& b, bool own, const TeamBallParameters& p) {
  const bool usable = b.onField.allFinite() && b.onField.norm() <= kTeamBallFieldLimit &&
                      std::isfinite(b.age) && b.age >= 0 && b.age <= p.maxAge &&
                      std::isfinite(b.poseConfidence) && b.poseConfidence > 0 && !b.fallen;
  if (!usable) return std::nullopt;
  const double decay = std::exp(-std::log(2.0) * b.age / p.ageHalfLife);
  const double weight = std::min(b.poseConfidence, 1.0) * decay * (own ? p.ownWeight : 1.0);
  if (!(weight > 0)) return std::nullopt;
  const Eigen::Vector2d velocity =
      b.velocityOnField.allFinite() ? b.velocityOnField : Eigen::Vector2d::Zero();
  return WeightedReport{own, b.player, b.onField, velocity, b.age, weight, b.poseConfidence};
}

// The smallest value at which the weights at or below it reach half the total.
double weightedMedianOf(std::vector<std::pair<double, double>> valueWeight) {
  std::sort(valueWeight.begin(), valueWeight.end());
  double total = 0;
  for (const auto& vw : valueWeight)
    total += vw.second;
  double below = 0;
  for (const auto& vw : valueWeight) {
    below += vw.second;
    if (below >= 0.5 * total) return vw.first;
  }
  return valueWeight.back().first;
}

Eigen::Vector2d teamConsensus(const std::vector<WeightedReport>& reports) {
  std::vector<std::pair<double, double>> xs, ys;
  for (const WeightedReport& r : reports) {
    xs.emplace_back(r.onField.x(), r.weight);
    ys.emplace_back(r.onField.y(), r.weight);
  }
  return {weightedMedianOf(std::move(xs)), weightedMedianOf(std::move(ys))};
}

std::vector<bool> teamInliers(const std::vector<WeightedReport>& reports, const Eigen::Vector2d& centre,
                              double distance) {
  std::vector<bool> in;
  for (const WeightedReport& r : reports)
    in.push_back((r.onField - centre).norm() <= distance);
  return in;
}

}  // namespace

TeamBallEstimate fuseTeamBall(std::span<const TeammateBall> teammates, const std::optional<TeammateBall>& own,
                              const TeamBallParameters& parameters) {
  std::vector<WeightedReport> reports;
  if (own)
    if (auto r = weighTeamReport(*own, true, parameters)) reports.push_back(*r);
  for (const TeammateBall& b : teammates)
    if (auto r = weighTeamReport(b, false, parameters)) reports.push_back(*r);
  TeamBallEstimate e;
  if (reports.empty()) return e;
  // A fixed order (own first, then by player and position), so the sums below do not depend on the
  // order the reports came in.
  std::sort(reports.begin(), reports.end(), [](const WeightedReport& a, const WeightedReport& b) {
    return std::make_tuple(!a.own, a.player, a.onField.x(), a.onField.y(), a.age) <
           std::make_tuple(!b.own, b.player, b.onField.x(), b.onField.y(), b.age);
  });
  // Own first: the sort put a usable own ball at the front.
  const WeightedReport& first = reports.front();
  const bool ownFresh =
      first.own && first.age <= parameters.ownFirstAge && first.confidence >= parameters.ownFirstConfidence;
  const Eigen::Vector2d centre = ownFresh ? reports.front().onField : teamConsensus(reports);
  std::vector<bool> in = teamInliers(reports, centre, parameters.outlierDistance);
  if (std::find(in.begin(), in.end(), true) == in.end()) {
    // The per-axis median fell between reports that all disagree: trust the heaviest one.
    const auto heaviest = std::max_element(reports.begin(), reports.end(),
                                           [](const auto& a, const auto& b) { return a.weight < b.weight; });
    in = teamInliers(reports, heaviest->onField, parameters.outlierDistance);
  }
  Eigen::Vector2d sum = Eigen::Vector2d::Zero(), velocities = Eigen::Vector2d::Zero();
  double weights = 0;
  e.age = parameters.maxAge;
  for (std::size_t i = 0; i < reports.size(); ++i) {
    const WeightedReport& r = reports[i];
    if (!in[i]) {
      e.outliers.push_back(r.player);
      continue;
    }
    sum += r.weight * r.onField;
    velocities += r.weight * r.velocity;
    weights += r.weight;
    e.age = std::min(e.age, r.age);
    e.oldestAge = std::max(e.oldestAge, r.age);
    ++e.contributors;
  }
  std::sort(e.outliers.begin(), e.outliers.end());
  e.outliers.erase(std::unique(e.outliers.begin(), e.outliers.end()), e.outliers.end());
  e.known = e.contributors > 0;
  e.position = sum / weights;
  e.velocity = velocities / weights;
  return e;
}

}  // namespace splkit::worldmodel
