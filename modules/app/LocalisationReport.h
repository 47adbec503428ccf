#pragma once

// What a simulated run records of each robot's localisation and world model against the ground truth:
// every new localisation.pose, world.ball and world.team_ball is compared with the truth at the
// estimate's time, in the robot's own team frame (SimRunner flips the simulator's world frame). It becomes
// the "localisation" section of the robot's summary and, with an output folder, localisation.png.
//
// The figures (docs/benchmarks.md#localisation):
// - pose_rmse_m, heading_rmse_deg: root mean square over the valid estimates;
// - share_particles, share_kalman, share_invalid: the share of estimates (they come at the perception
//   thread's steady rate, so of time) in each filter mode, and without a pose;
// - recovery after a kidnap (and, apart, after a return from a penalty): the time from the event to the
//   start of the first stretch of at least kRecoveryHoldS in which every estimate is within
//   kRecoveryMetres and kRecoveryDegrees of the truth, looked for until the robot's next event;
// - mirrored_s: the time the estimate was nearer the mirrored truth (-x, -y, theta + pi) than the truth,
//   by poseDistance (the field's point symmetry makes the two look alike);
// - checkpoints: the estimate judged at given moments (a game's SET + 5 s, a return + 5 s);
// - ball_error_m (own ball, robot frame, while known; also for a true distance of 1-4 m) and
//   team_ball_error_m (field frame, while known).

#include <Eigen/Core>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "field/FieldDescription.h"
#include "perception/localisation/PoseEstimate.h"
#include "perception/worldmodel/WorldTypes.h"

namespace splkit {

class LocalisationReport {
 public:
  // The plan's rule for "recovered" (plan22.md WP6): under 0.3 m and 15 degrees, held for 1 s.
  static constexpr double kRecoveryMetres = 0.3, kRecoveryDegrees = 15.0, kRecoveryHoldS = 1.0;
  // How much a radian of heading counts against a metre of position when comparing an estimate with the
  // truth and its mirror: half a metre, so a heading off by pi outweighs a position off by 1.5 m.
  static constexpr double kMetresPerRadian = 0.5;

  // t in s of the run; truth (x, y, theta) in the robot's team frame.
  void sample(int robot, double t, const Eigen::Vector3d& truthTeamFrame, const localisation::PoseEstimate&);
  // The own ball: truth in the robot frame and on the field (team frame).
  void ball(int robot, double t, const Eigen::Vector2d& truthInRobot, const Eigen::Vector2d& truthOnField,
            const worldmodel::BallEstimate&);
  void teamBall(int robot, double t, const Eigen::Vector2d& truthOnField,
                const worldmodel::TeamBallEstimate&);
  // Both at once (the plan's form).
  void ball(int robot, double t, const Eigen::Vector2d& truthInRobot, const Eigen::Vector2d& truthOnField,
            const worldmodel::BallEstimate&, const worldmodel::TeamBallEstimate&);
  void kidnapped(int robot, double t);
  void returned(int robot, double t);
  // The estimate is judged at the first sample at or after t (the summary's "checkpoints").
  void checkpoint(int robot, double t, const std::string& label);

  // Whether any estimate of the robot was compared (kidnaps and checkpoints alone do not count).
  bool seen(int robot) const;
  // Empty (null) when nothing of the robot was seen.
  nlohmann::json summary(int robot) const;
  // localisation.png: the field with each robot's true path (black) and estimated path (colour), under
  // it position and heading error over time and the filter mode, markers at kidnaps and returns. Robots
  // with no samples are left out; nothing is written (and nothing returned) when none has any.
  std::vector<std::string> writePictures(const std::filesystem::path& folder, const FieldDescription& field,
                                         const std::vector<int>& robots) const;

  // The distance poseDistance compares: position error plus kMetresPerRadian per radian of heading.
  static double poseDistance(const Eigen::Vector3d& a, const Eigen::Vector3d& b);

 private:
  struct PoseSample {
    double t = 0;
    Eigen::Vector3d truth = Eigen::Vector3d::Zero(), estimate = Eigen::Vector3d::Zero();
    bool valid = false;
    localisation::FilterMode mode = localisation::FilterMode::Particles;
    double positionError = 0, headingError = 0;  // m, rad (absolute)
    bool mirrored = false;
  };
  struct Event {
    double t = 0;
    bool kidnap = true;  // false: returned from a penalty
  };
  struct BallSample {
    double t = 0, error = 0, trueDistance = 0;
  };
  struct Checkpoint {
    double t = 0;
    std::string label;
  };
  struct Trace {
    std::vector<PoseSample> poses;
    std::vector<Event> events;
    std::vector<Checkpoint> checkpoints;
    std::vector<BallSample> balls, teamBalls;
    std::size_t ballSamples = 0, teamBallSamples = 0;  // known or not
    localisation::PoseEstimate last;                   // its counters: what the filter did
  };
  // Seconds from events[i] to recovery; nullopt when it never recovered before the next event.
  std::optional<double> recoveryAfter(const Trace&, std::size_t event) const;
  nlohmann::json recoveries(const Trace&, bool kidnaps) const;
  nlohmann::json checkpoints(const Trace&) const;

  std::map<int, Trace> robots_;  // by robot index
};

}  // namespace splkit
