#pragma once
// The least squares of a selection of the rows of an orthonormal basis: a
// shortcut for tsid's last stage when it is a posture (its 32 rows pick the
// joints' coordinates, all scaled alike, out of the 38 of y, over the 20
// directions left).
//
// B = d Z_J (m x r): rows J (m distinct rows) of Z (n x r, orthonormal
// columns), all scaled by the same d. With K the k = n - m rows not picked,
// Z_J^T Z_J = I - Z_K^T Z_K, so the normal equations of min |B u - c| are
//   d^2 (I - U^T U) u = B^T c,   U = Z_K (k x r),
// and by the Woodbury identity
//   u = (w + U^T G^-1 U w) / d^2,   w = B^T c,   G = I - U U^T (k x k).
// That is k x k work instead of a QR of the m x r block (k = 6 against
// r = 20 on the humanoid). G's eigenvalues are the 1 - sigma_i(U)^2 (and
// ones), which are also those of I - U^T U below 1, so with G = L L^T
//   sigma_min(B)^2 = d^2 lambda_min(I - U^T U) >= d^2 / |L^-1|_F^2.
// Taken only when that certifies full column rank as solveFullRankLeastSquares()
// does (sigma_min > 2 tol sqrt(m): the truncated LQ keeps every direction,
// the solution is the unique one) and when lambda_min(G) >= kMinCurvature:
// the normal equations lose a factor 1 / lambda_min of accuracy, so this
// keeps them within ~1e-13 of the QR's solution. Otherwise false: the caller
// takes the QR or the general path. Allocation-free after reserve().
#include <cmath>
#include <vector>

#include "single_entry_rows.hpp"

namespace hierarch::solvers {

class SelectionLeastSquares {
 public:
  /// Bases of up to n rows and r columns.
  void reserve(int n, int r) {
    picked_.assign(std::max(n, 1), 0);
    rest_.reserve(std::max(n, 1));
    U_ = MatrixX::Zero(std::max(n, 1), std::max(r, 1));
    G_ = MatrixX::Zero(std::max(n, 1), std::max(n, 1));
    w_ = VectorX::Zero(std::max(r, 1));
    t_ = VectorX::Zero(std::max(n, 1));
  }

  /// u = argmin |B u - c| with B (m x r) the rows `rows` describes (analysed
  /// on the stage's rows over the n coordinates of Z) times Z (n x r). True
  /// when the shortcut applies (above); u: r entries.
  bool solve(const SingleEntryRows& rows, const Eigen::Ref<const MatrixX>& Z, const Eigen::Ref<const MatrixX>& B,
             const Eigen::Ref<const VectorX>& c, double tol, Eigen::Ref<VectorX> u) {
    const int n = static_cast<int>(Z.rows()), r = static_cast<int>(Z.cols()), m = static_cast<int>(B.rows());
    if (r == 0 || m < r || !pickRows(rows, n)) return false;
    const int k = static_cast<int>(rest_.size());
    if (k >= r) return false;  // no cheaper than the QR
    const double d = rows.value(0);
    auto U = U_.topLeftCorner(k, r);
    for (int i = 0; i < k; ++i) U.row(i) = Z.row(rest_[i]);
    double inverse_norm2 = 0.0;
    if (k > 0 && !factorGram(U, inverse_norm2)) return false;
    const double lambda_min = k > 0 ? 1.0 / inverse_norm2 : 1.0;
    const double bound = 2.0 * tol * std::sqrt(static_cast<double>(m));
    if (!(lambda_min >= kMinCurvature) || !(d * d * lambda_min > bound * bound)) return false;
    auto w = w_.head(r);
    w.noalias() = B.transpose() * c;
    u = w;
    if (k > 0) {
      auto t = t_.head(k);
      t.noalias() = U * w;
      solveGram(t);
      u.noalias() += U.transpose() * t;
    }
    u /= d * d;
    return true;
  }

 private:
  // lambda_min(G) below this: the QR instead (see the top of the file).
  static constexpr double kMinCurvature = 1e-2;

  // Every row on one variable, all with the same value, on distinct
  // coordinates of Z; rest_ gets the coordinates not picked.
  bool pickRows(const SingleEntryRows& rows, int n) {
    const int m = rows.numRows();
    if (m == 0 || m > n) return false;
    const double d = rows.value(0);
    if (!(d != 0.0)) return false;
    std::fill(picked_.begin(), picked_.begin() + n, 0);
    for (int i = 0; i < m; ++i) {
      const int j = rows.column(i);
      if (j < 0 || j >= n || picked_[j] || rows.value(i) != d) return false;
      picked_[j] = 1;
    }
    rest_.clear();  // within the reserved capacity
    for (int j = 0; j < n; ++j)
      if (!picked_[j]) rest_.push_back(j);
    return true;
  }

  // G = I - U U^T = L L^T into G_'s lower triangle; |L^-1|_F^2 into
  // inverse_norm2. False when G is not numerically positive definite.
  bool factorGram(const Eigen::Ref<const MatrixX>& U, double& inverse_norm2) {
    const int k = static_cast<int>(U.rows());
    auto G = G_.topLeftCorner(k, k);
    for (int j = 0; j < k; ++j)
      for (int i = j; i < k; ++i) G(i, j) = (i == j ? 1.0 : 0.0) - U.row(i).dot(U.row(j));
    for (int j = 0; j < k; ++j) {
      double pivot = G(j, j) - G.row(j).head(j).squaredNorm();
      if (!(pivot > 0.0)) return false;
      pivot = std::sqrt(pivot);
      G(j, j) = pivot;
      for (int i = j + 1; i < k; ++i) G(i, j) = (G(i, j) - G.row(i).head(j).dot(G.row(j).head(j))) / pivot;
    }
    // |L^-1|_F^2 by columns of L^-1 (forward substitution of each unit vector).
    inverse_norm2 = 0.0;
    auto x = t_.head(k);
    for (int col = 0; col < k; ++col) {
      x.setZero();
      x[col] = 1.0;
      for (int i = col; i < k; ++i) {
        const double s = i > col ? G.row(i).segment(col, i - col).dot(x.segment(col, i - col)) : 0.0;
        x[i] = (x[i] - s) / G(i, i);
      }
      inverse_norm2 += x.squaredNorm();
    }
    return std::isfinite(inverse_norm2);
  }

  // t <- G^-1 t = L^-T L^-1 t (substitutions; k is small).
  void solveGram(Eigen::Ref<VectorX> t) const {
    const int k = static_cast<int>(t.size());
    const auto G = G_.topLeftCorner(k, k);
    for (int i = 0; i < k; ++i) t[i] = (t[i] - G.row(i).head(i).dot(t.head(i))) / G(i, i);
    for (int i = k - 1; i >= 0; --i) t[i] = (t[i] - G.col(i).tail(k - 1 - i).dot(t.tail(k - 1 - i))) / G(i, i);
  }

  std::vector<char> picked_;
  std::vector<int> rest_;
  MatrixX U_, G_;
  VectorX w_, t_;
};

}  // namespace hierarch::solvers
