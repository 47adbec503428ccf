#include "motion/kinematics/LegKinematics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>

namespace splkit::motion {

namespace {

using Angles = std::array<double, 6>;
constexpr double kLegReachTolerance = 1e-6;  // m and rad
constexpr double kInf = std::numeric_limits<double>::infinity();

Eigen::Matrix3d rotX(double a) {
  const double c = std::cos(a), s = std::sin(a);
  Eigen::Matrix3d r;
  r << 1, 0, 0, 0, c, -s, 0, s, c;
  return r;
}

Eigen::Matrix3d rotY(double a) {
  const double c = std::cos(a), s = std::sin(a);
  Eigen::Matrix3d r;
  r << c, 0, s, 0, 1, 0, -s, 0, c;
  return r;
}

double wrap(double a) {
  if (a > std::numbers::pi) return a - 2.0 * std::numbers::pi;
  if (a < -std::numbers::pi) return a + 2.0 * std::numbers::pi;
  return a;
}

// Geodesic angle between two orientations; atan2 of both parts keeps it precise near zero, where acos
// of the trace alone would lose half the digits.
double rotationAngle(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  const Eigen::Matrix3d e = a.transpose() * b;
  const double s = 0.5 * std::hypot(e(2, 1) - e(1, 2), e(0, 2) - e(2, 0), e(1, 0) - e(0, 1));
  const double c = 0.5 * (e.trace() - 1.0);
  const double angle = std::atan2(s, c);
  return std::isfinite(angle) ? angle : std::numbers::pi;
}

// Knee angle (>= 0) that puts hip and ankle `dist` apart; the stretched or fully folded leg when no angle
// does. Written through the half angle so a nearly stretched knee keeps its precision.
double kneeFor(double dist, double thigh, double tibia) {
  const double full = thigh + tibia;
  const double half = (full - dist) * (full + dist) / (4.0 * thigh * tibia);  // (1 - cos knee) / 2
  const double h = std::isfinite(half) ? std::clamp(half, 0.0, 1.0) : (dist > full ? 0.0 : 1.0);
  return 2.0 * std::asin(std::sqrt(h));
}

double violation(const BodyModel& m, const LegChain& leg, const Angles& a, int first) {
  double v = 0.0;
  for (int k = first; k < 6; ++k) {
    const auto j = static_cast<std::size_t>(leg.joints[static_cast<std::size_t>(k)]);
    v += std::max(
        {0.0, m.lower[j] - a[static_cast<std::size_t>(k)], a[static_cast<std::size_t>(k)] - m.upper[j]});
  }
  return v;
}

void clampAll(const BodyModel& m, const LegChain& leg, Angles& a) {
  for (std::size_t k = 0; k < 6; ++k)
    a[k] = m.clamp(leg.joints[k], a[k]);
}

struct Candidate {
  Angles a{};
  double violation = kInf;
};

// The exact six-joint solutions: knee bent forward or backward, ankle roll with the hip above or below the
// ankle's xy plane (a deep squat with the toes up puts it below). The hip's other Euler branch always puts
// HipRoll past pi/2 and is never within a NAO's limits.
constexpr int kMaxCandidates = 4;

int sixJointCandidates(const BodyModel& m, Side side, const Eigen::Isometry3d& target, Candidate* out) {
  const LegChain& leg = m.leg(side);
  const Eigen::Matrix3d& R = target.linear();
  const Eigen::Vector3d d = R.transpose() * (leg.hip - target.translation());  // hip in the ankle frame
  const double knee = kneeFor(std::hypot(d.x(), d.y(), d.z()), leg.thigh, leg.tibia);
  // The tilted yaw axis is Rx(beta) z (after flipping it to point up), so yaw-roll-pitch at the hip is a
  // z-x-y Euler sequence in a frame turned by beta about x.
  Eigen::Vector3d n = leg.yawAxis;
  const double yawSign = n.z() < 0.0 ? -1.0 : 1.0;
  n *= yawSign;
  const double beta = std::atan2(-n.y(), n.z());
  const Eigen::Matrix3d unTilt = rotX(-beta);
  int count = 0;
  for (const double ankleRoll : {std::atan2(d.y(), d.z()), std::atan2(-d.y(), -d.z())}) {
    const Eigen::Vector3d w = rotX(ankleRoll) * d;  // in the ankle pitch plane
    for (const double sign : {1.0, -1.0}) {
      if (sign < 0.0 && knee == 0.0) continue;  // one stretched leg, not two
      const double k = sign * knee;
      Candidate& c = out[count++];
      const double anklePitch =
          wrap(std::atan2(-leg.thigh * std::sin(k), leg.tibia + leg.thigh * std::cos(k)) -
               std::atan2(w.x(), w.z()));
      const Eigen::Matrix3d N = unTilt * R * rotX(-ankleRoll) * rotY(-(k + anklePitch));
      const double tiltedRoll = std::asin(std::clamp(N(2, 1), -1.0, 1.0));
      c.a = {yawSign * std::atan2(-N(0, 1), N(1, 1)),
             wrap(tiltedRoll + beta),
             std::atan2(-N(2, 0), N(2, 2)),
             k,
             anklePitch,
             ankleRoll};
      c.violation = violation(m, leg, c.a, 0);
    }
  }
  return count;
}

// Position first with the hip yaw fixed (knee forward or backward, the leg below or above the hip's
// pitch plane), then the sole normal with the two ankle joints.
int fixedYawCandidates(const BodyModel& m, Side side, const Eigen::Isometry3d& target, double hipYaw,
                       Candidate* out) {
  const LegChain& leg = m.leg(side);
  const Eigen::Matrix3d yawT = Eigen::AngleAxisd(hipYaw, leg.yawAxis).toRotationMatrix().transpose();
  const Eigen::Vector3d p = yawT * (target.translation() - leg.hip);
  const Eigen::Matrix3d R = yawT * target.linear();
  const double knee = kneeFor(std::hypot(p.x(), p.y(), p.z()), leg.thigh, leg.tibia);
  int count = 0;
  for (const double hipRoll : {std::atan2(p.y(), -p.z()), std::atan2(-p.y(), p.z())}) {
    const Eigen::Vector3d inPlane = rotX(-hipRoll) * p;
    for (const double sign : {1.0, -1.0}) {
      if (sign < 0.0 && knee == 0.0) continue;  // one stretched leg, not two
      const double k = sign * knee;
      Candidate& c = out[count++];
      const double hipPitch =
          wrap(std::atan2(inPlane.x(), inPlane.z()) -
               std::atan2(-leg.tibia * std::sin(k), -leg.thigh - leg.tibia * std::cos(k)));
      const Eigen::Vector3d normal = (rotX(hipRoll) * rotY(hipPitch + k)).transpose() * R.col(2);
      c.a = {hipYaw,
             hipRoll,
             hipPitch,
             k,
             std::atan2(normal.x(), normal.z()),
             std::atan2(-normal.y(), std::hypot(normal.x(), normal.z()))};
      c.violation = violation(m, leg, c.a, 1);
    }
  }
  return count;
}

bool finite(const Eigen::Isometry3d& t) {
  return t.matrix().allFinite();
}

LegIk evaluate(const BodyModel& m, Side side, const Eigen::Isometry3d& target, Angles a) {
  clampAll(m, m.leg(side), a);
  LegIk r;
  r.angles = a;
  const Eigen::Isometry3d reached = legAnkle(m, side, a);
  const Eigen::Vector3d dp = reached.translation() - target.translation();
  r.positionError = std::hypot(dp.x(), dp.y(), dp.z());
  r.rotationError = rotationAngle(reached.linear(), target.linear());
  if (!std::isfinite(r.positionError)) r.positionError = kInf;
  r.reachable = r.positionError <= kLegReachTolerance && r.rotationError <= kLegReachTolerance;
  return r;
}

LegIk safeAnswer(const BodyModel& m, Side side) {
  LegIk r;
  clampAll(m, m.leg(side), r.angles);
  r.reachable = false;
  r.positionError = r.rotationError = kInf;
  return r;
}

// Ranks imperfect answers: a radian of orientation counts like 5 cm of position.
double badness(const LegIk& r) {
  return r.positionError + 0.05 * r.rotationError;
}

// The candidate closest to the limits; among equals the earlier one (knee bent forward, the usual stance).
const Candidate& best(const Candidate* c, int count) {
  int b = 0;
  for (int i = 1; i < count; ++i) {
    if (c[i].violation + 1e-12 < c[b].violation) b = i;
  }
  return c[b];
}

LegIk withHipYaw(const BodyModel& m, Side side, const Eigen::Isometry3d& target, double hipYaw) {
  Candidate c[kMaxCandidates];
  const int count = fixedYawCandidates(m, side, target, hipYaw, c);
  // Among those as good on the limits, the one nearest the target orientation.
  const double least = best(c, count).violation;
  LegIk r;
  bool have = false;
  for (int i = 0; i < count; ++i) {
    if (c[i].violation > least + 1e-12) continue;
    LegIk e = evaluate(m, side, target, c[i].a);
    if (!have || badness(e) + 1e-12 < badness(r)) r = e, have = true;
  }
  return r;
}

}  // namespace

Eigen::Isometry3d legAnkle(const BodyModel& model, Side side, const Angles& angles) {
  const LegChain& leg = model.leg(side);
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  for (std::size_t k = 0; k < 6; ++k) {
    const BodyLink& l = model.links[static_cast<std::size_t>(leg.links[k])];
    pose.translation() += pose.linear() * l.origin;
    pose.linear() = pose.linear() * Eigen::AngleAxisd(angles[k], l.axis).toRotationMatrix();
  }
  return pose;
}

void setLegAngles(const BodyModel& model, Side side, const Angles& angles, JointAngles& q) {
  const LegChain& leg = model.leg(side);
  for (std::size_t k = 0; k < 6; ++k)
    q[static_cast<std::size_t>(leg.joints[k])] = angles[k];
}

LegIk solveLeg(const BodyModel& model, Side side, const Eigen::Isometry3d& ankleInTorso) {
  if (!finite(ankleInTorso)) return safeAnswer(model, side);
  Candidate c[kMaxCandidates];
  const int count = sixJointCandidates(model, side, ankleInTorso, c);
  const Candidate& pick = best(c, count);
  LegIk r = evaluate(model, side, ankleInTorso, pick.a);
  if (pick.violation > 0.0) {
    // Past a limit: clamping alone can throw the foot far off. Holding the clamped hip yaw and meeting
    // the position with the other joints is often much closer.
    const double yaw = model.clamp(model.leg(side).joints[0], pick.a[0]);
    const LegIk alt = withHipYaw(model, side, ankleInTorso, yaw);
    if (badness(alt) < badness(r)) r = alt;
  }
  return r;
}

LegIk solveLegWithHipYaw(const BodyModel& model, Side side, const Eigen::Isometry3d& ankleInTorso,
                         double hipYawPitch) {
  const int yawJoint = model.leg(side).joints[0];
  if (!finite(ankleInTorso) || !std::isfinite(hipYawPitch)) {
    LegIk r = safeAnswer(model, side);
    if (std::isfinite(hipYawPitch)) r.angles[0] = model.clamp(yawJoint, hipYawPitch);
    return r;
  }
  return withHipYaw(model, side, ankleInTorso, model.clamp(yawJoint, hipYawPitch));
}

LegsIk solveLegs(const BodyModel& model, const Eigen::Isometry3d& leftAnkle,
                 const Eigen::Isometry3d& rightAnkle, JointAngles q) {
  const bool leftOk = finite(leftAnkle), rightOk = finite(rightAnkle);
  LegIk left, right;
  if (!leftOk || !rightOk) {
    // Solve the usable leg alone and let the other hold a safe pose with the same hip yaw.
    left = leftOk ? solveLeg(model, Side::Left, leftAnkle) : safeAnswer(model, Side::Left);
    right = rightOk ? solveLeg(model, Side::Right, rightAnkle) : safeAnswer(model, Side::Right);
    if (!leftOk && rightOk) left.angles[0] = right.angles[0];
    right.angles[0] = left.angles[0];
  } else {
    Candidate cl[kMaxCandidates], cr[kMaxCandidates];
    const int nl = sixJointCandidates(model, Side::Left, leftAnkle, cl);
    const int nr = sixJointCandidates(model, Side::Right, rightAnkle, cr);
    // The branch pair that agrees best on the shared joint while staying within the limits.
    double bestCost = kInf;
    int bi = 0, bj = 0;
    for (int i = 0; i < nl; ++i) {
      for (int j = 0; j < nr; ++j) {
        const double cost = cl[i].violation + cr[j].violation + std::abs(cl[i].a[0] - cr[j].a[0]);
        if (cost + 1e-12 < bestCost) bestCost = cost, bi = i, bj = j;
      }
    }
    const Candidate &a = cl[bi], &b = cr[bj];
    const double yaw = model.clamp(model.leg(Side::Left).joints[0], 0.5 * (a.a[0] + b.a[0]));
    if (a.violation == 0.0 && b.violation == 0.0 && std::abs(a.a[0] - b.a[0]) < 1e-12) {
      left = evaluate(model, Side::Left, leftAnkle, a.a);
      right = evaluate(model, Side::Right, rightAnkle, b.a);
    } else {
      left = withHipYaw(model, Side::Left, leftAnkle, yaw);
      right = withHipYaw(model, Side::Right, rightAnkle, yaw);
    }
    left.angles[0] = right.angles[0] = yaw;
  }
  setLegAngles(model, Side::Left, left.angles, q);
  setLegAngles(model, Side::Right, right.angles, q);
  LegsIk r;
  r.q = q;
  r.maxPositionError = std::max(left.positionError, right.positionError);
  r.maxRotationError = std::max(left.rotationError, right.rotationError);
  r.reachable = left.reachable && right.reachable;
  return r;
}

Eigen::Isometry3d soleToAnkle(const BodyModel& model, Side side, const Eigen::Isometry3d& soleInTorso) {
  return soleInTorso * Eigen::Translation3d(-sided(side, model.soleInFoot));
}

Eigen::Isometry3d ankleToSole(const BodyModel& model, Side side, const Eigen::Isometry3d& ankleInTorso) {
  return ankleInTorso * Eigen::Translation3d(sided(side, model.soleInFoot));
}

double legIkRoundTripMaxError(const BodyModel& model, int samples, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  auto draw = [&](int j) {
    const auto k = static_cast<std::size_t>(j);
    return std::uniform_real_distribution<double>(model.lower[k], model.upper[k])(rng);
  };
  double worst = 0.0;
  auto error = [&](Side s, const Angles& a, const Eigen::Isometry3d& target) {
    worst = std::max(worst, (legAnkle(model, s, a).translation() - target.translation()).norm());
  };
  for (int n = 0; n < samples; ++n) {
    JointAngles q{};
    for (const Side s : {Side::Left, Side::Right}) {
      for (const int j : model.leg(s).joints)
        q[static_cast<std::size_t>(j)] = draw(j);  // the shared hip yaw is drawn twice; harmless
    }
    Angles al, ar;
    for (std::size_t k = 0; k < 6; ++k) {
      al[k] = q[static_cast<std::size_t>(model.leg(Side::Left).joints[k])];
      ar[k] = q[static_cast<std::size_t>(model.leg(Side::Right).joints[k])];
    }
    const Eigen::Isometry3d tl = legAnkle(model, Side::Left, al), tr = legAnkle(model, Side::Right, ar);
    error(Side::Left, solveLeg(model, Side::Left, tl).angles, tl);
    error(Side::Right, solveLeg(model, Side::Right, tr).angles, tr);
    const LegsIk both = solveLegs(model, tl, tr, JointAngles{});
    for (std::size_t k = 0; k < 6; ++k) {
      al[k] = both.q[static_cast<std::size_t>(model.leg(Side::Left).joints[k])];
      ar[k] = both.q[static_cast<std::size_t>(model.leg(Side::Right).joints[k])];
    }
    error(Side::Left, al, tl);
    error(Side::Right, ar, tr);
  }
  return worst;
}

}  // namespace splkit::motion
