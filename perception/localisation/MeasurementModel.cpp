#include "perception/localisation/MeasurementModel.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace splkit::localisation {

namespace {

constexpr double kMeasurementPi = 3.14159265358979323846;

const MeasurementParameters& checkedMeasurementParameters(const MeasurementParameters& params) {
  if (const std::string problem = outOfRange(params); !problem.empty())
    throw std::invalid_argument("MeasurementParameters: " + problem);
  return params;
}

// A line's direction is only known modulo pi: the residual is taken into (-pi/2, pi/2].
double wrapMeasurementHalfTurn(double a) {
  return a - kMeasurementPi * std::round(a / kMeasurementPi);
}

// wrapAngle for the sums of a few wrapped angles the model forms, without fmod's cost.
double wrapSmallAngle(double a) {
  if (!std::isfinite(a)) return a;
  while (a > kMeasurementPi)
    a -= 2 * kMeasurementPi;
  while (a <= -kMeasurementPi)
    a += 2 * kMeasurementPi;
  return a;
}

}  // namespace

struct MeasurementModel::Prepared {
  ObservationKind kind = ObservationKind::Line;
  Eigen::Vector2d z = Eigen::Vector2d::Zero(), b = Eigen::Vector2d::Zero();
  // Lines: the observed line as normal . p = offset (robot frame), and the cosine of the widest angle
  // residual the gate lets through (0 when any angle may pass).
  Eigen::Vector2d normal = Eigen::Vector2d::Zero();
  double offset = 0, cosAngleGate = 0;
  // Noise in measurement space: lines (distance, angle), points (x, y) and the direction's variance.
  Eigen::Matrix2d noise = Eigen::Matrix2d::Identity(), information = Eigen::Matrix2d::Identity();
  double directionVariance = 1;
  bool hasDirection = false;
  double direction = 0;
  double radius2 = 0;  // points: field-frame squared distance beyond which the gate cannot pass
  double gate = 0, weight = 1;
  std::span<const PointLandmark> landmarks;
};

MeasurementModel::MeasurementModel(const FieldLandmarks& landmarks, const MeasurementParameters& params)
    : params_(checkedMeasurementParameters(params)) {
  for (const FieldLine& l : landmarks.lines) {
    LineLandmark m;
    m.from = l.from;
    m.length = (l.to - l.from).norm();
    m.along = (l.to - l.from) / m.length;
    m.normal = Eigen::Vector2d(-m.along.y(), m.along.x());
    m.offset = m.normal.dot(l.from);
    lines_.push_back(m);
  }
  for (std::size_t i = 0; i < landmarks.intersections.size(); ++i) {
    const FieldIntersection& x = landmarks.intersections[i];
    junctions_[static_cast<std::size_t>(x.type)].push_back(
        {x.point, x.direction, false, static_cast<int>(i)});
  }
  // The halfway line runs along y through the circle's centre.
  circle_.push_back({landmarks.circleCentre, kMeasurementPi / 2, true, 0});
  for (std::size_t i = 0; i < landmarks.penaltyMarks.size(); ++i)
    marks_.push_back({landmarks.penaltyMarks[i], 0, false, static_cast<int>(i)});
  for (std::size_t i = 0; i < landmarks.goalPosts.size(); ++i)
    posts_.push_back({landmarks.goalPosts[i], 0, false, static_cast<int>(i)});
}

std::span<const MeasurementModel::PointLandmark> MeasurementModel::pointsFor(const Observation& o) const {
  switch (o.kind) {
    case ObservationKind::Intersection:
      return junctions_[std::min<std::size_t>(static_cast<std::size_t>(o.type), 2)];
    case ObservationKind::CentreCircle:
      return circle_;
    case ObservationKind::PenaltyMark:
      return marks_;
    case ObservationKind::GoalPost:
      return posts_;
    case ObservationKind::Line:
      break;
  }
  return {};
}

void MeasurementModel::prepare(const ObservationSet& set, std::vector<Prepared>& out) const {
  out.clear();
  out.reserve(set.items.size());
  const double perMetre2 = params_.sigmaPerMetre * params_.sigmaPerMetre;
  for (const Observation& o : set.items) {
    Prepared p;
    p.kind = o.kind;
    p.z = o.a;
    p.b = o.b;
    p.weight = o.confidence;
    p.directionVariance = params_.directionSigma * params_.directionSigma;
    if (o.kind == ObservationKind::Line) {
      const Eigen::Vector2d d = o.b - o.a;
      if (!(d.norm() > 0)) continue;  // observationsFrom never gives one; a hand-made set might
      const Eigen::Vector2d u = d.normalized();
      p.normal = Eigen::Vector2d(-u.y(), u.x());
      p.offset = p.normal.dot(o.a);
      const double distance = ((o.a + o.b) / 2).norm();
      p.noise = Eigen::Vector2d(params_.lineSigma * params_.lineSigma + perMetre2 * distance * distance,
                                params_.lineAngleSigma * params_.lineAngleSigma)
                    .asDiagonal();
      p.gate = params_.gateChi2;
      const double widest = std::sqrt(p.gate * p.noise(1, 1));
      p.cosAngleGate = widest >= kMeasurementPi / 2 ? 0.0 : std::cos(widest);
    } else {
      const double distance = o.a.norm();
      const double extra = params_.pointSigma * params_.pointSigma + perMetre2 * distance * distance;
      p.noise = o.covariance + extra * Eigen::Matrix2d::Identity();
      p.hasDirection = o.hasDirection;
      p.direction = o.direction;
      p.gate = params_.gateChi2 * (p.hasDirection ? 1.5 : 1.0);
      const double trace = p.noise.trace(), det = p.noise.determinant();
      const double largest = trace / 2 + std::sqrt(std::max(0.0, trace * trace / 4 - det));
      p.radius2 = p.gate * largest;
      p.landmarks = pointsFor(o);
    }
    p.information = p.noise.inverse();
    if (!p.information.allFinite() || !(p.weight >= 0)) continue;
    out.push_back(p);
  }
}

bool MeasurementModel::overlaps(const LineLandmark& l, const Pose2& pose, double c, double s,
                                const Prepared& p) const {
  const auto along = [&](const Eigen::Vector2d& r) {
    const Eigen::Vector2d f(pose.x + c * r.x() - s * r.y(), pose.y + s * r.x() + c * r.y());
    return l.along.dot(f - l.from);
  };
  const double ta = along(p.z), tb = along(p.b);
  return std::max(ta, tb) >= -params_.lineOverlap && std::min(ta, tb) <= l.length + params_.lineOverlap;
}

MeasurementModel::Best MeasurementModel::bestLine(const Pose2& pose, double c, double s,
                                                  const Prepared& p) const {
  Best best;
  // The observed normal carried into the field frame, compared with each field line's normal.
  const Eigen::Vector2d n(c * p.normal.x() - s * p.normal.y(), s * p.normal.x() + c * p.normal.y());
  for (std::size_t i = 0; i < lines_.size(); ++i) {
    const LineLandmark& l = lines_[i];
    const double dot = n.dot(l.normal);
    if (std::abs(dot) < p.cosAngleGate) continue;
    // Either way round: the field line's normal flipped when it points away from the observed one.
    const double sign = dot >= 0 ? 1.0 : -1.0;
    const double predicted = sign * (l.offset - l.normal.x() * pose.x - l.normal.y() * pose.y);
    const double ed = p.offset - predicted;
    const double m2Distance = ed * ed * p.information(0, 0);
    if (m2Distance > p.gate) continue;  // before the angle's atan2: most parallel lines fail here
    const double cross = sign * (l.normal.x() * n.y() - l.normal.y() * n.x());
    const double ea = std::atan2(cross, std::abs(dot));
    const double m2 = m2Distance + ea * ea * p.information(1, 1);
    if (m2 > p.gate || (best.landmark >= 0 && m2 >= best.m2)) continue;
    if (!overlaps(l, pose, c, s, p)) continue;
    best = {static_cast<int>(i), m2};
  }
  return best;
}

MeasurementModel::Best MeasurementModel::bestPoint(const Pose2& pose, double c, double s,
                                                   const Prepared& p) const {
  Best best;
  const Eigen::Vector2d q(pose.x + c * p.z.x() - s * p.z.y(), pose.y + s * p.z.x() + c * p.z.y());
  for (const PointLandmark& l : p.landmarks) {
    const Eigen::Vector2d e = q - l.point;
    if (e.squaredNorm() > p.radius2) continue;  // no residual this large passes the gate
    const Eigen::Vector2d r(c * e.x() + s * e.y(), -s * e.x() + c * e.y());  // robot frame
    double m2 = r.dot(p.information * r);
    if (p.hasDirection) {
      const double raw = p.direction + pose.theta - l.direction;
      const double ed = l.modPi ? wrapMeasurementHalfTurn(raw) : wrapSmallAngle(raw);
      m2 += ed * ed / p.directionVariance;
    }
    if (m2 > p.gate || (best.landmark >= 0 && m2 >= best.m2)) continue;
    best = {l.index, m2};
  }
  return best;
}

MeasurementModel::Best MeasurementModel::best(const Pose2& pose, double c, double s,
                                              const Prepared& p) const {
  return p.kind == ObservationKind::Line ? bestLine(pose, c, s, p) : bestPoint(pose, c, s, p);
}

double MeasurementModel::observationLogLikelihood(const Best& b, const Prepared& p) const {
  const double floor = params_.outlierFloor;
  if (b.landmark < 0) return p.weight * floor;
  // log(exp(-m2/2) + exp(floor)), computed without overflow.
  const double matched = -0.5 * b.m2;
  const double hi = std::max(matched, floor), lo = std::min(matched, floor);
  return p.weight * (hi + std::log1p(std::exp(lo - hi)));
}

double MeasurementModel::logLikelihood(const Pose2& pose, const ObservationSet& set) const {
  double out = 0;
  const Particle particle{pose, 1};
  logLikelihoods(std::span<const Particle>(&particle, 1), set, std::span<double>(&out, 1));
  return out;
}

void MeasurementModel::logLikelihoods(std::span<const Particle> particles, const ObservationSet& set,
                                      std::span<double> out) const {
  std::vector<Prepared> prepared;
  prepare(set, prepared);
  const std::size_t n = std::min(particles.size(), out.size());
  for (std::size_t i = 0; i < n; ++i) {
    const Pose2& pose = particles[i].pose;
    const double c = std::cos(pose.theta), s = std::sin(pose.theta);
    double sum = 0;
    for (const Prepared& p : prepared)
      sum += observationLogLikelihood(best(pose, c, s, p), p);
    out[i] = sum;
  }
}

Association MeasurementModel::associate(const Pose2& pose, const Observation& o) const {
  ObservationSet one;
  one.items.push_back(o);
  std::vector<Prepared> prepared;
  prepare(one, prepared);
  if (prepared.empty()) return {};
  const Best b = best(pose, std::cos(pose.theta), std::sin(pose.theta), prepared.front());
  return b.landmark < 0 ? Association{} : Association{b.landmark, b.m2};
}

// The Kalman filter's view: the landmark with the smallest r^T (H P H^T + R)^-1 r inside the gate.
bool MeasurementModel::linearLine(const Pose2& pose, const Eigen::Matrix3d& poseCovariance, const Prepared& p,
                                  LinearMeasurement& out) const {
  const double c = std::cos(pose.theta), s = std::sin(pose.theta);
  const Eigen::Vector2d n(c * p.normal.x() - s * p.normal.y(), s * p.normal.x() + c * p.normal.y());
  double bestM2 = p.gate;
  bool found = false;
  for (const LineLandmark& l : lines_) {
    const double dot = n.dot(l.normal), sign = dot >= 0 ? 1.0 : -1.0;
    // h = (sign (offset - normal . t), angle(sign normal) - theta)
    Eigen::Vector2d r(p.offset - sign * (l.offset - l.normal.x() * pose.x - l.normal.y() * pose.y),
                      std::atan2(sign * (l.normal.x() * n.y() - l.normal.y() * n.x()), std::abs(dot)));
    Eigen::Matrix<double, 2, 3> h;
    h << -sign * l.normal.x(), -sign * l.normal.y(), 0, 0, 0, -1;
    const Eigen::Matrix2d innovation = h * poseCovariance * h.transpose() + p.noise;
    const double m2 = r.dot(innovation.inverse() * r);
    if (!(m2 <= bestM2) || !overlaps(l, pose, c, s, p)) continue;
    bestM2 = m2;
    found = true;
    out.residual = r;
    out.jacobian = h;
    out.noise = p.noise;
  }
  return found;
}

bool MeasurementModel::linearPoint(const Pose2& pose, const Eigen::Matrix3d& poseCovariance,
                                   const Prepared& p, LinearMeasurement& out) const {
  const double c = std::cos(pose.theta), s = std::sin(pose.theta);
  const int rows = p.hasDirection ? 3 : 2;
  Eigen::Matrix3d noise = Eigen::Matrix3d::Zero();
  noise.topLeftCorner<2, 2>() = p.noise;
  noise(2, 2) = p.directionVariance;
  double bestM2 = p.gate;
  bool found = false;
  for (const PointLandmark& l : p.landmarks) {
    const Eigen::Vector2d d = l.point - Eigen::Vector2d(pose.x, pose.y);
    const Eigen::Vector2d predicted(c * d.x() + s * d.y(), -s * d.x() + c * d.y());  // R^T (L - t)
    Eigen::Vector3d r = Eigen::Vector3d::Zero();
    r.head<2>() = p.z - predicted;
    Eigen::Matrix3d h = Eigen::Matrix3d::Zero();
    h.row(0) << -c, -s, predicted.y();
    h.row(1) << s, -c, -predicted.x();
    if (p.hasDirection) {
      const double raw = p.direction - (l.direction - pose.theta);
      r(2) = l.modPi ? wrapMeasurementHalfTurn(raw) : wrapAngle(raw);
      h.row(2) << 0, 0, -1;
    }
    const Eigen::MatrixXd hr = h.topRows(rows);
    const Eigen::MatrixXd innovation = hr * poseCovariance * hr.transpose() + noise.topLeftCorner(rows, rows);
    const Eigen::VectorXd rr = r.head(rows);
    const double m2 = rr.dot(innovation.inverse() * rr);
    if (!(m2 <= bestM2)) continue;
    bestM2 = m2;
    found = true;
    out.residual = rr;
    out.jacobian = hr;
    out.noise = noise.topLeftCorner(rows, rows);
  }
  return found;
}

std::vector<LinearMeasurement> MeasurementModel::linearise(const Pose2& pose,
                                                           const Eigen::Matrix3d& poseCovariance,
                                                           const ObservationSet& set) const {
  std::vector<LinearMeasurement> out;
  if (!pose.finite() || !poseCovariance.allFinite()) return out;
  std::vector<Prepared> prepared;
  prepare(set, prepared);
  for (const Prepared& p : prepared) {
    LinearMeasurement m;
    const bool found = p.kind == ObservationKind::Line ? linearLine(pose, poseCovariance, p, m)
                                                       : linearPoint(pose, poseCovariance, p, m);
    if (found) out.push_back(std::move(m));
  }
  return out;
}

}  // namespace splkit::localisation
