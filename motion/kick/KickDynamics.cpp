#include "motion/kick/KickDynamics.h"

#include <Eigen/Dense>
#include <algorithm>

#include "motion/kinematics/ForwardKinematics.h"

namespace splkit::motion {

namespace {

// The five leg joints' columns of a full 25-joint Jacobian.
template <int Rows>
Eigen::Matrix<double, Rows, 5> legColumns(const BodyModel& model, Side side,
                                          const Eigen::Matrix<double, Rows, joint::Count>& full) {
  const LegChain& leg = model.leg(side);
  Eigen::Matrix<double, Rows, 5> out;
  for (int k = 0; k < 5; ++k)
    out.col(k) = full.col(leg.joints[static_cast<std::size_t>(k + 1)]);
  return out;
}

}  // namespace

LegMatrix legMassMatrix(const BodyModel& model, const JointAngles& q, Side side) {
  const LegChain& leg = model.leg(side);
  LegMatrix m = LegMatrix::Zero();
  for (int k = 1; k < 6; ++k) {
    const int link = leg.links[static_cast<std::size_t>(k)];
    const BodyLink& l = model.links[static_cast<std::size_t>(link)];
    const auto j = legColumns<6>(model, side, jacobian(model, q, link, l.com));
    const Eigen::Matrix3d r = linkPose(model, q, link).linear();
    const Eigen::Matrix3d inertia = r * l.inertia.asDiagonal() * r.transpose();
    m += l.mass * j.topRows<3>().transpose() * j.topRows<3>() +
         j.bottomRows<3>().transpose() * inertia * j.bottomRows<3>();
  }
  return m;
}

Eigen::Matrix<double, 6, 5> legPointJacobian(const BodyModel& model, const JointAngles& q, Side side,
                                             const Eigen::Vector3d& pointInFoot) {
  return legColumns<6>(model, side, jacobian(model, q, model.leg(side).links[5], pointInFoot));
}

double virtualMass(const BodyModel& model, const JointAngles& q, Side side,
                   const Eigen::Vector3d& pointInFoot, const Eigen::Vector3d& direction) {
  const double n = direction.norm();
  if (!(n > 0)) return 0.0;
  const Eigen::Vector3d u = direction / n;
  const Eigen::Matrix<double, 3, 5> jc = legPointJacobian(model, q, side, pointInFoot).topRows<3>();
  const LegMatrix m = legMassMatrix(model, q, side);
  // u^T Jc M^-1 Jc^T u, with M^-1 Jc^T u from a solve (M is symmetric positive definite).
  const LegVector x = m.ldlt().solve(jc.transpose() * u);
  const double mobility = u.dot(jc * x);
  return mobility > 0 ? 1.0 / mobility : INFINITY;
}

double ballSpeedAfter(double footSpeed, double footMass, double ballMass, double restitution) {
  const double e = std::clamp(restitution, 0.0, 1.0);
  return (1.0 + e) * footMass / (footMass + ballMass) * footSpeed;
}

double footSpeedFor(double ballSpeed, double footMass, double ballMass, double restitution) {
  const double e = std::clamp(restitution, 0.0, 1.0);
  return ballSpeed * (footMass + ballMass) / ((1.0 + e) * footMass);
}

LegVector legJointVelocities(const BodyModel& model, const JointAngles& q, Side side,
                             const Eigen::Vector3d& pointInFoot, const Eigen::Vector3d& velocity,
                             double verticalWeight) {
  const Eigen::Matrix<double, 3, 5> jv = legPointJacobian(model, q, side, pointInFoot).topRows<3>();
  // In joint speeds scaled by their limits (x = qd / limit), the least effort sum x^2 that meets the
  // horizontal velocity, with the vertical velocity's deviation weighted in: a stacked least-squares
  // problem whose horizontal rows outweigh the rest by far.
  const LegVector limit = legVector(model, side, model.maxSpeed);
  const Eigen::Matrix<double, 3, 5> scaled = jv * limit.asDiagonal();
  constexpr double kHard = 1e4;
  Eigen::Matrix<double, 8, 5> a;
  Eigen::Matrix<double, 8, 1> b;
  a << kHard * scaled.topRows<2>(), verticalWeight * scaled.row(2), LegMatrix::Identity();
  b << kHard * velocity.head<2>(), verticalWeight * velocity.z(), LegVector::Zero();
  const LegVector x = a.colPivHouseholderQr().solve(b);
  return limit.asDiagonal() * x;
}

void setLegVector(const BodyModel& model, Side side, const LegVector& v, JointAngles& out) {
  const LegChain& leg = model.leg(side);
  for (int k = 0; k < 5; ++k)
    out[static_cast<std::size_t>(leg.joints[static_cast<std::size_t>(k + 1)])] = v[k];
}

LegVector legVector(const BodyModel& model, Side side, const JointAngles& all) {
  const LegChain& leg = model.leg(side);
  LegVector v;
  for (int k = 0; k < 5; ++k)
    v[k] = all[static_cast<std::size_t>(leg.joints[static_cast<std::size_t>(k + 1)])];
  return v;
}

}  // namespace splkit::motion
