#include "motion/kinematics/HeadKinematics.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace splkit::motion {

namespace {

constexpr double kYawAtTightest = 2.086;
constexpr double kConverged = 1e-12;  // rad of aiming error

double tightness(double yaw) {
  if (!std::isfinite(yaw)) return 1.0;  // unknown yaw: assume the tightest range
  return std::min(std::abs(yaw), kYawAtTightest) / kYawAtTightest;
}

// Signed angle turning `from` into `to` about `axis`, both projected onto the plane normal to it.
double angleAbout(const Eigen::Vector3d& axis, Eigen::Vector3d from, Eigen::Vector3d to) {
  from -= from.dot(axis) * axis;
  to -= to.dot(axis) * axis;
  return std::atan2(axis.dot(from.cross(to)), from.dot(to));
}

const BodyLink& link(const BodyModel& m, int i) {
  return m.links[static_cast<std::size_t>(i)];
}

// Aiming error seen from the camera: the point's azimuth and elevation off the optical axis.
Eigen::Vector2d aimError(const BodyModel& m, double yaw, double pitch, const Eigen::Isometry3d& cam,
                         const Eigen::Vector3d& point) {
  const Eigen::Vector3d p = cameraInTorso(m, yaw, pitch, cam).inverse() * point;
  return {std::atan2(p.y(), p.x()), std::atan2(p.z(), std::hypot(p.x(), p.y()))};
}

// Gauss-Newton on the two aiming angles, the yaw optionally held; finite differences suffice since the
// residual itself is exact. Returns whether the point ended up on the axis.
bool aim(const BodyModel& m, const Eigen::Isometry3d& cam, const Eigen::Vector3d& point, bool holdYaw,
         double& yaw, double& pitch) {
  constexpr double h = 1e-7;
  for (int it = 0; it < 40; ++it) {
    const Eigen::Vector2d e = aimError(m, yaw, pitch, cam, point);
    if (holdYaw ? std::abs(e.y()) < kConverged : e.norm() < kConverged) return true;
    const Eigen::Vector2d dp = (aimError(m, yaw, pitch + h, cam, point) - e) / h;
    Eigen::Vector2d step;
    if (holdYaw) {
      if (!(std::abs(dp.y()) > 1e-9)) return false;
      step = {0.0, -e.y() / dp.y()};
    } else {
      Eigen::Matrix2d J;
      J.col(0) = (aimError(m, yaw + h, pitch, cam, point) - e) / h;
      J.col(1) = dp;
      if (!(std::abs(J.determinant()) > 1e-12)) return false;
      step = -J.inverse() * e;
    }
    const double n = step.cwiseAbs().maxCoeff();
    if (!std::isfinite(n)) return false;
    if (n > 0.5) step *= 0.5 / n;  // far from the answer the linearisation is poor
    yaw += step.x();
    pitch += step.y();
  }
  const Eigen::Vector2d e = aimError(m, yaw, pitch, cam, point);
  return holdYaw ? std::abs(e.y()) < 1e-9 : e.norm() < 1e-9;
}

}  // namespace

double headPitchLower(double yaw) {
  return -0.672 + tightness(yaw) * (-0.449 + 0.672);
}
double headPitchUpper(double yaw) {
  return 0.515 + tightness(yaw) * (0.330 - 0.515);
}

Eigen::Isometry3d cameraInTorso(const BodyModel& model, double yaw, double pitch,
                                const Eigen::Isometry3d& cameraInHead) {
  if (model.headYawLink < 0) throw std::invalid_argument("cameraInTorso: the body model has no head");
  const BodyLink& y = link(model, model.headYawLink);
  const BodyLink& p = link(model, model.headPitchLink);
  return Eigen::Translation3d(y.origin) * Eigen::AngleAxisd(yaw, y.axis) * Eigen::Translation3d(p.origin) *
         Eigen::AngleAxisd(pitch, p.axis) * cameraInHead;
}

HeadTarget lookAt(const BodyModel& model, const Eigen::Vector3d& pointInTorso,
                  const Eigen::Isometry3d& cameraInHead) {
  if (model.headYawLink < 0) throw std::invalid_argument("lookAt: the body model has no head");
  const int yawJoint = model.angleIndex(model.headYawLink),
            pitchJoint = model.angleIndex(model.headPitchLink);
  auto pitchLimits = [&](double yaw, double angle) {
    const double lo = std::max(model.lower[static_cast<std::size_t>(pitchJoint)], headPitchLower(yaw));
    const double hi = std::min(model.upper[static_cast<std::size_t>(pitchJoint)], headPitchUpper(yaw));
    return std::isnan(angle) ? std::clamp(0.0, lo, hi) : std::clamp(angle, lo, hi);
  };
  HeadTarget t;
  t.yaw = model.clamp(yawJoint, 0.0);
  t.pitch = pitchLimits(t.yaw, 0.0);
  if (!pointInTorso.allFinite() || !cameraInHead.matrix().allFinite()) return t;

  // Start from the answer for a camera sitting on both axes; the iteration corrects for its offset.
  const BodyLink& yl = link(model, model.headYawLink);
  const BodyLink& pl = link(model, model.headPitchLink);
  double yaw = angleAbout(yl.axis, Eigen::Vector3d::UnitX(), pointInTorso - yl.origin);
  const Eigen::Vector3d inYaw = Eigen::AngleAxisd(-yaw, yl.axis) * (pointInTorso - yl.origin) - pl.origin;
  double pitch = angleAbout(pl.axis, cameraInHead.linear().col(0), inYaw - cameraInHead.translation());
  bool onAxis = aim(model, cameraInHead, pointInTorso, false, yaw, pitch);

  const double clampedYaw = model.clamp(yawJoint, std::remainder(yaw, 2.0 * std::numbers::pi));
  if (clampedYaw != std::remainder(yaw, 2.0 * std::numbers::pi) || !onAxis) {
    // Past the yaw range (or no exact aim at all): turn as far as allowed and aim the pitch from there.
    yaw = clampedYaw;
    pitch = std::isfinite(pitch) ? pitch : 0.0;
    aim(model, cameraInHead, pointInTorso, true, yaw, pitch);
    onAxis = false;
  }
  yaw = clampedYaw;
  const double wrappedPitch = std::isfinite(pitch) ? std::remainder(pitch, 2.0 * std::numbers::pi) : 0.0;
  t.yaw = yaw;
  t.pitch = pitchLimits(yaw, wrappedPitch);
  const Eigen::Vector3d seen = cameraInTorso(model, t.yaw, t.pitch, cameraInHead).inverse() * pointInTorso;
  t.reachable = onAxis && t.pitch == wrappedPitch && seen.x() > 0.0;
  return t;
}

}  // namespace splkit::motion
