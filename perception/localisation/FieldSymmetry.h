#pragma once

// What breaks the field's point symmetry (every landmark maps onto its own kind under
// (x, y, theta) -> (-x, -y, theta + pi)): where the rules put a robot, and the team's ball. All in the own
// team's field frame (+x toward the opponent goal, so the own half is x < 0).

#include <Eigen/Core>
#include <vector>

#include "field/FieldDescription.h"
#include "perception/localisation/Pose2.h"

namespace splkit::localisation {

// Where a robot of this team may be at INITIAL, READY or SET (and a goalkeeper any time it has not
// left its half): its half, facing the opponent half (loosely), and the strips along the two side lines
// of its half where robots enter in READY, facing the field.
std::vector<PoseRegion> ownHalf(const FieldDescription& field);
// The entry points along both side lines of the own half, facing the field (evenly spread, goal line
// side first, the +y side line first).
std::vector<Pose2> sidelineEntries(const FieldDescription& field);
// Where a robot comes back after a penalty: level with its own penalty mark on either side line,
// facing the field. The simulator's Referee uses (-(L/2 - penaltyMarkDistance), +W/2) facing -pi/2
// (modules/sim/Referee.cpp, tickPenalties); the rules allow either side line.
std::vector<Pose2> penaltyReturns(const FieldDescription& field);
// Whether the team's ball argues for the mirrored pose: the own ball, seen from the mirror, lies within
// `tolerance` of the team ball while seen from the pose it does not. False on non-finite input.
bool teamBallPrefersMirror(const Pose2& pose, const Eigen::Vector2d& ballInRobot,
                           const Eigen::Vector2d& teamBall, double tolerance);

}  // namespace splkit::localisation
