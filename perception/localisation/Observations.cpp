#include "perception/localisation/Observations.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace splkit::localisation {

namespace {

bool finiteObservationPoint(const Eigen::Vector2d& v) {
  return std::isfinite(v.x()) && std::isfinite(v.y());
}

// Symmetric (to rounding), positive definite, and no axis wider than the limit.
bool usableObservationCovariance(const Eigen::Matrix2d& c, double maxEigenvalue) {
  if (!c.allFinite()) return false;
  if (std::abs(c(0, 1) - c(1, 0)) > 1e-9 * (1 + c.cwiseAbs().maxCoeff())) return false;
  const double trace = c(0, 0) + c(1, 1), det = c(0, 0) * c(1, 1) - c(0, 1) * c(1, 0);
  if (!(c(0, 0) > 0 && det > 0)) return false;
  const double largest = trace / 2 + std::sqrt(std::max(0.0, trace * trace / 4 - det));
  return largest <= maxEigenvalue;
}

bool usableObservationConfidence(double c) {
  return std::isfinite(c) && c >= 0 && c <= 1;
}

class ObservationCollector {
 public:
  ObservationCollector(const ObservationLimits& limits, std::uint8_t camera, ObservationSet& out)
      : limits_(limits), camera_(camera), out_(out) {}

  template <class P>
  void point(ObservationKind kind, const P& p) {
    if (!finiteObservationPoint(p.position) || p.position.norm() > limits_.maxDistance ||
        !usableObservationCovariance(p.covariance, limits_.maxCovariance) ||
        !usableObservationConfidence(p.confidence)) {
      ++out_.rejected;
      return;
    }
    Observation o;
    o.kind = kind;
    o.a = o.b = p.position;
    o.covariance = p.covariance;
    o.confidence = p.confidence;
    o.camera = camera_;
    out_.items.push_back(o);
  }

  void intersection(const vision::IntersectionPercept& p) {
    const std::size_t before = out_.items.size();
    point(ObservationKind::Intersection, p);
    if (out_.items.size() == before) return;
    Observation& o = out_.items.back();
    o.type = p.type;
    // An X's direction is one of four (its lines cross at right angles): too ambiguous to use.
    if (p.type != IntersectionType::X) {
      if (!std::isfinite(p.direction)) {
        out_.items.pop_back();
        ++out_.rejected;
        return;
      }
      o.direction = p.direction;
      o.hasDirection = true;
    }
  }

  void line(const vision::LinePercept& p) {
    if (!finiteObservationPoint(p.from) || !finiteObservationPoint(p.to) ||
        p.from.norm() > limits_.maxDistance || p.to.norm() > limits_.maxDistance ||
        (p.to - p.from).norm() < limits_.minLineLength || !usableObservationConfidence(p.confidence)) {
      ++out_.rejected;
      return;
    }
    Observation o;
    o.kind = ObservationKind::Line;
    o.a = p.from;
    o.b = p.to;
    const Eigen::Vector2d d = p.to - p.from;
    o.direction = std::atan2(d.y(), d.x());
    o.hasDirection = true;
    o.confidence = p.confidence;
    o.camera = camera_;
    out_.items.push_back(o);
  }

 private:
  const ObservationLimits& limits_;
  std::uint8_t camera_;
  ObservationSet& out_;
};

double distanceToLineThrough(const Eigen::Vector2d& p, const Observation& line) {
  const Eigen::Vector2d d = (line.b - line.a).normalized();
  const Eigen::Vector2d w = p - line.a;
  return std::abs(d.x() * w.y() - d.y() * w.x());
}

// The halfway line runs through the circle's centre: the nearest line through it gives the circle a
// direction (modulo pi), and with it a heading.
void pairCircleWithLine(std::vector<Observation>& items, double maxDistance) {
  for (Observation& c : items) {
    if (c.kind != ObservationKind::CentreCircle) continue;
    double best = maxDistance;
    for (const Observation& l : items) {
      if (l.kind != ObservationKind::Line) continue;
      const double d = distanceToLineThrough(c.a, l);
      if (d <= best) {
        best = d;
        c.direction = l.direction;
        c.hasDirection = true;
      }
    }
  }
}

}  // namespace

double observationDistance(const Observation& o) {
  if (o.kind != ObservationKind::Line) return o.a.norm();
  const Eigen::Vector2d d = o.b - o.a;
  const double t = std::clamp(-o.a.dot(d) / d.squaredNorm(), 0.0, 1.0);
  return (o.a + t * d).norm();
}

ObservationSet observationsFrom(const vision::CameraPercepts& percepts, const ObservationLimits& limits) {
  ObservationSet out;
  out.time = percepts.time;
  ObservationCollector collect(limits, percepts.camera, out);
  for (const vision::LinePercept& p : percepts.lines)
    collect.line(p);
  for (const vision::IntersectionPercept& p : percepts.intersections)
    collect.intersection(p);
  for (const vision::PointPercept& p : percepts.centreCircle)
    collect.point(ObservationKind::CentreCircle, p);
  for (const vision::PointPercept& p : percepts.penaltyMarks)
    collect.point(ObservationKind::PenaltyMark, p);
  for (const vision::GoalPostPercept& p : percepts.goalPosts)
    collect.point(ObservationKind::GoalPost, p);
  pairCircleWithLine(out.items, limits.circleLineDistance);

  // Nearest first (the nearer, the better measured); ties keep the percepts' order, so it is
  // deterministic.
  std::vector<double> distance(out.items.size());
  for (std::size_t i = 0; i < out.items.size(); ++i)
    distance[i] = observationDistance(out.items[i]);
  std::vector<std::size_t> order(out.items.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t i, std::size_t j) { return distance[i] < distance[j]; });
  const std::size_t keep = std::min(order.size(), static_cast<std::size_t>(std::max(limits.maxPerFrame, 0)));
  std::vector<Observation> sorted;
  sorted.reserve(keep);
  for (std::size_t k = 0; k < keep; ++k)
    sorted.push_back(out.items[order[k]]);
  out.items = std::move(sorted);
  return out;
}

}  // namespace splkit::localisation
