// The Cholesky factorisation H = U^T U of the active-set backend: on H's
// profile (skyline) or dense, whichever is cheaper for this H.
#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>

#include "hierarch/qp/active_set_qp.hpp"
#include "active_set_detail.hpp"

namespace hierarch {

namespace {

// Automatic choice, measured (bench/qp_benchmarks.cpp, BM_QpFactorisation;
// docs/performance.md, 2026-12-22): dense wins when the profile saves less
// than this factor of the dense work. Eigen's blocked Cholesky is faster per
// multiply-add than the profile loop (dot products over columns), the more so
// for small n, where the loop's per-column overhead counts: at n = 30 dense
// won at work ratios 3.1 and 4.2 (3.5 against 4.0 and 3.8 us), the profile at
// 10; at n = 60 and 120 the profile won at every ratio down to 1.7 (72 against
// 76 us), dense at 1 (a full H: 1.3x faster).
constexpr int kSmall = 40;
constexpr double kDenseSpeedupSmall = 5.0;
constexpr double kDenseSpeedup = 1.5;

}  // namespace

// H = U^T U (L = U^T). False: H not positive definite. With f_j the first
// non-zero row of column j of H (upper triangle), U(i, j) = 0 for i < f_j: the
// substitutions with U skip those entries whichever factorisation made U.
// Work, in multiply-adds: profile ~ sum_j (j - f_j)^2 / 2, dense ~ n^3 / 6.
bool ActiveSetQp::factorise() {
  const int n = n_;
  const Eigen::MatrixXd& H = p_->H;
  double max_diag = 0.0;
  for (int j = 0; j < n; ++j) max_diag = std::max(max_diag, std::abs(H(j, j)));
  min_pivot_ = active_set::kPivot * max_diag;
  if (max_diag == 0.0) return n == 0;
  double profile_work = 0.0, dense_work = 0.0;
  for (int j = 0; j < n; ++j) {
    int f = 0;
    while (f < j && H(f, j) == 0.0) ++f;
    first_[j] = f;
    profile_work += 0.5 * static_cast<double>(j - f) * static_cast<double>(j - f);
    dense_work += 0.5 * static_cast<double>(j) * static_cast<double>(j);
  }
  bool dense = factorisation == Factorisation::Dense;
  if (factorisation == Factorisation::Automatic)
    dense = dense_work < (n <= kSmall ? kDenseSpeedupSmall : kDenseSpeedup) * profile_work;
  return dense ? factoriseDense(min_pivot_) : factoriseProfile(min_pivot_);
}

// Left-looking Cholesky on the profile: a QP whose Hessian is made of
// independent blocks (GHC: one per task) costs the sum of its blocks' cubes,
// not the cube of their sum.
bool ActiveSetQp::factoriseProfile(double min_pivot) {
  const int n = n_;
  const Eigen::MatrixXd& H = p_->H;
  for (int j = 0; j < n; ++j) {
    const int f = first_[j];
    U_.col(j).head(f).setZero();
    for (int i = f; i < j; ++i) {
      const int k0 = std::max(f, first_[i]);
      U_(i, j) = (H(i, j) - U_.col(i).segment(k0, i - k0).dot(U_.col(j).segment(k0, i - k0))) / U_(i, i);
    }
    const double pivot = H(j, j) - U_.col(j).segment(f, j - f).squaredNorm();
    if (!(pivot > min_pivot)) return false;
    U_(j, j) = std::sqrt(pivot);
  }
  return true;
}

// Eigen's blocked Cholesky, in place in U_'s leading block (no allocation:
// the LLT object wraps the block). Its zeros above the profile are exact.
bool ActiveSetQp::factoriseDense(double min_pivot) {
  const int n = n_;
  auto block = U_.topLeftCorner(n, n);
  block.triangularView<Eigen::Upper>() = p_->H.triangularView<Eigen::Upper>();
  Eigen::Ref<Eigen::MatrixXd> ref(block);
  Eigen::LLT<Eigen::Ref<Eigen::MatrixXd>, Eigen::Upper> llt(ref);
  if (llt.info() != Eigen::Success) return false;
  for (int j = 0; j < n; ++j)
    if (!(U_(j, j) * U_(j, j) > min_pivot)) return false;
  return true;
}

}  // namespace hierarch
