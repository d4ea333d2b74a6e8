// Goldfarb-Idnani dual active-set method. Notation of the paper: the active
// set A has q constraints with normals N (n x q) and multipliers u; with
// H = L L^T and L^-1 N = Q [R; 0], J = L^-T Q = [J1 J2] (J1: n x q). For a
// candidate constraint n_p^T x >= b_p with d = J^T n_p = [d1; d2]:
//   primal step direction  z = J2 d2          (= H^-1 (I - N N*) n_p),
//   dual step direction    r = R^-1 d1        (= N* n_p),
//   full step              t2 = -s_p / (z^T n_p) = -s_p / |d2|^2,
//   partial step           t1 = min over active inequalities with r_j > 0 of u_j / r_j.
//
// In the range space of the active set: neither J nor J2 is formed. Only Q1,
// the first q columns of Q (n x q, orthonormal), and R are kept; with
// v = L^-1 n_p (a forward substitution on H's profile):
//   d1 = Q1^T v,  w = v - Q1 d1 (= Q2 d2, |w| = |d2|),  z = L^-T w,
// and adding the constraint appends w / |w| to Q1 (Gram-Schmidt, done twice
// for orthogonality to roundoff) and [d1; |w|] to R. An iteration costs O(n q)
// plus two substitutions with L, instead of the O(n^2) of J's rotations: the
// working matrix grows with the active constraints, not with n, and a block
// diagonal H (GHC: one block per task) keeps its substitutions per block.
//
// This file: the steps of the method and the cold solve. The factorisation
// of H, the hotstart and the final refinement are in active_set_factorisation.cpp,
// active_set_hotstart.cpp and active_set_refinement.cpp.
#include "hierarch/qp/active_set_qp.hpp"
#include "qp_vector_validation.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "active_set_detail.hpp"

namespace hierarch {

using active_set::kDependence;
using active_set::kInf;
using active_set::kWaive;

namespace {

// Assigns without growing the string when its capacity suffices (real-time paths).
void setMessage(std::string& message, const char* text) { message.assign(text); }

// "lower side of row 3" etc., into a caller's buffer (no allocation).
void describeConstraint(int id, int n_eq, int n_in, char* out, std::size_t size) {
  if (id < n_eq) {
    std::snprintf(out, size, "equality row %d", id);
  } else if (id < n_eq + 2 * n_in) {
    const int k = id - n_eq;
    std::snprintf(out, size, "%s side of row %d", k % 2 == 0 ? "lower" : "upper", k / 2);
  } else {
    const int k = id - n_eq - 2 * n_in;
    std::snprintf(out, size, "%s bound of x[%d]", k % 2 == 0 ? "lower" : "upper", k / 2);
  }
}

// Rows per block in the fused Givens sweeps (fastest of 4..64 measured at n = 300).
constexpr int kRowBlock = 32;

// The Givens rotation (c, s) with c a + s b = h, -s a + c b = 0 (h = +-|(a, b)|).
inline void givens(double a, double b, double& c, double& s, double& h) {
  if (b == 0.0) {
    c = 1.0;
    s = 0.0;
    h = a;
    return;
  }
  const double scale = std::max(std::abs(a), std::abs(b));
  const double as = a / scale, bs = b / scale;
  h = scale * std::sqrt(as * as + bs * bs);
  c = a / h;
  s = b / h;
}

// Applies a chain of rotations to the columns of Q1 (n rows, column stride ld):
// for j = first .. last - 1, columns (j, j+1) <- (c_j J_j + s_j J_{j+1},
// -s_j J_j + c_j J_{j+1}). Each row block is swept once with the running
// column kept in registers, instead of reading and writing two whole columns
// per rotation.
template <int Block>
inline void chainUpBlock(double* J, int ld, int row, int first, int last, const double* c, const double* s) {
  double carry[Block];
  for (int r = 0; r < Block; ++r) carry[r] = J[static_cast<std::ptrdiff_t>(first) * ld + row + r];
  for (int j = first; j < last; ++j) {
    double* cur = J + static_cast<std::ptrdiff_t>(j) * ld + row;
    const double* next = J + static_cast<std::ptrdiff_t>(j + 1) * ld + row;
    const double cj = c[j], sj = s[j];
    for (int r = 0; r < Block; ++r) {
      const double b = next[r];
      cur[r] = cj * carry[r] + sj * b;
      carry[r] = -sj * carry[r] + cj * b;
    }
  }
  double* out = J + static_cast<std::ptrdiff_t>(last) * ld + row;
  for (int r = 0; r < Block; ++r) out[r] = carry[r];
}

void rotateChainUp(double* J, int ld, int n, int first, int last, const double* c, const double* s) {
  int row = 0;
  for (; row + kRowBlock <= n; row += kRowBlock) chainUpBlock<kRowBlock>(J, ld, row, first, last, c, s);
  for (; row + 2 <= n; row += 2) chainUpBlock<2>(J, ld, row, first, last, c, s);
  for (; row < n; ++row) chainUpBlock<1>(J, ld, row, first, last, c, s);
}

}  // namespace

void ActiveSetQp::reserve(int n, int n_eq, int n_in) {
  n = std::max(n, 0);
  n_eq = std::max(n_eq, 0);
  n_in = std::max(n_in, 0);
  cap_n_ = n;
  cap_eq_ = n_eq;
  cap_in_ = n_in;
  U_.setZero(n, n);
  first_.assign(static_cast<std::size_t>(n), 0);
  Q_.setZero(n, n);
  R_.setZero(n, n);
  d_.setZero(n);
  z_.setZero(n);
  r_.setZero(n);
  u_.setZero(n + 1);
  gc_.setZero(n);
  gs_.setZero(n);
  np_.setZero(n);
  w_.setZero(n);
  ax_.setZero(n_in);
  norm_eq_.setZero(n_eq);
  norm_in_.setZero(n_in);
  active_.assign(static_cast<std::size_t>(n) + 1, -1);
  active_is_eq_.assign(static_cast<std::size_t>(n) + 1, 0);
  is_active_.assign(static_cast<std::size_t>(n_eq) + 2 * static_cast<std::size_t>(n_in) + 2 * n, 0);
  s_.setZero(n);
  y_.setZero(n);
  x_backup_.setZero(n);
  slack_.setZero(n);
  eq_work_.setZero(n_eq);
  H_kept_.setZero(n, n);
  A_eq_kept_.setZero(n_eq, n);
  A_kept_.setZero(n_in, n);
  W_.setZero(n, n);
  Q2_.setZero(n, n);
  Hr_.setZero(n, n);
  beta_.setZero(n);
  r_diag_.setZero(n);
  kept_ = false;
  q_ = 0;
}

std::vector<int> ActiveSetQp::activeSet() const {
  return std::vector<int>(active_.begin(), active_.begin() + q_);
}

bool ActiveSetQp::isEqualityLike(int id) const {
  if (id < n_eq_) return true;
  id -= n_eq_;
  if (id < 2 * n_in_) {
    const int i = id / 2;
    return p_->l(i) == p_->u(i);
  }
  const int j = (id - 2 * n_in_) / 2;
  return p_->lb(j) == p_->ub(j);
}

double ActiveSetQp::rhs(int id) const {
  if (id < n_eq_) return p_->b_eq(id);
  id -= n_eq_;
  if (id < 2 * n_in_) return (id % 2 == 0) ? p_->l(id / 2) : -p_->u(id / 2);
  id -= 2 * n_in_;
  return (id % 2 == 0) ? p_->lb(id / 2) : -p_->ub(id / 2);
}

double ActiveSetQp::normalNorm(int id) const {
  if (id < n_eq_) return norm_eq_(id);
  id -= n_eq_;
  if (id < 2 * n_in_) return norm_in_(id / 2);
  return 1.0;
}

double ActiveSetQp::slack(int id) const {
  const Eigen::VectorXd& x = *x_;
  if (id < n_eq_) return p_->A_eq.row(id).dot(x) - p_->b_eq(id);
  id -= n_eq_;
  if (id < 2 * n_in_) {
    const int i = id / 2;
    const double ax = p_->A.row(i).dot(x);
    return (id % 2 == 0) ? ax - p_->l(i) : p_->u(i) - ax;
  }
  id -= 2 * n_in_;
  const int j = id / 2;
  return (id % 2 == 0) ? x(j) - p_->lb(j) : p_->ub(j) - x(j);
}

double ActiveSetQp::violationThreshold(int id) const {
  return tol_ * std::max(1.0, normalNorm(id) + std::abs(rhs(id)));
}

// For a candidate n_p = N r depending on the active normals (r_ holds r): the
// slack it inherits from the active constraints, each satisfied to its
// violation threshold, amplified by kWaive for the roundoff of the steps taken
// at an ill-conditioned vertex.
double ActiveSetQp::waiveThreshold(int id) const {
  double inherited = violationThreshold(id);
  for (int j = 0; j < q_; ++j) inherited += std::abs(r_(j)) * violationThreshold(active_[j]);
  return kWaive * inherited;
}

// v = L^-1 b in place (L = U^T: forward substitution on the profile), from
// row `from` on (the entries of b before it are zero).
void ActiveSetQp::solveLower(Eigen::VectorXd& b, int from) const {
  for (int j = from; j < n_; ++j) {
    const int f = std::max(first_[j], from);
    double v = b(j);
    if (j > f) v -= U_.col(j).segment(f, j - f).dot(b.segment(f, j - f));
    b(j) = v / U_(j, j);
  }
}

// z = L^-T w in place (back substitution with U on the profile).
void ActiveSetQp::solveUpper(Eigen::VectorXd& w) const {
  for (int k = n_ - 1; k >= 0; --k) {
    if (w(k) == 0.0) continue;
    w(k) /= U_(k, k);
    const int f = first_[k];
    if (k > f) w.segment(f, k - f) -= w(k) * U_.col(k).segment(f, k - f);
  }
}

// v = L^-1 n_p, d1 = Q1^T v into d_.head(q), w = v - Q1 d1 into w_; returns
// |v| (= |d|). Gram-Schmidt twice: w orthogonal to Q1 to roundoff.
double ActiveSetQp::computeD(int id) {
  solveLower(np_, loadNormal(id, np_));
  return projectOut();
}

// v.head(n) = the normal of constraint id; returns the index of its first
// possibly non-zero entry (j for a bound on x_j, else 0).
int ActiveSetQp::loadNormal(int id, Eigen::VectorXd& v) const {
  const int n = n_;
  if (id < n_eq_) {
    v.head(n) = p_->A_eq.row(id).transpose();
    return 0;
  }
  const int k = id - n_eq_;
  if (k < 2 * n_in_) {
    v.head(n) = p_->A.row(k / 2).transpose();
    if (k % 2 == 1) v.head(n) = -v.head(n);
    return 0;
  }
  const int j = (k - 2 * n_in_) / 2;
  v.head(n).setZero();
  v(j) = ((k - 2 * n_in_) % 2 == 1) ? -1.0 : 1.0;
  return j;
}

// With v = L^-1 n_p in np_: d1 = Q1^T v into d_.head(q), w = v - Q1 d1 into
// w_ (Gram-Schmidt twice: orthogonal to Q1 to roundoff); returns |v|.
double ActiveSetQp::projectOut() {
  const int n = n_, q = q_;
  const auto v = np_.head(n);
  const double v_norm = v.norm();
  auto w = w_.head(n);
  w = v;
  auto d1 = d_.head(q);
  if (q > 0) {
    auto Q1 = Q_.topLeftCorner(n, q);
    d1.noalias() = Q1.transpose() * w;
    w.noalias() -= Q1 * d1;
    auto again = r_.head(q);  // scratch: r_ is computed from d1 afterwards
    again.noalias() = Q1.transpose() * w;
    w.noalias() -= Q1 * again;
    d1 += again;
  }
  return v_norm;
}

// Adds the constraint of the last computeD() (d1 in d_, w in w_, |w| = w_norm)
// as active position q: Q1 gains w / |w|, R the column [d1; |w|].
void ActiveSetQp::appendToFactorisation(int id, bool equality, double w_norm) {
  const int n = n_, q = q_;
  Q_.col(q).head(n) = w_.head(n) / w_norm;
  for (int i = 0; i < q; ++i) R_(i, q) = d_(i);
  R_(q, q) = w_norm;
  active_[q] = id;
  active_is_eq_[q] = equality ? 1 : 0;
  is_active_[id] = 1;
  q_ = q + 1;
}

// Removes active position k; u_ and active_ entries k+1..q (q included: the
// multiplier of the constraint being added) move down by one.
void ActiveSetQp::dropFromFactorisation(int k) {
  const int n = n_, q = q_;
  is_active_[active_[k]] = 0;
  for (int j = k; j < q; ++j) {
    active_[j] = active_[j + 1];
    active_is_eq_[j] = active_is_eq_[j + 1];
    u_(j) = u_(j + 1);
  }
  // Shift the columns of R left; R becomes upper Hessenberg from column k.
  for (int j = k; j < q - 1; ++j)
    for (int i = 0; i <= j + 1; ++i) R_(i, j) = R_(i, j + 1);
  // Restore the triangle row by row; the rotations act on columns j, j+1 of J.
  double* c = gc_.data();
  double* s = gs_.data();
  for (int j = k; j < q - 1; ++j) {
    double h;
    givens(R_(j, j), R_(j + 1, j), c[j], s[j], h);
    R_(j, j) = h;
    R_(j + 1, j) = 0.0;
    for (int col = j + 1; col < q - 1; ++col) {
      const double ra = R_(j, col), rb = R_(j + 1, col);
      R_(j, col) = c[j] * ra + s[j] * rb;
      R_(j + 1, col) = -s[j] * ra + c[j] * rb;
    }
  }
  if (k < q - 1) rotateChainUp(Q_.data(), static_cast<int>(Q_.outerStride()), n, k, q - 1, c, s);
  q_ = q - 1;
}

// One constraint through steps 2 and 3 of the method: partial steps (each
// drops one active inequality) until a full step adds it.
ActiveSetQp::AddOutcome ActiveSetQp::addConstraint(int id, bool equality) {
  const int n = n_;
  Eigen::VectorXd& x = *x_;
  u_(q_) = 0.0;
  for (;;) {
    if (iterations_ >= options.max_iterations) return AddOutcome::IterationLimit;
    const int q = q_;
    const double d_norm = computeD(id);
    const double s = slack(id);
    const double d2_norm = w_.head(n).norm();
    const bool dependent = !(d2_norm > kDependence * d_norm);

    // r = R^-1 d1 (back substitution, column oriented).
    auto r = r_.head(q);
    r = d_.head(q);
    solveR(r_);

    // An equality depending on the active ones (only equalities are active in
    // the equality phase) is implied or contradicts them.
    if (equality && dependent)
      return std::abs(s) <= violationThreshold(id) ? AddOutcome::Dependent : AddOutcome::Infeasible;

    // Partial step: the first active inequality whose multiplier reaches zero
    // (none in the equality phase). Multipliers are >= 0 up to roundoff.
    double t1 = kInf;
    int block = -1;
    for (int j = 0; j < q && !equality; ++j) {
      if (active_is_eq_[j] || !(r(j) > 0.0)) continue;
      const double ratio = std::max(u_(j), 0.0) / r(j);
      if (ratio < t1) {
        t1 = ratio;
        block = j;
      }
    }

    // Full step: the one that makes the constraint hold with equality.
    double t2 = kInf;
    if (!dependent) {
      t2 = -s / (d2_norm * d2_norm);
      if (!equality) t2 = std::max(t2, 0.0);
      z_.head(n) = w_.head(n);
      solveUpper(z_);
    }

    if (t2 == kInf && t1 == kInf) {
      // n_p depends on the active normals (n_p = N r) and no active inequality
      // can be dropped. At a degenerate vertex (several constraints active, H
      // ill-conditioned) the slack of such a constraint is the combination
      // sum r_j s_j of the active slacks plus roundoff of the steps: a
      // violation within the amplified tolerances of the active constraints is
      // not a proof of infeasibility. The constraint is then waived (implied by
      // the active ones to their accuracy) and re-checked before returning.
      if (!equality && -s <= waiveThreshold(id)) return AddOutcome::Waived;
      return AddOutcome::Infeasible;
    }
    ++iterations_;
    if (t2 == kInf) {  // Dual step only: n_p depends on the active normals.
      u_.head(q) -= t1 * r;
      u_(q) += t1;
      dropFromFactorisation(block);
      continue;
    }
    const double t = std::min(t1, t2);
    x.noalias() += t * z_.head(n);
    u_.head(q) -= t * r;
    u_(q) += t;
    if (t2 <= t1) {
      appendToFactorisation(id, equality, d2_norm);
      return AddOutcome::Added;
    }
    u_(block) = 0.0;
    dropFromFactorisation(block);
  }
}

// The most violated inequality side that is not active (-1: none), by
// distance -s / |n| among those with -s > violationThreshold.
int ActiveSetQp::mostViolated() {
  int best = -1;
  double best_distance = 0.0;
  const auto consider = [&](int id, double s, double norm, double b) {
    if (is_active_[id]) return;
    if (!(-s > tol_ * std::max(1.0, norm + std::abs(b)))) return;
    const double distance = norm > 0.0 ? -s / norm : std::numeric_limits<double>::max();
    if (distance > best_distance) {
      best_distance = distance;
      best = id;
    }
  };
  const Eigen::VectorXd& x = *x_;
  if (n_in_ > 0) {
    ax_.head(n_in_).noalias() = p_->A * x;
    for (int i = 0; i < n_in_; ++i) {
      const double l = p_->l(i), u = p_->u(i);
      if (l == u) continue;
      const int id = n_eq_ + 2 * i;
      if (l != -kInf) consider(id, ax_(i) - l, norm_in_(i), l);
      if (u != kInf) consider(id + 1, u - ax_(i), norm_in_(i), u);
    }
  }
  if (has_bounds_) {
    for (int j = 0; j < n_; ++j) {
      const double lb = p_->lb(j), ub = p_->ub(j);
      if (lb == ub) continue;
      const int id = n_eq_ + 2 * n_in_ + 2 * j;
      if (lb != -kInf) consider(id, x(j) - lb, 1.0, lb);
      if (ub != kInf) consider(id + 1, ub - x(j), 1.0, ub);
    }
  }
  return best;
}

// 1/2 x^T H x + g^T x over H's profile (upper triangle, as factorised):
// x^T H x = sum_j H_jj x_j^2 + 2 sum_j x_j sum_{f_j <= i < j} H_ij x_i.
double ActiveSetQp::profileObjective(const Eigen::VectorXd& x) const {
  const Eigen::MatrixXd& H = p_->H;
  double value = 0.0;
  for (int j = 0; j < n_; ++j) {
    const int f = first_[j];
    const double off = j > f ? H.col(j).segment(f, j - f).dot(x.segment(f, j - f)) : 0.0;
    value += x(j) * (0.5 * H(j, j) * x(j) + off + p_->g(j));
  }
  return value;
}

// The slacks n^T x - b of the working set into out (position k: active_[k]),
// with one product A x (in ax_; ax_current: ax_ already holds it, as after
// mostViolated()) rather than a strided row product per row.
void ActiveSetQp::activeSlacks(Eigen::VectorXd& out, bool ax_current) {
  const Eigen::VectorXd& x = *x_;
  bool rows = false;
  for (int k = 0; k < q_ && !rows; ++k) rows = active_[k] >= n_eq_ && active_[k] < n_eq_ + 2 * n_in_;
  if (rows && !ax_current) ax_.head(n_in_).noalias() = p_->A * x;
  for (int k = 0; k < q_; ++k) {
    const int id = active_[k];
    const int row = id - n_eq_;
    if (id < n_eq_ || row >= 2 * n_in_)
      out(k) = slack(id);
    else
      out(k) = row % 2 == 0 ? ax_(row / 2) - p_->l(row / 2) : p_->u(row / 2) - ax_(row / 2);
  }
}

// The largest scaled residual |n^T x - b| / max(1, |n| + |b|) of the working set.
double ActiveSetQp::activeResidual(bool ax_current) {
  activeSlacks(slack_, ax_current);
  double worst = 0.0;
  for (int k = 0; k < q_; ++k) {
    const int id = active_[k];
    worst = std::max(worst, std::abs(slack_(k)) / std::max(1.0, normalNorm(id) + std::abs(rhs(id))));
  }
  return worst;
}

// u = R^-1 u in place on the first q entries (back substitution, by columns).
void ActiveSetQp::solveR(Eigen::VectorXd& v) const {
  for (int k = q_ - 1; k >= 0; --k) {
    v(k) /= R_(k, k);
    if (k > 0) v.head(k) -= v(k) * R_.col(k).head(k);
  }
}

// v = R^-T v in place on the first q entries (forward substitution with R^T).
void ActiveSetQp::solveRTransposed(Eigen::VectorXd& v) const {
  for (int i = 0; i < q_; ++i) {
    const double dot = i > 0 ? R_.col(i).head(i).dot(v.head(i)) : 0.0;
    v(i) = (v(i) - dot) / R_(i, i);
  }
}

void ActiveSetQp::computeNorms() {
  for (int i = 0; i < n_eq_; ++i) norm_eq_(i) = p_->A_eq.row(i).norm();
  for (int i = 0; i < n_in_; ++i) norm_in_(i) = p_->A.row(i).norm();
}

QpStatus ActiveSetQp::solve(const QpProblem& problem, QpResult& result) {
  result.iterations = 0;
  result.objective = 0.0;
  // Matrices bitwise equal to the kept (validated) copies: only the vectors are checked.
  same_matrices_ = matchesKeptMatrices(problem);
  if (!(same_matrices_ ? validateQpVectors(problem, result) : validateQpProblem(problem, result))) {
    kept_ = false;
    return result.status;
  }
  const int n = problem.numVariables();
  const int n_eq = problem.numEqualities();
  const int n_in = problem.numInequalities();
  if (n > cap_n_ || n_eq > cap_eq_ || n_in > cap_in_)
    reserve(std::max(n, cap_n_), std::max(n_eq, cap_eq_), std::max(n_in, cap_in_));

  p_ = &problem;
  x_ = &result.x;
  n_ = n;
  n_eq_ = n_eq;
  n_in_ = n_in;
  iterations_ = 0;
  has_bounds_ = problem.lb.size() != 0;
  tol_ = options.tolerance > 0.0 ? options.tolerance : 1e-9;
  if (result.x.size() != n) result.x.resize(n);
  const std::size_t num_ids = static_cast<std::size_t>(n_eq) + 2 * static_cast<std::size_t>(n_in) + 2 * n;
  std::fill(is_active_.begin(), is_active_.begin() + num_ids, 0);

  int spent = 0;  // Iterations of a hotstart that fell back.
  QpStatus status = QpStatus::NumericalError;
  if (canHotstart()) {
    if (solveHot(result, status)) {
      p_ = nullptr;
      x_ = nullptr;
      return status;
    }
    ++counts_.fallbacks;
    spent = iterations_;
    std::fill(is_active_.begin(), is_active_.begin() + num_ids, 0);
  } else {
    ++counts_.cold;
  }
  status = solveCold(result);
  result.iterations += spent;
  p_ = nullptr;
  x_ = nullptr;
  return status;
}

// From scratch: factorise H, x = -H^-1 g, the equalities, then the inequalities.
QpStatus ActiveSetQp::solveCold(QpResult& result) {
  Eigen::VectorXd& x = result.x;
  q_ = 0;
  iterations_ = 0;
  hot_since_rebuild_ = 0;
  kept_ = false;
  kept_copy_ = false;
  range_current_ = true;
  null_space_current_ = false;
  if (!factorise()) {
    x.setZero();
    result.status = QpStatus::InvalidInput;
    result.message = "H is not positive definite: the active-set backend needs a strictly convex QP";
    return result.status;
  }
  computeNorms();
  changed_streak_ = 0;
  if (warm_start) keepMatrices();

  // Unconstrained minimum x = -H^-1 g = -U^-1 U^-T g.
  x = -p_->g;
  solveLower(x, 0);
  solveUpper(x);
  const QpStatus status = addEqualities(result);
  if (status != QpStatus::Optimal) return status;
  return iterate(result);
}

// Adds A_eq, then rows with l == u, then bounds with lb == ub. Returns Optimal
// when all are added (or redundant), else the finished failure.
QpStatus ActiveSetQp::addEqualities(QpResult& result) {
  for (int id = 0; id < n_eq_ + 2 * n_in_ + 2 * (has_bounds_ ? n_ : 0); ++id) {
    if (id >= n_eq_ && ((id - n_eq_) % 2 == 1 || !isEqualityLike(id))) continue;
    switch (addConstraint(id, true)) {
      case AddOutcome::Added:
      case AddOutcome::Dependent:  // Consistent with the others: redundant.
      case AddOutcome::Waived:     // (inequalities only)
        break;
      case AddOutcome::Infeasible: {
        char what[64], message[128];
        describeConstraint(id, n_eq_, n_in_, what, sizeof what);
        std::snprintf(message, sizeof message, "infeasible: %s contradicts the equalities before it", what);
        return finish(result, QpStatus::Infeasible, message);
      }
      case AddOutcome::IterationLimit:
        return finish(result, QpStatus::IterationLimit, "iteration limit reached");
    }
  }
  return QpStatus::Optimal;
}

// From a dual feasible iterate: the most violated inequality, repeatedly, until
// none is violated; then the refinement on the working set and a re-check.
QpStatus ActiveSetQp::iterate(QpResult& result) {
  const int num_ids = n_eq_ + 2 * n_in_ + 2 * (has_bounds_ ? n_ : 0);
  int num_waived = 0, rechecks = 0, refinements = 0;
  for (;;) {
    int id = mostViolated();
    if (id < 0 && num_waived > 0) {
      // Steps taken after a waiver may have moved a waived constraint: re-check
      // them (by slack, as when they were waived; is_active_ 2 -> 0 lets
      // mostViolated() pick them again when they are violated).
      bool any = false;
      for (int k = 0; k < num_ids; ++k) {
        if (is_active_[k] != 2) continue;
        is_active_[k] = 0;
        if (-slack(k) > violationThreshold(k)) any = true;
      }
      num_waived = 0;
      if (any && rechecks++ < 3) continue;
      id = -1;
    }
    if (id < 0 && refinements < active_set::kMaxRefinements) {
      ++refinements;  // (x unchanged since mostViolated() computed A x into ax_)
      if (refineOnWorkingSet(true)) id = mostViolated();
    }
    if (id < 0) return finish(result, QpStatus::Optimal, nullptr);
    switch (addConstraint(id, false)) {
      case AddOutcome::Added:
        break;
      case AddOutcome::Waived:
        is_active_[id] = 2;
        ++num_waived;
        break;
      case AddOutcome::Dependent:
      case AddOutcome::Infeasible: {
        char what[64], message[160];
        describeConstraint(id, n_eq_, n_in_, what, sizeof what);
        std::snprintf(message, sizeof message,
                      "infeasible: %s is violated and no step can satisfy it with the active constraints", what);
        return finish(result, QpStatus::Infeasible, message);
      }
      case AddOutcome::IterationLimit:
        return finish(result, QpStatus::IterationLimit, "iteration limit reached");
    }
  }
}

QpStatus ActiveSetQp::finish(QpResult& result, QpStatus status, const char* message) {
  result.status = status;
  result.iterations = iterations_;
  result.objective = profileObjective(result.x);
  if (message == nullptr)
    result.message.clear();
  else
    setMessage(result.message, message);
  kept_ = status == QpStatus::Optimal && warm_start;
  kept_n_ = n_;
  kept_eq_ = n_eq_;
  kept_in_ = n_in_;
  kept_bounds_ = has_bounds_;
  return status;
}

}  // namespace hierarch
