#pragma once
// Blocked (compact WY) application of a product of Householder reflections
// (Schreiber & Van Loan 1989; LAPACK's dlarft/dlarfb): with the reflections
// H_i = I - tau_i v_i v_i^T of RowSpaceReflectors,
//   H_0 H_1 ... H_{k-1} = I - V T V^T,   T upper triangular (k x k),
// so Z <- Z H_0 ... H_{k-1} is Z - (Z V) T V^T: two matrix-matrix products
// over Z instead of k matrix-vector products and k rank-one updates.
#include "row_space_elimination.hpp"

namespace hierarch::solvers {

class CompactWY {
 public:
  /// Fewer reflections than this are applied one by one (measured: no gain below).
  static constexpr int kMinBlock = 4;
  /// Up to `max_reflections` reflections, applied to bases of up to `max_basis_rows` rows.
  void reserve(int max_basis_rows, int max_reflections) {
    const int k = std::max(max_reflections, 1);
    T_ = MatrixX::Zero(k, k);
    ZV_ = MatrixX::Zero(std::max(max_basis_rows, 1), k);
    ZVT_ = ZV_;
    t_ = VectorX::Zero(k);
  }

  /// Z (n x r, r = the reflections' directions) <- Z H_0 ... H_{k-1}. Allocation-free.
  void applyOnTheRight(const RowSpaceReflectors& q, Block Z) {
    const int k = q.count, r = static_cast<int>(Z.cols()), n = static_cast<int>(Z.rows());
    if (k == 0) return;
    if (k < kMinBlock) {
      for (int i = 0; i < k; ++i)
        Z.rightCols(r - i).applyHouseholderOnTheRight(q.V.col(i).segment(i + 1, r - i - 1), q.tau[i], ZV_.data());
      return;
    }
    buildT(q, r);
    const auto V = q.V.topLeftCorner(r, k);
    auto ZV = ZV_.topLeftCorner(n, k);
    auto ZVT = ZVT_.topLeftCorner(n, k);
    ZV.noalias() = Z * V;
    ZVT.noalias() = ZV * T_.topLeftCorner(k, k).triangularView<Eigen::Upper>();
    Z.noalias() -= ZVT * V.transpose();
  }

  /// Z (r x r) <- H_0 ... H_{k-1} = I - V T V^T: the rotated basis when the
  /// free directions were the identity (the first elimination of a solve).
  void formProduct(const RowSpaceReflectors& q, Block Z) {
    const int k = q.count, r = static_cast<int>(Z.cols());
    Z.setIdentity();
    if (k == 0) return;
    buildT(q, r);
    const auto V = q.V.topLeftCorner(r, k);
    auto VT = ZVT_.topLeftCorner(r, k);
    VT.noalias() = V * T_.topLeftCorner(k, k).triangularView<Eigen::Upper>();
    Z.noalias() -= VT * V.transpose();
  }

 private:
  // T(i, i) = tau_i, T(0:i, i) = -tau_i T(0:i, 0:i) V(:, 0:i)^T v_i (v_i is zero above row i).
  void buildT(const RowSpaceReflectors& q, int r) {
    const int k = q.count;
    for (int i = 0; i < k; ++i) {
      T_(i, i) = q.tau[i];
      if (i == 0) continue;
      auto t = t_.head(i);
      t.noalias() = q.V.block(i, 0, r - i, i).transpose() * q.V.col(i).segment(i, r - i);
      t *= -q.tau[i];
      T_.col(i).head(i).noalias() = T_.topLeftCorner(i, i).triangularView<Eigen::Upper>() * t;
    }
  }

  MatrixX T_, ZV_, ZVT_;
  VectorX t_;
};

}  // namespace hierarch::solvers
