#pragma once

// The other robots on the field: those the cameras saw (vision::RobotPercept, robot frame, placed on the
// field by the robot's pose) and the teammates that reported where they are. Sightings and reports within
// mergeDistance of each other are one robot (position fused by covariance; a teammate's report gives it
// its player number); a robot not seen for seenMaxAge and not reported for reportedMaxAge is forgotten.
// Robots walk, so a track's covariance grows with the time since it was last seen or reported (at
// walkSpeed), both when a newer observation is fused with it and in list(now). Deterministic: tracks keep
// the order they were made in.

#include <array>
#include <cstdint>
#include <vector>

#include "framework/Fields.h"
#include "perception/localisation/Pose2.h"
#include "perception/vision/Percepts.h"
#include "perception/worldmodel/WorldTypes.h"

namespace splkit::worldmodel {

struct ObstacleParameters {
  double mergeDistance = 0.5;  // m: closer than a NAO's width plus the percepts' error is one robot
  double seenMaxAge = 3;       // s
  double reportedMaxAge = 10;  // s: a teammate sends a state about every 7 s
  double maxDistance = 6;      // m: farther sightings are not believed (truth perception's range)
  double minConfidence = 0.3;
  double reportSigma = 0.3;  // m: a teammate's own localisation, as it reports it
  double walkSpeed = 0.3;    // m/s: a NAO walks about 0.25 m/s (the kinematic body's limit)
  int maxTracks = 32;        // the oldest goes when more are needed

  template <class V>
  void visit(V&& v) const {
    v("merge_distance", mergeDistance, within(0.0, 5.0, "m, sightings and reports closer are one robot"));
    v("seen_max_age", seenMaxAge, within(0.0, 600.0, "s a robot no longer seen is kept"));
    v("reported_max_age", reportedMaxAge, within(0.0, 600.0, "s a teammate's report is kept"));
    v("max_distance", maxDistance, within(0.1, 50.0, "m, farther sightings are refused"));
    v("min_confidence", minConfidence, within(0.0, 1.0, "sightings below it are refused"));
    v("report_sigma", reportSigma, within(0.001, 10.0, "m, the error of a teammate's reported position"));
    v("walk_speed", walkSpeed, within(0.0, 10.0, "m/s at which a track's uncertainty grows"));
    v("max_tracks", maxTracks, within(1, 1000, "robots kept at most"));
  }
};

class ObstacleModel {
 public:
  // Throws std::invalid_argument naming a parameter outside its range.
  explicit ObstacleModel(const ObstacleParameters& parameters);

  // A robot the cameras saw at `now` (s). ownColours: the own team's field player and goalkeeper jerseys
  // (Unknown when not known: the team is then unknown too). False (and counted) when refused: non-finite,
  // a covariance that is not SPD, too far, too unsure, or a non-finite pose.
  bool seen(const vision::RobotPercept& percept, const localisation::Pose2& robotOnField,
            const std::array<vision::JerseyColour, 2>& ownColours, double now);
  // An obstacle already on the field (another model's list), seen at `time`.
  bool add(const Obstacle& obstacle, double time);
  // A teammate's report of where it stands, made at `time`.
  bool reported(int player, const Eigen::Vector2d& onField, double time);
  // The robots known at `now`, with their ages and grown covariances.
  ObstacleList list(double now) const;
  void clear() { tracks_.clear(); }

  std::uint64_t rejected() const { return rejected_; }

 private:
  struct Track {
    Obstacle obstacle;
    double time = 0;  // of the newest observation
    double lastSeen = -1e9, lastReported = -1e9;
  };

  void integrate(const Obstacle& obstacle, double time, bool report);
  bool alive(const Track& t, double now) const;
  Track* match(const Obstacle& obstacle);

  ObstacleParameters parameters_;
  std::vector<Track> tracks_;
  std::uint64_t rejected_ = 0;
};

}  // namespace splkit::worldmodel
