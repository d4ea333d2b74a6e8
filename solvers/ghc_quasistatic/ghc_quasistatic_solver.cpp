// The quasi-static GHC solver (Liu & Padois, "Whole-Body Hierarchical Motion
// and Force Control for Humanoid Robots", §3.1 and §3.3): the Jacobian-
// transpose variant of GHC. One QP over z = [w_1 ... w_m | w_c]: one task
// wrench w_k per motion task (its selected rows) and the contact wrenches of
// the layout. In the SDK's conventions (w_c = wrench ON the robot, at the
// contact frame origin in its axes; g(q) = generalised gravity torques, the
// torques that hold the robot still) the generalised force the actuators
// and contacts must produce is
//
//   F(z) = sum_k P_k J_k^T w_k - J_c^T w_c + g(q)            (paper 9b, 10)
//
// with the actuated rows F_a = tau and the unactuated (root) rows F_u = 0 —
// the static equilibrium of the root: J_c,u^T w_c = g_u + sum_k (P_k J_k^T w_k)_u.
// Then S^T tau + J_c^T w_c - g = sum_k P_k J_k^T w_k: the robot is driven as
// if the projected task wrenches pushed its task frames, gravity compensated.
//
//   min  sum_k |w_k - w*_k|^2 + sum_wrench-tasks weight |A_w w_c - b_w|^2 + w_r |z|^2
//   s.t. F_u(z) = 0                                  (floating base only)
//        every constraint whose rows do not involve qdd (torque limits,
//        friction cones, CoP, unilateral ...), with tau = F_a(z) substituted;
//        constraints with qdd terms (equation of motion, contact
//        accelerations, joint position/velocity limits, obstacle) are skipped.
//
// w*_k = MotionTask::desiredWrench: by default the task's PID as a virtual
// spring-damper, Kp e_k + Kd (xd_ref - J_k v) + Ki int(e_k); a force task's
// force reference with its force feedback. J_k: the task's selected rows.
// The output is x = [qdd | tau | w_c] with qdd the forward dynamics
// qdd = M^-1 (S^T tau + J_c^T w_c - h(q, v)), so that x satisfies the equation-of-motion rows exactly.
//
// YAML (solver node): type: ghc-quasistatic, levels, alpha, regularization
// (default 1e-6), wrench_regularization (the contact wrenches' part of w_r,
// default: regularization), epsilon (default 1e-9): as for `ghc`.
#include <Eigen/Cholesky>
#include <cmath>
#include <string>

#include "../ghc/generalized_projector.hpp"
#include "../ghc/ghc_settings.hpp"
#include "../ghc/priority_matrix.hpp"
#include "../ghc/task_priorities.hpp"
#include "hierarch/model.hpp"
#include "hierarch/problem/hierarchy_solver.hpp"
#include "hierarch/registry/plugin_api.hpp"

namespace hierarch {
namespace {

class GhcQuasiStaticSolver final : public HierarchySolver {
 public:
  explicit GhcQuasiStaticSolver(const SolverSetup& setup)
      : config_(setup.config),
        settings_(ghc::readSettings(setup.config)),
        model_(setup.model),
        nv_(setup.layout.nv()),
        na_(setup.layout.numActuated()),
        nw_(setup.layout.numWrenches()),
        nx_(setup.layout.size()),
        act_(setup.layout.actuatedOffset()),
        contacts_(setup.layout.contacts()),
        make_qp_(setup.make_qp) {
    qp_ = make_qp_();
    // Unactuated velocity coordinates (the root's, for a floating base).
    for (int k = 0; k < nv_; ++k)
      if (k < act_ || k >= act_ + na_) unactuated_.push_back(k);
    contact_jacobian_ = Matrix6X::Zero(6, nv_);
    Jc_ = Eigen::MatrixXd::Zero(std::max(nw_, 1), nv_);
    llt_.compute(Eigen::MatrixXd::Identity(nv_, nv_));  // sized (and its state defined: the size constructor leaves it unset)
    force_ = Eigen::VectorXd::Zero(nv_);
  }

  const char* type() const override { return "ghc-quasistatic"; }

  void configure(const std::vector<Task*>& tasks, const Priorities& priorities,
                 const std::vector<Constraint*>& constraints) override {
    nt_ = static_cast<int>(tasks.size());
    stateUnenforced(constraints);
    offset_.assign(nt_, -1);
    std::vector<int> dims(nt_, 0);
    int rows = 0;
    for (int k = 0; k < nt_; ++k)
      if (!tasks[k]->isWrenchTask()) offset_[k] = rows, dims[k] = tasks[k]->dimension(), rows += dims[k];
    nr_ = rows;
    projectors_.configure(nv_, dims);
    const Eigen::MatrixXd alpha = ghc::initialAlpha(settings_.alpha, first_configure_, priorities, nt_, config_);
    first_configure_ = false;
    for (int i = 0; i < nt_; ++i)
      for (int j = 0; j < nt_; ++j) projectors_.setAlpha(i, j, alpha(i, j));
    priorities_.configure(alpha);
    J_ = Eigen::MatrixXd::Zero(std::max(nr_, 1), nv_);
    target_ = Eigen::VectorXd::Zero(std::max(nr_, 1));
    nz_ = nr_ + nw_;
    G_ = Eigen::MatrixXd::Zero(nv_, nz_);
    n_rows_ = 0;
    for (const Constraint* c : constraints) n_rows_ += c->numEqualities() + c->numInequalities();
    n_eq_ = static_cast<int>(unactuated_.size());
    problem_.resize(nz_, n_eq_, n_rows_);
    result_.x = Eigen::VectorXd::Zero(nz_);
    result_.message.reserve(256);
    row_ = Eigen::RowVectorXd::Zero(nz_);
    configured_ = nt_ > 0;
  }

  void solve(const ControlContext& ctx, const std::vector<Task*>& tasks, const std::vector<Constraint*>& constraints,
             SolverOutput& out) override {
    if (!configured_ || static_cast<int>(tasks.size()) != nt_) {
      out.status = SolveStatus::NotConfigured;
      out.message = "the ghc-quasistatic solver was not configured for these tasks";
      return;
    }
    // --- Task Jacobians, desired wrenches, projectors ----------------------------
    for (int k = 0; k < nt_; ++k) {
      if (offset_[k] < 0) continue;
      const Task& t = *tasks[k];
      const int d = t.dimension();
      J_.middleRows(offset_[k], d) = t.matrix().leftCols(nv_);
      if (const auto* motion = dynamic_cast<const MotionTask*>(&t))
        motion->desiredWrench(ctx, target_.segment(offset_[k], d));
      else  // a non-PD task on qdd: its rows, no desired wrench
        target_.segment(offset_[k], d).setZero();
    }
    priorities_.advance(ctx.time);
    for (int i = 0; i < nt_; ++i)
      for (int j = 0; j < nt_; ++j) projectors_.setAlpha(i, j, priorities_.value(i, j));
    projectors_.compute(J_, settings_.epsilon);

    // --- F(z) = G z + g --------------------------------------------------------
    for (int k = 0; k < nt_; ++k) {
      if (offset_[k] < 0) continue;
      const int d = tasks[k]->dimension();
      auto block = G_.middleCols(offset_[k], d);
      if (projectors_.isIdentity(k))
        block = J_.middleRows(offset_[k], d).transpose();
      else
        block.noalias() = projectors_.P(k) * J_.middleRows(offset_[k], d).transpose();  // P symmetric
    }
    for (const ContactVariable& c : contacts_) {
      frameJacobian(ctx.model, ctx.data, c.frame, ReferenceFrame::Local, contact_jacobian_);
      G_.middleCols(nr_ + c.offset - (nx_ - nw_), c.dimension) = -contact_jacobian_.topRows(c.dimension).transpose();
    }
    const VectorX& gravity = generalizedGravity(model_, ctx.data, ctx.state.q);

    // --- Objective ---------------------------------------------------------------
    problem_.H.setZero();
    problem_.H.diagonal().setConstant(2.0 * settings_.regularization);
    problem_.H.diagonal().tail(nw_).setConstant(2.0 * settings_.wrench_regularization);
    problem_.H.diagonal().head(nr_).array() += 2.0;
    problem_.g.setZero();
    problem_.g.head(nr_) = -2.0 * target_.head(nr_);
    for (int k = 0; k < nt_; ++k) {
      if (offset_[k] >= 0) continue;
      const double weight = tasks[k]->weight();
      if (!(weight > 0.0)) continue;
      const auto Aw = tasks[k]->matrix().rightCols(nw_);
      problem_.H.bottomRightCorner(nw_, nw_).noalias() += (2.0 * weight) * Aw.transpose() * Aw;
      problem_.g.tail(nw_).noalias() -= (2.0 * weight) * Aw.transpose() * tasks[k]->vector();
    }
    // --- Root equilibrium: F_u(z) = 0 ---------------------------------------------
    for (int r = 0; r < n_eq_; ++r) {
      problem_.A_eq.row(r) = G_.row(unactuated_[r]);
      problem_.b_eq[r] = -gravity[unactuated_[r]];
    }
    // --- Constraints without qdd, tau = F_a(z) -------------------------------------
    int row = 0;
    for (const Constraint* c : constraints) {
      const bool on_qdd = actsOnAccelerations(*c);
      for (int e = 0; e < c->numEqualities(); ++e, ++row) {
        if (on_qdd) {
          skipRow(row);
          continue;
        }
        const double shift = mapRow(c->equalityMatrix().row(e), gravity, row);
        problem_.l[row] = problem_.u[row] = c->equalityVector()[e] - shift;
      }
      for (int i = 0; i < c->numInequalities(); ++i, ++row) {
        if (on_qdd) {
          skipRow(row);
          continue;
        }
        const double shift = mapRow(c->inequalityMatrix().row(i), gravity, row);
        problem_.l[row] = c->lowerBound()[i] - shift;
        problem_.u[row] = c->upperBound()[i] - shift;
      }
    }

    const QpStatus status = qp_->solve(problem_, result_);
    out.status = toSolveStatus(status);
    out.iterations = result_.iterations;
    out.message = status == QpStatus::Optimal ? "" : toString(status);
    // tau = F_a(z); qdd = M^-1 (sum_k P_k J_k^T w_k + g - h)
    force_.noalias() = G_ * result_.x;
    force_ += gravity;
    out.x.segment(nv_, na_) = force_.segment(act_, na_);
    out.x.tail(nw_) = result_.x.tail(nw_);
    force_.noalias() = G_.leftCols(nr_) * result_.x.head(nr_);
    force_ += gravity;
    force_ -= ctx.data.nle;
    llt_.compute(ctx.data.M);
    llt_.solveInPlace(force_);
    out.x.head(nv_) = force_;
  }

  bool setPriority(int i, int j, double alpha) override { return priorities_.setNow(i, j, alpha); }
  bool setPriorities(const Eigen::MatrixXd& alpha) override { return priorities_.setAll(alpha); }
  bool hasPriorityMatrix() const override { return true; }
  double priority(int i, int j) const override { return priorities_.value(i, j); }

  bool scheduleTransition(int i, int j, double target, double t1, double t2) override {
    return priorities_.transition(i, j, target, t1, t2);
  }

 private:
  // The constraints whose rows involve qdd are left out (the quasi-static
  // formulation has no accelerations): said once, and their inequalities
  // checked by the Controller.
  void stateUnenforced(const std::vector<Constraint*>& constraints) {
    clearStatements(static_cast<int>(constraints.size()));
    std::string names;
    for (std::size_t i = 0; i < constraints.size(); ++i) {
      const Constraint* c = constraints[i];
      if (!actsOnAccelerations(*c) || std::string(c->type()) == "equation-of-motion") continue;
      names += (names.empty() ? "'" : ", '") + c->name() + "'";
      if (c->numInequalities() > 0) markUnenforced(static_cast<int>(i));
    }
    if (!names.empty())
      warn("ghc-quasistatic leaves out the acceleration-level constraints " + names +
           " (the quasi-static formulation has no joint accelerations); their limits are checked, not enforced");
  }
  bool actsOnAccelerations(const Constraint& c) const {
    return (c.numEqualities() > 0 && c.equalityMatrix().leftCols(nv_).cwiseAbs().maxCoeff() > 0.0) ||
           (c.numInequalities() > 0 && c.inequalityMatrix().leftCols(nv_).cwiseAbs().maxCoeff() > 0.0);
  }

  void skipRow(int row) {
    problem_.A.row(row).setZero();
    problem_.l[row] = -std::numeric_limits<double>::infinity();
    problem_.u[row] = std::numeric_limits<double>::infinity();
  }

  // [0 | a_tau | a_w] x  ->  a_tau (G_a z + g_a) + a_w w_c; returns a_tau g_a.
  template <typename Row>
  double mapRow(const Row& a, const VectorX& gravity, int row) {
    row_.setZero();
    double shift = 0.0;
    for (int k = 0; k < na_; ++k) {
      const double c = a[nv_ + k];
      if (c == 0.0) continue;
      row_ += c * G_.row(act_ + k);
      shift += c * gravity[act_ + k];
    }
    row_.tail(nw_) += a.tail(nw_);
    problem_.A.row(row) = row_;
    return shift;
  }

  ConfigNode config_;
  ghc::Settings settings_;
  const Model& model_;
  int nv_, na_, nw_, nx_, act_;
  std::vector<ContactVariable> contacts_;
  std::vector<int> unactuated_;
  int nt_ = 0, nr_ = 0, nz_ = 0, n_eq_ = 0, n_rows_ = 0;
  bool first_configure_ = true, configured_ = false;
  std::vector<int> offset_;  // task -> first row of its wrench in z, -1 for wrench tasks
  ghc::GeneralizedProjectors projectors_;
  ghc::TaskPriorities priorities_;
  Eigen::MatrixXd J_, G_, Jc_;
  Matrix6X contact_jacobian_;
  Eigen::VectorXd target_, force_;
  Eigen::RowVectorXd row_;
  Eigen::LLT<Eigen::MatrixXd> llt_;
  std::function<std::unique_ptr<QpBackend>()> make_qp_;
  std::unique_ptr<QpBackend> qp_;
  QpProblem problem_;
  QpResult result_;
};

}  // namespace
}  // namespace hierarch

HIERARCH_PLUGIN("solver-ghc-quasistatic", registrar) {
  registrar.addSolver("ghc-quasistatic", [](const hierarch::SolverSetup& setup) {
    return std::make_unique<hierarch::GhcQuasiStaticSolver>(setup);
  });
}
