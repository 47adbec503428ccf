#include "perception/localisation/PoseCandidates.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace splkit::localisation {

namespace {

constexpr double kCandidatePi = 3.14159265358979323846;
// How far a candidate may be from another to be the same (m, rad), and how well another observation
// must fit a candidate to count as explained by it (m, rad): loose, since these are only seeds.
constexpr double kSamePosition = 0.15, kSameHeading = 0.15;
constexpr double kFitDistance = 0.4, kFitAngle = 0.25;
// Two posts of one goal, seen: their distance may be off by this much (m).
constexpr double kPostPairTolerance = 0.35;

// The pose that puts the robot-frame point `seen` (with robot-frame heading `seenDirection`) on the
// field point `at` (with field heading `fieldDirection`).
Pose2 poseExplaining(const Eigen::Vector2d& seen, double seenDirection, const Eigen::Vector2d& at,
                     double fieldDirection) {
  const double theta = wrapAngle(fieldDirection - seenDirection);
  const double c = std::cos(theta), s = std::sin(theta);
  return {at.x() - (c * seen.x() - s * seen.y()), at.y() - (s * seen.x() + c * seen.y()), theta};
}

bool candidateOnCarpet(const Pose2& p, const FieldLandmarks& f) {
  return p.finite() && std::abs(p.x) <= f.halfCarpet.x() && std::abs(p.y) <= f.halfCarpet.y();
}

const Observation* nearestSeenLine(const ObservationSet& set) {
  for (const Observation& o : set.items)
    if (o.kind == ObservationKind::Line) return &o;  // the set is nearest first
  return nullptr;
}

void junctionCandidates(const Observation& o, const FieldLandmarks& f, std::vector<Pose2>& out) {
  if (o.kind != ObservationKind::Intersection || !o.hasDirection) return;
  for (const FieldIntersection& x : f.intersections)
    if (x.type == o.type) out.push_back(poseExplaining(o.a, o.direction, x.point, x.direction));
}

void circleCandidates(const Observation& o, const FieldLandmarks& f, std::vector<Pose2>& out) {
  if (o.kind != ObservationKind::CentreCircle || !o.hasDirection) return;
  for (double along : {kCandidatePi / 2, -kCandidatePi / 2})  // the halfway line, either way round
    out.push_back(poseExplaining(o.a, o.direction, f.circleCentre, along));
}

void markCandidates(const Observation& o, const Observation* line, const FieldLandmarks& f,
                    std::vector<Pose2>& out) {
  if (o.kind != ObservationKind::PenaltyMark || line == nullptr) return;
  // Every field line runs along x or y, so a line's direction gives the heading modulo a quarter turn.
  const Eigen::Vector2d d = line->b - line->a;
  const double seen = std::atan2(d.y(), d.x());
  for (const Eigen::Vector2d& mark : f.penaltyMarks)
    for (int k = 0; k < 4; ++k)
      out.push_back(poseExplaining(o.a, seen, mark, k * kCandidatePi / 2));
}

void postPairCandidates(const ObservationSet& set, const FieldLandmarks& f, std::vector<Pose2>& out) {
  for (std::size_t i = 0; i < set.items.size(); ++i) {
    const Observation& p = set.items[i];
    if (p.kind != ObservationKind::GoalPost) continue;
    for (std::size_t j = i + 1; j < set.items.size(); ++j) {
      const Observation& q = set.items[j];
      if (q.kind != ObservationKind::GoalPost) continue;
      const Eigen::Vector2d seen = q.a - p.a;
      if (std::abs(seen.norm() - f.goalWidth) > kPostPairTolerance) continue;
      const double seenAngle = std::atan2(seen.y(), seen.x());
      for (std::size_t g = 0; g + 1 < f.goalPosts.size(); g += 2) {
        for (int flip = 0; flip < 2; ++flip) {
          const Eigen::Vector2d& a = f.goalPosts[g + flip];
          const Eigen::Vector2d& b = f.goalPosts[g + 1 - flip];
          const Eigen::Vector2d field = b - a;
          out.push_back(
              poseExplaining((p.a + q.a) / 2, seenAngle, (a + b) / 2, std::atan2(field.y(), field.x())));
        }
      }
    }
  }
}

// Whether the observation lies on a landmark of its kind when seen from the pose (loosely).
bool candidateExplains(const Pose2& pose, const Observation& o, const FieldLandmarks& f) {
  if (o.kind == ObservationKind::Line) {
    const Eigen::Vector2d a = pose.apply(o.a), b = pose.apply(o.b);
    for (const FieldLine& l : f.lines) {
      const Eigen::Vector2d u = (l.to - l.from).normalized(), n(-u.y(), u.x());
      const Eigen::Vector2d d = (b - a).normalized();
      if (std::abs(u.x() * d.y() - u.y() * d.x()) > std::sin(kFitAngle)) continue;
      if (std::abs(n.dot((a + b) / 2 - l.from)) > kFitDistance) continue;
      return true;
    }
    return false;
  }
  const Eigen::Vector2d q = pose.apply(o.a);
  const auto near = [&](const Eigen::Vector2d& p) { return (q - p).norm() <= kFitDistance; };
  switch (o.kind) {
    case ObservationKind::Intersection:
      return std::any_of(f.intersections.begin(), f.intersections.end(),
                         [&](const FieldIntersection& x) { return x.type == o.type && near(x.point); });
    case ObservationKind::CentreCircle:
      return near(f.circleCentre);
    case ObservationKind::PenaltyMark:
      return std::any_of(f.penaltyMarks.begin(), f.penaltyMarks.end(), near);
    case ObservationKind::GoalPost:
      return std::any_of(f.goalPosts.begin(), f.goalPosts.end(), near);
    case ObservationKind::Line:
      break;
  }
  return false;
}

bool sameCandidate(const Pose2& a, const Pose2& b) {
  return std::hypot(a.x - b.x, a.y - b.y) <= kSamePosition &&
         std::abs(wrapAngle(a.theta - b.theta)) <= kSameHeading;
}

}  // namespace

std::vector<Pose2> poseCandidates(const ObservationSet& set, const FieldLandmarks& landmarks,
                                  std::size_t max) {
  std::vector<Pose2> made;
  const Observation* line = nearestSeenLine(set);
  for (const Observation& o : set.items) {
    if (!o.a.allFinite() || !o.b.allFinite() || !std::isfinite(o.direction)) continue;
    circleCandidates(o, landmarks, made);
    junctionCandidates(o, landmarks, made);
    markCandidates(o, line, landmarks, made);
  }
  postPairCandidates(set, landmarks, made);

  std::vector<Pose2> unique;
  for (const Pose2& p : made) {
    if (!candidateOnCarpet(p, landmarks)) continue;
    if (std::none_of(unique.begin(), unique.end(), [&](const Pose2& u) { return sameCandidate(p, u); }))
      unique.push_back(p);
  }
  std::vector<int> support(unique.size(), 0);
  for (std::size_t i = 0; i < unique.size(); ++i)
    for (const Observation& o : set.items)
      support[i] += candidateExplains(unique[i], o, landmarks) ? 1 : 0;
  std::vector<std::size_t> order(unique.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return support[a] > support[b]; });
  std::vector<Pose2> out;
  for (std::size_t k = 0; k < order.size() && out.size() < max; ++k)
    out.push_back(unique[order[k]]);
  return out;
}

}  // namespace splkit::localisation
