#pragma once

// How well a pose explains one frame's observations, and the same measurements linearised for the
// Kalman filter. Each observation is compared with the landmarks of its kind as seen from the pose:
//   lines: (signed distance of the line from the robot, angle of its normal), either way round, and only
//          where the observed segment overlaps the field line (loosely);
//   L/T junctions: the point and the direction (wrapped); X junctions: the point;
//   the centre circle: its centre, and the direction of the halfway line through it when seen (mod pi);
//   penalty marks and goal posts: the point.
// Each observation takes the best landmark inside the gate (smallest Mahalanobis distance), and its log
// likelihood is log(exp(-m^2/2) + exp(floor)), or the floor when none is inside: a robust mixture, so one
// false percept costs every particle the same bounded amount instead of killing the right one. It is
// scaled by the observation's confidence.

#include <Eigen/Core>
#include <cstdint>
#include <span>
#include <vector>

#include "framework/Fields.h"
#include "perception/localisation/FieldLandmarks.h"
#include "perception/localisation/LinearMeasurement.h"
#include "perception/localisation/Observations.h"
#include "perception/localisation/Pose2.h"

namespace splkit::localisation {

struct MeasurementParameters {
  double lineSigma = 0.08;       // m, a line's distance
  double lineAngleSigma = 0.08;  // rad, a line's angle
  double pointSigma = 0.05;      // m, added to every point's covariance (the field's paint, the kinematics)
  double sigmaPerMetre = 0.03;   // m per m of distance, added to every observation
  double directionSigma = 0.15;  // rad, an L/T's direction or the circle's line
  double gateChi2 = 9.21;        // for two degrees of freedom (99 %); scaled by dof / 2 for others
  double outlierFloor = -4;      // log likelihood of an observation no landmark explains
  double lineOverlap = 0.5;      // m a seen segment may reach past the end of its field line

  template <class V>
  void visit(V&& v) const {
    v("line_sigma", lineSigma, within(1e-3, 2.0, "m; a line's distance noise"));
    v("line_angle_sigma", lineAngleSigma, within(1e-3, 1.5, "rad; a line's angle noise"));
    v("point_sigma", pointSigma, within(0.0, 2.0, "m; added to every point percept's covariance"));
    v("sigma_per_metre", sigmaPerMetre, within(0.0, 1.0, "m/m; noise growing with distance"));
    v("direction_sigma", directionSigma, within(1e-3, 3.0, "rad; an L/T's or the circle line's direction"));
    v("gate_chi2", gateChi2, within(0.1, 100.0, "squared Mahalanobis gate for two degrees of freedom"));
    v("outlier_floor", outlierFloor, within(-50.0, 0.0, "log likelihood of an unexplained observation"));
    v("line_overlap", lineOverlap, within(0.0, 5.0, "m; how far a seen line may reach past its field line"));
  }
};

// The landmark an observation was matched with: an index into FieldLandmarks' list of its kind (lines,
// intersections, penaltyMarks, goalPosts; 0 for the circle), or -1 when none is inside the gate.
struct Association {
  int landmark = -1;
  double mahalanobis2 = 0;
};

class MeasurementModel {
 public:
  // Throws std::invalid_argument on parameters out of range (a setup error, not a hot path).
  MeasurementModel(const FieldLandmarks& landmarks, const MeasurementParameters& params);

  double logLikelihood(const Pose2& pose, const ObservationSet& set) const;
  // One log likelihood per particle into out (the first min(particles, out) are filled). Allocates only
  // once per call, none per particle.
  void logLikelihoods(std::span<const Particle> particles, const ObservationSet& set,
                      std::span<double> out) const;
  Association associate(const Pose2& pose, const Observation& o) const;
  // One measurement per observation associated inside the gate, which is widened by the pose covariance
  // (H P H^T + R). Lines: (signed distance, angle); points: 2D, plus a row for a direction.
  std::vector<LinearMeasurement> linearise(const Pose2& pose, const Eigen::Matrix3d& poseCovariance,
                                           const ObservationSet& set) const;

  const MeasurementParameters& parameters() const { return params_; }

  // Per observation, what does not depend on the pose (public for the implementation's helpers only).
  struct Prepared;

 private:
  struct LineLandmark {
    Eigen::Vector2d from, along, normal;
    double offset = 0, length = 0;  // normal . p = offset on the line
  };
  struct PointLandmark {
    Eigen::Vector2d point;
    double direction = 0;
    bool modPi = false;  // the direction is a line's (the circle's halfway line)
    int index = 0;       // in FieldLandmarks' list of its kind
  };
  struct Best {
    int landmark = -1;
    double m2 = 0;
  };

  std::span<const PointLandmark> pointsFor(const Observation& o) const;
  void prepare(const ObservationSet& set, std::vector<Prepared>& out) const;
  Best bestLine(const Pose2& pose, double c, double s, const Prepared& p) const;
  Best bestPoint(const Pose2& pose, double c, double s, const Prepared& p) const;
  Best best(const Pose2& pose, double c, double s, const Prepared& p) const;
  double observationLogLikelihood(const Best& b, const Prepared& p) const;
  bool overlaps(const LineLandmark& l, const Pose2& pose, double c, double s, const Prepared& p) const;
  bool linearLine(const Pose2& pose, const Eigen::Matrix3d& poseCovariance, const Prepared& p,
                  LinearMeasurement& out) const;
  bool linearPoint(const Pose2& pose, const Eigen::Matrix3d& poseCovariance, const Prepared& p,
                   LinearMeasurement& out) const;

  MeasurementParameters params_;
  std::vector<LineLandmark> lines_;
  std::vector<PointLandmark> junctions_[3];  // by IntersectionType
  std::vector<PointLandmark> circle_, marks_, posts_;
};

}  // namespace splkit::localisation
