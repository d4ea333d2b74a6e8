#pragma once
// A hierarchy solver arranges the rows of tasks and constraints into its
// QP(s), or its recursion, and returns the decision vector x of the layout.
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "hierarch/config/config_node.hpp"
#include "hierarch/problem/constraint.hpp"
#include "hierarch/problem/priorities.hpp"
#include "hierarch/problem/solve_status.hpp"
#include "hierarch/problem/task.hpp"
#include "hierarch/qp/qp_backend.hpp"

namespace hierarch {

/// The solver status a QP outcome means.
inline SolveStatus toSolveStatus(QpStatus s) {
  switch (s) {
    case QpStatus::Optimal: return SolveStatus::Optimal;
    case QpStatus::Infeasible: return SolveStatus::Infeasible;
    case QpStatus::IterationLimit: return SolveStatus::IterationLimit;
    default: return SolveStatus::NumericalError;
  }
}

struct SolverSetup {
  const Model& model;
  const VariableLayout& layout;
  /// The solver's own options: the block named after its type under
  /// `solver:` (e.g. `solver: {type: hqp, hqp: {regularization: 1e-9}}`); an
  /// empty map (every option at its default) when the file has none.
  ConfigNode config;
  double dt = 0.001;
  /// Makes a QP backend of the configured type (each call a new instance).
  std::function<std::unique_ptr<QpBackend>()> make_qp;
  /// Whether the configuration named the hierarchy (`levels:`); without it
  /// every task has a level of its own, in list order.
  bool levels_given = false;
};

struct SolverOutput {
  VectorX x;  ///< layout.size()
  SolveStatus status = SolveStatus::NotConfigured;
  int iterations = 0;  ///< QP iterations, summed over QPs.
  /// Per task (controller order, sized by the controller, NaN on entry to
  /// solve()): the residual of the task's own term in the solver's objective
  /// when that is not |A x - b| at the solution. GHC fills it with
  /// |A_q qdd'_k - b_k|, task k measured on its own variable qdd'_k (the
  /// quantity its QP minimises, eq. 19a); NaN means "the task residual".
  VectorX task_objectives;
  const char* message = "";
  /// The priority level whose QP failed (0 = the highest), when the solver
  /// solves level by level (hqp); -1 otherwise or on success.
  int failed_level = -1;
};

class HierarchySolver {
 public:
  virtual ~HierarchySolver() = default;
  virtual const char* type() const = 0;

  /// What this solver does not honour of the configured problem (tsid:
  /// inequalities; ghc-quasistatic: acceleration-level constraints; weighted:
  /// strict levels), one sentence each, stated by configure(). The Controller
  /// exposes them and `hierarch solve` prints them.
  const std::vector<std::string>& warnings() const { return warnings_; }
  /// Whether the inequality rows of constraint `index` (controller order)
  /// are enforced. The Controller checks the rows that are not against each
  /// result, and reports SolveStatus::LimitViolated when one is violated.
  bool enforcesInequalities(int index) const {
    return index < 0 || index >= static_cast<int>(unenforced_.size()) || unenforced_[index] == 0;
  }

  /// Set-up, and again whenever tasks, priorities or constraints change:
  /// size every buffer here. May allocate.
  virtual void configure(const std::vector<Task*>& tasks, const Priorities& priorities,
                         const std::vector<Constraint*>& constraints) = 0;

  /// One control step, after every task and constraint was updated. Must not
  /// allocate; must not throw.
  virtual void solve(const ControlContext& ctx, const std::vector<Task*>& tasks,
                     const std::vector<Constraint*>& constraints, SolverOutput& out) = 0;

  // --- Run-time priorities (GHC; other solvers keep the default: false) ---
  // Task indices are those of the controller's task list. Following the GHC
  // paper, alpha_ij in [0, 1] is the priority of task j with respect to task i:
  // 0 = j strictly lower than i, 1 = j strictly higher, in between = soft;
  // alpha_ii is task i's existence (0 = active, 1 = deleted). Setting an
  // off-diagonal alpha_ij also sets alpha_ji = 1 - alpha_ij. Neither call
  // allocates; both return false (and change nothing) when the solver has no
  // such notion or an argument is out of range. configure() resets the
  // priorities to those of its Priorities argument.

  /// Sets alpha_ij (and alpha_ji = 1 - alpha_ij when i != j) from the next solve on.
  virtual bool setPriority(int task_i, int task_j, double alpha) {
    (void)task_i, (void)task_j, (void)alpha;
    return false;
  }
  /// Moves alpha_ij from its value a0 at the time of the call to alpha_target
  /// a1 over [t1, t2] (t2 > t1, times as ControlContext::time) with
  ///   alpha(t) = a0 + (a1 - a0) (0.5 - 0.5 cos(pi (t - t1) / (t2 - t1))),
  /// evaluated at ctx.time in every solve (a0 before t1, a1 after t2), and
  /// alpha_ji = 1 - alpha_ij when i != j.
  virtual bool scheduleTransition(int task_i, int task_j, double alpha_target, double t1, double t2) {
    (void)task_i, (void)task_j, (void)alpha_target, (void)t1, (void)t2;
    return false;
  }
  /// Whether the solver has a priority matrix alpha (setPriority works).
  virtual bool hasPriorityMatrix() const { return false; }
  /// Sets the whole nt x nt alpha matrix from the next solve on (entries as
  /// given: no alpha_ji = 1 - alpha_ij completion; alpha_ij = alpha_ji = 0
  /// means "the same level"), cancelling the solver's own transitions. The
  /// Controller's run-time hierarchy drives GHC through this. Allocation-free;
  /// false (nothing changed) without a priority matrix or on a wrong size.
  virtual bool setPriorities(const Eigen::MatrixXd& alpha) {
    (void)alpha;
    return false;
  }
  /// alpha_ij in force at the last solve (NaN without a priority matrix).
  virtual double priority(int task_i, int task_j) const {
    (void)task_i, (void)task_j;
    return std::numeric_limits<double>::quiet_NaN();
  }

 protected:
  /// For configure(): forget the previous configuration's statements.
  void clearStatements(int num_constraints) {
    warnings_.clear();
    unenforced_.assign(static_cast<std::size_t>(num_constraints), 0);
  }
  void warn(std::string what) {
    for (const std::string& w : warnings_)
      if (w == what) return;
    warnings_.push_back(std::move(what));
  }
  /// Constraint `index` keeps its inequality rows out of this solver's problem.
  void markUnenforced(int index) {
    if (index >= 0 && index < static_cast<int>(unenforced_.size())) unenforced_[index] = 1;
  }

 private:
  std::vector<std::string> warnings_;
  std::vector<char> unenforced_;
};

}  // namespace hierarch
