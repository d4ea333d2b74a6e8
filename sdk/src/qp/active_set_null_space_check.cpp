// The null-space check of the kept working set (ActiveSetQp::null_space_check):
// when H or A changed and the kept working set nearly fills the n variables,
// the kept working set is first tried on its null space, which needs no
// factorisation of the normals in the H^-1 metric.
//
// With the working set's normals N (n x q, independent) and right-hand sides
// b, the point of the working set solves
//   min 1/2 x^T H x + g^T x   s.t.  N^T x = b.
// With the Householder QR N = Q [R; 0], Q = [Q1 Q2] (Q2: n x (n - q), a basis
// of null(N^T)):
//   x_p = Q1 R^-T b                      (N^T x_p = b),
//   (Q2^T H Q2) y = -Q2^T (H x_p + g),   x = x_p + Q2 y,
//   R u = Q1^T (H x + g)                 (H x + g = N u: Q2^T (H x + g) = 0).
// The point is the QP's optimum when every multiplier of an inequality is
// >= 0 (dual feasible) and every other constraint holds to its violation
// threshold (primal feasible): it is then accepted (the optimum is unique,
// H being positive definite, so it is the cold solve's to roundoff).
// Otherwise the hotstart goes on as before (Q1, R rebuilt in the H^-1 metric,
// the dual iterations), with nothing lost but the check.
//
// Work, in multiply-adds: the QR ~ q^2 (n - q/3), Q2 ~ 2 n q (n - q), H Q2
// ~ n^2 (n - q), the reduced Hessian ~ n (n - q)^2 / 2; against the rebuild's
// ~ n^2 q / 2 (L^-1 N) + 2 n q^2 (Gram-Schmidt twice). The check is tried when
// it is the cheaper (chooseNullSpaceCheck()): q near n, as on the levels of
// an HQP cascade whose bounds are active. The factors stay valid while H and
// A do: a re-solve with only the vectors changed (the HQP refinement steps)
// costs O(n^2).
//
// Trailing variables that no active normal touches and H does not couple to
// the others (an HQP level's padding variables, kept at zero) are solved
// apart, x_j = -g_j / H_jj: the check works on the leading `coupled`
// variables only (coupledVariables()).
#include <algorithm>
#include <cmath>

#include "hierarch/qp/active_set_qp.hpp"
#include "active_set_detail.hpp"

namespace hierarch {

// 1 + the last variable an active normal touches or H couples to another.
int ActiveSetQp::coupledVariables() const {
  const Eigen::MatrixXd& H = p_->H;
  for (int j = n_ - 1; j >= 0; --j) {
    for (int i = 0; i < n_; ++i)
      if (i != j && H(i, j) != 0.0) return j + 1;
    for (int c = 0; c < q_; ++c) {
      const int id = active_[c];
      const int k = id - n_eq_;
      if (id < n_eq_) {
        if (p_->A_eq(id, j) != 0.0) return j + 1;
      } else if (k < 2 * n_in_) {
        if (p_->A(k / 2, j) != 0.0) return j + 1;
      } else if ((k - 2 * n_in_) / 2 == j) {
        return j + 1;
      }
    }
  }
  return 0;
}

// Sets coupled_ (the variables the check would work on); true when the check
// is cheaper than the rebuild.
bool ActiveSetQp::chooseNullSpaceCheck() {
  if (2 * q_ < n_) return false;  // (never cheaper; and coupledVariables() is O(n^2) at worst)
  coupled_ = coupledVariables();
  const double n = n_, q = q_, m = coupled_, k = m - q;
  if (!(q > 0 && k >= 0)) return false;
  const double check = q * q * (m - q / 3.0) + 2.0 * m * q * k + m * m * k + 0.5 * m * k * k;
  const double rebuild = 0.5 * n * n * q + 2.0 * n * q * q;
  return check < rebuild;
}

// v = Q v (Q = H_0 H_1 ... H_{q-1}), on the first `coupled` entries.
template <typename Vector>
void ActiveSetQp::applyQ(Vector&& v) const {
  const int m = coupled_;
  for (int c = q_ - 1; c >= 0; --c) {
    const auto h = W_.col(c).segment(c, m - c);
    auto part = v.segment(c, m - c);
    part -= (beta_(c) * h.dot(part)) * h;
  }
}

// v = Q^T v, on the first `coupled` entries.
void ActiveSetQp::applyQTransposed(Eigen::VectorXd& v) const {
  const int m = coupled_;
  for (int c = 0; c < q_; ++c) {
    const auto h = W_.col(c).segment(c, m - c);
    auto part = v.segment(c, m - c);
    part -= (beta_(c) * h.dot(part)) * h;
  }
}

// Householder QR of the kept working set's normals (in the working set's
// order), Q2, the reduced Hessian and its Cholesky factor. False when a normal
// is now dependent on those before it, a side became infinite, or the reduced
// Hessian is not positive definite: the rebuild then decides.
bool ActiveSetQp::factoriseOnNullSpace() {
  const int n = coupled_, q = q_, k = n - q;  // (the variables after `coupled` are apart)
  for (int c = 0; c < q; ++c) {
    const int id = active_[c];
    if (!std::isfinite(rhs(id))) return false;
    loadNormal(id, np_);
    W_.col(c).head(n) = np_.head(n);  // (zero after n: coupledVariables())
  }
  for (int c = 0; c < q; ++c) {
    auto v = W_.col(c).segment(c, n - c);
    const double norm = v.norm();
    const double whole = std::sqrt(norm * norm + W_.col(c).head(c).squaredNorm());
    if (!(norm > active_set::kDependence * whole)) return false;
    const double alpha = v(0) >= 0.0 ? -norm : norm;
    v(0) -= alpha;  // v = x - alpha e_1, |v|^2 = 2 norm (norm + |x_0|)
    beta_(c) = 1.0 / (norm * (norm + std::abs(v(0) + alpha)));
    r_diag_(c) = alpha;
    for (int j = c + 1; j < q; ++j) {
      auto col = W_.col(j).segment(c, n - c);
      col -= (beta_(c) * v.dot(col)) * v;
    }
  }
  // Q2 = Q [0; I], the reduced Hessian Q2^T H Q2 and its Cholesky factor (lower).
  for (int j = 0; j < k; ++j) {
    auto e = Q2_.col(j).head(n);
    e.setZero();
    e(q + j) = 1.0;
    applyQ(Q2_.col(j));
  }
  if (k == 0) return true;
  const auto H = p_->H.topLeftCorner(n, n);
  // (Column by column: Eigen's matrix-matrix product allocates its blocking buffers.)
  auto Hr = Hr_.topLeftCorner(k, k);
  for (int j = 0; j < k; ++j) {
    w_.head(n).noalias() = H * Q2_.col(j).head(n);
    Hr.col(j).noalias() = Q2_.topLeftCorner(n, k).transpose() * w_.head(n);
  }
  for (int j = 0; j < k; ++j) {  // (pivots against factorise()'s threshold on this H)
    double d = Hr(j, j) - Hr.row(j).head(j).squaredNorm();
    if (!(d > min_pivot_)) return false;
    d = std::sqrt(d);
    Hr(j, j) = d;
    for (int i = j + 1; i < k; ++i) Hr(i, j) = (Hr(i, j) - Hr.row(i).head(j).dot(Hr.row(j).head(j))) / d;
  }
  return true;
}

// The point and multipliers of the working set from the null-space factors
// (this problem's vectors); true, with the solve finished Optimal, when the
// point is optimal.
bool ActiveSetQp::solveOnNullSpace(QpResult& result) {
  const int n = coupled_, q = q_, k = n - q;
  const auto H = p_->H.topLeftCorner(n, n);
  Eigen::VectorXd& x = *x_;
  // This problem's sides: one that became infinite ends the check; whether a
  // row is equality-like (its multiplier free) is read again.
  for (int c = 0; c < q; ++c) {
    const int id = active_[c];
    if (!std::isfinite(rhs(id))) return false;
    active_is_eq_[c] = isEqualityLike(id) ? 1 : 0;
  }
  for (int j = n; j < n_; ++j) x(j) = -p_->g(j) / p_->H(j, j);  // the variables apart
  // x_p = Q [R^-T b; 0].
  for (int i = 0; i < q; ++i) {
    const double dot = i > 0 ? W_.col(i).head(i).dot(s_.head(i)) : 0.0;
    s_(i) = (rhs(active_[i]) - dot) / r_diag_(i);
  }
  s_.segment(q, k).setZero();
  applyQ(s_);
  x.head(n) = s_.head(n);
  if (k > 0) {
    // y = -(Q2^T H Q2)^-1 Q2^T (H x_p + g), x = x_p + Q2 y.
    y_.head(n).noalias() = H * x.head(n);
    y_.head(n) += p_->g.head(n);
    applyQTransposed(y_);
    auto y = y_.segment(q, k);
    const auto Hr = Hr_.topLeftCorner(k, k);
    for (int i = 0; i < k; ++i) y(i) = (-y(i) - Hr.row(i).head(i).dot(y.head(i))) / Hr(i, i);
    for (int i = k - 1; i >= 0; --i) y(i) = (y(i) - Hr.col(i).segment(i + 1, k - 1 - i).dot(y.segment(i + 1, k - 1 - i))) / Hr(i, i);
    x.head(n).noalias() += Q2_.topLeftCorner(n, k) * y;
  }
  // u = R^-1 (Q^T (H x + g)).head(q); inequalities need u >= 0.
  u_.head(n).noalias() = H * x.head(n);
  u_.head(n) += p_->g.head(n);
  applyQTransposed(u_);
  for (int i = q - 1; i >= 0; --i) {
    const double dot = i + 1 < q ? W_.row(i).segment(i + 1, q - 1 - i).dot(u_.segment(i + 1, q - 1 - i)) : 0.0;
    u_(i) = (u_(i) - dot) / r_diag_(i);
  }
  for (int c = 0; c < q; ++c) {
    if (!active_is_eq_[c] && !(u_(c) >= 0.0)) return false;
    is_active_[active_[c]] = 1;
  }
  if (!x.allFinite() || mostViolated() >= 0 || !equalitiesHold()) return false;
  finish(result, QpStatus::Optimal, nullptr);
  return true;
}

}  // namespace hierarch
