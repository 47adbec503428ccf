#include "motion/kinematics/ArmKinematics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace splkit::motion {

namespace {

using ArmAngles = std::array<double, 5>;  // the four solved joints and WristYaw
constexpr double kArmReachTolerance = 1e-6;
constexpr double kDamping = 0.01;  // m: keeps steps bounded near the stretched-arm singularity

struct ArmState {
  std::array<Eigen::Vector3d, 4> origin, axis;  // torso frame
  Eigen::Vector3d hand;
};

ArmState armState(const BodyModel& m, Side side, const ArmAngles& a) {
  const ArmChain& arm = m.arm(side);
  ArmState s;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  for (std::size_t k = 0; k < 5; ++k) {
    const BodyLink& l = m.links[static_cast<std::size_t>(arm.links[k])];
    pose.translation() += pose.linear() * l.origin;
    if (k < 4) s.origin[k] = pose.translation(), s.axis[k] = pose.linear() * l.axis;
    pose.linear() = pose.linear() * Eigen::AngleAxisd(a[k], l.axis).toRotationMatrix();
  }
  s.hand = pose * sided(side, m.handOffset);
  return s;
}

void clampArm(const BodyModel& m, Side side, ArmAngles& a) {
  for (std::size_t k = 0; k < 5; ++k)
    a[k] = m.clamp(m.arm(side).joints[k], a[k]);
}

// Damped least squares, projected onto the limits: joints resting on a limit that the step would push
// further out drop from the step, so the others still make progress. The damping adapts
// (Levenberg-Marquardt): large where steps fail, tiny near the answer, where the nearly stretched arm
// would otherwise crawl.
double descend(const BodyModel& m, Side side, const Eigen::Vector3d& target, ArmAngles& a) {
  const ArmChain& arm = m.arm(side);
  ArmState s = armState(m, side, a);
  double err = (target - s.hand).norm();
  double damping = kDamping;
  for (int it = 0; it < 200 && err > 1e-13 && damping < 10.0; ++it) {
    const Eigen::Vector3d e = target - s.hand;
    Eigen::Matrix<double, 3, 4> J;
    for (int k = 0; k < 4; ++k)
      J.col(k) = s.axis[static_cast<std::size_t>(k)].cross(s.hand - s.origin[static_cast<std::size_t>(k)]);
    Eigen::Vector4d step = Eigen::Vector4d::Zero();
    std::array<bool, 4> free{true, true, true, true};
    for (int pass = 0; pass < 4; ++pass) {
      Eigen::Matrix<double, 3, 4> Jf = J;
      for (int k = 0; k < 4; ++k) {
        if (!free[static_cast<std::size_t>(k)]) Jf.col(k).setZero();
      }
      const Eigen::Matrix3d A = Jf * Jf.transpose() + damping * damping * Eigen::Matrix3d::Identity();
      step = Jf.transpose() * A.ldlt().solve(e);
      bool changed = false;
      for (std::size_t k = 0; k < 4; ++k) {
        const auto j = static_cast<std::size_t>(arm.joints[k]);
        const bool atLower = a[k] <= m.lower[j] && step(static_cast<int>(k)) < 0.0;
        const bool atUpper = a[k] >= m.upper[j] && step(static_cast<int>(k)) > 0.0;
        if (free[k] && (atLower || atUpper)) free[k] = false, changed = true;
      }
      if (!changed) break;
    }
    const double biggest = step.cwiseAbs().maxCoeff();
    if (!std::isfinite(biggest) || biggest < 1e-15) break;
    if (biggest > 0.3) step *= 0.3 / biggest;
    ArmAngles next = a;
    for (std::size_t k = 0; k < 4; ++k)
      next[k] += step(static_cast<int>(k));
    clampArm(m, side, next);
    const ArmState ns = armState(m, side, next);
    const double nextErr = (target - ns.hand).norm();
    if (nextErr < err) {
      a = next, s = ns, err = nextErr;
      damping = std::max(damping * 0.3, 1e-7);
    } else {
      damping *= 4.0;
    }
  }
  return err;
}

}  // namespace

Eigen::Vector3d handPosition(const BodyModel& model, Side side, const JointAngles& q) {
  if (model.arm(side).links[0] < 0) throw std::invalid_argument("handPosition: the body model has no arms");
  ArmAngles a;
  for (std::size_t k = 0; k < 5; ++k)
    a[k] = q[static_cast<std::size_t>(model.arm(side).joints[k])];
  return armState(model, side, a).hand;
}

ArmIk solveArm(const BodyModel& model, Side side, const Eigen::Vector3d& handInTorso,
               const JointAngles& seed) {
  const ArmChain& arm = model.arm(side);
  if (arm.links[0] < 0) throw std::invalid_argument("solveArm: the body model has no arms");
  ArmAngles start;
  for (std::size_t k = 0; k < 5; ++k)
    start[k] = seed[static_cast<std::size_t>(arm.joints[k])];
  clampArm(model, side, start);
  ArmIk r;
  std::copy_n(start.begin(), 4, r.angles.begin());
  if (!handInTorso.allFinite()) {
    r.positionError = std::numeric_limits<double>::infinity();
    return r;
  }
  ArmAngles best = start;
  double bestErr = descend(model, side, handInTorso, best);
  // Joint limits can trap the descent on the wrong side of the arm; other starts fix that. A target
  // beyond the stretched arm's reach needs no second opinion.
  double reach = sided(side, model.handOffset).norm();
  for (std::size_t k = 1; k < 5; ++k)
    reach += model.links[static_cast<std::size_t>(arm.links[k])].origin.norm();
  const Eigen::Vector3d shoulder = model.links[static_cast<std::size_t>(arm.links[0])].origin;
  if (bestErr > kArmReachTolerance && (handInTorso - shoulder).norm() < reach) {
    const double pitches[] = {-2.0, -1.0, 0.0, 1.0, 2.0};
    const double elbowYaws[] = {-2.0, -1.0, 0.0, 1.0, 2.0};
    for (const double p : pitches) {
      for (const double y : elbowYaws) {
        if (bestErr <= kArmReachTolerance) break;
        ArmAngles a = start;
        for (std::size_t k = 0; k < 4; ++k) {
          const auto j = static_cast<std::size_t>(arm.joints[k]);
          a[k] = 0.5 * (model.lower[j] + model.upper[j]);  // mid-range for the roll joints
        }
        a[0] = p, a[2] = y;
        clampArm(model, side, a);
        const double err = descend(model, side, handInTorso, a);
        if (err < bestErr) bestErr = err, best = a;
      }
    }
  }
  std::copy_n(best.begin(), 4, r.angles.begin());
  r.positionError = bestErr;
  r.reachable = bestErr <= kArmReachTolerance;
  return r;
}

}  // namespace splkit::motion
