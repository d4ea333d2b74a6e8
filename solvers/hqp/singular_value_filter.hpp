#pragma once
// Singularity-robust damping of an HQP level's seen directions by numerical
// filtering (Deo & Walker 1992; Chiaverini 1997): with L (m x k) the level's
// rows on the directions it sees (A_k Z -> [L 0]) and L = U S V^T, the level
// minimises |L z + r|^2 + sum_i lambda_i^2 (v_i^T z)^2 where
//     lambda_i^2 = lambda_max^2 (1 - (s_i / eps)^2)   for s_i < eps, else 0,
// continuous in every singular value (no switch at a threshold): a direction
// seen well (s_i >= eps) is solved exactly, one seen ever more weakly gets a
// damping growing to lambda_max^2, so its gain s_i / (s_i^2 + lambda_i^2)
// stays bounded by 1 / (2 lambda_i) instead of growing as 1 / s_i near an
// algorithmic singularity.
//
// The singular values come from a one-sided (Hestenes) Jacobi SVD of L, run
// only when a cheap lower bound of the smallest one, 1 / |T^-1|_F with T the
// lower-triangular top of L, is below eps (otherwise every lambda_i is 0 and
// the level is exact, as without the filter). Allocation-free after reserve().
// The damped directions are kept (damped()), for a reference the level may be
// pulled to instead of z = 0 (damped_direction_reference.hpp).
#include <algorithm>
#include <cmath>
#include <vector>

#include "hierarch/spatial/spatial_vector.hpp"

namespace hierarch::solvers {

class SingularValueFilter {
 public:
  /// Buffers for levels of at most `rows` rows and `seen` seen directions.
  void reserve(int rows, int seen) {
    W_ = MatrixX::Zero(std::max(rows, 1), std::max(seen, 1));
    V_ = MatrixX::Zero(std::max(seen, 1), std::max(seen, 1));
    T_inv_ = MatrixX::Zero(std::max(seen, 1), std::max(seen, 1));
    damped_.reserve(std::max(seen, 1));
  }

  /// Adds 2 sum_i lambda_i^2 v_i v_i^T to H_seen (k x k, the level's seen
  /// block 2 L^T L) for L = the lower-trapezoidal m x k block. Returns the
  /// largest lambda_i^2 added (0: the level is left exact).
  template <typename LBlock, typename HBlock>
  double apply(const LBlock& L, HBlock H_seen, double eps, double lambda_max) {
    const int m = static_cast<int>(L.rows()), k = static_cast<int>(L.cols());
    damped_.clear();
    if (k == 0 || !(lambda_max > 0.0) || !(eps > 0.0)) return 0.0;
    if (W_.rows() < m || W_.cols() < k) reserve(std::max(m, int(W_.rows())), std::max(k, int(W_.cols())));  // never in a configured run
    if (smallestSingularValueBound(L) >= eps) return 0.0;
    auto W = W_.topLeftCorner(m, k);
    auto V = V_.topLeftCorner(k, k);
    W = L;
    V.setIdentity();
    jacobiSvd(W, V);
    double largest = 0.0;
    for (int i = 0; i < k; ++i) {
      const double s = W.col(i).norm();
      if (s >= eps) continue;
      const double ratio = s / eps;
      const double lambda2 = lambda_max * lambda_max * (1.0 - ratio * ratio);
      H_seen.noalias() += (2.0 * lambda2) * V.col(i) * V.col(i).transpose();
      damped_.push_back({i, s, lambda2});  // within the reserved capacity
      largest = std::max(largest, lambda2);
    }
    return largest;
  }

  /// The directions the last apply() damped: how many, each one's v_i (the
  /// first k entries are the seen coordinates), lambda_i^2 and s_i.
  int damped() const { return static_cast<int>(damped_.size()); }
  auto dampedDirection(int j) const { return V_.col(damped_[j].column); }
  double dampedLambda2(int j) const { return damped_[j].lambda2; }
  double dampedSingularValue(int j) const { return damped_[j].sigma; }

 private:
  /// 1 / |T^-1|_F <= s_min(T) <= s_min(L), T the lower-triangular top k x k of L.
  template <typename LBlock>
  double smallestSingularValueBound(const LBlock& L) {
    const int k = static_cast<int>(L.cols());
    auto X = T_inv_.topLeftCorner(k, k);
    X.setIdentity();
    for (int j = 0; j < k; ++j) {  // forward substitution, column by column
      for (int i = j; i < k; ++i) {
        double v = X(i, j);
        for (int p = j; p < i; ++p) v -= L(i, p) * X(p, j);
        if (L(i, i) == 0.0) return 0.0;
        X(i, j) = v / L(i, i);
      }
    }
    const double norm = X.norm();
    return std::isfinite(norm) && norm > 0.0 ? 1.0 / norm : 0.0;
  }

  /// One-sided Jacobi: rotates the columns of W (m x k) until they are
  /// orthogonal, accumulating the rotations in V; then W = U S, L = W V^T.
  template <typename WBlock, typename VBlock>
  static void jacobiSvd(WBlock& W, VBlock& V) {
    const int k = static_cast<int>(W.cols());
    for (int sweep = 0; sweep < kMaxSweeps; ++sweep) {
      bool rotated = false;
      for (int p = 0; p + 1 < k; ++p) {
        for (int q = p + 1; q < k; ++q) {
          const double a = W.col(p).squaredNorm(), b = W.col(q).squaredNorm(), g = W.col(p).dot(W.col(q));
          if (!(std::abs(g) > kOrthogonality * std::sqrt(a * b))) continue;
          rotated = true;
          const double zeta = (b - a) / (2.0 * g);
          const double t = (zeta >= 0.0 ? 1.0 : -1.0) / (std::abs(zeta) + std::sqrt(1.0 + zeta * zeta));
          const double c = 1.0 / std::sqrt(1.0 + t * t), s = c * t;
          rotate(W, p, q, c, s);
          rotate(V, p, q, c, s);
        }
      }
      if (!rotated) return;
    }
  }

  template <typename Block>
  static void rotate(Block& M, int p, int q, double c, double s) {
    for (int i = 0; i < M.rows(); ++i) {
      const double mp = M(i, p), mq = M(i, q);
      M(i, p) = c * mp - s * mq;
      M(i, q) = s * mp + c * mq;
    }
  }

  static constexpr int kMaxSweeps = 30;
  static constexpr double kOrthogonality = 1e-15;
  MatrixX W_, V_, T_inv_;
  struct Damped {
    int column;      // of V
    double sigma;    // s_i
    double lambda2;  // lambda_i^2
  };
  std::vector<Damped> damped_;
};

}  // namespace hierarch::solvers
