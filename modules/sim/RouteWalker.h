#pragma once

// A robot walked along seeded random waypoints on the field, for measuring localisation (bench
// localisation, config/scenarios/localisation.yaml): the route is steered by the simulator's ground truth
// (sim.truth), never by the robot's own estimate, so it does not depend on what is measured. Writes
// motion.request walk velocities while the game is PLAYING (or there is no GameController) and the robot
// is not penalised; otherwise, and for players not listed, it asks to stand. It steers around the other
// robots (sim.robots) as RouteWalk says. Simulator only.

#include <cmath>
#include <cstdint>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "field/FieldDescription.h"
#include "framework/Module.h"
#include "framework/Random.h"
#include "modules/motion/MotionKeys.h"
#include "modules/sim/SimBody.h"
#include "modules/sim/SimKeys.h"
#include "modules/teamcomm/TeamCommKeys.h"
#include "motion/MotionRequest.h"
#include "teamcomm/GameControlData.h"

namespace splkit {

// The route itself, pure: waypoints drawn uniformly on the field inside `margin` of the outer lines, each
// at least kMinimumLeg from the last, and the walk velocity that heads for the current one.
//
// The driver gives way to other robots, as a person steering it with a joystick would: what the bench
// measures is localisation, and blind routes through six walking robots end in collisions and falls
// (docs/benchmarks.md#localisation). Obstacle avoidance by the robot itself is the planner's (issue 24).
// Within kInfluence of another robot the heading bends away from it and to its right (two robots meeting
// head on both pass on the right), the forward speed falls to nothing as one comes within kContact in
// front, a waypoint another robot stands on is given up, and so is one not approached by kProgress in
// kPatience.
class RouteWalk {
 public:
  static constexpr double kArriveRadius = 0.3;  // m: a waypoint this near counts as reached
  static constexpr double kMinimumLeg = 1.0;    // m between consecutive waypoints
  static constexpr double kTurnInPlace = 0.8;   // rad: a bearing beyond this turns before walking
  static constexpr double kMaxTurn = 0.8;       // rad/s
  static constexpr double kTurnGain = 1.5;      // rad/s per rad of bearing
  static constexpr double kInfluence = 1.0;     // m between centres: other robots nearer bend the route
  static constexpr double kContact = 0.4;       // m between centres: no step toward a robot this near
  static constexpr double kOccupied = 0.6;      // m: a waypoint this near another robot is redrawn
  static constexpr double kPatience = 10.0;     // s without kProgress toward a waypoint gives it up
  static constexpr double kProgress = 0.2;      // m

  // Throws std::invalid_argument for a speed outside (0, 1] m/s, a negative margin or a field too
  // small for the margin and a leg.
  RouteWalk(const FieldDescription& field, std::uint64_t seed, double speed, double margin = 0.5);

  // The velocity (vx, vy m/s, vtheta rad/s, robot frame) from `groundPose` (x, y, yaw, field frame)
  // toward the waypoint, around the `others` (robot positions, field frame), at time `now` (s), moving
  // on to the next waypoint first when this one is reached or given up. Zero for a pose that is not
  // finite; others that are not finite are ignored.
  Eigen::Vector3d velocity(const Eigen::Vector3d& groundPose, const std::vector<Eigen::Vector2d>& others = {},
                           double now = 0.0);
  const Eigen::Vector2d& waypoint() const { return waypoint_; }
  int reached() const { return reached_; }
  int givenUp() const { return givenUp_; }

 private:
  Eigen::Vector2d draw(const std::vector<Eigen::Vector2d>& others);
  void next(const std::vector<Eigen::Vector2d>& others, double now);
  bool keepsWaypoint(const Eigen::Vector2d& position, const std::vector<Eigen::Vector2d>& others, double now);
  Eigen::Vector2d heading(const Eigen::Vector2d& position, const std::vector<Eigen::Vector2d>& others) const;

  Random random_;
  double speed_;
  Eigen::Vector2d half_;  // the waypoints' box: |x| <= half_.x(), |y| <= half_.y()
  Eigen::Vector2d waypoint_ = Eigen::Vector2d::Zero();
  int reached_ = 0, givenUp_ = 0;
  double closest_ = INFINITY;  // m: the nearest the robot came to this waypoint
  double since_ = 0.0;         // s: when it last came kProgress nearer
};

class RouteWalker final : public Module {
 public:
  static constexpr const char* kName = "RouteWalker";
  static constexpr const char* kDescription =
      "Walks listed players along seeded random waypoints, steered by the simulator's truth (motion.request)";

  RouteWalker();
  void init() override;
  void cycle() override;

 private:
  bool playing() const;

  Input<SimTruth> truth_{this, keys::simTruth};
  Input<SimRobotsTruth> robots_{this, keys::simRobots, Need::Optional};
  Input<GameControlData> game_{this, keys::gameControllerData, Need::Optional};
  Output<motion::MotionRequest> request_{this, keys::motionRequest};

  Parameter<std::vector<int>> players_{
      this, "players", {1}, "Player numbers that walk the route (others stand)"};
  Parameter<std::uint64_t> seed_{this, "seed", 1, "Route seed (combined with team and player number)"};
  Parameter<double> speed_{this, "speed", 0.2, "Forward speed on the route (m/s)", 0.02, 1.0};
  Parameter<double> margin_{this, "margin", 0.5, "Distance kept from the outer lines (m)", 0.0, 2.0};

  std::uint8_t team_ = 0, player_ = 0;
  bool walks_ = false;
  std::optional<RouteWalk> route_;
};

}  // namespace splkit
