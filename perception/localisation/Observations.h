#pragma once

// One camera frame's landmark percepts as localisation uses them: checked (bad ones counted, not
// used), the circle's centre paired with a line through it for a heading, nearest first and capped.
// Everything stays in the robot frame; the measurement model carries it to each particle.

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "field/FieldDescription.h"
#include "framework/Fields.h"
#include "perception/vision/Percepts.h"

namespace splkit::localisation {

enum class ObservationKind : std::uint8_t { Line, Intersection, CentreCircle, PenaltyMark, GoalPost };

struct Observation {
  ObservationKind kind = ObservationKind::Line;
  Eigen::Vector2d a = Eigen::Vector2d::Zero();  // the point, or a line's first end (robot frame, m)
  Eigen::Vector2d b = Eigen::Vector2d::Zero();  // a line's other end
  IntersectionType type = IntersectionType::L;  // intersections only
  // Robot-frame heading (rad): an L's bisector or a T's stem; for the centre circle, the direction of the
  // line through it (a line's direction, so only known modulo pi); for a line, from a to b.
  double direction = 0;
  bool hasDirection = false;
  // The percept's covariance (m^2); zero for lines, whose noise the measurement parameters give.
  Eigen::Matrix2d covariance = Eigen::Matrix2d::Zero();
  double confidence = 1;
  std::uint8_t camera = 0;
};

struct ObservationLimits {
  double maxDistance = 8;            // m from the robot; further percepts are rejected
  double minLineLength = 0.15;       // m; shorter segments carry no usable direction
  double maxCovariance = 4;          // m^2, the largest eigenvalue accepted
  int maxPerFrame = 24;              // observations kept, nearest first
  double circleLineDistance = 0.25;  // m; a line this close to the circle's centre is the halfway line

  template <class V>
  void visit(V&& v) const {
    v("max_distance", maxDistance, within(0.5, 20.0, "m; percepts further from the robot are rejected"));
    v("min_line_length", minLineLength, within(0.0, 2.0, "m; shorter line segments are rejected"));
    v("max_covariance", maxCovariance, within(1e-4, 100.0, "m^2; largest covariance eigenvalue accepted"));
    v("max_per_frame", maxPerFrame, within(1, 200, "observations kept per frame, nearest first"));
    v("circle_line_distance", circleLineDistance,
      within(0.0, 1.0, "m; a line this close to the circle's centre gives the circle a direction"));
  }
};

struct ObservationSet {
  std::vector<Observation> items;
  std::uint64_t rejected = 0;  // percepts thrown away as bad (not those dropped by the cap)
  std::int64_t time = 0;       // the frame's capture time (ns, run clock)
};

// Rejects and counts non-finite values, positions that are too far, lines that are too short,
// covariances that are not symmetric positive definite or too large, and confidences outside [0, 1].
// Balls and robots are not landmarks and are ignored. Never throws.
ObservationSet observationsFrom(const vision::CameraPercepts& percepts, const ObservationLimits& limits);

// The distance that orders observations (m): a point's, or a segment's nearest point's.
double observationDistance(const Observation& o);

}  // namespace splkit::localisation
