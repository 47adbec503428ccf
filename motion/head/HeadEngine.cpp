#include "motion/head/HeadEngine.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "motion/kinematics/HeadKinematics.h"

namespace splkit::motion {

namespace {

bool finiteAngles(const HeadAngles& a) {
  return std::isfinite(a.yaw) && std::isfinite(a.pitch);
}

}  // namespace

HeadEngine::HeadEngine(const BodyModel& model, const HeadEngineParameters& parameters,
                       std::array<Eigen::Isometry3d, 2> cameraInHead, std::vector<HeadAngles> scan)
    : model_(model), parameters_(parameters), cameraInHead_(std::move(cameraInHead)), scan_(std::move(scan)) {
  if (model_.headYawLink < 0 || model_.headPitchLink < 0)
    throw std::invalid_argument("HeadEngine: the body model has no head");
  if (const std::string error = outOfRange(parameters_); !error.empty())
    throw std::invalid_argument("HeadEngine: " + error);
  for (const Eigen::Isometry3d& camera : cameraInHead_)
    if (!camera.matrix().allFinite()) throw std::invalid_argument("HeadEngine: a camera mount is not finite");
  for (const HeadAngles& waypoint : scan_)
    if (!finiteAngles(waypoint)) throw std::invalid_argument("HeadEngine: a scan waypoint is not finite");
  yawJoint_ = model_.angleIndex(model_.headYawLink);
  pitchJoint_ = model_.angleIndex(model_.headPitchLink);
}

void HeadEngine::reset() {
  velocity_.setZero();
  scanning_ = false;
}

HeadAngles HeadEngine::limited(const HeadAngles& target) const {
  HeadAngles out;
  out.yaw = model_.clamp(yawJoint_, target.yaw);
  const auto j = static_cast<std::size_t>(pitchJoint_);
  const double lo = std::max(model_.lower[j], headPitchLower(out.yaw));
  const double hi = std::min(model_.upper[j], headPitchUpper(out.yaw));
  out.pitch = std::isfinite(target.pitch) ? std::clamp(target.pitch, lo, hi) : std::clamp(0.0, lo, hi);
  return out;
}

HeadAngles HeadEngine::scanTarget(const HeadAngles& current) {
  if (scan_.empty()) return limited(current);
  if (!scanning_) {
    // Join the loop where the head already is, rather than swinging back to its start.
    scanning_ = true;
    double best = INFINITY;
    for (std::size_t i = 0; i < scan_.size(); ++i) {
      const HeadAngles w = limited(scan_[i]);
      const double d = std::hypot(w.yaw - current.yaw, w.pitch - current.pitch);
      if (d < best) best = d, scanIndex_ = i;
    }
  }
  const HeadAngles w = limited(scan_[scanIndex_]);
  if (std::abs(w.yaw - current.yaw) < parameters_.scanTolerance &&
      std::abs(w.pitch - current.pitch) < parameters_.scanTolerance)
    scanIndex_ = (scanIndex_ + 1) % scan_.size();
  return limited(scan_[scanIndex_]);
}

HeadAngles HeadEngine::aim(const HeadRequest& request, const HeadAngles& current,
                           const Eigen::Isometry3d& robotToTorso, bool& ok) {
  ok = true;
  switch (request.mode) {
    case HeadRequest::Mode::Angles:
      ok = request.angles.allFinite();
      return limited({request.angles.x(), request.angles.y()});
    case HeadRequest::Mode::LookAt: {
      ok = request.target.allFinite() && robotToTorso.matrix().allFinite() && request.camera < 2;
      if (!ok) return limited(current);
      const Eigen::Vector3d inTorso = robotToTorso * request.target.cast<double>();
      const HeadTarget t = lookAt(model_, inTorso, cameraInHead_[request.camera]);
      return limited({t.yaw, t.pitch});
    }
    case HeadRequest::Mode::Scan:
      return scanTarget(current);
    case HeadRequest::Mode::Auto:
      break;
  }
  return limited(current);
}

double HeadEngine::move(double from, double to, double& velocity, double speed, double dt) const {
  // The fastest speed from which the joint still stops at the target slowing by exactly a dt a cycle
  // (position after velocity): from (k + f) a dt it covers a dt^2 ((k + 1) f + k (k + 1) / 2), and the
  // next cycle's speed on this profile is a dt less, so following it never brakes harder than allowed
  // (nor overshoots into a joint limit). Never past the target within this cycle, never above the speed.
  const double a = parameters_.maxAcceleration;
  const double e = to - from;
  const double steps = std::abs(e) / (a * dt * dt);
  const double k = std::floor((std::sqrt(1.0 + 8.0 * steps) - 1.0) / 2.0);
  const double f = (steps - k * (k + 1.0) / 2.0) / (k + 1.0);
  const double braking = (k + f) * a * dt;
  const double want = std::copysign(std::min({speed, braking, std::abs(e) / dt}), e);
  velocity += std::clamp(want - velocity, -a * dt, a * dt);
  return from + velocity * dt;
}

HeadAngles HeadEngine::cycle(const HeadRequest& request, const HeadAngles& current,
                             const Eigen::Isometry3d& robotToTorso, double dt) {
  if (request.mode != HeadRequest::Mode::Scan) scanning_ = false;
  const HeadAngles from = limited(current);
  bool ok = request.mode == HeadRequest::Mode::Auto ||
            (finiteAngles(current) && std::isfinite(dt) && std::isfinite(request.maxSpeed));
  if (ok && request.mode != HeadRequest::Mode::Auto) target_ = aim(request, from, robotToTorso, ok);
  if (!ok) ++rejected_;
  if (!ok || request.mode == HeadRequest::Mode::Auto || !(dt > 0.0)) {
    velocity_.setZero();
    target_ = from;
    return from;
  }
  double speed = parameters_.maxSpeed;
  if (request.maxSpeed > 0.0f) speed = std::min(speed, double{request.maxSpeed});
  if (request.mode == HeadRequest::Mode::Scan) speed = std::min(speed, parameters_.scanSpeed);
  const auto joint = [&](int j) {
    const double limit = model_.maxSpeed[static_cast<std::size_t>(j)];
    return limit > 0.0 ? std::min(speed, limit) : speed;
  };
  HeadAngles next;
  next.yaw = move(from.yaw, target_.yaw, velocity_.x(), joint(yawJoint_), dt);
  // The pitch range narrows with |yaw| (0.1 rad per rad): a pitch target outside the range at the yaw
  // reached this cycle is approached as far as that range allows, so the pitch brakes into the moving
  // limit instead of hitting it, and follows it from there.
  next.pitch =
      move(from.pitch, limited({next.yaw, target_.pitch}).pitch, velocity_.y(), joint(pitchJoint_), dt);
  next = limited(next);
  velocity_ = {(next.yaw - from.yaw) / dt, (next.pitch - from.pitch) / dt};
  return next;
}

}  // namespace splkit::motion
