#pragma once

// The team's ball: the robot's own ball fused with the balls its teammates last reported. Each report
// weighs its sender's pose confidence times exp(-ln 2 * age / half-life), the own ball ownWeight times
// more; reports older than maxAge, from fallen robots (their pose is in doubt) or non-finite are left out.
// The consensus is the weighted median (per axis): a report farther than outlierDistance from it is an
// outlier, and the team ball is the weighted mean of the rest.
//
// The team message carries no ball velocity, and a robot sends about one state every 7 s (1200 packets
// per game among 7 robots), so teammates' balls are seconds old. With a moving ball the team ball rests on
// the own ball (fresh, and weighted up): its velocity is the own ball's while the own ball is among the
// inliers, and zero otherwise. Carrying velocity would need a new wire version.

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
  // Only the own ball has one: the message has no velocity field.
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

  template <class V>
  void visit(V&& v) const {
    v("max_age", maxAge, within(0.0, 600.0, "s, older ball reports are ignored"));
    v("outlier_distance", outlierDistance,
      within(0.01, 20.0, "m from the consensus beyond which a ball is an outlier"));
    v("own_weight", ownWeight, within(0.0, 100.0, "the own ball's weight relative to a teammate's"));
    v("age_half_life", ageHalfLife, within(0.01, 600.0, "s of age that halve a report's weight"));
  }
};

// Deterministic: the result does not depend on the order of `teammates`. Unknown when nothing is left.
TeamBallEstimate fuseTeamBall(std::span<const TeammateBall> teammates, const std::optional<TeammateBall>& own,
                              const TeamBallParameters& parameters);

}  // namespace splkit::worldmodel
