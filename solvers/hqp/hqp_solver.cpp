// The hierarchical QP solver (HQP; Kanoun, Lamiraux & Wieber 2009; Escande,
// Mansard & Wieber 2014): one QP per priority level, from the highest,
//   level k:  min  |A_k x - b_k|^2 + w_r |x|^2
//             s.t. every constraint row (equalities and inequalities) and
//                  A_j x = A_j x*   for every higher level j < k,
// where x* is the solution of the previous level. Fixing A_j x to its achieved
// value (rather than fixing the active inequalities, or bounding the level-j
// objective) keeps the residual A_j x - b_j of every higher level exactly as it
// was, whether or not inequalities are active there, and keeps the problem a
// QP with linear equalities.
//
// Structure exploited: the equalities (hard equalities, then each solved level)
// are eliminated rather than passed to the QP. x = x* + Z z with Z an
// orthonormal basis of their null space, maintained by row-pivoted Householder
// (LQ) steps applied to Z from the right; each level's QP is then over z only
// (dimension n - rank, no equality rows), with the inequality rows A_in Z.
// Adding, removing or changing a lower level cannot change any higher level:
// its computations come first and do not depend on it.
//
// Within a level, a task of weight w contributes w |A_i x - b_i|^2 (its rows
// scaled by sqrt(w), as in the weighted solver); weight 0 removes the task.
//
// Each level's QP damps the directions the level does not see (relative
// `regularization`), then proximal-point refinement solves remove the bias
// that damping causes when inequalities couple them with the seen ones, so a
// level's residual is its exact optimum (see solveLevel()).
//
// YAML (solver node): type: hqp, levels: [[...], ...] (from Priorities),
//                     regularization: w_r (default 1e-9, > 0), relative to each level's scale,
//                     refinement_steps: (default 3, >= 0) proximal-point re-solves per level at most,
//                     rank_tolerance: (default 1e-7) relative rank threshold: directions a level
//                     sees more weakly than this count as its null space,
//                     singular_velocity_damping: kv (default 0, 1/s): damped directions pulled
//                     toward qdd = -kv v instead of keeping qdd (damped_direction_reference.hpp),
//                     singular_handover: h (default 0: off; > 1): near the rank threshold the
//                     damped directions move to what the level below asks,
//                     torque_elimination: (default true) the hard equalities' null space with
//                     the torques eliminated first (torque_eliminated_null_space.hpp); false:
//                     by the Householder LQ of all the hard rows (the former path, same results).
#include <algorithm>
#include <cmath>

#include "../max_abs_entry.hpp"
#include "../row_space_elimination.hpp"
#include "../single_entry_rows.hpp"
#include "level_point_check.hpp"
#include "level_trace.hpp"
#include "damped_direction_reference.hpp"
#include "singular_value_filter.hpp"
#include "torque_eliminated_null_space.hpp"
#include "hierarch/problem/hierarchy_solver.hpp"
#include "hierarch/registry/plugin_api.hpp"

namespace hierarch {
namespace {

int severity(SolveStatus s) {
  switch (s) {
    case SolveStatus::Optimal: return 0;
    case SolveStatus::IterationLimit: return 1;
    case SolveStatus::NumericalError: return 2;
    case SolveStatus::Infeasible: return 3;
    default: return 4;
  }
}

struct LevelRows {
  std::vector<int> tasks;
  int rows = 0;
  QpProblem problem;
  QpResult result;
  std::unique_ptr<QpBackend> qp;
  VectorX g0, z, damping;  // refinement: the level's own g, the previous z, the damping added to H's diagonal
};

class HqpSolver final : public HierarchySolver {
 public:
  /// Each refinement step re-solves every level's QP (docs/solvers.md).
  static constexpr int kMaxRefinementSteps = 100;

  explicit HqpSolver(const SolverSetup& setup)
      : nx_(setup.layout.size()), nv_(setup.layout.nv()), na_(setup.layout.numActuated()),
        nw_(setup.layout.numWrenches()), make_qp_(setup.make_qp) {
    regularization_ = setup.config.get<double>("regularization", 1e-9);
    if (!(regularization_ > 0.0)) setup.config.failAt("regularization", "must be positive (it keeps every level's QP strictly convex)");
    rank_tolerance_ = setup.config.get<double>("rank_tolerance", 1e-7);
    if (!(rank_tolerance_ > 0.0)) setup.config.failAt("rank_tolerance", "must be positive");
    singular_damping_ = setup.config.get<double>("singular_damping", kDefaultSingularDamping);
    if (!(singular_damping_ >= 0.0)) setup.config.failAt("singular_damping", "must be >= 0 (0: every level exact)");
    singular_threshold_ = setup.config.get<double>("singular_threshold", kDefaultSingularThreshold);
    if (!(singular_threshold_ > 0.0)) setup.config.failAt("singular_threshold", "must be positive");
    refinement_steps_ = setup.config.boundedInt("refinement_steps", 3, 0, kMaxRefinementSteps);
    singular_velocity_damping_ = setup.config.get<double>("singular_velocity_damping", 0.0);
    if (!(singular_velocity_damping_ >= 0.0) || !std::isfinite(singular_velocity_damping_))
      setup.config.failAt("singular_velocity_damping", "must be a finite gain >= 0 (1/s; 0: damped directions keep qdd)");
    singular_handover_ = setup.config.get<double>("singular_handover", 0.0);
    if (!(singular_handover_ == 0.0 || (singular_handover_ > 1.0 && std::isfinite(singular_handover_))))
      setup.config.failAt("singular_handover", "must be 0 (off) or a finite ratio > 1 over the rank threshold");
    eliminate_torques_ = setup.config.get<bool>("torque_elimination", true);
    const std::string trace = setup.config.get<std::string>("trace", "");
    if (!trace.empty() && !trace_.open(trace)) setup.config.failAt("trace", "cannot write '" + trace + "'");
  }

  const char* type() const override { return "hqp"; }

  void configure(const std::vector<Task*>& tasks, const Priorities& priorities,
                 const std::vector<Constraint*>& constraints) override {
    trace_.claim();  // a blended level switch's new instance traces from now on
    n_eq_ = 0, n_in_ = 0;
    for (const Constraint* c : constraints) n_eq_ += c->numEqualities(), n_in_ += c->numInequalities();
    C_ = MatrixX::Zero(std::max(n_eq_, 1), nx_);
    d_ = VectorX::Zero(std::max(n_eq_, 1));
    Ain_ = MatrixX::Zero(n_in_, nx_);
    lower_ = VectorX::Zero(n_in_);
    upper_ = VectorX::Zero(n_in_);
    ain_x_ = VectorX::Zero(n_in_);
    level_az_ = VectorX::Zero(n_in_);
    ain_norm_ = VectorX::Zero(n_in_);
    ain_rows_.reserve(n_in_, nx_, nx_);
    Z_ = MatrixX::Identity(nx_, nx_);
    x_ = VectorX::Zero(nx_);
    torques_.reserve(nv_, na_, nw_, n_eq_);
    // Upper bound of every level's QP size: n minus the hard equalities (exact
    // when they have full row rank; a bigger null space grows it once).
    cap_ = std::max(nx_ - n_eq_, 0);
    int max_rows = std::max(n_eq_, 1);
    levels_.clear();
    levels_.resize(priorities.numLevels());
    for (int l = 0; l < priorities.numLevels(); ++l) {
      LevelRows& level = levels_[l];
      level.tasks = priorities.levels[l];
      level.rows = 0;
      for (const int t : level.tasks) level.rows += tasks[t]->dimension();
      max_rows = std::max(max_rows, level.rows);
      level.qp = make_qp_();
      sizeLevel(level, cap_);
    }
    least_norm_.tasks.clear();
    least_norm_.qp = make_qp_();
    sizeLevel(least_norm_, cap_);
    filter_.reserve(max_rows, cap_);
    pull_.reserve(max_rows);
    u_ = VectorX::Zero(nx_);
    A_ = MatrixX::Zero(max_rows, nx_);
    b_ = VectorX::Zero(max_rows);
    res_ = VectorX::Zero(max_rows);
    AZ_ = MatrixX::Zero(max_rows, nx_);
    level_rows_.reserve(max_rows, nx_, nx_);
    perm_.assign(max_rows, 0);
    work_ = VectorX::Zero(std::max(nx_, max_rows) + 1 + max_rows);  // eliminateRowSpace's row norms last
    configured_ = !levels_.empty();
  }

  void solve(const ControlContext& ctx, const std::vector<Task*>& tasks, const std::vector<Constraint*>& constraints,
             SolverOutput& out) override {
    out.iterations = 0;
    if (!configured_) {
      out.status = SolveStatus::NotConfigured;
      out.message = "no task";
      return;
    }
    // Hard rows.
    int eq = 0, in = 0;
    for (const Constraint* c : constraints) {
      const int ne = c->numEqualities(), ni = c->numInequalities();
      C_.middleRows(eq, ne) = c->equalityMatrix();
      d_.segment(eq, ne) = c->equalityVector();
      Ain_.middleRows(in, ni) = c->inequalityMatrix();
      lower_.segment(in, ni) = c->lowerBound();
      upper_.segment(in, ni) = c->upperBound();
      eq += ne, in += ni;
    }
    analyseInequalityRows();
    // Z_ = I unless the torque elimination writes it (it writes the columns
    // used from then on, the null space of the hard rows).
    if (n_eq_ == 0 || !eliminate_torques_) Z_.setIdentity();
    x_.setZero();
    if (trace_.on()) trace_.nextStep(ctx.time, ctx.dt);
    int c0 = 0;  // Z_.rightCols(nx_ - c0) spans the current feasible directions
    if (n_eq_ > 0) {
      c0 = eliminateHardEqualities();
      res_.head(n_eq_).noalias() = C_.topRows(n_eq_) * x_;
      const double violation = solvers::maxAbsEntry(res_.head(n_eq_) - d_.head(n_eq_));
      if (!(violation <= 1e-8 * (1.0 + solvers::maxAbsEntry(d_.head(n_eq_))))) {
        fail(out, SolveStatus::Infeasible, "the equality constraints are inconsistent");
        return;
      }
    }
    SolveStatus worst = SolveStatus::Optimal;
    for (std::size_t l = 0; l < levels_.size(); ++l) {
      LevelRows& level = levels_[l];
      const int m = gatherRows(level, tasks);
      if (m < 0) {
        fail(out, SolveStatus::NumericalError, "numerical-error: a task's matrix or target is not finite");
        return;
      }
      const int r = nx_ - c0;
      if (m == 0 || r == 0) continue;
      // Rotate the free directions so that the first `rank` of them span the
      // row space of this level (G = A Z -> [L 0]) and the rest its null space.
      // The objective |L z_R + res|^2 is then left unregularised, so a level's
      // optimum is exact; w_r |x|^2 acts only along directions this level does
      // not see, keeping the QP strictly convex without biasing the task.
      level_rows_.analyse(A_.topRows(m));
      level_rows_.multiply(A_.topRows(m), Z_.rightCols(r), AZ_.topLeftCorner(m, r));
      level_rows_.multiply(A_.topRows(m), x_, res_.head(m));
      res_.head(m) -= b_.head(m);
      const double scale = std::max(1.0, solvers::maxAbsEntry(A_.topRows(m)));
      if (trace_.on()) trace_.levelRows(AZ_.topLeftCorner(m, r), rank_tolerance_ * scale);
      const int rank = solvers::eliminateRowSpace(AZ_.block(0, 0, m, r), Z_.block(0, c0, nx_, r), rank_tolerance_ * scale, perm_, work_);
      for (int i = 0; i < m; ++i) work_[i] = res_[perm_[i]];
      res_.head(m) = work_.head(m);
      if (r > level.problem.numVariables()) sizeLevel(level, r);  // only if the hard equalities lost rank
      QpProblem& p = level.problem;
      const int n = p.numVariables();
      const auto L = AZ_.block(0, 0, m, rank);
      p.H.setZero();
      p.H.topLeftCorner(rank, rank).noalias() = 2.0 * L.transpose() * L;
      // Damping of the unseen directions, relative to the level's own scale:
      // small enough not to trade against the task when inequalities couple
      // seen and unseen directions, large enough for a strictly convex QP.
      // A level that sees none of the free directions cannot move (z = 0).
      if (rank == 0) continue;
      // Everything relative to the level's own largest curvature (no floor: a
      // level of tiny weight keeps the same conditioning as any other).
      const double scale_h = p.H.diagonal().head(rank).maxCoeff();
      // Singularity-robust damping of the weakly seen directions, relative to
      // the level's largest row-space column norm sqrt(scale_h / 2).
      const double s_ref = std::sqrt(0.5 * scale_h);
      sr_damping_ = filter_.apply(L, p.H.topLeftCorner(rank, rank), singular_threshold_ * s_ref, singular_damping_ * s_ref);
      level.damping.setZero();
      level.damping.segment(rank, r - rank).setConstant(regularization_ * scale_h);
      p.H.diagonal().segment(rank, r - rank) = level.damping.segment(rank, r - rank);
      p.H.diagonal().tail(n - r).setConstant(scale_h);  // padding variables: stay at 0
      p.g.setZero();
      p.g.head(rank).noalias() = 2.0 * L.transpose() * res_.head(m);
      pullDampedDirections(l, c0, rank, rank_tolerance_ * scale, ctx, tasks, p);
      out.failed_level = static_cast<int>(l);
      if (!solveLevel(level, r, rank, scale_h, out, worst)) return;
      if (trace_.on())
        trace_.levelDone(static_cast<int>(l), m, r, rank, seen_damped_, refinements_, sr_damping_, refused_levels_, Ain_, lower_, upper_, x_);
      // Lower levels move only in this level's null space: its residual stays.
      c0 += rank;
    }
    // Last level: the least-norm x among everything the tasks left free.
    out.failed_level = static_cast<int>(levels_.size());  // the least-norm level below the tasks
    if (c0 < nx_ && !solveLeastNormLevel(c0, out, worst)) return;
    out.failed_level = -1;
    out.x = x_;
    out.status = worst;
    out.message = worst == SolveStatus::Optimal ? "" : toString(worst);
  }

 private:
  /// x = minimum-norm solution of C x = d, Z_.rightCols(nx_ - rank) a basis of
  /// null(C); returns rank(C). With the torques eliminated first when the
  /// equation of motion defines them (torque_eliminated_null_space.hpp), else
  /// by the LQ of C itself (pseudo-inverse through the LQ). Same subspace, same
  /// metric, same x to rounding.
  int eliminateHardEqualities() {
    const double scale = std::max(1.0, solvers::maxAbsEntry(C_.topRows(n_eq_)));
    const double tol = rank_tolerance_ * scale;
    if (eliminate_torques_) {
      const int rank = torques_.eliminate(C_.topRows(n_eq_), d_.head(n_eq_), tol, Z_, x_);
      if (rank >= 0) return rank;
      Z_.setIdentity();
      x_.setZero();
    }
    AZ_.topRows(n_eq_) = C_.topRows(n_eq_);
    res_.head(n_eq_) = d_.head(n_eq_);
    const int rank = solvers::eliminateRowSpace(AZ_.block(0, 0, n_eq_, nx_), Z_.block(0, 0, nx_, nx_), tol, perm_, work_);
    solveTrapezoidal(n_eq_, rank, 0);
    return rank;
  }

  /// The reference c_i of each damped direction (damped_direction_reference.hpp):
  /// g -= 2 lambda_i^2 c_i v_i, so the level minimises lambda_i^2 (v_i^T z - c_i)^2
  /// there. Nothing when neither reference is on (c_i = 0, as before).
  void pullDampedDirections(std::size_t l, int c0, int rank, double rank_threshold, const ControlContext& ctx,
                            const std::vector<Task*>& tasks, QpProblem& p) {
    if (!(singular_velocity_damping_ > 0.0) && !(singular_handover_ > 1.0)) return;
    const auto Zs = Z_.block(0, c0, nx_, rank);
    for (int j = 0; j < filter_.damped(); ++j) {
      const auto v = filter_.dampedDirection(j).head(rank);
      u_.noalias() = Zs * v;
      double c = singular_velocity_damping_ > 0.0
                     ? solvers::velocityDampingCoordinate(u_, x_, ctx.state.v, ctx.layout.qddOffset(), singular_velocity_damping_)
                     : 0.0;
      const double w = solvers::handOverWeight(filter_.dampedSingularValue(j), rank_threshold, singular_handover_);
      if (w > 0.0) c = (1.0 - w) * c + w * lowerLevelsCoordinate(l, tasks);
      p.g.head(rank) -= (2.0 * filter_.dampedLambda2(j) * c) * v;
    }
  }

  /// What the first level below l that sees u_ asks along it (1-D least
  /// squares), or the least-norm level's wish -u.x when none does.
  double lowerLevelsCoordinate(std::size_t l, const std::vector<Task*>& tasks) {
    for (std::size_t k = l + 1; k < levels_.size(); ++k) {
      pull_.clear();
      for (const int t : levels_[k].tasks) {
        const Task& task = *tasks[t];
        if (task.weight() > 0.0 && task.dimension() > 0) pull_.add(task.matrix(), task.vector(), task.weight(), u_, x_);
      }
      if (pull_.sees()) return pull_.coordinate();
    }
    return -u_.dot(x_) / u_.squaredNorm();
  }

  /// min |x + Z z|^2 over the remaining free directions, under the inequalities.
  bool solveLeastNormLevel(int c0, SolverOutput& out, SolveStatus& worst) {
    const int r = nx_ - c0;
    QpProblem& p = least_norm_.problem;
    if (r > p.numVariables()) sizeLevel(least_norm_, r);
    const int n = p.numVariables();
    p.H.setZero();
    p.H.diagonal().head(r).setConstant(2.0);
    p.H.diagonal().tail(n - r).setOnes();
    p.g.setZero();
    p.g.head(r).noalias() = 2.0 * Z_.rightCols(r).transpose() * x_;
    return solveStep(least_norm_, r, out, worst);
  }

  /// A task level's QP (H, g and level.damping set; seen directions first):
  /// solved, then refined so that the damping cannot bias the level's residual.
  ///  * The seen block 2 L^T L is positive definite in exact arithmetic, but a
  ///    direction seen barely above the rank threshold (singular value ~1e-7 of
  ///    the level's scale, near a kinematic singularity) has a curvature ~1e-14
  ///    relative, below the backend's Cholesky pivot threshold: the backend then
  ///    rejects H (InvalidInput). The seen block is then damped too, by
  ///    kSeenDamping x the level's scale, and the QP solved again.
  ///  * With damping D (unseen directions, and the seen ones in that case) the
  ///    QP minimises f(z) + z^T D z / 2, which trades the level's objective f
  ///    against |z| when inequalities couple seen and unseen directions.
  ///    Proximal-point steps remove that bias: each solves the same QP with
  ///    g = g0 - D z_prev, i.e. min f(z) + (z - z_prev)^T D (z - z_prev) / 2,
  ///    whose fixed points are the exact minimisers of f over the feasible set;
  ///    the error contracts by ~D / (D + curvature) per step (1e-9 with the
  ///    default damping). Skipped when D z = 0 (nothing is biased).
  bool solveLevel(LevelRows& level, int r, int rank, double scale_h, SolverOutput& out, SolveStatus& worst) {
    QpProblem& p = level.problem;
    level.g0 = p.g;
    setInequalities(level, r);
    QpStatus status = level.qp->solve(p, level.result);
    int iterations = level.result.iterations;
    seen_damped_ = false, refinements_ = 0;
    if (status == QpStatus::InvalidInput && allFinite(p)) {
      seen_damped_ = true;
      level.damping.head(rank).setConstant(kSeenDamping * scale_h);
      p.H.diagonal().head(rank) += level.damping.head(rank);
      status = level.qp->solve(p, level.result);
      iterations += level.result.iterations;
    }
    if (status == QpStatus::Optimal) {
      for (int step = 0; step < refinement_steps_; ++step) {
        level.z = level.result.x;
        const double pull = solvers::maxAbsEntry(level.damping.head(r).cwiseProduct(level.z.head(r)));
        if (!(pull > 0.0)) break;
        p.g = level.g0;
        p.g.head(r) -= level.damping.head(r).cwiseProduct(level.z.head(r));
        const QpStatus refined = level.qp->solve(p, level.result);
        iterations += level.result.iterations;
        ++refinements_;
        if (refined != QpStatus::Optimal) {  // keep the last optimal z
          level.result.x = level.z;
          break;
        }
        const double change = solvers::maxAbsEntry(level.result.x.head(r) - level.z.head(r));
        if (!(change > 1e-12 * (1.0 + solvers::maxAbsEntry(level.z.head(r))))) break;
      }
    }
    level.result.iterations = iterations;
    return finishStep(level, r, status, out, worst);
  }

  static bool allFinite(const QpProblem& p) {
    return p.H.allFinite() && p.g.allFinite() && (p.A.size() == 0 || p.A.allFinite()) &&
           !p.l.hasNaN() && !p.u.hasNaN();
  }

  /// Completes a level's QP over z (H and g set) with the inequality rows on
  /// the free directions Z_.rightCols(r), solves it and moves x by Z z.
  /// Returns false (out failed) when the QP fails.
  bool solveStep(LevelRows& level, int r, SolverOutput& out, SolveStatus& worst) {
    setInequalities(level, r);
    const QpStatus status = level.qp->solve(level.problem, level.result);
    return finishStep(level, r, status, out, worst);
  }

  /// The inequality rows of a level's QP on the free directions Z_.rightCols(r).
  void setInequalities(LevelRows& level, int r) {
    QpProblem& p = level.problem;
    const int n = p.numVariables();
    auto Zr = Z_.rightCols(r);
    if (n_in_ > 0) {
      p.A.rightCols(n - r).setZero();
      ain_rows_.multiply(Ain_, Zr, p.A.leftCols(r));
      ain_rows_.multiply(Ain_, x_, ain_x_);
      p.l = lower_ - ain_x_;
      p.u = upper_ - ain_x_;
      // A higher level's optimum satisfies its active bounds only to the QP's
      // tolerance: a bound that x* violates by that much must not make z = 0
      // infeasible (the violated row may have no component in the remaining
      // directions, and the level would be reported infeasible).
      for (int i = 0; i < n_in_; ++i) {
        const double tol = 1e-7 * (1.0 + ain_norm_[i] + std::abs(ain_x_[i]));
        if (p.l[i] > 0.0 && p.l[i] <= tol) p.l[i] = 0.0;
        if (p.u[i] < 0.0 && p.u[i] >= -tol) p.u[i] = 0.0;
      }
    }
  }

  /// The inequality rows' structure and norms, the same for every level of a
  /// solve: the bounds on one variable (torque and velocity limits) make their
  /// rows of A_in Z copies of rows of Z (single_entry_rows.hpp).
  void analyseInequalityRows() {
    ain_rows_.analyse(Ain_);
    for (int i = 0; i < n_in_; ++i) ain_norm_[i] = ain_rows_.rowNorm(Ain_, i);
  }

  /// Reports the status of a level's QP and moves x by Z z (false: out failed).
  bool finishStep(LevelRows& level, int r, QpStatus status, SolverOutput& out, SolveStatus& worst) {
    const QpProblem& p = level.problem;
    auto Zr = Z_.rightCols(r);
    // The bounds were clamped above so that z = 0 is feasible: an `infeasible`
    // from the backend is then a numerical failure of the backend, not a fact.
    const bool zero_feasible = n_in_ == 0 || ((p.l.array() <= 0.0).all() && (p.u.array() >= 0.0).all());
    const QpStatus reported = status == QpStatus::Infeasible && zero_feasible ? QpStatus::NumericalError : status;
    out.iterations += level.result.iterations;
    const SolveStatus s = toSolveStatus(reported);
    if (severity(s) > severity(worst)) worst = s;
    if (reported != QpStatus::Optimal && reported != QpStatus::IterationLimit) {
      fail(out, s, reported == status ? toString(status) : "numerical-error: the level QP reported infeasible although z = 0 is feasible");
      return false;
    }
    // A backend's "optimal" point is checked before it moves x: one that
    // violates the level's inequalities (seen: 473 scaled on a humanoid
    // least-norm level, 1e6 N m against |tau| <= 2 on a K3 level) is not
    // taken; the level stays unsolved (z = 0: the higher levels keep their
    // residuals, and x stays where they left it, within the bounds to their
    // QPs' accuracy). The step's status is unchanged: the command is the
    // solution of the levels above, which the Controller may use (an
    // iteration-limit would send it to its fallback). (Seen on a humanoid
    // least-norm level whose z = 0 was outside a bound by more than the 1e-7
    // that setInequalities() forgives: the backend should have said
    // infeasible.)
    if (!level.result.x.allFinite() || solvers::violatesBeyond(p, level.result.x, kAcceptedViolation, level_az_)) {
      ++refused_levels_;
      return true;
    }
    x_.noalias() += Zr * level.result.x.head(r);
    return true;
  }

  void sizeLevel(LevelRows& level, int n) {
    level.problem.resize(n, 0, n_in_);
    level.result.x = VectorX::Zero(n);
    level.result.message.reserve(256);
    level.g0 = VectorX::Zero(n);
    level.z = VectorX::Zero(n);
    level.damping = VectorX::Zero(n);
    level.qp->reserve(n, 0, n_in_);
  }

  // Stacks the level's rows, each task's scaled by sqrt(weight); -1 when a
  // row is not finite.
  int gatherRows(const LevelRows& level, const std::vector<Task*>& tasks) {
    int m = 0;
    for (const int t : level.tasks) {
      const Task& task = *tasks[t];
      const int rows = task.dimension();
      const double w = task.weight();
      if (!(w > 0.0) || rows == 0) continue;
      const double s = std::sqrt(w);
      A_.middleRows(m, rows) = s * task.matrix();
      b_.segment(m, rows) = s * task.vector();
      if (!A_.middleRows(m, rows).allFinite() || !b_.segment(m, rows).allFinite()) return -1;
      m += rows;
    }
    return m;
  }

  // After eliminateRowSpace on (AZ_ rows [0,m), Z_ cols from c0) with right-hand side
  // res_: x += Z L^+ P res (least squares in the row space, minimum norm).
  void solveTrapezoidal(int m, int rank, int c0) {
    if (rank == 0) return;
    for (int i = 0; i < m; ++i) work_[i] = res_[perm_[i]];
    res_.head(m) = work_.head(m);
    solvers::solveInEliminatedRowSpace(AZ_.block(0, 0, m, rank), res_.head(m), rank, work_);
    x_.noalias() += Z_.middleCols(c0, rank) * res_.head(rank);
  }

  void fail(SolverOutput& out, SolveStatus s, const char* message) {
    out.status = s;
    out.message = message;
    out.x.setZero();
  }

  int nx_, nv_, na_, nw_;
  bool eliminate_torques_ = true;  // `torque_elimination`
  solvers::TorqueEliminatedNullSpace torques_;
  // Damping of a level's seen directions when their curvature is too small for
  // the backend's Cholesky (relative to the level's scale; see solveLevel()).
  static constexpr double kSeenDamping = 1e-12;
  // Largest scaled violation (qpConstraintViolation, level_point_check.hpp) of a level QP's result that is accepted.
  static constexpr double kAcceptedViolation = 1e-4;
  double regularization_ = 1e-9, rank_tolerance_ = 1e-7;
  int refinement_steps_ = 3;
  // Singularity-robust damping (singular_value_filter.hpp), relative to each level's scale.
  static constexpr double kDefaultSingularDamping = 0.1, kDefaultSingularThreshold = 0.1;
  double singular_damping_ = kDefaultSingularDamping, singular_threshold_ = kDefaultSingularThreshold;
  double sr_damping_ = 0.0;
  // Where the damped directions are pulled (damped_direction_reference.hpp).
  double singular_velocity_damping_ = 0.0, singular_handover_ = 0.0;
  solvers::LowerLevelPull pull_;
  VectorX u_;
  solvers::SingularValueFilter filter_;
  long refused_levels_ = 0;  // level QP points refused since configure() (finishStep; the trace's `refused`)
  bool seen_damped_ = false;  // the last level's diagnostics (trace)
  int refinements_ = 0;
  solvers::HqpLevelTrace trace_;
  LevelRows least_norm_;
  std::function<std::unique_ptr<QpBackend>()> make_qp_;
  int n_eq_ = 0, n_in_ = 0, cap_ = 0;
  bool configured_ = false;
  std::vector<LevelRows> levels_;
  MatrixX C_, Ain_, Z_, A_, AZ_;
  VectorX d_, lower_, upper_, ain_x_, ain_norm_, x_, b_, res_, work_;
  VectorX level_az_;  // a level QP's A z (the check of its point, finishStep())
  solvers::SingleEntryRows ain_rows_, level_rows_;  // the structure of A_in's rows (per solve) and of a level's
  std::vector<int> perm_;
};

}  // namespace
}  // namespace hierarch

HIERARCH_PLUGIN("solver-hqp", registrar) {
  registrar.addSolver("hqp", [](const hierarch::SolverSetup& setup) {
    return std::make_unique<hierarch::HqpSolver>(setup);
  });
}
