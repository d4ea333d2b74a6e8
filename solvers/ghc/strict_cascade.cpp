// GHC's strict cascade (strict_cascade.hpp).
#include "strict_cascade.hpp"

#include <algorithm>
#include <cmath>

namespace hierarch::ghc {
namespace {

// Whether the row value v is within tolerance of the finite bound `bound`,
// scaled like qpConstraintViolation: max(1, |n| + |bound|).
bool touches(double v, double bound, double row_norm, double tolerance) {
  return std::isfinite(bound) && std::abs(v - bound) <= tolerance * std::max(1.0, row_norm + std::abs(bound));
}

// Whether v reaches a bound of [lo, hi]: on one (touches), or beyond one when
// `beyond_counts` (a truncated point may leave the feasible set).
bool reaches(double v, double lo, double hi, double row_norm, double tolerance, bool beyond_counts) {
  return (beyond_counts && (v < lo || v > hi)) || touches(v, lo, row_norm, tolerance) ||
         touches(v, hi, row_norm, tolerance);
}

}  // namespace

// The rows' values A x are accumulated stage by stage (the columns after the
// blocks first, then each stage's blocks): one product A x in all, each
// truncation checked on the way; the row norms once.
bool StrictCascade::needed(const QpProblem& single, const StrictStages& stages, const Eigen::VectorXd& x,
                           double tolerance) {
  if (stages.count() < 2) return false;
  const int n_in = single.numInequalities(), rest = single.numVariables() - blocks_ * nv_;
  auto values = row_values_.head(n_in);
  auto norms = row_norms_.head(n_in);
  norms = single.A.rowwise().norm();
  values.noalias() = single.A.rightCols(rest) * x.tail(rest);
  const bool bounded = single.lb.size() == x.size() && (single.lb.array().isFinite().any() || single.ub.array().isFinite().any());
  for (int s = 0; s < stages.count(); ++s) {
    for (int b = 0; b < blocks_; ++b)
      if (stages.stage(b) == s) values.noalias() += single.A.middleCols(b * nv_, nv_) * x.segment(b * nv_, nv_);
    const bool last = s + 1 == stages.count();
    for (int r = 0; r < n_in; ++r)
      if (reaches(values[r], single.l[r], single.u[r], norms[r], tolerance, !last)) return true;
    if (!bounded) continue;
    for (int i = 0; i < x.size(); ++i) {
      const int b = i < blocks_ * nv_ ? i / nv_ : -1;
      const double xi = b < 0 || stages.stage(b) <= s ? x[i] : 0.0;
      if (reaches(xi, single.lb[i], single.ub[i], 1.0, tolerance, !last)) return true;
    }
  }
  return false;
}

bool StrictCascade::solve(const QpProblem& single, const StrictStages& stages, const Eigen::MatrixXd& task_rows,
                          const std::vector<int>& row_block, double held_diagonal) {
  iterations_ = 0;
  failed_stage_ = -1;
  problem_.H = single.H;
  problem_.g = single.g;
  problem_.A = single.A;
  problem_.l = single.l;
  problem_.u = single.u;
  problem_.lb = single.lb;
  problem_.ub = single.ub;
  problem_.A_eq.topRows(n_eq_) = single.A_eq;
  problem_.A_eq.bottomRows(problem_.numEqualities() - n_eq_).setZero();
  problem_.b_eq.head(n_eq_) = single.b_eq;
  problem_.b_eq.tail(problem_.numEqualities() - n_eq_).setZero();
  for (int b = 0; b < blocks_; ++b)
    if (stages.stage(b) > 0) hold(b, held_diagonal);
  for (int s = 0; s < stages.count(); ++s) {
    if (s > 0)
      for (int b = 0; b < blocks_; ++b) {
        if (stages.stage(b) == s - 1) fixTasksOf(b, task_rows, row_block);
        if (stages.stage(b) == s) release(single, stages, s, b);
      }
    const QpStatus status = qp_->solve(problem_, result_);
    iterations_ += result_.iterations;
    if (status != QpStatus::Optimal) {
      failed_stage_ = s;
      return false;
    }
  }
  return true;
}

// Variable `block` out of the stage: no objective, no constraint column, no
// coupling in H; the diagonal keeps it strictly convex, so the QP sets it to 0.
void StrictCascade::hold(int block, double held_diagonal) {
  const int o = block * nv_;
  problem_.H.middleRows(o, nv_).setZero();
  problem_.H.middleCols(o, nv_).setZero();
  problem_.H.block(o, o, nv_, nv_).diagonal().setConstant(held_diagonal);
  problem_.g.segment(o, nv_).setZero();
  problem_.A.middleCols(o, nv_).setZero();
  problem_.A_eq.topRows(n_eq_).middleCols(o, nv_).setZero();
}

// Variable `block` back as in the single QP, except its coupling in H with
// variables still held (non-zero only when a wrench task acts through tau).
void StrictCascade::release(const QpProblem& single, const StrictStages& stages, int stage, int block) {
  const int o = block * nv_;
  problem_.H.middleRows(o, nv_) = single.H.middleRows(o, nv_);
  problem_.H.middleCols(o, nv_) = single.H.middleCols(o, nv_);
  for (int c = 0; c < blocks_; ++c)
    if (stages.stage(c) > stage) {
      problem_.H.block(o, c * nv_, nv_, nv_).setZero();
      problem_.H.block(c * nv_, o, nv_, nv_).setZero();
    }
  problem_.g.segment(o, nv_) = single.g.segment(o, nv_);
  problem_.A.middleCols(o, nv_) = single.A.middleCols(o, nv_);
  problem_.A_eq.topRows(n_eq_).middleCols(o, nv_) = single.A_eq.middleCols(o, nv_);
}

// A_k qdd'_b = y_k for every task k on variable `block`, y_k from the stage
// that just ended.
void StrictCascade::fixTasksOf(int block, const Eigen::MatrixXd& task_rows, const std::vector<int>& row_block) {
  const int o = block * nv_;
  const auto x = result_.x.segment(o, nv_);
  for (int r = 0; r < static_cast<int>(row_block.size()); ++r) {
    if (row_block[r] != block) continue;
    problem_.A_eq.row(n_eq_ + r).segment(o, nv_) = task_rows.row(r);
    problem_.b_eq[n_eq_ + r] = task_rows.row(r).dot(x);
  }
}

}  // namespace hierarch::ghc
