#pragma once

// What the world model publishes: the robot's own ball ("world.ball"), the team's ball
// ("world.team_ball") and the obstacles ("world.robots_seen" from its own cameras, "world.obstacles" with
// the teammates' reports). Field positions are in the own team's frame. visit() lets memory hash and
// show them.

#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace splkit::worldmodel {

struct BallEstimate {
  bool known = false;  // seen within the lost age
  Eigen::Vector2d positionInRobot = Eigen::Vector2d::Zero(), velocityInRobot = Eigen::Vector2d::Zero();
  Eigen::Vector2d positionOnField = Eigen::Vector2d::Zero(), velocityOnField = Eigen::Vector2d::Zero();
  Eigen::Matrix2d positionCovariance = Eigen::Matrix2d::Identity();  // robot frame, m^2
  double age = 0;                                                    // s since it was last seen
  bool moving = false;
  // s the ball has lain within the filter's restRadius of where it came to rest, by the own sightings
  // (0 once it rolled away; a rolling ball's is under restRadius / speed): what teammates reported since
  // then shows the ball where it is now, what they reported before may not.
  double restingFor = 0;
  std::int64_t time = 0;       // ns, run clock
  std::uint64_t rejected = 0;  // percepts refused (non-finite, absurd, outside the gate)

  template <class V>
  void visit(V&& v) const {
    v("known", known), v("positionInRobot", positionInRobot), v("velocityInRobot", velocityInRobot);
    v("positionOnField", positionOnField), v("velocityOnField", velocityOnField);
    v("positionCovariance", positionCovariance), v("age", age), v("moving", moving),
        v("restingFor", restingFor);
    v("time", time);
    v("rejected", rejected);
  }
};

struct TeamBallEstimate {
  bool known = false;
  Eigen::Vector2d position = Eigen::Vector2d::Zero(), velocity = Eigen::Vector2d::Zero();  // field
  double age = 0;             // s, of the newest contribution
  double oldestAge = 0;       // s, of the oldest contribution
  int contributors = 0;       // robots whose ball was used (the robot itself included)
  std::vector<int> outliers;  // players whose ball disagreed with the consensus
  // The teammates' consensus without this robot's own ball, of what they reported since the own ball came
  // to rest (TeamModel): the evidence localisation weighs against its own view when the field's symmetry
  // is in doubt (the fused ball above leans on the own ball).
  bool othersKnown = false;
  Eigen::Vector2d othersPosition = Eigen::Vector2d::Zero();
  int othersContributors = 0;
  double othersAge = 0;        // s, of their newest report
  double othersOldestAge = 0;  // s, of their oldest report used

  template <class V>
  void visit(V&& v) const {
    v("known", known), v("position", position), v("velocity", velocity), v("age", age),
        v("oldestAge", oldestAge);
    v("contributors", contributors), v("outliers", outliers), v("othersKnown", othersKnown);
    v("othersPosition", othersPosition), v("othersContributors", othersContributors);
    v("othersAge", othersAge), v("othersOldestAge", othersOldestAge);
  }
};

struct Obstacle {
  Eigen::Vector2d positionOnField = Eigen::Vector2d::Zero();
  Eigen::Matrix2d covariance = Eigen::Matrix2d::Identity();
  int team = -1;   // -1 unknown, 0 own, 1 opponent
  int player = 0;  // 0 unknown
  double age = 0;  // s since last seen or reported

  template <class V>
  void visit(V&& v) const {
    v("positionOnField", positionOnField), v("covariance", covariance), v("team", team);
    v("player", player), v("age", age);
  }
};

struct ObstacleList {
  std::vector<Obstacle> obstacles;

  template <class V>
  void visit(V&& v) const {
    v("obstacles", obstacles);
  }
};

}  // namespace splkit::worldmodel
