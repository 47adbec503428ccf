#pragma once

// The team's ball: the robot's own ball fused with the balls its teammates last reported. Each report
// weighs its sender's pose confidence times exp(-ln 2 * age / half-life), the own ball ownWeight times
// more; reports older than maxAge, from fallen robots (their pose is in doubt) or non-finite are left out.
// The consensus is the own ball while it is fresh and the robot sure of its pose (seen within ownFirstAge
// at a pose confidence of at least ownFirstConfidence: this robot's eyes know where the ball is now,
// better than any report made before it was kicked), otherwise the weighted median (per axis). A report
// farther than outlierDistance from the consensus is an outlier, and the team ball is the weighted mean of
// the rest, position and velocity.
//
// A robot sends about one state every 7 s (1200 packets per game among 7 robots), so teammates' balls
// are seconds old: the caller rolls each report on from when it was sent, by the velocity it carries and
// the field's rolling deceleration (rollBall), before fusing.

#include <Eigen/Core>
#include <optional>
#include <span>

#include "framework/Fields.h"
#include "perception/worldmodel/WorldTypes.h"

namespace splkit::worldmodel {

struct TeammateBall {
  int player = 0;
  Eigen::Vector2d onField = Eigen::Vector2d::Zero();  // own team's field frame
  double age = 0;                                     // s since the sender saw it, now
  double poseConfidence = 0;                          // the sender's, 0..1
  bool fallen = false;
  Eigen::Vector2d velocityOnField = Eigen::Vector2d::Zero();
};

struct TeamBallParameters {
  // s: older reports are stale. A robot sends about one message per 7 s (the 1200-packet budget of a
  // game shared by 7 robots, FACTS.md), so a shorter age would leave the team ball to the own ball;
  // the age weighting keeps old reports from pulling a moving ball back.
  double maxAge = 8;
  double outlierDistance = 1;  // m from the consensus
  double ownWeight = 2;        // the own ball counts this many times a teammate's
  double ageHalfLife = 1.5;    // s: a report's weight halves with this much age
  // s: an own ball seen this recently is the consensus the reports are judged against. Reports made
  // before a kick agree with each other about a place the ball has left; the own camera does not.
  double ownFirstAge = 0.5;
  double ownFirstConfidence = 0.5;  // a pose this unsure may have the field mirrored: the team decides

  template <class V>
  void visit(V&& v) const {
    v("max_age", maxAge, within(0.0, 600.0, "s, older ball reports are ignored"));
    v("outlier_distance", outlierDistance,
      within(0.01, 20.0, "m from the consensus beyond which a ball is an outlier"));
    v("own_weight", ownWeight, within(0.0, 100.0, "the own ball's weight relative to a teammate's"));
    v("age_half_life", ageHalfLife, within(0.01, 600.0, "s of age that halve a report's weight"));
    v("own_first_age", ownFirstAge,
      within(0.0, 600.0,
             "s: an own ball seen this recently is the consensus (0: the weighted median always)"));
    v("own_first_confidence", ownFirstConfidence,
      within(0.0, 1.0, "the pose confidence an own ball needs to be the consensus"));
  }
};

// Deterministic: the result does not depend on the order of `teammates`. Unknown when nothing is left.
TeamBallEstimate fuseTeamBall(std::span<const TeammateBall> teammates, const std::optional<TeammateBall>& own,
                              const TeamBallParameters& parameters);

}  // namespace splkit::worldmodel
