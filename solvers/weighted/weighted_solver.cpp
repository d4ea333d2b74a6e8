// The weighted solver (Salini et al.): one QP over x = [qdd, tau, wrenches]
//   min  sum_i w_i |A_i x - b_i|^2 + w_r |x|^2   s.t. every constraint row,
// with the task weights read at every step, so that changing a weight over
// time gives a smooth transition between behaviours.
//
// YAML (block solver.weighted): regularization: w_r (default 1e-6, > 0) on
// qdd and tau; wrench_regularization: w_w (default w_r, > 0) on the contact
// wrenches (docs/solvers.md, weighted: what H2(a)'s controller needed).
// The top-level `levels` are not used (a warning says so).
#include "hierarch/problem/hierarchy_solver.hpp"
#include "hierarch/qp/least_squares_term.hpp"
#include "hierarch/registry/plugin_api.hpp"

namespace hierarch {
namespace {

class WeightedSolver final : public HierarchySolver {
 public:
  explicit WeightedSolver(const SolverSetup& setup)
      : nx_(setup.layout.size()), nw_(setup.layout.numWrenches()), levels_given_(setup.levels_given),
        make_qp_(setup.make_qp) {
    regularization_ = setup.config.get<double>("regularization", 1e-6);
    if (!(regularization_ > 0.0)) setup.config.failAt("regularization", "must be positive (it keeps the QP strictly convex)");
    wrench_regularization_ = setup.config.get<double>("wrench_regularization", regularization_);
    if (!(wrench_regularization_ > 0.0)) setup.config.failAt("wrench_regularization", "must be positive");
    qp_ = make_qp_();
  }

  const char* type() const override { return "weighted"; }

  void configure(const std::vector<Task*>&, const Priorities& priorities,
                 const std::vector<Constraint*>& constraints) override {
    clearStatements(static_cast<int>(constraints.size()));
    if (levels_given_ && priorities.numLevels() > 1)
      warn("weighted has no strict levels: the " + std::to_string(priorities.numLevels()) +
           " levels are not used, each task counts with its `weight`");
    int n_eq = 0, n_in = 0;
    for (const Constraint* c : constraints) n_eq += c->numEqualities(), n_in += c->numInequalities();
    problem_.resize(nx_, n_eq, n_in);
    result_.x = VectorX::Zero(nx_);
    qp_->reserve(nx_, n_eq, n_in);
  }

  void solve(const ControlContext&, const std::vector<Task*>& tasks, const std::vector<Constraint*>& constraints,
             SolverOutput& out) override {
    // 1/2 x^T H x + g^T x  ==  sum w |A x - b|^2 + w_r |x|^2  (up to a constant)
    problem_.H.setZero();
    problem_.H.diagonal().setConstant(2.0 * regularization_);
    problem_.H.diagonal().tail(nw_).setConstant(2.0 * wrench_regularization_);
    problem_.g.setZero();
    for (const Task* t : tasks) {
      const double w = t->weight();
      if (w == 0.0) continue;
      addLeastSquaresTerm(problem_.H, problem_.g, t->matrix(), t->vector(), w);
    }
    int eq = 0, in = 0;
    for (const Constraint* c : constraints) {
      const int ne = c->numEqualities(), ni = c->numInequalities();
      problem_.A_eq.middleRows(eq, ne) = c->equalityMatrix();
      problem_.b_eq.segment(eq, ne) = c->equalityVector();
      problem_.A.middleRows(in, ni) = c->inequalityMatrix();
      problem_.l.segment(in, ni) = c->lowerBound();
      problem_.u.segment(in, ni) = c->upperBound();
      eq += ne;
      in += ni;
    }
    const QpStatus status = qp_->solve(problem_, result_);
    out.status = toSolveStatus(status);
    out.iterations = result_.iterations;
    // The backend's own message says what went wrong (it lives in result_).
    out.message = status == QpStatus::Optimal ? "" : result_.message.empty() ? toString(status) : result_.message.c_str();
    out.x = result_.x;
  }

 private:
  int nx_, nw_;
  bool levels_given_ = false;
  double regularization_ = 1e-6, wrench_regularization_ = 1e-6;
  std::function<std::unique_ptr<QpBackend>()> make_qp_;
  std::unique_ptr<QpBackend> qp_;
  QpProblem problem_;
  QpResult result_;
};

}  // namespace
}  // namespace hierarch

HIERARCH_PLUGIN("solver-weighted", registrar) {
  registrar.addSolver("weighted", [](const hierarch::SolverSetup& setup) {
    return std::make_unique<hierarch::WeightedSolver>(setup);
  });
}
