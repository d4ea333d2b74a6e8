// Hotstart of the active-set backend: the next solve starts from the previous
// optimal solve's working set and factors instead of from scratch.
//
// With H = L L^T and L^-1 N = Q1 R for the working set's normals N and
// right-hand sides b, the point of the working set (the minimiser of the
// objective with those constraints held as equalities) and its multipliers are
//   s = L^-1 g,   y = Q1^T s + R^-T b,   x = L^-T (Q1 y - s),   u = R^-1 y
// (then H x + g = N u and N^T x = b). An active inequality whose multiplier is
// negative is dropped (Givens rotations on Q1 and R, as in the method) and y,
// u recomputed, until every multiplier has its sign: (x, working set) is then
// a dual feasible start of the Goldfarb-Idnani iterations, which add the
// violated constraints (and drop others on the way) as from any such start.
// When H or A changed, H is refactorised and Q1, R rebuilt from the working
// set's normals in one pass (Gram-Schmidt, twice, column by column; normals
// now dependent are left out) before the same steps.
#include <cmath>
#include <cstring>

#include "hierarch/qp/active_set_qp.hpp"
#include "active_set_detail.hpp"

namespace hierarch {

bool ActiveSetQp::canHotstart() const {
  return warm_start && kept_ && kept_n_ == n_ && kept_eq_ == n_eq_ && kept_in_ == n_in_ &&
         kept_bounds_ == has_bounds_;
}

// True when the solve ended Optimal from the kept state; false: solve cold.
bool ActiveSetQp::solveHot(QpResult& result, QpStatus& status) {
  iterations_ = 0;
  if (same_matrices_) {
    ++counts_.hot;
    changed_streak_ = 0;
    if (null_space_current_ && checkOnNullSpace(result, status)) return true;
    if (!range_current_ || ++hot_since_rebuild_ >= active_set::kRebuildPeriod) {
      hot_since_rebuild_ = 0;
      rebuildWorkingSet();  // (U_ is current: the matrices are those it was factorised from)
    }
  } else {
    ++counts_.refactorised;
    ++changed_streak_;
    hot_since_rebuild_ = 0;
    kept_copy_ = false;
    null_space_current_ = false;
    if (!factorise()) return false;
    computeNorms();
    if (changed_streak_ < active_set::kCopyStreak || changed_streak_ % active_set::kCopyStreak == 0) keepMatrices();
    if (null_space_check && chooseNullSpaceCheck()) {
      null_space_current_ = factoriseOnNullSpace();
      if (null_space_current_ && checkOnNullSpace(result, status)) {
        range_current_ = false;
        return true;
      }
    }
    rebuildWorkingSet();
  }
  range_current_ = true;
  null_space_current_ = false;  // the dual iterations change the working set
  refreshWorkingSet();
  pointFromWorkingSet();
  status = iterate(result);
  return status == QpStatus::Optimal && equalitiesHold();
}

// The null-space check's point (active_set_null_space_check.cpp); on failure
// the working set's flags are cleared for the rebuild.
bool ActiveSetQp::checkOnNullSpace(QpResult& result, QpStatus& status) {
  if (solveOnNullSpace(result)) {
    ++counts_.null_space;
    status = QpStatus::Optimal;
    return true;
  }
  ++counts_.null_space_refused;
  for (int k = 0; k < q_; ++k) is_active_[active_[k]] = 0;
  return false;
}

// Bitwise: the kept factors are those of these very matrices. (A relative
// tolerance would need the factors of nearby matrices to be corrected, by
// iterative refinement at every step; a changed H or A is refactorised.)
// Called by solve() before anything is set (the kept sizes are checked first);
// matrices that match passed validateQpProblem() when they were kept.
bool ActiveSetQp::matchesKeptMatrices(const QpProblem& p) const {
  if (!(warm_start && kept_ && kept_copy_)) return false;
  const Eigen::Index n = kept_n_;
  if (p.g.size() != n || p.H.rows() != n || p.H.cols() != n || p.b_eq.size() != kept_eq_ || p.A_eq.rows() != kept_eq_ ||
      (kept_eq_ > 0 && p.A_eq.cols() != n) || p.l.size() != kept_in_ || p.A.rows() != kept_in_ ||
      (kept_in_ > 0 && p.A.cols() != n))
    return false;
  const auto same = [](const double* a, const double* b, int count) {
    return count == 0 || std::memcmp(a, b, sizeof(double) * static_cast<std::size_t>(count)) == 0;
  };
  for (int j = 0; j < n; ++j)
    if (!same(p.H.col(j).data(), H_kept_.col(j).data(), j + 1)) return false;
  for (int j = 0; j < n && kept_eq_ > 0; ++j)
    if (!same(p.A_eq.col(j).data(), A_eq_kept_.col(j).data(), kept_eq_)) return false;
  for (int j = 0; j < n && kept_in_ > 0; ++j)
    if (!same(p.A.col(j).data(), A_kept_.col(j).data(), kept_in_)) return false;
  return true;
}

// Copies what matchesKeptMatrices() compares (H's upper triangle, A_eq, A).
void ActiveSetQp::keepMatrices() {
  kept_copy_ = true;
  const QpProblem& p = *p_;
  for (int j = 0; j < n_; ++j) H_kept_.col(j).head(j + 1) = p.H.col(j).head(j + 1);
  if (n_eq_ > 0) A_eq_kept_.topLeftCorner(n_eq_, n_) = p.A_eq;
  if (n_in_ > 0) A_kept_.topLeftCorner(n_in_, n_) = p.A;
}

// Q1 and R from the working set's normals with the current L, in the working
// set's order; a normal now dependent on those before it is left out. (One
// substitution per normal, on H's profile: Eigen's blocked triangular solve
// of all normals at once allocates its blocking buffers beyond 128 KB.)
void ActiveSetQp::rebuildWorkingSet() {
  const int kept = q_;
  q_ = 0;
  for (int k = 0; k < kept; ++k) {  // appendToFactorisation() writes position q_ <= k.
    const int id = active_[k];
    const bool equality = active_is_eq_[k] != 0;
    const double v_norm = computeD(id);
    const double w_norm = w_.head(n_).norm();
    if (!(w_norm > active_set::kDependence * v_norm)) continue;
    appendToFactorisation(id, equality, w_norm);
  }
}

// The kept working set against the new bounds: sides that became infinite are
// dropped; equality-like or not is read again (l == u may have changed).
void ActiveSetQp::refreshWorkingSet() {
  for (int k = q_ - 1; k >= 0; --k) {
    const int id = active_[k];
    is_active_[id] = 1;
    if (!std::isfinite(rhs(id))) {
      dropFromFactorisation(k);  // Positions after k (already refreshed) move down.
      continue;
    }
    active_is_eq_[k] = isEqualityLike(id) ? 1 : 0;
  }
}

// x and u of the working set (see the top of the file); drops the active
// inequality with the most negative multiplier until none is negative.
void ActiveSetQp::pointFromWorkingSet() {
  const int n = n_;
  s_.head(n) = p_->g;
  solveLower(s_, 0);
  for (;;) {
    const int q = q_;
    for (int k = 0; k < q; ++k) y_(k) = rhs(active_[k]);
    solveRTransposed(y_);
    if (q > 0) y_.head(q).noalias() += Q_.topLeftCorner(n, q).transpose() * s_.head(n);
    u_.head(q) = y_.head(q);
    solveR(u_);
    int worst = -1;
    double most_negative = 0.0;
    for (int k = 0; k < q; ++k) {
      if (!active_is_eq_[k] && u_(k) < most_negative) {
        most_negative = u_(k);
        worst = k;
      }
    }
    if (worst < 0) break;
    dropFromFactorisation(worst);
    ++iterations_;
  }
  Eigen::VectorXd& x = *x_;
  x = -s_.head(n);
  if (q_ > 0) x.noalias() += Q_.topLeftCorner(n, q_) * y_.head(q_);
  solveUpper(x);
}

// Every equality-like constraint outside the working set (dependent on it, or
// l == u newly) holds at x; the cold solve would have added it otherwise.
bool ActiveSetQp::equalitiesHold() const {
  const auto holds = [&](int id) { return std::abs(slack(id)) <= violationThreshold(id); };
  for (int i = 0; i < n_eq_; ++i)
    if (!is_active_[i] && !holds(i)) return false;
  for (int i = 0; i < n_in_; ++i) {
    const int id = n_eq_ + 2 * i;
    if (p_->l(i) == p_->u(i) && !is_active_[id] && !is_active_[id + 1] && !holds(id)) return false;
  }
  for (int j = 0; j < n_ && has_bounds_; ++j) {
    const int id = n_eq_ + 2 * n_in_ + 2 * j;
    if (p_->lb(j) == p_->ub(j) && !is_active_[id] && !is_active_[id + 1] && !holds(id)) return false;
  }
  return true;
}

}  // namespace hierarch
