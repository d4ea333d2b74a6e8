#pragma once
// Null-space bookkeeping shared by the hqp and tsid solvers: row-pivoted
// Householder (LQ) elimination of a block of rows against the free directions
// Z, and the least-squares step in the eliminated row space.
// eliminateRowSpace() applies each reflection to Z as it is made;
// factorRowSpace() keeps them (RowSpaceReflectors), for a caller that may not
// need the rotated Z (tsid's last stage). A blocked (compact WY) update of Z,
// Z - (Z V) T V^T, was tried and measured slower at these sizes (hqp's and
// tsid's humanoid benchmarks, bases of 38-70 rows, 3-20 reflections); not kept.
#include <Eigen/Householder>
#include <algorithm>
#include <cmath>
#include <vector>

#include "hierarch/spatial/spatial_vector.hpp"

namespace hierarch::solvers {

using Block = Eigen::Block<MatrixX>;

namespace detail {
/// The squared norms of B's rows, kept in the last m entries of work (after
/// the max(m, n) + 1 the reflections use) and downdated step by step.
inline Eigen::Ref<VectorX> rowNorms(Block& B, VectorX& work) {
  const int m = static_cast<int>(B.rows());
  auto norms = work.tail(m);
  norms.setZero();
  for (int j = 0; j < B.cols(); ++j) norms += B.col(j).cwiseAbs2();
  return norms;
}

/// Step i of the row-pivoted LQ of B (m x r): brings the row whose remaining
/// part (columns i..r-1) is longest to row i, reflects that part onto its
/// first entry and applies the reflection to the rows below. False when no
/// remaining row is longer than tol. On true, the essential part of the
/// reflection is in B.row(i).tail(r - i - 1) until finishRow(). norms2: the
/// squared norms of the rows' remaining parts, downdated here (recomputed when
/// cancellation would make them inaccurate: LAPACK's dlaqp2 criterion).
inline bool pivotAndReflect(Block& B, int i, double tol, std::vector<int>& order, double& tau, double& beta, VectorX& work,
                            Eigen::Ref<VectorX> norms2) {
  const int m = static_cast<int>(B.rows()), r = static_cast<int>(B.cols());
  int best = -1;
  double best_norm2 = tol * tol;
  for (int p = i; p < m; ++p)
    if (norms2[p] > best_norm2) best_norm2 = norms2[p], best = p;
  if (best < 0) return false;
  if (best != i) {
    B.row(i).swap(B.row(best));
    std::swap(order[i], order[best]);
    std::swap(norms2[i], norms2[best]);
  }
  auto row = B.row(i).tail(r - i);
  row.makeHouseholderInPlace(tau, beta);
  const auto essential = B.row(i).tail(r - i - 1).transpose();
  if (i + 1 < m) B.block(i + 1, i, m - i - 1, r - i).applyHouseholderOnTheRight(essential, tau, work.data());
  // The reflection keeps each row's norm over columns i..r-1: the part left
  // (columns i+1..) loses B(p, i)^2. Recompute when most of it cancelled.
  constexpr double kRecompute = 1e-4;  // ~ sqrt(machine epsilon) on the norm^2 scale: dlaqp2's tol3z
  for (int p = i + 1; p < m; ++p) {
    const double before = norms2[p], left = before - B(p, i) * B(p, i);
    norms2[p] = left > kRecompute * before ? left : B.row(p).tail(r - i - 1).squaredNorm();
  }
  return true;
}

/// Row i of [L 0] after its reflection was used: beta on the diagonal, zeros right of it.
inline void finishRow(Block& B, int i, double beta) {
  B(i, i) = beta;
  B.row(i).tail(B.cols() - i - 1).setZero();
}
}  // namespace detail

/// Reduces B (m x r: rows times the free directions) to lower-trapezoidal
/// [L 0] by Householder reflections applied on the right, to B and to Z (the
/// r free directions), pivoting rows by the norm of their remaining part.
/// order[i] is the original row now in row i. Returns the rank: the first
/// `rank` columns of Z then span the directions the rows see, the others their
/// null space. Allocation-free (work: at least max(m, n) + 1 + m entries).
inline int eliminateRowSpace(Block B, Block Z, double tol, std::vector<int>& order, VectorX& work) {
  const int m = static_cast<int>(B.rows()), r = static_cast<int>(B.cols());
  for (int i = 0; i < m; ++i) order[i] = i;
  auto norms2 = detail::rowNorms(B, work);
  int rank = 0;
  for (int i = 0; i < std::min(m, r); ++i) {
    double tau = 0.0, beta = 0.0;
    if (!detail::pivotAndReflect(B, i, tol, order, tau, beta, work, norms2)) break;
    Z.rightCols(r - i).applyHouseholderOnTheRight(B.row(i).tail(r - i - 1).transpose(), tau, work.data());
    detail::finishRow(B, i, beta);
    ++rank;
  }
  return rank;
}

/// The reflections of one row-space elimination over r free directions:
/// H_i = I - tau_i v_i v_i^T, v_i = [0 (i entries); 1; essential_i], column i
/// of V (r x count, explicit zeros and unit diagonal). Z <- Z H_0 ... H_{count-1}
/// rotates the free directions as eliminateRowSpace() does.
struct RowSpaceReflectors {
  MatrixX V;
  VectorX tau;
  int count = 0;
  void reserve(int max_directions, int max_reflections) {
    V = MatrixX::Zero(std::max(max_directions, 1), std::max(max_reflections, 1));
    tau = VectorX::Zero(std::max(max_reflections, 1));
  }
};

/// eliminateRowSpace() without touching Z: the reflections are kept in q
/// (reserved for B.cols() directions and min(B.rows(), B.cols()) reflections).
/// Same pivoting, same B, same rank. Allocation-free (work: at least 2 m + 1 entries).
inline int factorRowSpace(Block B, double tol, std::vector<int>& order, RowSpaceReflectors& q, VectorX& work) {
  const int m = static_cast<int>(B.rows()), r = static_cast<int>(B.cols());
  for (int i = 0; i < m; ++i) order[i] = i;
  auto norms2 = detail::rowNorms(B, work);
  int rank = 0;
  for (int i = 0; i < std::min(m, r); ++i) {
    double tau = 0.0, beta = 0.0;
    if (!detail::pivotAndReflect(B, i, tol, order, tau, beta, work, norms2)) break;
    auto v = q.V.col(i).head(r);
    v.head(i).setZero();
    v[i] = 1.0;
    v.tail(r - i - 1) = B.row(i).tail(r - i - 1).transpose();
    q.tau[i] = tau;
    detail::finishRow(B, i, beta);
    ++rank;
  }
  q.count = rank;
  return rank;
}

/// Z (n x r) <- Z H_0 ... H_{count-1}, as eliminateRowSpace() does it (work:
/// at least n entries).
inline void applyReflectorsOnTheRight(const RowSpaceReflectors& q, Block Z, VectorX& work) {
  const int r = static_cast<int>(Z.cols());
  for (int i = 0; i < q.count; ++i)
    Z.rightCols(r - i).applyHouseholderOnTheRight(q.V.col(i).segment(i + 1, r - i - 1), q.tau[i], work.data());
}

/// u <- H_0 ... H_{count-1} u (u: r entries): the coordinates, on the free
/// directions before the elimination, of u given on the rotated ones. With it
/// Z (Q u) replaces (Z Q) u when Z Q is not needed otherwise.
inline void rotateCoordinates(const RowSpaceReflectors& q, Eigen::Ref<VectorX> u) {
  const int r = static_cast<int>(u.size());
  for (int i = q.count - 1; i >= 0; --i) {
    const auto v = q.V.col(i).segment(i, r - i);
    const double s = q.tau[i] * v.dot(u.tail(r - i));
    u.tail(r - i) -= s * v;
  }
}

/// After eliminateRowSpace: W = the first `rank` columns of the eliminated
/// rows (m x rank, destroyed), rhs = the right-hand side in row order
/// (m entries, permuted by `order` already). Leaves in rhs.head(rank) the
/// least-squares coordinates along the seen directions (exact when the rows
/// are independent, rank == m). Allocation-free.
inline void solveInEliminatedRowSpace(Block W, Eigen::Ref<VectorX> rhs, int rank, VectorX& work) {
  const int m = static_cast<int>(W.rows());
  if (rank == 0) return;
  if (rank < m) {
    // Least squares over the dependent rows: W = [L1; L2], L1 lower triangular
    // (rank x rank), L2 the m - rank dependent rows. From the last column to the
    // first, one reflection on row j and the rows of L2 moves column j's L2
    // part onto the diagonal; row j is zero right of j and L2 already is, so
    // the columns done stay done. W becomes [L1'; 0] with L1' lower triangular
    // (m - rank + 1 entries per reflection, instead of m - j for a plain QR).
    const int d = m - rank;
    auto L2 = W.bottomRows(d);
    for (int j = rank - 1; j >= 0; --j) {
      auto v = L2.col(j);
      const double sigma = v.squaredNorm();
      if (sigma == 0.0) continue;
      const double alpha = W(j, j), norm = std::sqrt(alpha * alpha + sigma);
      const double beta = alpha >= 0.0 ? -norm : norm, tau = (beta - alpha) / beta;
      v /= alpha - beta;  // the essential part; 1 on row j
      if (j > 0) {
        auto s = work.head(j);
        s.noalias() = L2.leftCols(j).transpose() * v;
        s += W.row(j).head(j).transpose();
        s *= tau;
        W.row(j).head(j) -= s.transpose();
        L2.leftCols(j).noalias() -= v * s.transpose();
      }
      const double sr = tau * (rhs[j] + v.dot(rhs.tail(d)));
      rhs[j] -= sr;
      rhs.tail(d) -= sr * v;
      W(j, j) = beta;
    }
  }
  W.topLeftCorner(rank, rank).triangularView<Eigen::Lower>().solveInPlace(rhs.head(rank));
}

}  // namespace hierarch::solvers
