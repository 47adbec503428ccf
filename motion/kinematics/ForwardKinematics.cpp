#include "motion/kinematics/ForwardKinematics.h"

#include <array>
#include <stdexcept>

namespace splkit::motion {

namespace {

using PoseBuffer = std::array<Eigen::Isometry3d, BodyModel::kMaxLinks>;

double angleOf(const BodyModel& m, const JointAngles& q, int i) {
  const int j = m.angleIndex(i);
  return j < 0 ? 0.0 : q[static_cast<std::size_t>(j)];
}

Eigen::Isometry3d localPose(const BodyLink& l, double angle) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = l.origin;
  if (angle != 0.0) t.linear() = Eigen::AngleAxisd(angle, l.axis).toRotationMatrix();
  return t;
}

// Fills out[0..links) without touching the heap; the callers own the storage.
void computePoses(const BodyModel& m, const JointAngles& q, Eigen::Isometry3d* out) {
  out[0] = Eigen::Isometry3d::Identity();
  for (std::size_t i = 1; i < m.links.size(); ++i) {
    const BodyLink& l = m.links[i];
    out[i] = out[static_cast<std::size_t>(l.parent)] * localPose(l, angleOf(m, q, static_cast<int>(i)));
  }
}

Eigen::Vector3d weightedCom(const BodyModel& m, const Eigen::Isometry3d* poses) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  double mass = 0.0;
  for (std::size_t i = 0; i < m.links.size(); ++i) {
    sum += m.links[i].mass * (poses[i] * m.links[i].com);
    mass += m.links[i].mass;
  }
  return mass > 0.0 ? Eigen::Vector3d(sum / mass) : Eigen::Vector3d::Zero();
}

}  // namespace

Poses linkPoses(const BodyModel& model, const JointAngles& q) {
  Poses out;
  linkPoses(model, q, out);
  return out;
}

void linkPoses(const BodyModel& model, const JointAngles& q, Poses& out) {
  out.resize(model.links.size());
  if (!out.empty()) computePoses(model, q, out.data());
}

Eigen::Isometry3d linkPose(const BodyModel& model, const JointAngles& q, int link) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  for (int i = link; i > 0; i = model.links[static_cast<std::size_t>(i)].parent) {
    pose = localPose(model.links[static_cast<std::size_t>(i)], angleOf(model, q, i)) * pose;
  }
  return pose;
}

Eigen::Vector3d centreOfMass(const BodyModel& model, const JointAngles& q) {
  PoseBuffer poses;
  computePoses(model, q, poses.data());
  return weightedCom(model, poses.data());
}

Eigen::Vector3d centreOfMass(const BodyModel& model, const Poses& poses) {
  if (poses.size() != model.links.size()) throw std::invalid_argument("centreOfMass: one pose per link");
  return weightedCom(model, poses.data());
}

Eigen::Matrix<double, 6, joint::Count> jacobian(const BodyModel& model, const JointAngles& q, int link,
                                                const Eigen::Vector3d& pointInLink) {
  if (link < 0 || link >= static_cast<int>(model.links.size()))
    throw std::out_of_range("jacobian: no such link");
  PoseBuffer poses;
  computePoses(model, q, poses.data());
  const Eigen::Vector3d point = poses[static_cast<std::size_t>(link)] * pointInLink;
  Eigen::Matrix<double, 6, joint::Count> J = Eigen::Matrix<double, 6, joint::Count>::Zero();
  for (int i = link; i > 0; i = model.links[static_cast<std::size_t>(i)].parent) {
    const int j = model.angleIndex(i);
    if (j < 0) continue;
    const Eigen::Isometry3d& p = poses[static_cast<std::size_t>(i)];
    const Eigen::Vector3d w = p.linear() * model.links[static_cast<std::size_t>(i)].axis;
    J.col(j).head<3>() += w.cross(point - p.translation());
    J.col(j).tail<3>() += w;
  }
  return J;
}

Eigen::Matrix<double, 3, joint::Count> comJacobian(const BodyModel& model, const JointAngles& q) {
  PoseBuffer poses;
  computePoses(model, q, poses.data());
  // Turning joint i moves the whole subtree below it, so its column needs only the subtree's mass and
  // mass-weighted centre: gathered leaves first, which the parents-before-children order allows.
  std::array<double, BodyModel::kMaxLinks> mass{};
  std::array<Eigen::Vector3d, BodyModel::kMaxLinks> moment;
  const std::size_t n = model.links.size();
  for (std::size_t i = 0; i < n; ++i) {
    mass[i] = model.links[i].mass;
    moment[i] = model.links[i].mass * (poses[i] * model.links[i].com);
  }
  for (std::size_t i = n; i-- > 1;) {
    const auto p = static_cast<std::size_t>(model.links[i].parent);
    mass[p] += mass[i];
    moment[p] += moment[i];
  }
  Eigen::Matrix<double, 3, joint::Count> J = Eigen::Matrix<double, 3, joint::Count>::Zero();
  if (!(mass[0] > 0.0)) return J;
  for (std::size_t i = 1; i < n; ++i) {
    const int j = model.angleIndex(static_cast<int>(i));
    if (j < 0) continue;
    const Eigen::Vector3d w = poses[i].linear() * model.links[i].axis;
    J.col(j) += w.cross(moment[i] - mass[i] * poses[i].translation()) / mass[0];
  }
  return J;
}

}  // namespace splkit::motion
