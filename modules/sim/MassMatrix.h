#pragma once

// The mass matrix of a floating-base Bullet multibody with revolute joints, and its inverse, in the
// coordinates Bullet's constraint rows use: base angular velocity and base centre-of-mass velocity in
// world axes, then one velocity per joint. A row's response to a unit impulse is M^-1 J^T.
//
// Why: Bullet computes that response with a full articulated-body pass per row (about 15 000
// instructions for the NAO), and a standing NAO has some fifty rows per step. Here M is built once per
// step from composite rigid bodies and factored as L^T D L in the tree's own sparsity (entry (i, j) is
// non-zero only if one dof is an ancestor of the other, so the factor has no fill-in; Featherstone's
// LTDL). L^-1 has the same pattern, so M^-1 = L^-1 D^-1 L^-T comes out of it in a few thousand
// multiply-adds: a joint-space row's response is then a column of it, any other row's one product.

#include <Eigen/Core>
#include <vector>

class btMultiBody;

namespace splkit {

class MassMatrix {
 public:
  // The body must have a floating base and revolute joints only (std::invalid_argument otherwise).
  explicit MassMatrix(const btMultiBody& body);

  // Recomputes and factors M for the body's current configuration (its cached link rotations and
  // offsets, which Bullet keeps current whenever joint positions change). Throws std::runtime_error if
  // M is not positive definite (a link without mass or inertia).
  void update();

  int size() const { return static_cast<int>(m_.rows()); }
  const Eigen::MatrixXd& matrix() const { return m_; }
  const Eigen::MatrixXd& inverse() const { return inverse_; }

  // out = M^-1 force, both of size() (distinct arrays): the velocity change a generalized impulse causes.
  void solve(const double* force, double* out) const;
  // out = M^-1 (e_a - e_b), the response to a unit impulse on dof a against dof b (b < 0: none).
  void solveUnit(int a, int b, double* out) const;
  // For `link` (-1: the base), as of the last update: the generalized forces of a unit torque about each
  // world axis, then of a unit force along each at the link's centre of mass (jac, 6 x size() values),
  // and the velocity changes they cause (response, 6 x size()). Any point force on the link is a
  // combination of these six.
  void wrenchBasis(int link, double* jac, double* response) const;
  // The same for one force of unit size along `direction` at the world point `point` on `link`.
  void pointForce(int link, const Eigen::Vector3d& point, const Eigen::Vector3d& direction, double* jac,
                  double* response) const;
  // The velocity change over dt from the forces and torques accumulated on the body (world frame, at
  // the centres of mass) and its velocity-product terms (Coriolis, centrifugal, gyroscopic), with no
  // joint torques and no damping: Bullet's articulated-body pass, from M^-1 and one recursive Newton-
  // Euler pass instead. du has size() values.
  void freeMotion(double dt, double* du) const;
  // The world centre of mass of `link` (-1: the base) as of the last update: the point wrenchBasis's
  // forces act at.
  const Eigen::Vector3d& centreOfMass(int link) const { return com_[static_cast<std::size_t>(link + 1)]; }

 private:
  // update's stages: each body's pose, joint motion and own and composite inertia; M from them; its
  // L^T D L factor; L^-1; and M^-1 = L^-1 D^-1 L^-T.
  void bodyInertias();
  void assembleMatrix();
  void factor();
  void invertFactor();
  void assembleInverse();
  // The generalized force of the wrench [moment about the world origin; force] on `link` (jac, size()
  // values) and the velocity change it causes (response).
  void wrench(int link, const Eigen::Vector3d& moment, const Eigen::Vector3d& force, double* jac,
              double* response) const;

  const btMultiBody& body_;
  Eigen::MatrixXd m_;
  std::vector<int> linkOfDof_;  // the link a joint dof moves (-1: base dofs)
  // L by rows, packed: dof i's ancestors (parent first; the base's six form a chain)
  // ancestor_[start_[i]..start_[i + 1]) and their entries lower_[...], and 1 / D.
  std::vector<int> start_;
  std::vector<int> ancestor_;
  std::vector<double> lower_;
  std::vector<double> diagonal_;  // D
  std::vector<double> inverseDiagonal_;
  std::vector<double> unlower_;                                // L^-1 in the same packing
  std::vector<std::vector<std::pair<int, int>>> descendants_;  // per dof: (descendant, its packed entry)
  Eigen::MatrixXd inverse_;
  Eigen::Matrix<double, Eigen::Dynamic, 6> baseColumns_;  // W's first six columns
  Eigen::Matrix<double, 6, 1> baseScale_;                 // their 1 / D
  std::vector<int> index_;                                // scratch: one column of W, packed
  std::vector<double> value_;
  // Per body (0: base, i + 1: link i), in world axes: rotation, centre of mass, joint motion, and the
  // composite (subtree) inertia about the world origin as mass, first moment and rotational part.
  std::vector<Eigen::Matrix3d> rotation_;
  std::vector<Eigen::Vector3d> com_;
  std::vector<Eigen::Matrix<double, 6, 1>> motion_;
  std::vector<double> mass_;
  std::vector<Eigen::Vector3d> moment_;
  std::vector<Eigen::Matrix3d> rotational_;
  std::vector<double> ownMass_;  // each body's own inertia, before the subtree sums
  std::vector<Eigen::Vector3d> ownMoment_;
  std::vector<Eigen::Matrix3d> ownRotational_;
  mutable std::vector<Eigen::Matrix<double, 6, 1>> velocity_, bias_, force_;  // freeMotion's scratch
  mutable Eigen::VectorXd generalized_;
};

}  // namespace splkit
