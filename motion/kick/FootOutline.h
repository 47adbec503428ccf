#pragma once

// The kicking foot's outline seen from above, as two cubic Bezier curves round the front of the sole:
// one from the inner side round the inner toe corner to the middle of the toe, one from there round the
// outer corner to the outer side. A kick in direction d touches the ball at the outline's point whose
// outward normal is d (SPEC 4.2), so every direction from straight sideways inwards, through forwards, to
// straight sideways outwards has exactly one contact point.
//
// Coordinates: the left foot's AnkleRoll frame, top view (x forward, y left), m. The left foot's inner
// side is -y; the right foot mirrors y.

#include <Eigen/Core>
#include <array>

#include "motion/kinematics/BodyModel.h"

namespace splkit::motion {

struct Bezier3 {
  std::array<Eigen::Vector2d, 4> p{};

  Eigen::Vector2d point(double t) const;
  Eigen::Vector2d tangent(double t) const;  // derivative, not normalised
  // Unit outward normal of an outline traversed counter-clockwise (the tangent turned right).
  Eigen::Vector2d normal(double t) const;
};

struct FootContact {
  bool valid = false;  // false for a direction with a backward component: the front cannot push it
  bool inner = false;  // on the inner curve (the inner half of the toe)
  double t = 0.0;      // curve parameter
  Eigen::Vector2d point = Eigen::Vector2d::Zero();   // ankle frame, top view
  Eigen::Vector2d normal = Eigen::Vector2d::Zero();  // unit, outward
};

class FootOutline {
 public:
  // The sole's front at x = front, its sides at y = +-halfWidth; each curve runs `rounding` m along the
  // side and the toe from a corner (its two middle control points sit on the corner).
  FootOutline(double front, double halfWidth, double rounding);
  // From the body model's sole (BodyModel::soleInFoot, soleHalfSize), the toe rounded over half its width.
  static FootOutline fromModel(const BodyModel& model);

  // The point whose outward normal is `direction` (need not be unit) for the given foot.
  FootContact contactFor(Side side, const Eigen::Vector2d& direction) const;

  const Bezier3& inner() const { return inner_; }  // left foot: from the inner side to the toe's middle
  const Bezier3& outer() const { return outer_; }  // left foot: from the toe's middle to the outer side

 private:
  Bezier3 inner_, outer_;
};

}  // namespace splkit::motion
