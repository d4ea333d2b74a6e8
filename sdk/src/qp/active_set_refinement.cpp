// The last step of every solve of the active-set backend: one step of
// iterative refinement of (x, u) on the KKT system of the working set,
//   [H  -N] [dx]     [r1]      r1 = H x + g - N u   (stationarity),
//   [N^T 0] [du] = - [r2],     r2 = N^T x - b       (the active rows),
// with the factors at hand (H = L L^T, L^-1 N = Q1 R):
//   s = L^-1 r1,  y = Q1^T s - R^-T r2,  du = R^-1 y,  dx = L^-T (Q1 y - s).
// The x accumulated by the steps of the method drifts off the active rows on
// ill-conditioned H (the steps L^-T w are large and cancel); the correction
// brings it back. It is kept only when it does not increase the largest
// scaled residual of the active rows, and skipped when that is below 1e-14.
#include "hierarch/qp/active_set_qp.hpp"

namespace hierarch {

namespace {

// Active rows already holding to this (scaled) are left as they are.
constexpr double kNothingToCorrect = 1e-14;

}  // namespace

// y = H x over H's profile (upper triangle, symmetric).
void ActiveSetQp::profileProduct(const Eigen::VectorXd& x, Eigen::VectorXd& y) const {
  const Eigen::MatrixXd& H = p_->H;
  y.head(n_).setZero();
  for (int j = 0; j < n_; ++j) {
    const int f = first_[j];
    double yj = H(j, j) * x(j);
    if (j > f) {
      yj += H.col(j).segment(f, j - f).dot(x.segment(f, j - f));
      y.segment(f, j - f) += x(j) * H.col(j).segment(f, j - f);
    }
    y(j) += yj;
  }
}

// v -= N u (u by active position), through one product with A^T and A_eq^T
// (ax_ and eq_work_ hold the multipliers scattered by row).
void ActiveSetQp::subtractActiveNormals(const Eigen::VectorXd& u, Eigen::VectorXd& v) {
  ax_.head(n_in_).setZero();
  eq_work_.head(n_eq_).setZero();
  for (int k = 0; k < q_; ++k) {
    const int id = active_[k];
    const int row = id - n_eq_;
    if (id < n_eq_) {
      eq_work_(id) += u(k);
    } else if (row < 2 * n_in_) {
      ax_(row / 2) += row % 2 == 0 ? u(k) : -u(k);
    } else {
      const int b = row - 2 * n_in_;
      v(b / 2) -= b % 2 == 0 ? u(k) : -u(k);
    }
  }
  if (n_in_ > 0) v.head(n_).noalias() -= p_->A.transpose() * ax_.head(n_in_);
  if (n_eq_ > 0) v.head(n_).noalias() -= p_->A_eq.transpose() * eq_work_.head(n_eq_);
}

// True when x moved (the constraints are then to be checked again).
bool ActiveSetQp::refineOnWorkingSet(bool ax_current) {
  const int n = n_, q = q_;
  Eigen::VectorXd& x = *x_;
  const double before = activeResidual(ax_current);  // (slack_ holds the slacks)
  if (!(before > kNothingToCorrect)) return false;
  y_.head(q) = slack_.head(q);
  profileProduct(x, s_);
  s_.head(n) += p_->g;
  subtractActiveNormals(u_, s_);
  solveRTransposed(y_);
  solveLower(s_, 0);
  auto Q1 = Q_.topLeftCorner(n, q);
  d_.head(q).noalias() = Q1.transpose() * s_.head(n);
  d_.head(q) -= y_.head(q);
  z_.head(n) = -s_.head(n);
  z_.head(n).noalias() += Q1 * d_.head(q);
  solveUpper(z_);
  x_backup_.head(n) = x;
  x += z_.head(n);
  if (!(activeResidual(false) <= before)) {
    x = x_backup_.head(n);
    return false;
  }
  solveR(d_);
  u_.head(q) += d_.head(q);
  return true;
}

}  // namespace hierarch
