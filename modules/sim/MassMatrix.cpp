#include "modules/sim/MassMatrix.h"

#include "modules/sim/Kernels.h"

#include <BulletDynamics/Featherstone/btMultiBody.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <stdexcept>
#include <string>

namespace splkit {

namespace {

Eigen::Vector3d eig(const btVector3& v) {
  return {v.x(), v.y(), v.z()};
}

Eigen::Matrix3d eig(const btMatrix3x3& m) {
  Eigen::Matrix3d r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      r(i, j) = m[i][j];
  return r;
}

}  // namespace

MassMatrix::MassMatrix(const btMultiBody& body) : body_(body) {
  if (body.hasFixedBase()) throw std::invalid_argument("MassMatrix: the multibody's base is fixed");
  for (int i = 0; i < body.getNumLinks(); ++i) {
    if (body.getLink(i).m_jointType != btMultibodyLink::eRevolute) {
      throw std::invalid_argument("MassMatrix: link " + std::to_string(i) + " is not revolute");
    }
  }
  const int bodies = body.getNumLinks() + 1;
  const int n = 6 + body.getNumDofs();
  m_.setZero(n, n);
  diagonal_.assign(static_cast<std::size_t>(n), 0.0);
  std::vector<int> parent(static_cast<std::size_t>(n), -1);  // each dof's parent dof
  for (int k = 1; k < 6; ++k)
    parent[static_cast<std::size_t>(k)] = k - 1;
  for (int i = 0; i < body.getNumLinks(); ++i) {
    const int p = body.getLink(i).m_parent;
    parent[static_cast<std::size_t>(6 + body.getLink(i).m_dofOffset)] =
        p < 0 ? 5 : 6 + body.getLink(p).m_dofOffset;
  }
  linkOfDof_.assign(static_cast<std::size_t>(n), -1);
  for (int i = 0; i < body.getNumLinks(); ++i)
    linkOfDof_[static_cast<std::size_t>(6 + body.getLink(i).m_dofOffset)] = i;
  start_.assign(1, 0);
  for (int i = 0; i < n; ++i) {
    for (int j = parent[static_cast<std::size_t>(i)]; j >= 0; j = parent[static_cast<std::size_t>(j)])
      ancestor_.push_back(j);
    start_.push_back(static_cast<int>(ancestor_.size()));
  }
  lower_.assign(ancestor_.size(), 0.0);
  unlower_.assign(ancestor_.size(), 0.0);
  descendants_.resize(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    for (int e = start_[static_cast<std::size_t>(i)]; e < start_[static_cast<std::size_t>(i) + 1]; ++e)
      descendants_[static_cast<std::size_t>(ancestor_[static_cast<std::size_t>(e)])].emplace_back(i, e);
  }
  inverse_.setZero(n, n);
  baseColumns_.setZero(n, 6);
  baseScale_.setZero();
  index_.assign(static_cast<std::size_t>(n), 0);
  value_.assign(static_cast<std::size_t>(n), 0.0);
  inverseDiagonal_.assign(static_cast<std::size_t>(n), 0.0);
  rotation_.resize(static_cast<std::size_t>(bodies));
  com_.resize(static_cast<std::size_t>(bodies));
  motion_.resize(static_cast<std::size_t>(bodies));
  mass_.resize(static_cast<std::size_t>(bodies));
  moment_.resize(static_cast<std::size_t>(bodies));
  rotational_.resize(static_cast<std::size_t>(bodies));
  ownMass_.resize(static_cast<std::size_t>(bodies));
  ownMoment_.resize(static_cast<std::size_t>(bodies));
  ownRotational_.resize(static_cast<std::size_t>(bodies));
  velocity_.resize(static_cast<std::size_t>(bodies));
  bias_.resize(static_cast<std::size_t>(bodies));
  force_.resize(static_cast<std::size_t>(bodies));
  generalized_.setZero(n);
}

void MassMatrix::update() {
  bodyInertias();
  assembleMatrix();
  factor();
  invertFactor();
  assembleInverse();
}

void MassMatrix::bodyInertias() {
  const btMultiBody& mb = body_;
  const int links = mb.getNumLinks();
  // Each body's own inertia about the world origin: mass m, first moment m c, and the rotational part
  // R I R^T + m (|c|^2 1 - c c^T). Summed over a subtree these give its composite inertia directly.
  auto own = [&](std::size_t b, double mass, const Eigen::Vector3d& inertia) {
    const Eigen::Matrix3d& R = rotation_[b];
    const Eigen::Vector3d& c = com_[b];
    mass_[b] = mass;
    moment_[b] = mass * c;
    rotational_[b] = R * inertia.asDiagonal() * R.transpose() +
                     mass * (c.squaredNorm() * Eigen::Matrix3d::Identity() - c * c.transpose());
    ownMass_[b] = mass;
    ownMoment_[b] = moment_[b];
    ownRotational_[b] = rotational_[b];
  };
  rotation_[0] = eig(btMatrix3x3(mb.getWorldToBaseRot().inverse()));
  com_[0] = eig(mb.getBasePos());
  own(0, mb.getBaseMass(), eig(mb.getBaseInertia()));
  for (int i = 0; i < links; ++i) {
    const btMultibodyLink& l = mb.getLink(i);
    const auto b = static_cast<std::size_t>(i + 1);
    const auto p = static_cast<std::size_t>(l.m_parent + 1);
    // m_cachedRotParentToThis takes parent-frame vectors into this link's frame.
    rotation_[b] = rotation_[p] * eig(btMatrix3x3(l.m_cachedRotParentToThis)).transpose();
    com_[b] = com_[p] + rotation_[b] * eig(l.m_cachedRVector);
    const Eigen::Vector3d axis = rotation_[b] * eig(l.getAxisTop(0));
    const Eigen::Vector3d pivot = com_[b] - rotation_[b] * eig(l.m_dVector);
    // Plücker motion about the world origin: rotation about the axis through the pivot.
    motion_[b] << axis, pivot.cross(axis);
    own(b, l.m_mass, eig(l.m_inertiaLocal));
  }
  for (int i = links - 1; i >= 0; --i) {  // children come after their parents
    const auto b = static_cast<std::size_t>(i + 1);
    const auto p = static_cast<std::size_t>(mb.getLink(i).m_parent + 1);
    mass_[p] += mass_[b];
    moment_[p] += moment_[b];
    rotational_[p] += rotational_[b];
  }
}

void MassMatrix::assembleMatrix() {
  const btMultiBody& mb = body_;
  const int links = mb.getNumLinks();
  // Composite inertia of body b's subtree times a motion [w; v]: [J w + h x v; m v - h x w].
  auto force = [&](std::size_t b, const Eigen::Matrix<double, 6, 1>& s) {
    Eigen::Matrix<double, 6, 1> f;
    const Eigen::Vector3d w = s.head<3>(), v = s.tail<3>();
    f.head<3>() = rotational_[b] * w + moment_[b].cross(v);
    f.tail<3>() = mass_[b] * v - moment_[b].cross(w);
    return f;
  };
  const Eigen::Vector3d& base = com_[0];
  // Base coordinates: rotation about the base's centre of mass, then its translation.
  Eigen::Matrix<double, 6, 6> baseMotion = Eigen::Matrix<double, 6, 6>::Zero();
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector3d e = Eigen::Vector3d::Unit(k);
    baseMotion.col(k) << e, base.cross(e);
    baseMotion.col(3 + k) << Eigen::Vector3d::Zero(), e;
  }
  for (int k = 0; k < 6; ++k) {
    const Eigen::Matrix<double, 6, 1> f = force(0, baseMotion.col(k));
    m_.block<6, 1>(0, k) = baseMotion.transpose() * f;
  }
  for (int i = 0; i < links; ++i) {
    const auto b = static_cast<std::size_t>(i + 1);
    const int col = 6 + mb.getLink(i).m_dofOffset;
    const Eigen::Matrix<double, 6, 1> f = force(b, motion_[b]);
    // Only the joint itself, its ancestors and the base see this subtree's inertia.
    m_(col, col) = motion_[b].dot(f);
    for (int a = mb.getLink(i).m_parent; a >= 0; a = mb.getLink(a).m_parent) {
      const int row = 6 + mb.getLink(a).m_dofOffset;
      m_(row, col) = m_(col, row) = motion_[static_cast<std::size_t>(a + 1)].dot(f);
    }
    const Eigen::Matrix<double, 6, 1> onBase = baseMotion.transpose() * f;
    m_.block(0, col, 6, 1) = onBase;
    m_.block(col, 0, 1, 6) = onBase.transpose();
  }
}

void MassMatrix::factor() {
  // L^T D L, eliminating from the leaves up: each dof only updates entries among its ancestors, so the
  // factor lives in the packed ancestor rows (entry (i, p_t) at start_[i] + t - 1, p_1 the parent).
  const int n = size();
  for (int i = 0; i < n; ++i) {
    diagonal_[static_cast<std::size_t>(i)] = m_(i, i);
    for (int e = start_[static_cast<std::size_t>(i)]; e < start_[static_cast<std::size_t>(i) + 1]; ++e)
      lower_[static_cast<std::size_t>(e)] = m_(i, ancestor_[static_cast<std::size_t>(e)]);
  }
  double* L = lower_.data();
  for (int k = n - 1; k >= 0; --k) {
    const double dk = diagonal_[static_cast<std::size_t>(k)];
    if (!(dk > 0.0)) throw std::runtime_error("MassMatrix: M is not positive definite");
    const int ek = start_[static_cast<std::size_t>(k)];
    const int m = start_[static_cast<std::size_t>(k) + 1] - ek;
    for (int t = 0; t < m; ++t) {
      const int pt = ancestor_[static_cast<std::size_t>(ek + t)];
      const double hkt = L[ek + t];
      const double a = hkt / dk;
      diagonal_[static_cast<std::size_t>(pt)] -= hkt * a;
      double* row = L + start_[static_cast<std::size_t>(pt)];  // p_t's ancestors are p_{t+1}.. p_m
      for (int u = t + 1; u < m; ++u)
        row[u - t - 1] -= L[ek + u] * a;
      L[ek + t] = a;
    }
  }
  for (int i = 0; i < n; ++i)
    inverseDiagonal_[static_cast<std::size_t>(i)] = 1.0 / diagonal_[static_cast<std::size_t>(i)];
}

void MassMatrix::invertFactor() {
  // W = L^-1 has L's pattern too. With i's ancestors p_1 (its parent) .. p_m (the root), and p_t at
  // place t - s - 1 among p_s's ancestors: W(i, p_t) = -sum_{s <= t} L(i, p_s) W(p_s, p_t), W(p, p) = 1.
  for (int i = 0; i < size(); ++i) {
    const int e0 = start_[static_cast<std::size_t>(i)];
    const int m = start_[static_cast<std::size_t>(i) + 1] - e0;
    for (int t = 1; t <= m; ++t) {
      double sum = lower_[static_cast<std::size_t>(e0 + t - 1)];
      for (int s = 1; s < t; ++s) {
        const int ps = ancestor_[static_cast<std::size_t>(e0 + s - 1)];
        sum += lower_[static_cast<std::size_t>(e0 + s - 1)] *
               unlower_[static_cast<std::size_t>(start_[static_cast<std::size_t>(ps)] + t - s - 1)];
      }
      unlower_[static_cast<std::size_t>(e0 + t - 1)] = -sum;
    }
  }
}

void MassMatrix::assembleInverse() {
  const int n = size();
  // M^-1 = W D^-1 W^T: a rank-one term per dof k over k and its descendants (column k of W). The base's
  // six reach every dof: together they are one rank-6 product. The joints' terms are small blocks.
  for (int k = 0; k < 6; ++k) {
    baseColumns_(k, k) = 1.0;
    for (const auto& [p, e] : descendants_[static_cast<std::size_t>(k)])
      baseColumns_(p, k) = unlower_[static_cast<std::size_t>(e)];
    baseScale_(k) = inverseDiagonal_[static_cast<std::size_t>(k)];
  }
  // Column j of the rank-6 term is the six columns of W weighted by D^-1 W(j, :) (Eigen's general
  // product packed and zero-filled for this 30 x 6 x 30 product, which cost three times the arithmetic).
  const double* w = baseColumns_.data();  // column-major, n x 6
  double* inv = inverse_.data();          // column-major, symmetric
  for (int j = 0; j < n; ++j) {
    double c[6];
    for (int k = 0; k < 6; ++k)
      c[k] = w[k * n + j] * baseScale_(k);
    combineSix(n, w, c, inv + static_cast<std::ptrdiff_t>(j) * n);
  }
  for (int k = 6; k < n; ++k) {
    const auto& column = descendants_[static_cast<std::size_t>(k)];
    const std::size_t len = column.size() + 1;
    index_[0] = k;
    value_[0] = 1.0;
    for (std::size_t c = 0; c < column.size(); ++c) {
      index_[c + 1] = column[c].first;
      value_[c + 1] = unlower_[static_cast<std::size_t>(column[c].second)];
    }
    const double d = inverseDiagonal_[static_cast<std::size_t>(k)];
    for (std::size_t a = 0; a < len; ++a) {
      double* col = inv + static_cast<std::ptrdiff_t>(index_[a]) * n;
      const double va = value_[a] * d;
      for (std::size_t b = 0; b < len; ++b)
        col[index_[b]] += va * value_[b];
    }
  }
}

void MassMatrix::solve(const double* force, double* out) const {
  Eigen::Map<Eigen::VectorXd>(out, size()).noalias() =
      inverse_ * Eigen::Map<const Eigen::VectorXd>(force, size());
}

void MassMatrix::wrench(int link, const Eigen::Vector3d& moment, const Eigen::Vector3d& force, double* jac,
                        double* response) const {
  const int n = size();
  // The dofs a wrench on this link reaches: its own joint and its ancestors (the base's six included).
  const int own = link < 0 ? 5 : 6 + body_.getLink(link).m_dofOffset;
  const auto forEachDof = [&](auto&& visit) {
    visit(own);
    for (int e = start_[static_cast<std::size_t>(own)]; e < start_[static_cast<std::size_t>(own) + 1]; ++e)
      visit(ancestor_[static_cast<std::size_t>(e)]);
  };
  std::fill(jac, jac + n, 0.0);
  forEachDof([&](int d) {
    if (d < 3) {
      jac[d] = (moment - com_[0].cross(force))[d];  // torque about the base's centre of mass
    } else if (d < 6) {
      jac[d] = force[d - 3];
    } else {
      const auto& s = motion_[static_cast<std::size_t>(linkOfDof_[static_cast<std::size_t>(d)] + 1)];
      jac[d] = s.head<3>().dot(moment) + s.tail<3>().dot(force);
    }
  });
  std::fill(response, response + n, 0.0);
  forEachDof([&](int d) { addScaled(n, jac[d], inverse_.col(d).data(), response); });
}

void MassMatrix::wrenchBasis(int link, double* jac, double* response) const {
  const int n = size();
  const Eigen::Vector3d& c = centreOfMass(link);
  for (int k = 0; k < 6; ++k) {
    const Eigen::Vector3d e = Eigen::Vector3d::Unit(k % 3);
    if (k < 3) {
      wrench(link, e, Eigen::Vector3d::Zero(), jac + k * n, response + k * n);  // a pure torque
    } else {
      wrench(link, c.cross(e), e, jac + k * n, response + k * n);  // a force at the centre of mass
    }
  }
}

void MassMatrix::pointForce(int link, const Eigen::Vector3d& point, const Eigen::Vector3d& direction,
                            double* jac, double* response) const {
  wrench(link, point.cross(direction), direction, jac, response);
}

void MassMatrix::freeMotion(double dt, double* du) const {
  using Vec6 = Eigen::Matrix<double, 6, 1>;
  const btMultiBody& mb = body_;
  const double* u = mb.getVelocityVector();
  const int links = mb.getNumLinks();
  // Spatial vectors in Plücker coordinates about the world origin: motion [w; v], force [n; f].
  const auto motionCross = [](const Vec6& a, const Vec6& b) {
    Vec6 r;
    r << a.head<3>().cross(b.head<3>()), a.head<3>().cross(b.tail<3>()) + a.tail<3>().cross(b.head<3>());
    return r;
  };
  const auto forceCross = [](const Vec6& v, const Vec6& h) {
    Vec6 r;
    r << v.head<3>().cross(h.head<3>()) + v.tail<3>().cross(h.tail<3>()), v.head<3>().cross(h.tail<3>());
    return r;
  };
  const auto inertiaTimes = [this](std::size_t b, const Vec6& x) {
    Vec6 r;
    r << ownRotational_[b] * x.head<3>() + ownMoment_[b].cross(x.tail<3>()),
        ownMass_[b] * x.tail<3>() - ownMoment_[b].cross(x.head<3>());
    return r;
  };
  const auto external = [this](std::size_t b, const btVector3& force, const btVector3& torque) {
    Vec6 w;
    const Eigen::Vector3d f = eig(force);
    w << eig(torque) + com_[b].cross(f), f;
    return w;
  };
  // Velocities outwards (the base's: rotation about its centre of mass, which moves at v_c), with the
  // accelerations the velocities alone cause: the base frame's axes are the world's, so only its
  // centre moves (v_c x w); a joint's axis moves with its parent (v_parent x S).
  const Eigen::Vector3d w(u[0], u[1], u[2]), vc(u[3], u[4], u[5]);
  velocity_[0] << w, vc + com_[0].cross(w);
  bias_[0] << Eigen::Vector3d::Zero(), vc.cross(w);
  force_[0] = inertiaTimes(0, bias_[0]) + forceCross(velocity_[0], inertiaTimes(0, velocity_[0])) -
              external(0, mb.getBaseForce(), mb.getBaseTorque());
  for (int i = 0; i < links; ++i) {
    const auto b = static_cast<std::size_t>(i + 1);
    const auto p = static_cast<std::size_t>(mb.getLink(i).m_parent + 1);
    const double qd = u[6 + mb.getLink(i).m_dofOffset];
    velocity_[b] = velocity_[p] + motion_[b] * qd;
    bias_[b] = bias_[p] + motionCross(velocity_[p], motion_[b]) * qd;
    force_[b] = inertiaTimes(b, bias_[b]) + forceCross(velocity_[b], inertiaTimes(b, velocity_[b])) -
                external(b, mb.getLinkForce(i), mb.getLinkTorque(i));
  }
  // Inwards: each joint carries its subtree; the generalized forces that hold it at zero acceleration.
  for (int i = links - 1; i >= 0; --i) {
    const auto b = static_cast<std::size_t>(i + 1);
    force_[static_cast<std::size_t>(mb.getLink(i).m_parent + 1)] += force_[b];
    generalized_[6 + mb.getLink(i).m_dofOffset] = motion_[b].dot(force_[b]);
  }
  const Vec6& total = force_[0];
  generalized_.head<3>() =
      total.head<3>() - com_[0].cross(total.tail<3>());  // torque about the base's centre
  generalized_.segment<3>(3) = total.tail<3>();
  Eigen::Map<Eigen::VectorXd>(du, size()).noalias() = -dt * (inverse_ * generalized_);
}

void MassMatrix::solveUnit(int a, int b, double* out) const {
  Eigen::Map<Eigen::VectorXd> x(out, size());
  x = inverse_.col(a);
  if (b >= 0) x -= inverse_.col(b);
}

}  // namespace splkit
