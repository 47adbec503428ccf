#pragma once

// Where the robot looks: the ball while it is seen, the team's ball for a while once it is lost, then the
// field scan; and, while the pose is uncertain, short glances at the nearest landmarks between. Plain Eigen
// in the robot frame (behaviour may not include motion/): the caller turns the command into a head
// request.

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "framework/Fields.h"

namespace splkit::behaviour {

struct HeadPolicyInput {
  double time = 0;  // s, any monotonic clock
  bool ballKnown = false;
  Eigen::Vector2d ballInRobot = Eigen::Vector2d::Zero();
  double ballAge = 0;  // s since the own cameras last saw it
  bool teamBallKnown = false;
  Eigen::Vector2d teamBallInRobot = Eigen::Vector2d::Zero();
  double poseSigma = 0, headingSigma = 0;         // m, rad: the pose estimate's spread
  std::vector<Eigen::Vector2d> landmarksInRobot;  // goal posts, circle centre, marks, corners
  bool upright = true;
};

enum class HeadActivity : std::uint8_t { TrackBall, SearchTeamBall, Scan, Glance };
const char* headActivityName(HeadActivity a);

struct HeadCommand {
  HeadActivity activity = HeadActivity::Scan;
  bool lookAt = false;                               // false: scan
  Eigen::Vector3d target = Eigen::Vector3d::Zero();  // robot frame, m (z above the ground)
};

struct HeadPolicyParameters {
  double lostAfter = 1.5;
  double searchTeamBall = 2.0;
  double uncertainSigma = 0.5;
  double uncertainHeading = 0.35;
  double glanceDuration = 0.6;
  double glanceInterval = 2.0;
  double landmarkRange = 4.0;
  double maxLandmarkBearing = 2.0;
  int glanceLandmarks = 2;
  double ballRadius = 0.05;

  template <class V>
  void visit(V&& v) const {
    v("lost_after", lostAfter, within(0.1, 10.0, "s, ball age after which it counts as lost"));
    v("search_team_ball", searchTeamBall, within(0.0, 20.0, "s, looking at the team ball before scanning"));
    v("uncertain_sigma", uncertainSigma,
      within(0.01, 10.0, "m, pose spread above which landmarks are glanced at"));
    v("uncertain_heading", uncertainHeading, within(0.01, 3.2, "rad, heading spread above which too"));
    v("glance_duration", glanceDuration, within(0.1, 5.0, "s, one glance at a landmark"));
    v("glance_interval", glanceInterval, within(0.0, 30.0, "s, from the end of one glance to the next"));
    v("landmark_range", landmarkRange, within(0.5, 12.0, "m, landmarks further away are not glanced at"));
    v("max_landmark_bearing", maxLandmarkBearing, within(0.1, 3.2, "rad, beyond the head's reach"));
    v("glance_landmarks", glanceLandmarks, within(1, 8, "the nearest this many landmarks take turns"));
    v("ball_radius", ballRadius, within(0.0, 0.2, "m, height of the ball's centre"));
  }
};

class HeadPolicy {
 public:
  // Throws std::invalid_argument for parameters out of range.
  explicit HeadPolicy(const HeadPolicyParameters& parameters);

  // One decision. Non-finite ball, team ball or landmark positions count as not known; a non-finite
  // time keeps the last command. Not upright: the scan (motion ignores the head while the robot falls or
  // gets up), and the policy starts afresh.
  HeadCommand decide(const HeadPolicyInput& in);

 private:
  bool glance(const HeadPolicyInput& in, HeadCommand& out);
  HeadCommand ballOrSearch(const HeadPolicyInput& in);

  HeadPolicyParameters parameters_;
  HeadCommand last_;
  bool started_ = false;
  bool tracking_ = false;
  double lostAt_ = -1e300;       // when the ball was last lost (or the first decision)
  double glanceUntil_ = -1e300;  // the running glance ends then
  double glanceEnded_ = -1e300;  // the last glance ended then
  Eigen::Vector3d glanceTarget_ = Eigen::Vector3d::Zero();
  std::size_t glanceTurn_ = 0;  // which of the nearest landmarks is next
};

}  // namespace splkit::behaviour
