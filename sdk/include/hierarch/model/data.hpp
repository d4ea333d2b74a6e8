#pragma once
// Every buffer the rigid-body algorithms write, sized once from a Model. After
// construction no algorithm allocates (tests/model/no_allocation_test.cpp).
#include <Eigen/Cholesky>
#include <vector>

#include "hierarch/model/model.hpp"
#include "hierarch/spatial/origin_inertia.hpp"

namespace hierarch {

class Data {
 public:
  explicit Data(const Model& model);

  // Per body, in the body frame unless named o* (world).
  std::vector<Transform> liMi;  ///< Body pose in its parent body (or world).
  std::vector<Transform> oMi;   ///< Body pose in the world.
  std::vector<Vector6> v;       ///< Body spatial velocity.
  std::vector<Vector6> a;       ///< Body spatial acceleration (no gravity).
  std::vector<Vector6> a_gf;    ///< Same, with gravity as a base acceleration (RNEA).
  std::vector<Vector6> f;       ///< Body force transmitted by its joint (RNEA).
  std::vector<OriginInertia> composite_world;  ///< Subtree inertia, world frame (CRBA, A_G).
  std::vector<Matrix6> articulated_inertia;   ///< ABA: articulated-body inertia, body frame.
  std::vector<Vector6> articulated_bias;      ///< ABA: articulated-body bias force, body frame.
  std::vector<Vector6> velocity_product;      ///< ABA: v x (S qd), body frame.
  std::vector<Vector6> joint_force_map;       ///< ABA: U = IA S of a one-DoF joint.
  VectorX joint_pivot;                        ///< ABA: D = S^T U of a one-DoF joint.
  VectorX joint_bias;                         ///< ABA: u = tau - S^T pA.

  std::vector<Transform> oMf;   ///< Frame poses in the world.

  Matrix6X J;          ///< Joint motion subspaces in the world frame at the world origin.
  MatrixX M;           ///< Joint-space inertia matrix (symmetric, both triangles).
  /// Sparse LTL factor of M, M = L^T L, with L^T in the upper triangle
  /// (mass_matrix_ltl.hpp); only the entries of each DoF's ancestors are set.
  MatrixX M_ltl;
  /// Parent DoF of each velocity coordinate: the previous coordinate of the
  /// same joint, else the last one of the nearest ancestor joint with DoFs, -1
  /// at the root. The nonzeros of M off the diagonal are (k, ancestors of k).
  std::vector<int> parent_dof;
  /// First DoF of the run of consecutive supports that ends at DoF k: the
  /// supports of k are [support_run_start[k], k], then those of
  /// parent_dof[support_run_start[k]]. Lets the LTL walk contiguous ranges.
  std::vector<int> support_run_start;
  /// Last velocity coordinate of each body's joint or, for a joint without
  /// DoFs, of its nearest ancestor joint with DoFs; -1 when there is none.
  std::vector<int> last_dof;
  VectorX tau;         ///< RNEA output.
  VectorX nle;         ///< Nonlinear effects h(q, v) = C(q, v) v + g(q).
  VectorX g;           ///< Generalised gravity.
  VectorX ddq;         ///< Forward-dynamics output.
  VectorX rhs;         ///< Forward-dynamics scratch.
  Eigen::LLT<MatrixX> M_llt;  ///< Dense Cholesky workspace for callers; forwardDynamics uses M_ltl.

  Vector3 com = Vector3::Zero();  ///< Centre of mass, world.
  Matrix3X Jcom;                  ///< CoM Jacobian, world axes.
  std::vector<double> subtree_mass;
  std::vector<Vector3> subtree_com;  ///< World frame.
  Matrix6X Ag;                       ///< Centroidal momentum matrix [linear; angular about CoM].
};

}  // namespace hierarch
