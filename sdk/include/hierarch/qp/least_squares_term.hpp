#pragma once
// A weighted least-squares term  w |A x - b|^2  added to a QP's objective
// 1/2 x^T H x + g^T x (up to a constant): H += 2 w A^T A, g -= 2 w A^T b,
// over the columns A touches only. A task's rows usually touch a few of the
// variables (a motion task the accelerations, a force set-point one contact's
// wrench): the products then cost m k^2 instead of m n^2 (k touched columns
// of n) and H keeps its zero blocks, which the active-set backend's profile
// factorisation exploits. Header-only, allocation-free.
#include <Eigen/Core>

namespace hierarch {

/// The contiguous range of columns [begin, begin + size) outside which a matrix is zero.
struct ColumnSpan {
  Eigen::Index begin = 0, size = 0;
};

template <typename Derived>
ColumnSpan nonZeroColumns(const Eigen::MatrixBase<Derived>& A) {
  Eigen::Index c0 = 0, c1 = A.cols();
  while (c0 < c1 && A.col(c0).isZero(0.0)) ++c0;
  while (c1 > c0 && A.col(c1 - 1).isZero(0.0)) --c1;
  return {c0, c1 - c0};
}

/// Adds w |A x - b|^2 to (H, g); returns the span of H it wrote (size 0: none).
template <typename MatA, typename VecB>
ColumnSpan addLeastSquaresTerm(Eigen::MatrixXd& H, Eigen::VectorXd& g, const Eigen::MatrixBase<MatA>& A,
                               const Eigen::MatrixBase<VecB>& b, double weight) {
  const ColumnSpan s = nonZeroColumns(A);
  if (s.size == 0 || weight == 0.0) return {s.begin, 0};
  const auto As = A.middleCols(s.begin, s.size);
  H.block(s.begin, s.begin, s.size, s.size).noalias() += (2.0 * weight) * As.transpose() * As;
  g.segment(s.begin, s.size).noalias() -= (2.0 * weight) * As.transpose() * b;
  return s;
}

}  // namespace hierarch
