#pragma once
// Soccer roles as allocation tasks (SPEC.md 7): where each role wants its robot to stand, what it costs a
// given robot to get there, and how each role's nature weighs those costs. The allocator (HybridAllocator,
// RoleAssigner) does the deciding; this file only models.
//
// Frame: the SPL field frame (FACTS.md 5's return packet): origin at the centre spot, +x toward the
// opponent goal, own goal at x = -halfLength, y to the left, headings in radians from +x, counter-clockwise.
// Units: metres, seconds, radians.
//
// Cost vector (alloc::Costs, lower is better, the order of Problem.h):
//   time     [s]  the robot's honest estimate of how long until it is in place, facing the right way
//   energy   [m]  metres of walking a cool, fully charged robot would need to spend the same energy
//   distance [m]  straight-line metres to the role's target, from where the robot believes it is
// Time and energy are estimates a robot makes about itself; distance is pure geometry. Keeping distance as
// its own criterion lets a nature prefer "whoever is there already" without trusting anybody's speed or
// confidence figures.
//
// Everything here is a pure function of its arguments; bad input throws std::invalid_argument whose
// message names the offending field (for example "roleCosts: robot.speed must be finite and > 0 (got 0)").

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>

#include "behaviour/allocation/Problem.h"

namespace splkit::roles {

// The values index per-role arrays (RoleAssigner's weights and bids), so keep them 0..3 in this order.
enum class SoccerRole : std::uint8_t { Goalkeeper = 0, Striker = 1, Supporter = 2, Defender = 3 };
inline constexpr std::array<SoccerRole, 4> kAllSoccerRoles = {SoccerRole::Goalkeeper, SoccerRole::Striker,
                                                              SoccerRole::Supporter, SoccerRole::Defender};

const char* name(SoccerRole r);  // "goalkeeper", "striker", "supporter", "defender" ("unknown" otherwise)
std::optional<SoccerRole> parseSoccerRole(std::string_view s);  // exactly the names above

// The criteria in alloc::Costs order.
inline constexpr std::array<const char*, alloc::kCriteria> kCriterionNames = {"time", "energy", "distance"};

// The SPL 2025 field (FACTS.md 3), half extents measured between line centres.
struct FieldGeometry {
  double halfLength = 4.5;  // goal lines at x = +-halfLength
  double halfWidth = 3.0;   // touch lines at y = +-halfWidth
  // Half the distance between the goal posts' centres: 1.5 m inner width plus one 0.1 m post diameter.
  double goalHalfWidth = 0.8;
  double goalAreaDepth = 0.6;  // goal area 600 x 2200 mm
  double goalAreaHalfWidth = 1.1;
  double penaltyAreaDepth = 1.65;  // penalty area 1650 x 4000 mm
  double penaltyAreaHalfWidth = 2.0;
  double penaltyMarkDistance = 1.3;  // from the goal line
  double centreCircleRadius = 0.75;
  double borderStrip = 0.7;  // carpet beyond the lines

  Eigen::Vector2d ownGoal() const { return {-halfLength, 0.0}; }
  Eigen::Vector2d opponentGoal() const { return {halfLength, 0.0}; }
};

// What the robot (or the team) believes about the ball. position and velocity are in the field frame and
// were true `age` seconds ago. Position and velocity are ignored while known is false, so an unknown ball
// may carry NaN.
struct BallView {
  bool known = false;
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  double age = 0;                                      // s since the observation, >= 0
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();  // m/s
};

// A robot's state as it bids for a role.
struct RobotCondition {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  // believed field position
  double heading = 0;                                  // rad
  double speed = 0.25;                                 // m/s forward walking speed, > 0 (Problem.h's default)
  double turnRate = 0.8;   // rad/s turning in place, > 0 (an estimate; set from the walking engine)
  double battery = 1;      // 0..1 charge
  double temperature = 0;  // 0..1 of the way from cool to the hottest joint's limit (the worst joint counts)
  double localisationConfidence = 1;  // 0..1, from the localisation filter
  bool fallen = false;
};

// Where each role stands. The defaults are the judgements documented in SoccerRoles.cpp.
struct TargetParams {
  double kickDistance = 0.2;       // striker: this far behind the ball, on the line from the opponent goal
  double keeperRadius = 0.5;       // goalkeeper: this far from its goal centre toward the ball
  double keeperLineMargin = 0.15;  // goalkeeper: at least this far in front of its goal line
  double defenderFraction = 1.0 / 3.0;  // defender: this fraction of the way from its goal centre to the ball
  double defenderAreaMargin = 0.25;     // defender: at least this far outside the penalty area
  double supporterForward = 1.0;        // supporter: this far from the ball toward the opponent goal line
  double supporterSide = 1.5;           // supporter: this far from the ball toward the roomier touch line
  double supporterSeparation = 1.2;     // supporter: at least this far from the striker's target
  double fieldMargin = 0.2;             // supporter and defender: at least this far inside the lines
  // Unknown ball: where striker and supporter search, as fractions of (halfLength, halfWidth).
  Eigen::Vector2d strikerSearch = Eigen::Vector2d(0.0, 0.0);
  Eigen::Vector2d supporterSearch = Eigen::Vector2d(1.0 / 3.0, -1.0 / 3.0);
  double ballDeceleration = 0.35;  // m/s^2 rolling on SPL turf (FACTS.md 3), to bring a stale ball up to now
  // s; an older ball counts as unknown: after a few seconds where a rolling ball went is a guess, and
  // searching from the default places beats walking to a guess.
  double maxBallAge = 5.0;
};

struct CostParams {
  TargetParams targets;
  // s added when fallen: a get-up motion plus standing still to re-stabilise takes several seconds on a
  // NAO; an estimate, to be set from the motion's measured duration.
  double getUpSeconds = 6.0;
  double confidenceFloor = 0.1;        // time is divided by max(localisationConfidence, this)
  double batteryFloor = 0.05;          // energy is divided by max(battery, this)
  double temperatureWeight = 2.0;      // energy factor 1 + temperatureWeight * temperature^2
  double omnidirectionalRadius = 0.5;  // m; closer targets are side-stepped, farther ones walked forward
};

// A role's target: where to stand and which way to face there.
struct RolePose {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  double heading = 0;
};

// The ball brought up to now (rolled on with constant deceleration for `age` seconds, then clamped to the
// field), or nullopt when it is unknown or older than maxBallAge.
std::optional<Eigen::Vector2d> currentBall(const BallView& ball, const FieldGeometry& field = {},
                                           const TargetParams& params = {});

// Role targets (positions in the field frame, heading = the way to face on arrival):
//   goalkeeper: keeperRadius from its goal centre toward the ball (never past the ball), kept inside the
//               goal area and keeperLineMargin in front of the goal line; faces the ball.
//   striker:    kickDistance behind the ball on the line from the opponent goal centre through the ball;
//               faces the opponent goal centre (the kick direction).
//   supporter:  supporterForward toward the opponent goal line and supporterSide toward the touch line with
//               more room, clamped to the field, and at least supporterSeparation from the striker target;
//               faces the ball.
//   defender:   defenderFraction of the way from its goal centre to the ball, moved out along that segment
//               until it is defenderAreaMargin outside the penalty area (to the nearest point outside it
//               when the ball itself is inside); faces the ball.
// Unknown ball: striker and supporter go to their search positions facing the opponent goal; goalkeeper
// and defender take their home positions, which are their targets for a ball on the centre spot.
RolePose rolePose(SoccerRole role, const BallView& ball, const FieldGeometry& field = {},
                  const TargetParams& params = {});
inline Eigen::Vector2d roleTarget(SoccerRole role, const BallView& ball, const FieldGeometry& field = {},
                                  const TargetParams& params = {}) {
  return rolePose(role, ball, field, params).position;
}
// The role's target as an allocation task (radius: reached within this distance).
alloc::Task roleTask(SoccerRole role, const BallView& ball, const FieldGeometry& field = {},
                     const TargetParams& params = {}, double radius = 0.2);

// The costs of `robot` reaching `target` (time, energy, distance; see the top of this file and
// SoccerRoles.cpp for the model).
alloc::Costs poseCosts(const RobotCondition& robot, const RolePose& target, const CostParams& params = {});
// poseCosts to rolePose(role, ...).
alloc::Costs roleCosts(SoccerRole role, const RobotCondition& robot, const BallView& ball,
                       const FieldGeometry& field = {}, const CostParams& params = {});

// Each role's default nature: a 3 x 3 pairwise comparison matrix over (time, energy, distance), reciprocal,
// CR <= 0.1 (the judgements are documented in SoccerRoles.cpp). Feed it to ahp::makeNature.
Eigen::Matrix3d defaultNature(SoccerRole role);
// Its column-mean criteria weights (SPEC.md 7.1), summing to 1.
Eigen::Vector3d defaultCriteriaWeights(SoccerRole role);

// The checks the functions above make, for callers that want to validate configuration early.
void validate(const FieldGeometry& field);
void validate(const TargetParams& params, const FieldGeometry& field);
void validate(const CostParams& params, const FieldGeometry& field);

}  // namespace splkit::roles
