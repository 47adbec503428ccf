#include "field/FieldDescription.h"

#include <cmath>

namespace splkit {

std::vector<FieldLine> FieldDescription::lines() const {
  // The outer lines' outer edges bound the field (FACTS.md 3), so their centres sit half a width in.
  const double x = length / 2 - lineWidth / 2, y = width / 2 - lineWidth / 2;
  std::vector<FieldLine> out = {
      {{-x, -y}, {x, -y}}, {{-x, y}, {x, y}},  // touch lines
      {{-x, -y}, {-x, y}}, {{x, -y}, {x, y}},  // goal lines
      {{0, -y}, {0, y}},                       // halfway line
  };
  for (int side : {-1, 1}) {
    for (const auto& [areaLength, areaWidth] :
         {std::pair{goalAreaLength, goalAreaWidth}, std::pair{penaltyAreaLength, penaltyAreaWidth}}) {
      const double front = side * (length / 2 - areaLength + lineWidth / 2);
      const double half = areaWidth / 2 - lineWidth / 2;
      out.push_back({{front, -half}, {front, half}});
      out.push_back({{side * x, -half}, {front, -half}});
      out.push_back({{side * x, half}, {front, half}});
    }
    // Penalty mark: a cross of two bars of the mark's size.
    const double mx = side * (length / 2 - penaltyMarkDistance), h = penaltyMarkSize / 2;
    out.push_back({{mx - h, 0}, {mx + h, 0}});
    out.push_back({{mx, -h}, {mx, h}});
  }
  out.push_back(
      {{-penaltyMarkSize / 2, 0}, {penaltyMarkSize / 2, 0}});  // centre mark across the halfway line
  return out;
}

std::vector<FieldIntersection> FieldDescription::intersections() const {
  std::vector<FieldLine> all = lines();
  std::vector<FieldLine> longLines;
  for (const FieldLine& l : all) {
    if ((l.to - l.from).norm() > 2 * penaltyMarkSize) longLines.push_back(l);
  }
  const double eps = 1e-9;
  std::vector<FieldIntersection> out;
  const auto addRays = [&](const FieldLine& l, const Eigen::Vector2d& p, std::vector<Eigen::Vector2d>& rays) {
    const Eigen::Vector2d d = (l.to - l.from).normalized();
    if ((p - l.from).norm() > eps) rays.push_back(-d);
    if ((p - l.to).norm() > eps) rays.push_back(d);
  };
  for (std::size_t i = 0; i < longLines.size(); ++i) {
    for (std::size_t j = i + 1; j < longLines.size(); ++j) {
      const FieldLine &a = longLines[i], &b = longLines[j];
      const Eigen::Vector2d da = a.to - a.from, db = b.to - b.from;
      const double den = da.x() * db.y() - da.y() * db.x();
      if (std::abs(den) < eps) continue;  // parallel
      const Eigen::Vector2d w = b.from - a.from;
      const double s = (w.x() * db.y() - w.y() * db.x()) / den;
      const double t = (w.x() * da.y() - w.y() * da.x()) / den;
      if (s < -eps || s > 1 + eps || t < -eps || t > 1 + eps) continue;
      FieldIntersection x;
      x.point = a.from + s * da;
      std::vector<Eigen::Vector2d> rays;
      addRays(a, x.point, rays);
      addRays(b, x.point, rays);
      if (rays.size() == 2) {
        x.type = IntersectionType::L;
        const Eigen::Vector2d bis = rays[0] + rays[1];
        x.direction = std::atan2(bis.y(), bis.x());
      } else if (rays.size() == 3) {
        x.type = IntersectionType::T;
        // The stem is the ray without an opposite.
        for (std::size_t k = 0; k < 3; ++k) {
          bool opposite = false;
          for (std::size_t m = 0; m < 3; ++m)
            opposite |= m != k && rays[k].dot(rays[m]) < -0.99;
          if (!opposite) x.direction = std::atan2(rays[k].y(), rays[k].x());
        }
      } else {
        x.type = IntersectionType::X;
        x.direction = std::atan2(rays[0].y(), rays[0].x());
      }
      out.push_back(x);
    }
  }
  for (int side : {-1, 1}) {
    FieldIntersection x;
    x.point = Eigen::Vector2d(0, side * centreCircleRadius());
    x.type = IntersectionType::X;
    x.direction = 3.14159265358979323846 / 2;
    out.push_back(x);
  }
  return out;
}

std::vector<Eigen::Vector2d> FieldDescription::penaltyMarks() const {
  return {{-(length / 2 - penaltyMarkDistance), 0.0}, {length / 2 - penaltyMarkDistance, 0.0}};
}

std::vector<Eigen::Vector2d> FieldDescription::goalPosts() const {
  std::vector<Eigen::Vector2d> out;
  const double r = goal.postDiameter / 2;
  for (int side : {-1, 1}) {
    for (int lr : {-1, 1}) {
      out.emplace_back(side * (length / 2 - lineWidth / 2 + r), lr * (goal.innerWidth / 2 + r));
    }
  }
  return out;
}

}  // namespace splkit
