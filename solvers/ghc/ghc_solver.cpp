// The GHC solver: Generalized Hierarchical Control (Liu, Tan & Padois),
// §IV.C. One QP over z = [qdd'_1 ... qdd'_m | tau | contact wrenches], one
// joint-acceleration variable qdd'_k per motion task k, with
//
//   qdd = sum_k P_k(alpha_k) qdd'_k                                   (18)
//   min  sum_k |A_k,q qdd'_k - b_k|^2 + sum_w |A_w,rest [tau; w] - b_w|^2
//        + w_r |z|^2                                                  (19a)
//   s.t. every constraint row [a_q | a_rest] x ~ b rewritten as
//        sum_k (a_q P_k) qdd'_k + a_rest [tau; w] ~ b                 (19b, 19c)
//
// where A_k,q is the qdd block of task k's rows (for the shipped motion tasks
// J_k on the selected axes, b_k = xdd*_k - Jdot_k v) and P_k the generalized
// projector (generalized_projector.hpp). Wrench tasks have no qdd'_k: they act
// on the wrench block directly, scaled by their weight (e.g. a small
// regularisation of a sole's moments); motion tasks' weights are not used
// (the paper's Q_i = I). The solution returned is x = [qdd | tau | w].
//
// Torque elimination. When every actuated torque tau_a is defined by an
// equality row in which it is the only torque (the actuated rows of the
// equation of motion: M_a qdd + h_a - tau - J_c,a^T w = 0), tau is affine in
// (qdd, w), tau = t0 + T [qdd; w], and leaves the QP: z = [qdd'_1 ... qdd'_m | w],
// its Hessian block diagonal per task, na fewer variables and equality rows.
// Every other row (torque limits, ...) is rewritten with tau substituted. tau
// is then not regularised (it is exact, a function of the accelerations):
// this also removes the coupling of the tasks' variables through |tau|^2,
// which would let a lower task move the free directions of a higher task's
// qdd'_k and so the residuals of the levels in between (docs/solvers.md).
// Without such rows (no equation of motion) tau stays a variable.
//
// Levels. The motion tasks of one level share one variable (the level's
// qdd'_L, stored in the block of its first task): their objectives form one
// least-squares block, sum_{k in L} e_k |A_k,q qdd'_L - b_k|^2, exactly as
// one level of HQP, and one projector P_L (from the first task's alphas to
// the tasks outside the level) maps it. e_k = 1 - alpha_kk fades a task of a
// shared level in or out (insertion, deletion); a task alone in its level
// keeps the paper's alpha_kk inside its projector. The other tasks' blocks
// carry no objective and no constraint column (zero by the regularisation).
// The grouping follows the controller's levels at configure().
//
// Beyond the paper (docs/solvers.md, ghc), both on by default, both with the
// paper's behaviour as an option:
//  * the strict cascade (strict_cascade.hpp, strict_stages.hpp): when an
//    inequality could be traded between strict priorities, the QP is solved
//    again stage by stage, each stage's task objectives fixed for the next;
//  * the filtered regularisation (filtered_regularization.hpp): w_r on the
//    directions a task does not see, w_r s^2 / (sigma^2 + s^2) on those it sees.
//
// YAML (block solver.ghc; the hierarchy is the top-level `levels`)
//   alpha:          optional full nt x nt matrix, task order = config task order
//                   (used at the first configure only; later set-ups, after
//                   addTask/removeTask/setTaskLevel, use the levels)
//   regularization: w_r > 0, default 1e-6
//   epsilon:        Gram-Schmidt tolerance, default 1e-9
//   under_active_bounds:    strict (default) | paper
//   regularization_profile: filtered (default) | uniform
//   filter_singular_value:  s of the filtered profile, default 0.01
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "filtered_regularization.hpp"
#include "generalized_projector.hpp"
#include "ghc_settings.hpp"
#include "priority_matrix.hpp"
#include "strict_cascade.hpp"
#include "strict_stages.hpp"
#include "task_priorities.hpp"
#include "../torque_defining_rows.hpp"
#include "hierarch/problem/hierarchy_solver.hpp"
#include "hierarch/qp/least_squares_term.hpp"
#include "hierarch/registry/plugin_api.hpp"

namespace hierarch {
namespace {

class GhcSolver final : public HierarchySolver {
 public:
  explicit GhcSolver(const SolverSetup& setup)
      : config_(setup.config),
        settings_(ghc::readSettings(setup.config)),
        nv_(setup.layout.nv()),
        na_(setup.layout.numActuated()),
        nw_(setup.layout.numWrenches()),
        nx_(setup.layout.size()),
        strict_under_bounds_(readUnderActiveBounds(setup.config)),
        filtered_(readRegularizationProfile(setup.config)),
        filter_singular_value_(readFilterSingularValue(setup.config)),
        make_qp_(setup.make_qp) {
    qp_ = make_qp_();
  }

  const char* type() const override { return "ghc"; }

  void configure(const std::vector<Task*>& tasks, const Priorities& priorities,
                 const std::vector<Constraint*>& constraints) override {
    nt_ = static_cast<int>(tasks.size());
    motion_.assign(nt_, -1);
    std::vector<int> dims(nt_, 0);
    nm_ = 0;
    max_wrench_rows_ = 0;
    int rows = 0;
    for (int k = 0; k < nt_; ++k) {
      if (!tasks[k]->isWrenchTask()) {
        motion_[k] = nm_++;
        dims[k] = tasks[k]->dimension();
        rows += dims[k];
      } else {
        max_wrench_rows_ = std::max(max_wrench_rows_, tasks[k]->dimension());
      }
    }
    projectors_.configure(nv_, dims);
    const Eigen::MatrixXd alpha = ghc::initialAlpha(settings_.alpha, first_configure_, priorities, nt_, config_);
    first_configure_ = false;
    priorities_.configure(alpha);
    groupLevels(tasks, priorities);
    clearStatements(static_cast<int>(constraints.size()));
    J_ = Eigen::MatrixXd::Zero(std::max(rows, 1), nv_);

    n_eq_ = n_in_ = 0;
    for (const Constraint* c : constraints) n_eq_ += c->numEqualities(), n_in_ += c->numInequalities();
    // Full problem: z = [qdd' | tau | w]; reduced (tau eliminated): z = [qdd' | w].
    full_.resize(nm_ * nv_ + na_ + nw_, n_eq_, n_in_);
    const int reduced_eq = std::max(n_eq_ - na_, 0);
    reduced_.resize(nm_ * nv_ + nw_, reduced_eq, n_in_);
    full_result_.x = Eigen::VectorXd::Zero(full_.numVariables());
    full_result_.message.reserve(256);
    reduced_result_.x = Eigen::VectorXd::Zero(reduced_.numVariables());
    reduced_result_.message.reserve(256);
    C_eq_ = Eigen::MatrixXd::Zero(n_eq_, nx_);
    C_in_ = Eigen::MatrixXd::Zero(n_in_, nx_);
    Cr_eq_ = Eigen::MatrixXd::Zero(reduced_eq, nv_ + nw_);
    Cr_in_ = Eigen::MatrixXd::Zero(n_in_, nv_ + nw_);
    torque_rows_.reserve(n_eq_, nv_, na_, nw_);
    const int wr = std::max(max_wrench_rows_, 1);
    W_x_ = Eigen::MatrixXd::Zero(wr, nx_);
    W_r_ = Eigen::MatrixXd::Zero(wr, nv_ + nw_);
    W_z_ = Eigen::MatrixXd::Zero(wr, full_.numVariables());
    w_b_ = Eigen::VectorXd::Zero(wr);
    qp_->reserve(full_.numVariables(), n_eq_, n_in_);
    row_block_.assign(rows, -1);
    stages_.resize(nm_);
    leader_.assign(nm_, -1);
    task_block_.assign(nt_, -1);
    for (int k = 0; k < nt_; ++k)
      if (motion_[k] >= 0) {
        task_block_[k] = motion_[rep_[k]];
        if (rep_[k] == k) leader_[motion_[k]] = k;
      }
    filter_.configure(nv_, rows);
    if (strict_under_bounds_) {
      full_cascade_.configure(nv_, nm_, rows, full_, make_qp_());
      reduced_cascade_.configure(nv_, nm_, rows, reduced_, make_qp_());
    }
    written_spans_.clear();
    written_spans_.reserve(static_cast<std::size_t>(nt_));
    configured_ = nt_ > 0;
  }

  void solve(const ControlContext& ctx, const std::vector<Task*>& tasks, const std::vector<Constraint*>& constraints,
             SolverOutput& out) override {
    if (!configured_ || static_cast<int>(tasks.size()) != nt_) {
      out.status = SolveStatus::NotConfigured;
      out.message = "the ghc solver was not configured for these tasks";
      return;
    }
    // --- Projectors ----------------------------------------------------------
    priorities_.advance(ctx.time);
    feedProjectorAlphas();
    for (int k = 0; k < nt_; ++k)
      if (motion_[k] >= 0) J_.middleRows(projectors_.offset(k), tasks[k]->dimension()) = tasks[k]->matrix().leftCols(nv_);
    projectors_.compute(J_, settings_.epsilon);

    // --- Constraint rows over x ------------------------------------------------
    int eq = 0, in = 0;
    for (const Constraint* c : constraints) {
      const int ne = c->numEqualities(), ni = c->numInequalities();
      C_eq_.middleRows(eq, ne) = c->equalityMatrix();
      full_.b_eq.segment(eq, ne) = c->equalityVector();
      C_in_.middleRows(in, ni) = c->inequalityMatrix();
      full_.l.segment(in, ni) = c->lowerBound();
      full_.u.segment(in, ni) = c->upperBound();
      eq += ne;
      in += ni;
    }
    const bool eliminate = torque_rows_.find(C_eq_, full_.b_eq);
    QpProblem& problem = eliminate ? reduced_ : full_;
    const int rest = eliminate ? nw_ : na_ + nw_;  // columns after the qdd' blocks

    // --- Objective: block diagonal over the qdd' blocks --------------------------
    Eigen::MatrixXd& H = problem.H;
    Eigen::VectorXd& g = problem.g;
    clearObjective(problem);
    g.setZero();
    H.diagonal().setConstant(2.0 * settings_.regularization);
    H.diagonal().tail(nw_).setConstant(2.0 * settings_.wrench_regularization);
    for (int k = 0; k < nt_; ++k) {
      const Task& t = *tasks[k];
      if (motion_[k] >= 0) {
        const int o = motion_[rep_[k]] * nv_;
        const double e = objectiveWeight(k);
        const int block = e > 0.0 ? motion_[rep_[k]] : -1;
        std::fill_n(row_block_.begin() + projectors_.offset(k), t.dimension(), block);
        if (block < 0) continue;
        const auto Aq = t.matrix().leftCols(nv_);
        H.block(o, o, nv_, nv_).noalias() += (2.0 * e) * Aq.transpose() * Aq;
        g.segment(o, nv_).noalias() -= (2.0 * e) * Aq.transpose() * t.vector();
      } else {
        addWrenchTask(t, eliminate, problem);
      }
    }
    if (filtered_) filterSeenDirections(tasks, H);

    // --- Constraints, rewritten on qdd = sum P_k qdd'_k --------------------------
    if (eliminate) {
      substituteTorques();
      rewrite(Cr_eq_, rest, reduced_.A_eq);
      rewrite(Cr_in_, rest, reduced_.A);
    } else {
      rewrite(C_eq_, rest, full_.A_eq);
      rewrite(C_in_, rest, full_.A);
    }

    QpResult& result = eliminate ? reduced_result_ : full_result_;
    const QpStatus status = qp_->solve(problem, result);
    out.status = toSolveStatus(status);
    out.iterations = result.iterations;
    out.message = status == QpStatus::Optimal ? "" : toString(status);
    const Eigen::VectorXd& z = status == QpStatus::Optimal ? strictSolution(problem, eliminate, result, out) : result.x;
    // x = [sum P_k qdd'_k | tau | w]
    auto qdd = out.x.head(nv_);
    qdd.setZero();
    for (int k = 0; k < nt_; ++k) {
      if (motion_[k] < 0) continue;
      const auto u = z.segment(motion_[rep_[k]] * nv_, nv_);
      if (rep_[k] != k)
        ;  // the level's variable, added once (by its first task)
      else if (projectors_.isIdentity(k))
        qdd += u;
      else
        qdd.noalias() += projectors_.P(k) * u;
      if (k < out.task_objectives.size()) {
        const Task& t = *tasks[k];
        double r2 = 0.0;
        for (int i = 0; i < t.dimension(); ++i) {
          const double ri = t.matrix().row(i).head(nv_).dot(u) - t.vector()[i];
          r2 += ri * ri;
        }
        out.task_objectives[k] = std::sqrt(r2);
      }
    }
    const int nu = nm_ * nv_;
    if (eliminate) {
      out.x.tail(nw_) = z.segment(nu, nw_);
      auto tau = out.x.segment(nv_, na_);
      tau = torque_rows_.t0();
      tau.noalias() += torque_rows_.T().leftCols(nv_) * qdd;
      tau.noalias() += torque_rows_.T().rightCols(nw_) * out.x.tail(nw_);
    } else {
      out.x.tail(na_ + nw_) = z.segment(nu, na_ + nw_);
    }
  }

  bool setPriority(int i, int j, double alpha) override { return priorities_.setNow(i, j, alpha); }
  bool setPriorities(const Eigen::MatrixXd& alpha) override { return priorities_.setAll(alpha); }
  bool hasPriorityMatrix() const override { return true; }
  double priority(int i, int j) const override { return priorities_.value(i, j); }

  bool scheduleTransition(int i, int j, double target, double t1, double t2) override {
    return priorities_.transition(i, j, target, t1, t2);
  }

 private:
  // `under_active_bounds`: strict (default, the cascade) or paper (the single QP).
  static bool readUnderActiveBounds(const ConfigNode& config) {
    const std::string mode = config.get<std::string>("under_active_bounds", "strict");
    if (mode != "strict" && mode != "paper")
      config.failAt("under_active_bounds", "must be 'strict' (the strict cascade) or 'paper' (the single QP), not '" +
                                               mode + "'");
    return mode == "strict";
  }

  // `regularization_profile`: filtered (default) or uniform (the paper's w_r |z|^2).
  static bool readRegularizationProfile(const ConfigNode& config) {
    const std::string mode = config.get<std::string>("regularization_profile", "filtered");
    if (mode != "filtered" && mode != "uniform")
      config.failAt("regularization_profile",
                    "must be 'filtered' (w_r on the directions a task does not see) or 'uniform' (the paper's "
                    "w_r |z|^2), not '" + mode + "'");
    return mode == "filtered";
  }

  static double readFilterSingularValue(const ConfigNode& config) {
    const double s = config.get<double>("filter_singular_value", 0.01);
    if (!(s > 0.0)) config.failAt("filter_singular_value", "must be positive");
    return s;
  }

  // e_k of motion task k's objective: 1 - alpha_kk in a shared level (its
  // fading in or out), 1 for a task alone in its level.
  double objectiveWeight(int k) const { return group_size_[rep_[k]] > 1 ? 1.0 - priorities_.value(k, k) : 1.0; }

  // The filtered profile (filtered_regularization.hpp): each level's
  // variable keeps w_r only on the directions its tasks do not see.
  void filterSeenDirections(const std::vector<Task*>& tasks, Eigen::MatrixXd& H) {
    for (int b = 0; b < nt_; ++b) {
      if (motion_[b] < 0 || rep_[b] != b) continue;
      filter_.clear();
      for (int k = 0; k < nt_; ++k) {
        if (rep_[k] != b || motion_[k] < 0) continue;
        const double e = objectiveWeight(k);
        if (e > 0.0) filter_.add(tasks[k]->matrix().leftCols(nv_), e);
      }
      const int o = motion_[b] * nv_;
      filter_.subtractSeen(H.block(o, o, nv_, nv_), 2.0 * settings_.regularization, filter_singular_value_);
    }
  }

  // The solution to return: the single QP's, or, when an inequality could be
  // traded between strict priorities (StrictCascade::needed), the strict
  // cascade's (strict_cascade.hpp). A failed stage keeps the single QP's solution and
  // says so in the message.
  const Eigen::VectorXd& strictSolution(const QpProblem& problem, bool eliminate, const QpResult& single,
                                        SolverOutput& out) {
    if (!strict_under_bounds_) return single.x;
    stages_.compute(projectors_, task_block_, leader_);
    ghc::StrictCascade& cascade = eliminate ? reduced_cascade_ : full_cascade_;
    if (!cascade.needed(problem, stages_, single.x, kActiveTolerance)) return single.x;
    const bool solved = cascade.solve(problem, stages_, J_, row_block_, 2.0 * settings_.regularization);
    out.iterations += cascade.iterations();
    if (solved) return cascade.solution();
    std::snprintf(cascade_message_, sizeof cascade_message_,
                  "strict cascade: stage %d failed (%s); the single-QP solution is returned", cascade.failedStage(),
                  toString(cascade.status()));
    out.message = cascade_message_;
    return single.x;
  }

  // rep_[k]: the first motion task of task k's level (k itself when alone);
  // group_size_[r]: the motion tasks of the level of r.
  void groupLevels(const std::vector<Task*>& tasks, const Priorities& priorities) {
    rep_.assign(nt_, -1);
    group_size_.assign(nt_, 0);
    for (const auto& level : priorities.levels) {
      int first = -1;
      for (const int k : level) {
        if (tasks[k]->isWrenchTask()) continue;
        if (first < 0) first = k;
        rep_[k] = first;
        ++group_size_[first];
      }
    }
    for (int k = 0; k < nt_; ++k)
      if (rep_[k] < 0) rep_[k] = k, group_size_[k] = tasks[k]->isWrenchTask() ? 0 : 1;
  }

  // The projectors' alphas from the task alphas: a level's projector (held
  // at its first task) takes the alphas of its first task that is not
  // deleted (alpha_kk < 1; a deleted task is projected into every other),
  // blind to the level's own rows when the level is shared; the other tasks
  // of a shared level get P = I (unused).
  void feedProjectorAlphas() {
    for (int i = 0; i < nt_; ++i) {
      int source = i;
      if (motion_[i] >= 0 && rep_[i] == i && group_size_[i] > 1)
        for (int k = 0; k < nt_; ++k)
          if (rep_[k] == i && priorities_.value(k, k) < 1.0) {
            source = k;
            break;
          }
      for (int j = 0; j < nt_; ++j) {
        double a = 0.0;
        if (motion_[i] >= 0 && rep_[i] == i) {
          const bool own_level = rep_[j] == i && (j != i || group_size_[i] > 1);
          a = own_level ? 0.0 : priorities_.value(source, j);
        }
        projectors_.setAlpha(i, j, a);
      }
    }
  }

  // Row `row` of C over [qdd | w] with tau substituted (TorqueDefiningRows::substitute).
  double substituteRow(const Eigen::MatrixXd& C, int row, Eigen::MatrixXd& out, int out_row) const {
    return torque_rows_.substitute(C.row(row), out.row(out_row));
  }

  void substituteTorques() {
    int k = 0;
    for (int r = 0; r < n_eq_; ++r) {
      if (torque_rows_.defines(r)) continue;
      reduced_.b_eq[k] = full_.b_eq[r] - substituteRow(C_eq_, r, Cr_eq_, k);
      ++k;
    }
    for (int r = 0; r < n_in_; ++r) {
      const double shift = substituteRow(C_in_, r, Cr_in_, r);
      reduced_.l[r] = full_.l[r] - shift;
      reduced_.u[r] = full_.u[r] - shift;
    }
  }

  // A wrench task's rows over x, rewritten onto z like the constraints, added
  // to the objective (they act on w, and on qdd through tau if they involve tau).
  void addWrenchTask(const Task& t, bool eliminate, QpProblem& problem) {
    const double weight = t.weight();
    if (!(weight > 0.0)) return;
    const int m = t.dimension();
    const int nz = problem.numVariables();
    W_x_.topRows(m) = t.matrix();
    w_b_.head(m) = t.vector();
    auto Wz = W_z_.topLeftCorner(m, nz);
    if (eliminate) {
      for (int i = 0; i < m; ++i) w_b_[i] -= substituteRow(W_x_, i, W_r_, i);
      rewrite(W_r_.topRows(m), nw_, Wz);
    } else {
      rewrite(W_x_.topRows(m), na_ + nw_, Wz);
    }
    // Over the columns the rows touch (a contact's force set-point: its wrench
    // variables alone), not all of z.
    const ColumnSpan span = addLeastSquaresTerm(problem.H, problem.g, Wz, w_b_.head(m), weight);
    if (span.size > 0) written_spans_.push_back({&problem, static_cast<int>(span.begin), static_cast<int>(span.size)});
  }

  // H is zero outside what the solves write: its diagonal, the qdd' blocks and
  // the wrench tasks' spans. The blocks and spans are cleared here and the
  // diagonal is rewritten whole by the regularisations, instead of clearing
  // all of H (nz^2 doubles, 0.6 MB on H1's humanoid) every step.
  void clearObjective(QpProblem& problem) {
    for (const WrittenSpan& w : written_spans_) w.problem->H.block(w.begin, w.begin, w.size, w.size).setZero();
    written_spans_.clear();
    for (int m = 0; m < nm_; ++m) problem.H.block(m * nv_, m * nv_, nv_, nv_).setZero();
  }

  // rows [a_q | a_rest] over [qdd | rest]  ->  [a_q P_1 | ... | a_q P_m | a_rest] over z
  template <typename In, typename Out>
  void rewrite(const In& C, int rest, Out&& A) const {
    if (C.rows() == 0) return;
    // Runs of rows with and without an acceleration part (friction cones and
    // CoP rows act on the wrenches alone): only the former pay the products.
    const int rows = static_cast<int>(C.rows());
    for (int r0 = 0; r0 < rows;) {
      const bool zero = C.row(r0).head(nv_).isZero(0.0);
      int r1 = r0 + 1;
      while (r1 < rows && C.row(r1).head(nv_).isZero(0.0) == zero) ++r1;
      const auto Cq = C.block(r0, 0, r1 - r0, nv_);
      for (int k = 0; k < nt_; ++k) {
        if (motion_[k] < 0) continue;
        auto block = A.block(r0, motion_[k] * nv_, r1 - r0, nv_);
        if (zero || rep_[k] != k)
          block.setZero();  // no acceleration part, or shares its level's variable
        else if (projectors_.isIdentity(k))
          block = Cq;
        else
          block.noalias() = Cq * projectors_.P(k);
      }
      r0 = r1;
    }
    A.rightCols(rest) = C.rightCols(rest);
  }

  ConfigNode config_;
  ghc::Settings settings_;
  int nv_, na_, nw_, nx_;
  bool strict_under_bounds_;
  bool filtered_;
  double filter_singular_value_;
  ghc::FilteredRegularization filter_;
  int nt_ = 0, nm_ = 0, n_eq_ = 0, n_in_ = 0, max_wrench_rows_ = 0;
  bool first_configure_ = true, configured_ = false;
  std::vector<int> motion_;  // task -> motion index (its qdd' block), -1 for wrench tasks
  ghc::GeneralizedProjectors projectors_;
  ghc::TaskPriorities priorities_;
  std::vector<int> rep_, group_size_;
  Eigen::MatrixXd J_, C_eq_, C_in_;      // rows over x = [qdd | tau | w]
  Eigen::MatrixXd Cr_eq_, Cr_in_;        // the same with tau substituted, over [qdd | w]
  solvers::TorqueDefiningRows torque_rows_;  // tau = t0 + T [qdd; w]
  Eigen::MatrixXd W_x_, W_r_, W_z_;      // one wrench task's rows over x, [qdd | w], z
  struct WrittenSpan {
    QpProblem* problem;
    int begin, size;  // H(begin.., begin..) written by a wrench task
  };
  std::vector<WrittenSpan> written_spans_;  // since the last clearObjective()
  Eigen::VectorXd w_b_;
  std::function<std::unique_ptr<QpBackend>()> make_qp_;
  std::unique_ptr<QpBackend> qp_;
  QpProblem full_, reduced_;
  QpResult full_result_, reduced_result_;
  // The strict cascade (strict_under_bounds_): one per problem form.
  static constexpr double kActiveTolerance = 1e-7;
  std::vector<int> row_block_;   // row of J_ -> its task's variable, -1 without objective
  std::vector<int> task_block_;  // task -> its level's variable, -1 for wrench tasks
  std::vector<int> leader_;      // variable -> the task whose projector maps it
  ghc::StrictStages stages_;
  ghc::StrictCascade full_cascade_, reduced_cascade_;
  char cascade_message_[160] = "";
};

}  // namespace
}  // namespace hierarch

HIERARCH_PLUGIN("solver-ghc", registrar) {
  registrar.addSolver("ghc", [](const hierarch::SolverSetup& setup) {
    return std::make_unique<hierarch::GhcSolver>(setup);
  });
}
