#include "perception/localisation/FieldSymmetry.h"

namespace splkit::localisation {

namespace {

constexpr double kSymmetryPi = 3.14159265358979323846;
// How far across a side line an entering robot may stand (m), and how far its heading may be off
// square to the line (rad): placement by hand is rough.
constexpr double kSidelineDepth = 0.3, kSidelineHeading = 0.5;
// Heading spread in the own half at INITIAL/SET: facing the opponent half, give or take this (rad).
constexpr double kOwnHalfHeading = kSymmetryPi / 2;
constexpr int kEntriesPerSideline = 4;

}  // namespace

std::vector<PoseRegion> ownHalf(const FieldDescription& field) {
  const double hl = field.length / 2, hw = field.width / 2;
  std::vector<PoseRegion> out;
  PoseRegion half;
  half.min = Eigen::Vector2d(-hl, -hw);
  half.max = Eigen::Vector2d(0, hw);
  half.theta = 0;
  half.thetaSpread = kOwnHalfHeading;
  out.push_back(half);
  for (double side : {1.0, -1.0}) {
    PoseRegion strip;
    strip.min = Eigen::Vector2d(-hl, side * hw - kSidelineDepth);
    strip.max = Eigen::Vector2d(0, side * hw + kSidelineDepth);
    strip.theta = -side * kSymmetryPi / 2;
    strip.thetaSpread = kSidelineHeading;
    out.push_back(strip);
  }
  return out;
}

std::vector<Pose2> sidelineEntries(const FieldDescription& field) {
  const double hl = field.length / 2, hw = field.width / 2;
  std::vector<Pose2> out;
  for (double side : {1.0, -1.0})
    for (int k = 0; k < kEntriesPerSideline; ++k) {
      // Evenly inside the own half's length, neither on the goal line nor on the halfway line.
      const double x = -hl + hl * (k + 1) / (kEntriesPerSideline + 1);
      out.push_back({x, side * hw, -side * kSymmetryPi / 2});
    }
  return out;
}

std::vector<Pose2> penaltyReturns(const FieldDescription& field) {
  const double x = -(field.length / 2 - field.penaltyMarkDistance), hw = field.width / 2;
  return {{x, hw, -kSymmetryPi / 2}, {x, -hw, kSymmetryPi / 2}};
}

bool teamBallPrefersMirror(const Pose2& pose, const Eigen::Vector2d& ballInRobot,
                           const Eigen::Vector2d& teamBall, double tolerance) {
  if (!pose.finite() || !ballInRobot.allFinite() || !teamBall.allFinite() || !std::isfinite(tolerance))
    return false;
  const Eigen::Vector2d own = pose.apply(ballInRobot);
  const Eigen::Vector2d mirror = mirrored(pose).apply(ballInRobot);  // = -own
  return (mirror - teamBall).norm() <= tolerance && (own - teamBall).norm() > tolerance;
}

}  // namespace splkit::localisation
