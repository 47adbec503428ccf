#pragma once

// The field model: dimensions, markings, landmarks, goals and the ball as data (config/fields/*.yaml is
// read into it by modules/field/FieldConfig.h). Pure: perception, behaviour and the simulator share it.

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

namespace splkit {

// The kinds of meeting point of two field lines, as vision classifies them.
enum class IntersectionType : std::uint8_t { L, T, X };

struct BallDescription {
  double radius = 0.05;
  double mass = 0.044;
  double rollingDeceleration = 0.33;  // m/s^2 while rolling on the carpet
  double friction = 0.8;
  double restitution = 0.5;
};

struct GoalDescription {
  double innerWidth = 1.5;
  double depth = 0.5;
  double height = 0.8;
  double postDiameter = 0.1;
};

// A straight field line, by the centre line of its painted width (field frame, metres).
struct FieldLine {
  Eigen::Vector2d from = Eigen::Vector2d::Zero();
  Eigen::Vector2d to = Eigen::Vector2d::Zero();
};

// Where two field lines meet (or the centre circle crosses the halfway line), as vision classifies it.
struct FieldIntersection {
  Eigen::Vector2d point = Eigen::Vector2d::Zero();
  IntersectionType type = IntersectionType::L;
  // Field-frame direction (rad): the L's bisector or the T's stem, pointing away from the corner along
  // the lines; for an X the direction of one of its lines.
  double direction = 0;
};

struct FieldDescription {
  std::string name;
  double length = 9.0;
  double width = 6.0;
  double border = 0.7;
  double lineWidth = 0.05;
  double goalAreaLength = 0.6, goalAreaWidth = 2.2;
  double penaltyAreaLength = 1.65, penaltyAreaWidth = 4.0;
  double penaltyMarkDistance = 1.3, penaltyMarkSize = 0.1;
  double centreCircleDiameter = 1.5;
  GoalDescription goal;
  BallDescription ball;
  double carpetFriction = 1.0;

  // The field's markings as ground truth (for rendering and for checking line percepts): the outer
  // lines, halfway line, goal and penalty areas, the penalty marks and centre mark as short crosses'
  // bars, all by the centre of the painted line; and the centre circle.
  std::vector<FieldLine> lines() const;
  // Every L, T and X of the markings: the lines' meeting points (the marks' short bars excluded) and the
  // two points where the centre circle crosses the halfway line.
  std::vector<FieldIntersection> intersections() const;
  std::vector<Eigen::Vector2d> penaltyMarks() const;
  // Post centres on the ground (the same places as SimWorld's colliders): field-side faces on the goal
  // line's inner edge, inner faces innerWidth apart. Order: -x goal right and left, +x goal.
  std::vector<Eigen::Vector2d> goalPosts() const;
  Eigen::Vector2d centreCircleCentre() const { return Eigen::Vector2d::Zero(); }
  double centreCircleRadius() const { return (centreCircleDiameter - lineWidth) / 2; }
  double carpetLength() const { return length + 2 * border; }
  double carpetWidth() const { return width + 2 * border; }
};

}  // namespace splkit
