#pragma once
// GHC's strict cascade: the single GHC QP re-solved stage by stage so that
// no lower task can trade a higher task's objective through an active bound.
//
// Why. In the paper's single QP (19) every task's objective weighs the same.
// The projectors keep a lower task out of a higher task's rows, but when an
// inequality is active its multiplier enters every variable's optimality
// condition: a lower task that pushes against the bound raises the
// multiplier, and the higher task's variable gives up part of its objective
// (at the rate set by the regularisation w_r of its free directions). On the
// KUKA of K1 with w_r = 0.01 that leaves the top elbow task at 2.8e-3 m.
//
// What. The stages come from the alphas (strict_stages.hpp). Stage s solves
// the same QP with
//   * the objectives of the variables of stages <= s (those of earlier stages
//     are constant, see below), the wrench tasks' objectives and the
//     regularisation;
//   * the variables of later stages held at 0 (their columns cleared and
//     their Hessian rows reduced to the regularisation: they are decoupled
//     and the QP sets them to 0);
//   * for every task k of an earlier stage, the equalities A_k qdd'_k = y_k,
//     y_k its value at the end of its own stage.
// A least-squares objective |A_k qdd'_k - b_k|^2 is strictly convex in
// A_k qdd'_k, so {A_k qdd'_k = y_k} is exactly the set of its optima over the
// feasible set: the later stages move only what the earlier ones left free
// (the components of qdd'_k that A_k does not see, every later variable, the
// wrenches), and an earlier task's objective cannot change. Each stage is
// feasible: the previous stage's solution, with the new variables at 0,
// satisfies it. The last stage's solution is returned.
//
// Equalities appended for tasks of later stages stay zero rows (0 = 0); the
// active-set backend takes them as redundant. Everything is sized in
// configure(); solve() does not allocate (with a real-time-safe backend).
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "hierarch/qp/qp_backend.hpp"
#include "strict_stages.hpp"

namespace hierarch::ghc {

class StrictCascade {
 public:
  /// nv: the size of one motion variable; blocks: the motion variables, at
  /// the head of z; task_rows: the rows of every motion task's A_k (the
  /// equalities a cascade can append); shape: the single QP (its sizes).
  void configure(int nv, int blocks, int task_rows, const QpProblem& shape, std::unique_ptr<QpBackend> qp) {
    nv_ = nv;
    blocks_ = blocks;
    n_eq_ = shape.numEqualities();
    problem_.resize(shape.numVariables(), n_eq_ + task_rows, shape.numInequalities());
    result_.x = Eigen::VectorXd::Zero(shape.numVariables());
    row_values_ = Eigen::VectorXd::Zero(std::max(shape.numInequalities(), 1));
    row_norms_ = row_values_;
    result_.message.reserve(256);
    qp_ = std::move(qp);
    qp_->reserve(shape.numVariables(), n_eq_ + task_rows, shape.numInequalities());
  }

  /// Whether the cascade can differ from the single QP's solution x: some
  /// inequality row or bound is active at x, or is violated or active at the
  /// truncation of x to the variables of stages <= s, for some s < the last
  /// (the point stage s would start from if it returned x's values: a lower
  /// task's motion may be what keeps a bound inactive for a higher one).
  /// Otherwise, on a problem whose equalities couple no variables, every
  /// stage returns x's values and the cascade is not run. The equalities are
  /// not checked: contacts and floating-base rows are shared by all stages.
  /// Allocation-free.
  bool needed(const QpProblem& single, const StrictStages& stages, const Eigen::VectorXd& x, double tolerance);

  /// Runs the stages of `stages` from the single QP `single` (whose objective
  /// holds every task). task_rows: the motion tasks' A_k over their level's
  /// variable, stacked; row_block[r]: the variable row r of task_rows acts on,
  /// -1 for a row without objective (a faded task). held_diagonal: the
  /// Hessian diagonal of a held variable (2 w_r). False when a stage fails
  /// (status(), message(), failedStage() say which and why).
  bool solve(const QpProblem& single, const StrictStages& stages, const Eigen::MatrixXd& task_rows,
             const std::vector<int>& row_block, double held_diagonal);

  const Eigen::VectorXd& solution() const { return result_.x; }
  int iterations() const { return iterations_; }
  QpStatus status() const { return result_.status; }
  const std::string& message() const { return result_.message; }
  int failedStage() const { return failed_stage_; }

 private:
  void hold(int block, double held_diagonal);
  void release(const QpProblem& single, const StrictStages& stages, int stage, int block);
  void fixTasksOf(int block, const Eigen::MatrixXd& task_rows, const std::vector<int>& row_block);

  int nv_ = 0, blocks_ = 0, n_eq_ = 0, iterations_ = 0, failed_stage_ = -1;
  QpProblem problem_;
  QpResult result_;
  Eigen::VectorXd row_values_, row_norms_;  // needed(): A x accumulated by stage, |row|
  std::unique_ptr<QpBackend> qp_;
};

}  // namespace hierarch::ghc
