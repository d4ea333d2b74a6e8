#pragma once
// The null space of the hard equalities C x = d over x = [qdd | tau | w],
// computed with the torques eliminated first (as the ghc solver does).
//
// When every actuated torque tau_a is defined by an equality row in which it
// is the only torque (the actuated rows of the equation of motion,
// M_a qdd + h_a - tau - J_a^T w = 0), tau is affine in y = [qdd; w]:
//   tau = t0 + T y,      x = E y + e,   E = [I_qdd 0; T; 0 I_w],  e = [0; t0; 0].
// The other rows become rows over y, C_r y = d_r (the floating-base rows and
// the contacts: 18 rows over 50 instead of 50 over 82 on the humanoid on two
// feet). With N an orthonormal basis of null(C_r) (Householder LQ over y),
// null(C) = E null(C_r), and
//   Z = E N L^-T,     L L^T = (E N)^T (E N) = I + (T N)^T (T N)
// is an orthonormal basis of null(C) in x (the Cholesky factor of a Gram
// matrix whose eigenvalues are >= 1: well conditioned). The particular
// solution is the minimum-norm x of C x = d, as the full elimination gives:
// any solution E y_p + e projected off span(Z). Lower levels see the same
// subspace with the same Euclidean metric of x, so the cascade's results
// (seen directions, damping, least-norm level) are those of eliminating
// C directly, to rounding; the work is an LQ of 18 rows over 50 and a few
// matrix products instead of 50 Householder steps on an 82 x 82 basis.
//
// Allocation-free after reserve().
#include <Eigen/Cholesky>
#include <vector>

#include "../row_space_elimination.hpp"
#include "../torque_defining_rows.hpp"

namespace hierarch::solvers {

class TorqueEliminatedNullSpace {
 public:
  void reserve(int nv, int na, int nw, int max_rows) {
    nv_ = nv, na_ = na, nw_ = nw, ny_ = nv + nw;
    const int rows = std::max(max_rows, 1);
    Cr_ = MatrixX::Zero(rows, ny_);
    dr_ = VectorX::Zero(rows);
    Zy_ = MatrixX::Identity(ny_, ny_);
    TN_ = MatrixX::Zero(na, ny_);
    G_ = MatrixX::Zero(ny_, ny_);
    yp_ = VectorX::Zero(ny_);
    coords_ = VectorX::Zero(ny_ + na);
    order_.assign(rows, 0);
    work_ = VectorX::Zero(std::max(ny_, rows) + 1 + rows);  // eliminateRowSpace's row norms last
    torque_rows_.reserve(rows, nv, na, nw);
  }

  /// C x = d (C: rows over x = [qdd | tau | w]). Writes the minimum-norm
  /// solution (least squares over inconsistent rows: the caller checks C x = d)
  /// into x and an orthonormal basis of null(C) into the right columns of Z
  /// (nx x nx); returns their first column, i.e. the rank of C. -1 when some
  /// torque has no row defining it alone (or the inputs are not finite): the
  /// caller then eliminates C directly. `tol`: the rank threshold of C's rows.
  int eliminate(const Eigen::Ref<const MatrixX>& C, const Eigen::Ref<const VectorX>& d, double tol, MatrixX& Z,
                VectorX& x) {
    if (!torque_rows_.find(C, d)) return -1;
    const int m = reduceRows(C, d);
    Zy_.setIdentity();
    yp_.setZero();
    int rank = 0;
    if (m > 0) {
      rank = eliminateRowSpace(Cr_.block(0, 0, m, ny_), Zy_.block(0, 0, ny_, ny_), tol, order_, work_);
      for (int i = 0; i < m; ++i) work_[i] = dr_[order_[i]];
      dr_.head(m) = work_.head(m);
      solveInEliminatedRowSpace(Cr_.block(0, 0, m, rank), dr_.head(m), rank, work_);
      if (rank > 0) yp_.noalias() = Zy_.leftCols(rank) * dr_.head(rank);
    }
    const int k = ny_ - rank, nx = ny_ + na_;
    if (!orthonormalBasis(k, Z)) return -1;
    particularSolution(k, Z, x);
    return nx - k;
  }

 private:
  // The rows that define no torque, over y with tau substituted.
  int reduceRows(const Eigen::Ref<const MatrixX>& C, const Eigen::Ref<const VectorX>& d) {
    int m = 0;
    for (int r = 0; r < static_cast<int>(C.rows()); ++r) {
      if (torque_rows_.defines(r)) continue;
      dr_[m] = d[r] - torque_rows_.substitute(C.row(r), Cr_.row(m));
      ++m;
    }
    return m;
  }

  // Z.rightCols(k) = E N L^-T, N = Zy_.rightCols(k). False if the Cholesky
  // factorisation fails (non-finite rows).
  bool orthonormalBasis(int k, MatrixX& Z) {
    if (k == 0) return true;
    const auto N = Zy_.rightCols(k);
    auto TN = TN_.leftCols(k);
    TN.noalias() = torque_rows_.T() * N;
    Eigen::Ref<MatrixX> gram = G_.topLeftCorner(k, k);
    gram.setIdentity();
    gram.noalias() += TN.transpose() * TN;
    Eigen::LLT<Eigen::Ref<MatrixX>> llt(gram);
    if (llt.info() != Eigen::Success) return false;
    auto Zk = Z.rightCols(k);
    Zk.topRows(nv_) = N.topRows(nv_);
    Zk.middleRows(nv_, na_) = TN;
    Zk.bottomRows(nw_) = N.bottomRows(nw_);
    llt.matrixU().solveInPlace<Eigen::OnTheRight>(Zk);
    return true;
  }

  // x = E y_p + e, projected off span(Z.rightCols(k)): the minimum-norm solution.
  void particularSolution(int k, const MatrixX& Z, VectorX& x) {
    x.head(nv_) = yp_.head(nv_);
    x.segment(nv_, na_) = torque_rows_.t0();
    x.segment(nv_, na_).noalias() += torque_rows_.T() * yp_;
    x.tail(nw_) = yp_.tail(nw_);
    if (k == 0) return;
    auto c = coords_.head(k);
    c.noalias() = Z.rightCols(k).transpose() * x;
    x.noalias() -= Z.rightCols(k) * c;
  }

  int nv_ = 0, na_ = 0, nw_ = 0, ny_ = 0;
  TorqueDefiningRows torque_rows_;
  MatrixX Cr_, Zy_, TN_, G_;
  VectorX dr_, yp_, coords_, work_;
  std::vector<int> order_;
};

}  // namespace hierarch::solvers
