#pragma once
// The least squares of a tall block that certainly has full column rank, by
// Householder QR from the left: a shortcut for tsid's last stage (a posture's
// 32 rows over the 20 directions left), whose rotated basis is not needed.
//
// factorRowSpace() (row-pivoted LQ, truncated where no remaining row is longer
// than tol) keeps all r directions of B (m x r, m >= r) when
// sigma_min(B) > tol sqrt(m): after i < r steps the remaining parts of the rows
// are B's components on the r - i directions not yet taken, whose squared
// Frobenius norm is >= (r - i) sigma_min^2, so the longest of the m - i rows
// is longer than sigma_min / sqrt(m). With R the QR's triangle,
// sigma_min(B) = sigma_min(R) >= 1 / |R^-1|_F. When that bound clears
// 2 tol sqrt(m) (a factor 2 for rounding), both decompositions give the unique
// least-squares solution, equal to rounding; the QR needs no reduction of the
// dependent rows and no rotation of the coordinates. Otherwise the caller
// takes the general path. Allocation-free (work: at least r entries;
// inverse: at least r x r).
#include <cmath>

#include "hierarch/spatial/spatial_vector.hpp"

namespace hierarch::solvers {

/// min |B u - c| for B (m x r, m >= r): true with u in c.head(r) when B
/// certainly has full column rank for the rank threshold tol (above); false
/// otherwise. B and c are overwritten either way.
inline bool solveFullRankLeastSquares(Eigen::Block<MatrixX> B, Eigen::Ref<VectorX> c, double tol, MatrixX& inverse,
                                      VectorX& work) {
  const int m = static_cast<int>(B.rows()), r = static_cast<int>(B.cols());
  if (r == 0 || m < r) return false;
  for (int j = 0; j < r; ++j) {
    double tau = 0.0, beta = 0.0;
    B.col(j).tail(m - j).makeHouseholderInPlace(tau, beta);
    const auto essential = B.col(j).tail(m - j - 1);
    if (j + 1 < r) B.block(j, j + 1, m - j, r - j - 1).applyHouseholderOnTheLeft(essential, tau, work.data());
    c.tail(m - j).applyHouseholderOnTheLeft(essential, tau, work.data());
    B(j, j) = beta;
  }
  // |R^-1|_F column by column (column k of R^-1 has entries 0..k only), by
  // column-oriented back substitution (contiguous axpys on R's columns).
  const auto R = B.topLeftCorner(r, r);
  double inverse_norm2 = 0.0;
  for (int k = 0; k < r; ++k) {
    auto x = inverse.col(k).head(k + 1);
    x.setZero();
    x[k] = 1.0;
    for (int i = k; i >= 0; --i) {
      x[i] /= R(i, i);
      if (i > 0) x.head(i) -= x[i] * R.col(i).head(i);
    }
    inverse_norm2 += x.squaredNorm();
  }
  const double bound = 2.0 * tol * std::sqrt(static_cast<double>(m));
  if (!(inverse_norm2 * bound * bound < 1.0)) return false;  // also when R^-1 is not finite
  R.triangularView<Eigen::Upper>().solveInPlace(c.head(r));
  return true;
}

}  // namespace hierarch::solvers
