// Task-space inverse dynamics (Del Prete et al.; the iCub paper, appendix C of
// the CoDyCo D3.1 reference, §2.4 and §3.4, eqs. 8-11): a strict hierarchy
// resolved by a recursion of projected pseudo-inverses, no QP.
//
// The admissible set is the equation of motion and every other equality
// constraint (the `contact` rows J_c qdd + Jdot_c v = 0 in particular). The
// torque is eliminated with the actuated rows of the equation of motion,
//   tau = M_a qdd + h_a - J_ca^T f,
// (the role of S-bar in eq. 10), leaving y = [qdd; f]; the unactuated
// (floating-base) rows and the contact rows constrain y. Then, level by level,
// with Z an orthonormal basis of the directions left free by the higher levels
// (the N_p of eq. 11, kept as a basis rather than a projector),
//   y  += Z (A_k Z)^+ (b_k - A_k y),       Z <- basis of null(A_k Z),
// the contact-force (wrench) tasks first, then the motion tasks in their
// priority order. Pseudo-inverses are truncated: a row-pivoted Householder LQ
// (complete orthogonal decomposition) drops directions below rank_tolerance,
// and least squares over dependent rows. Finally x = [qdd; tau(y); f].
//
// Inequality rows of any constraint (limits, friction cones, CoP, ...) are
// ignored. Within a level a task of weight w has its rows scaled by sqrt(w).
//
// YAML (solver node): type: tsid, levels (from Priorities),
//                     rank_tolerance: relative truncation (default 1e-9),
//                     force_distribution: none | momentum | min-torque (below).
//
// Force distribution (planar and, with `momentum`, point contacts). The
// contact wrenches are fixed before the motion tasks, from a
// centroidal-momentum-rate reference
//   Hdot* = [m xdd_c* ; -K_w L - K_i int L dt],   xdd_c* from the CoM task (`com_task`),
// (K_w: angular_momentum_gain, default 1; K_i: angular_momentum_integral_gain,
// default 0: Nava et al. 2016's remedy for the zero dynamics that damping
// alone leaves unstable, docs/solvers.md),
// by f = f_p + Z z, where f are the wrenches at each contact's `centre`
// (local axes), A f + [m g; 0] = Hdot* (A: the 6 x 6n map to the total wrench
// at the CoM), f_p = W^-1 A^T (A W^-1 A^T)^-1 (Hdot* - [m g; 0]) (W = diag of
// 1 for forces, `moment_weight` for moments), Z an orthonormal basis of
// null(A); `momentum`: z = 0; `min-torque`: z = argmin |tau(f)|^2 by a QP,
// with optional friction pyramids, CoP rectangles and |M_x| bounds. The CoM
// task itself leaves the recursion (the momentum rate is fixed by f).
// min-torque with `saturation: {angular_weight: s_a}`: when no admissible f
// meets Hdot* (a push), f is first the admissible one closest to it, the
// angular rows weighted by s_a (momentum_rate_saturation.hpp); the torque is
// then minimised around it.
// A contact whose constraint is disabled gets no wrench (its columns of A are
// dropped). With `momentum`, every wrench task on an enabled contact is a
// set-point: its rows E f = e (Nori et al. eq. 16 with w_arm = w_d) join
// A f = Hdot* - [m g; 0], f = W^-1 [A; E]^T ([A; E] W^-1 [A; E]^T)^-1 [..; e].
#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include <Eigen/Cholesky>
#include <memory>

#include "../max_abs_entry.hpp"
#include "../full_rank_least_squares.hpp"
#include "../row_space_elimination.hpp"
#include "../selection_least_squares.hpp"
#include "../single_entry_rows.hpp"
#include "momentum_rate_saturation.hpp"
#include "hierarch/model/centroidal.hpp"
#include "hierarch/config/config_error.hpp"
#include "hierarch/problem/hierarchy_solver.hpp"
#include "hierarch/registry/plugin_api.hpp"

namespace hierarch {
namespace {

class TsidSolver final : public HierarchySolver {
 public:
  explicit TsidSolver(const SolverSetup& setup) : layout_(setup.layout) {
    rank_tolerance_ = setup.config.get<double>("rank_tolerance", 1e-9);
    if (!(rank_tolerance_ > 0.0)) setup.config.failAt("rank_tolerance", "must be positive");
    nv_ = layout_.nv(), na_ = layout_.numActuated(), nw_ = layout_.numWrenches();
    nx_ = layout_.size(), ny_ = nv_ + nw_;
    readDistribution(setup);
  }

  const char* type() const override { return "tsid"; }

  void configure(const std::vector<Task*>& tasks, const Priorities& priorities,
                 const std::vector<Constraint*>& constraints) override {
    eom_ = -1;
    n_eq_ = 0;
    for (std::size_t i = 0; i < constraints.size(); ++i) {
      const Constraint* c = constraints[i];
      if (eom_ < 0 && std::strcmp(c->type(), "equation-of-motion") == 0 && c->numEqualities() == nv_) {
        eom_ = static_cast<int>(i);
        n_eq_ += nv_ - na_;  // unactuated rows only; the actuated ones give tau
      } else {
        n_eq_ += c->numEqualities();
      }
    }
    if (eom_ < 0) throw ConfigError("solver 'tsid' needs an 'equation-of-motion' constraint (it computes tau from it)");
    stateUnenforced(constraints);
    com_task_ = -1;
    if (mode_ != Distribution::None) {
      for (std::size_t t = 0; t < tasks.size() && com_task_ < 0; ++t)
        if (com_task_name_.empty() ? std::strcmp(tasks[t]->type(), "com") == 0 : tasks[t]->name() == com_task_name_)
          com_task_ = static_cast<int>(t);
      if (com_task_ < 0 || std::strcmp(tasks[com_task_]->type(), "com") != 0)
        throw ConfigError("solver 'tsid': force_distribution needs a 'com' task" +
                          (com_task_name_.empty() ? std::string() : " named '" + com_task_name_ + "'"));
    }
    // Wrench tasks first (in their level order), then the motion tasks. With a
    // force distribution the wrenches are fixed: no wrench task, no CoM task.
    stages_.clear();
    for (int pass = 0; pass < 2; ++pass)
      for (const auto& level : priorities.levels) {
        std::vector<int> stage;
        for (const int t : level) {
          if (mode_ != Distribution::None && (tasks[t]->isWrenchTask() || t == com_task_)) continue;
          if (tasks[t]->isWrenchTask() == (pass == 0)) stage.push_back(t);
        }
        if (!stage.empty()) stages_.push_back(stage);
      }
    int max_rows = std::max(n_eq_, 1);
    if (mode_ != Distribution::None) max_rows = std::max(max_rows, nw_);
    for (const auto& stage : stages_) {
      int rows = 0;
      for (const int t : stage) rows += tasks[t]->dimension();
      max_rows = std::max(max_rows, rows);
    }
    T_ = MatrixX::Zero(na_, ny_);
    t_ = VectorX::Zero(na_);
    Ay_ = MatrixX::Zero(max_rows, ny_);
    by_ = VectorX::Zero(max_rows);
    B_ = MatrixX::Zero(max_rows, ny_);
    c_ = VectorX::Zero(max_rows);
    ay_ = VectorX::Zero(max_rows);
    stage_rows_.reserve(max_rows, ny_, ny_);
    Z_ = MatrixX::Identity(ny_, ny_);
    y_ = VectorX::Zero(ny_);
    order_.assign(max_rows, 0);
    scratch_ = VectorX::Zero(std::max(max_rows, ny_) + 1 + max_rows);  // the eliminations' row norms last
    coordinates_ = VectorX::Zero(ny_);
    inverse_ = MatrixX::Zero(ny_, ny_);
    reflectors_.reserve(ny_, std::min(max_rows, ny_));
    selection_.reserve(ny_, ny_);
    configured_ = !stages_.empty() || mode_ != Distribution::None;
    if (mode_ != Distribution::None) {
      // Which constraint declares each contact (its enabled() is read every solve).
      const auto& contacts = layout_.contacts();
      contact_constraint_.assign(contacts.size(), -1);
      for (std::size_t i = 0; i < constraints.size(); ++i)
        for (const ContactDeclaration& d : constraints[i]->declaredContacts())
          for (std::size_t c = 0; c < contacts.size(); ++c)
            if (contacts[c].name == d.name) contact_constraint_[c] = static_cast<int>(i);
      // Wrench tasks: set-points of the distribution (momentum), refused with min-torque.
      setpoint_tasks_.clear();
      ne_ = 0;
      for (std::size_t t = 0; t < tasks.size(); ++t)
        if (tasks[t]->isWrenchTask()) {
          if (mode_ == Distribution::MinTorque)
            throw ConfigError("solver 'tsid': wrench task '" + tasks[t]->name() +
                              "' as a force set-point needs force_distribution: momentum (not min-torque)");
          setpoint_tasks_.push_back(static_cast<int>(t));
          ne_ += tasks[t]->dimension();
        }
      configureDistribution();
    }
  }

  void solve(const ControlContext& ctx, const std::vector<Task*>& tasks, const std::vector<Constraint*>& constraints,
             SolverOutput& out) override {
    out.iterations = 0;
    if (!configured_) {
      out.status = SolveStatus::NotConfigured;
      out.message = "no task";
      return;
    }
    // tau = T y + t from the actuated rows  [M_a | -I | -J_ca^T] x = -h_a.
    const Constraint& eom = *constraints[eom_];
    const int off = layout_.actuatedOffset();
    T_.leftCols(nv_) = eom.equalityMatrix().block(off, 0, na_, nv_);
    T_.rightCols(nw_) = eom.equalityMatrix().block(off, layout_.wrenchOffset(), na_, nw_);
    t_ = -eom.equalityVector().segment(off, na_);
    // The admissible set: unactuated rows and every other equality, over y.
    int m = 0;
    for (std::size_t i = 0; i < constraints.size(); ++i) {
      const Constraint& c = *constraints[i];
      if (static_cast<int>(i) == eom_) {
        m = reduce(c.equalityMatrix().topRows(off), c.equalityVector().head(off), 1.0, m);
        const int rest = nv_ - off - na_;
        if (rest > 0) m = reduce(c.equalityMatrix().bottomRows(rest), c.equalityVector().tail(rest), 1.0, m);
      } else if (c.numEqualities() > 0) {
        m = reduce(c.equalityMatrix(), c.equalityVector(), 1.0, m);
      }
    }
    Z_.setIdentity();
    y_.setZero();
    int c0 = 0;
    if (m > 0) {
      c0 = step(m, 0, true, true);
      c_.head(m).noalias() = Ay_.topRows(m) * y_;
      const double violation = solvers::maxAbsEntry(c_.head(m) - by_.head(m));
      if (!(violation <= 1e-8 * (1.0 + solvers::maxAbsEntry(by_.head(m))))) {
        out.status = SolveStatus::Infeasible;
        out.message = "the equality constraints are inconsistent";
        out.x.setZero();
        return;
      }
    }
    if (mode_ != Distribution::None) {
      if (!distribute(ctx, tasks, constraints)) {
        out.status = SolveStatus::Infeasible;
        out.message = "force distribution: the momentum rate and the wrench set-points are inconsistent";
        out.x.setZero();
        return;
      }
      if (saturation_ && !saturateMomentumRate()) {
        out.status = SolveStatus::Infeasible;
        out.message = "force distribution: the momentum-rate saturation QP failed";
        out.x.setZero();
        return;
      }
      // Rows [0 I] y = C f: the wrenches at the contact frames' origins.
      Ay_.topRows(nw_).setZero();
      Ay_.block(0, nv_, nw_, nw_).setIdentity();
      by_.head(nw_).noalias() = C_ * f_;
      c0 = step(nw_, c0);
    }
    for (std::size_t s = 0; s < stages_.size(); ++s) {
      if (c0 == ny_) break;  // no freedom left
      int rows = 0;
      for (const int t : stages_[s]) {
        const Task& task = *tasks[t];
        if (!(task.weight() > 0.0) || task.dimension() == 0) continue;
        rows = reduce(task.matrix(), task.vector(), std::sqrt(task.weight()), rows);
      }
      // The last stage's null space is not used: its basis is left as it is.
      if (rows > 0) c0 = step(rows, c0, s + 1 < stages_.size());
    }
    if (mode_ == Distribution::MinTorque && !minimizeTorque()) {
      out.status = SolveStatus::Infeasible;
      out.message = "min-torque force distribution: the QP failed";
      out.x.setZero();
      return;
    }
    out.x.segment(layout_.qddOffset(), nv_) = y_.head(nv_);
    out.x.segment(layout_.wrenchOffset(), nw_) = y_.tail(nw_);
    out.x.segment(layout_.tauOffset(), na_).noalias() = T_ * y_;
    out.x.segment(layout_.tauOffset(), na_) += t_;
    const bool finite = out.x.allFinite();
    out.status = finite ? SolveStatus::Optimal : SolveStatus::NumericalError;
    out.message = finite ? "" : "non-finite solution";
  }

 private:
  // Writes s * (rows a x = b over x) as rows over y into Ay_, by_ from row m.
  template <typename MA, typename VB>
  int reduce(const Eigen::MatrixBase<MA>& a, const Eigen::MatrixBase<VB>& b, double s, int m) {
    const int rows = static_cast<int>(a.rows());
    auto Ay = Ay_.middleRows(m, rows);
    auto by = by_.segment(m, rows);
    Ay.leftCols(nv_) = s * a.leftCols(nv_);
    Ay.rightCols(nw_) = s * a.middleCols(layout_.wrenchOffset(), nw_);
    by = s * b;
    const auto a_tau = a.middleCols(layout_.tauOffset(), na_);
    if (na_ > 0 && solvers::maxAbsEntry(a_tau) != 0.0) {
      Ay.noalias() += s * a_tau * T_;
      by.noalias() -= s * a_tau * t_;
    }
    return m + rows;
  }

  // One stage on rows [0, m) of Ay_, by_: y += Z (A Z)^+ (b - A y), then Z
  // loses the directions these rows fix (when `basis_needed`: a later stage
  // uses it). Returns the new first free column.
  // The solve's first step starts from Z = I, y = 0 (`identity`): B = A.
  int step(int m, int c0, bool basis_needed = true, bool identity = false) {
    const int r = ny_ - c0;
    auto Zr = Z_.rightCols(r);
    formStage(m, r, identity);
    const double scale = std::max(1.0, solvers::maxAbsEntry(B_.topLeftCorner(m, r)));
    const double tol = rank_tolerance_ * scale;
    // A last stage of full column rank (a posture's rows over the directions
    // left): its least squares by QR, the same solution (full_rank_least_squares.hpp).
    if (!basis_needed && m >= r) {
      // A posture's rows (a selection of y's coordinates, scaled alike): by
      // the normal equations on the few coordinates left out (selection_least_squares.hpp).
      auto u = coordinates_.head(r);
      if (!identity && selection_.solve(stage_rows_, Zr, B_.topLeftCorner(m, r), c_.head(m), tol, u)) {
        y_.noalias() += Zr * u;
        return c0 + r;
      }
      if (solvers::solveFullRankLeastSquares(B_.block(0, 0, m, r), c_.head(m), tol, inverse_, scratch_)) {
        y_.noalias() += Zr * c_.head(r);
        return c0 + r;
      }
      formStage(m, r, identity);  // overwritten: formed again for the general path
    }
    const int rank = solvers::factorRowSpace(B_.block(0, 0, m, r), tol, order_, reflectors_, scratch_);
    if (rank == 0) return c0;
    for (int i = 0; i < m; ++i) scratch_[i] = c_[order_[i]];
    c_.head(m) = scratch_.head(m);
    solvers::solveInEliminatedRowSpace(B_.block(0, 0, m, rank), c_.head(m), rank, scratch_);
    // y += (Z Q) [c; 0] as Z (Q [c; 0]): the rotated basis is not needed for it.
    auto u = coordinates_.head(r);
    u.setZero();
    u.head(rank) = c_.head(rank);
    solvers::rotateCoordinates(reflectors_, u);
    y_.noalias() += Zr * u;
    if (basis_needed && rank < r) solvers::applyReflectorsOnTheRight(reflectors_, Z_.block(0, c0, ny_, r), scratch_);
    return c0 + rank;
  }

  // B = A Z (m x r) and c = b - A y of a stage's rows.
  void formStage(int m, int r, bool identity) {
    c_.head(m) = by_.head(m);
    if (identity) {
      B_.topLeftCorner(m, r) = Ay_.topRows(m);
      return;
    }
    // Copies of rows of Z and entries of y for the rows on one variable (a
    // posture's), products for the others.
    stage_rows_.analyse(Ay_.topRows(m));
    stage_rows_.multiply(Ay_.topRows(m), Z_.rightCols(r), B_.topLeftCorner(m, r));
    stage_rows_.multiply(Ay_.topRows(m), y_, ay_.head(m));
    c_.head(m) -= ay_.head(m);
  }

  enum class Distribution { None, Momentum, MinTorque };

  // The recursion has no inequalities: every constraint's inequality rows
  // are left out, said once, and checked by the Controller.
  void stateUnenforced(const std::vector<Constraint*>& constraints) {
    clearStatements(static_cast<int>(constraints.size()));
    std::string names;
    for (std::size_t i = 0; i < constraints.size(); ++i) {
      if (constraints[i]->numInequalities() == 0) continue;
      names += (names.empty() ? "'" : ", '") + constraints[i]->name() + "'";
      markUnenforced(static_cast<int>(i));
    }
    if (!names.empty())
      warn("tsid enforces no inequality: the limits of " + names +
           " are checked, not enforced (its force distribution has its own friction and CoP bounds: solver.tsid)");
  }

  void readDistribution(const SolverSetup& setup) {
    const ConfigNode& c = setup.config;
    const std::string mode = c.get<std::string>("force_distribution", "none");
    if (mode == "none") mode_ = Distribution::None;
    else if (mode == "momentum") mode_ = Distribution::Momentum;
    else if (mode == "min-torque") mode_ = Distribution::MinTorque;
    else c.failAt("force_distribution", "unknown value '" + mode + "' (none, momentum, min-torque)");
    com_task_name_ = c.get<std::string>("com_task", "");
    angular_gain_ = c.get<double>("angular_momentum_gain", 1.0);
    angular_integral_gain_ = c.get<double>("angular_momentum_integral_gain", 0.0);
    if (!(angular_integral_gain_ >= 0.0)) c.failAt("angular_momentum_integral_gain", "must be >= 0");
    moment_weight_ = c.get<double>("moment_weight", 1e4);
    if (!(moment_weight_ > 0.0)) c.failAt("moment_weight", "must be positive");
    mu_ = c.get<double>("friction", 0.0);
    if (mu_ < 0.0) c.failAt("friction", "must be >= 0 (0: no friction pyramid)");
    min_normal_ = c.get<double>("min_normal_force", 0.0);
    max_mx_ = c.get<double>("max_moment_x", 0.0);
    if (max_mx_ < 0.0) c.failAt("max_moment_x", "must be >= 0 (0: no bound)");
    const int nc = static_cast<int>(layout_.contacts().size());
    centre_.assign(nc, Eigen::Vector2d::Zero());
    cop_lo_.assign(nc, Eigen::Vector2d::Constant(-1e30));
    cop_hi_.assign(nc, Eigen::Vector2d::Constant(1e30));
    use_cop_ = false;
    if (c.has("contacts")) {
      const ConfigNode contacts = c.child("contacts");
      for (int i = 0; i < nc; ++i) {
        const std::string& name = layout_.contacts()[i].name;
        if (!contacts.has(name)) continue;
        const ConfigNode k = contacts.child(name);
        if (k.has("centre")) centre_[i] = k.vector("centre", 2);
        if (k.has("cop_x")) {
          const VectorX r = k.vector("cop_x", 2);
          cop_lo_[i].x() = r[0], cop_hi_[i].x() = r[1], use_cop_ = true;
        }
        if (k.has("cop_y")) {
          const VectorX r = k.vector("cop_y", 2);
          cop_lo_[i].y() = r[0], cop_hi_[i].y() = r[1], use_cop_ = true;
        }
        k.checkNoUnknownKeys();
      }
      contacts.checkNoUnknownKeys();  // a name that is no declared contact
    }
    readSaturation(setup);
    if (mode_ == Distribution::None) return;
    for (int i = 0; i < nc; ++i) {
      const ContactVariable& cv = layout_.contacts()[i];
      if (cv.dimension == 6) continue;
      if (mode_ == Distribution::MinTorque)
        throw ConfigError("solver 'tsid': force_distribution min-torque needs planar contacts; '" + cv.name +
                          "' is a point contact (use momentum)");
      if (!centre_[i].isZero() || cop_lo_[i].x() > -1e30 || cop_lo_[i].y() > -1e30 || cop_hi_[i].x() < 1e30 ||
          cop_hi_[i].y() < 1e30)
        c.child("contacts").child(cv.name).fail("centre, cop_x and cop_y apply to planar contacts only; '" + cv.name +
                                                 "' is a point contact");
    }
    if (nc == 0) throw ConfigError("solver 'tsid': force_distribution needs at least one contact");
    mass_ = setup.model.totalMass();
    gravity_ = setup.model.gravity;
    if (mode_ == Distribution::MinTorque) {
      qp_ = setup.make_qp();
      if (!qp_) throw ConfigError("solver 'tsid': min-torque needs a QP backend");
    }
  }

  // `saturation: {angular_weight}` (min-torque only: its bounds are what saturates).
  void readSaturation(const SolverSetup& setup) {
    const ConfigNode& c = setup.config;
    if (!c.has("saturation")) return;
    const ConfigNode s = c.child("saturation");
    if (!s.isMap()) c.failAt("saturation", "expected a map {angular_weight}");
    if (mode_ != Distribution::MinTorque)
      c.failAt("saturation", "needs force_distribution: min-torque (the saturation keeps its friction and CoP bounds)");
    const double angular_weight = s.get<double>("angular_weight", 0.1);
    if (!(angular_weight > 0.0) || !std::isfinite(angular_weight)) s.failAt("angular_weight", "must be a positive number");
    s.checkNoUnknownKeys();
    saturation_ = std::make_unique<solvers::MomentumRateSaturation>(setup.make_qp(), angular_weight);
  }

  void configureDistribution() {
    const auto& contacts = layout_.contacts();
    const int nc = static_cast<int>(contacts.size());
    nf_ = nw_;
    fo_.assign(nc, 0);
    for (int i = 0; i < nc; ++i) fo_[i] = contacts[i].offset - layout_.wrenchOffset();
    Amap_ = MatrixX::Zero(6, nf_);
    Awork_ = MatrixX::Zero(6, nf_);
    Zf_ = MatrixX::Identity(nf_, nf_);
    C_ = MatrixX::Identity(nf_, nf_);
    winv_ = VectorX::Ones(nf_);
    for (int i = 0; i < nc; ++i)
      if (contacts[i].dimension == 6) winv_.segment<3>(fo_[i] + 3).setConstant(1.0 / moment_weight_);
    winv_eff_ = winv_;
    enabled_.assign(nc, 1);
    f_ = VectorX::Zero(nf_);
    hdot_ = Vector6::Zero();
    const int ng = 6 + ne_;
    Aaug_ = MatrixX::Zero(ng, nf_);
    AW_ = MatrixX::Zero(ng, nf_);
    rhs_ = VectorX::Zero(ng);
    lambda_ = VectorX::Zero(ng);
    gram_ = MatrixX::Zero(ng, ng);
    gram_ldlt_.compute(MatrixX::Identity(ng, ng));  // sized, its state defined (not the size constructor: UB on copy)
    residual_ = VectorX::Zero(ng);
    order_f_.assign(std::max(6, nf_), 0);
    scratch_f_ = VectorX::Zero(std::max(6, nf_) + 1 + 6);
    if (mode_ != Distribution::MinTorque) return;
    nz_ = nf_ - 6;
    n_in_ = 0;
    for (int i = 0; i < nc; ++i) n_in_ += 1 + (mu_ > 0.0 ? 4 : 0) + (use_cop_ ? 4 : 0) + (max_mx_ > 0.0 ? 1 : 0);
    D_ = MatrixX::Zero(n_in_, nf_);
    dl_ = VectorX::Zero(n_in_);
    du_ = VectorX::Zero(n_in_);
    dd_ = VectorX::Zero(n_in_);
    G_ = MatrixX::Zero(na_, nz_);
    CZ_ = MatrixX::Zero(nf_, nz_);
    tau0_ = VectorX::Zero(na_);
    df_ = VectorX::Zero(nf_);
    qp_problem_.resize(nz_, 0, n_in_);
    qp_->reserve(nz_, 0, n_in_);
    qp_result_.x = VectorX::Zero(nz_);
    if (saturation_) saturation_->configure(nf_, n_in_);
    sat_l_ = VectorX::Zero(n_in_);
    sat_u_ = VectorX::Zero(n_in_);
    // The constant rows of the inequalities, over f = [f; m] at the centres.
    rows_per_contact_ = 1 + (mu_ > 0.0 ? 4 : 0) + (use_cop_ ? 4 : 0) + (max_mx_ > 0.0 ? 1 : 0);
    for (int i = 0, r = 0; i < nc; ++i) {
      const int o = fo_[i];
      D_(r, o + 2) = 1.0, dl_[r] = min_normal_, du_[r] = kInf, ++r;  // f_z >= min
      if (mu_ > 0.0)
        for (int a = 0; a < 2; ++a) {  // |f_a| <= mu f_z
          D_(r, o + a) = 1.0, D_(r, o + 2) = -mu_, dl_[r] = -kInf, du_[r] = 0.0, ++r;
          D_(r, o + a) = 1.0, D_(r, o + 2) = mu_, dl_[r] = 0.0, du_[r] = kInf, ++r;
        }
      if (use_cop_) {
        // CoP from the centre: x = -m_y / f_z, y = m_x / f_z, inside [lo, hi] - centre.
        const Eigen::Vector2d lo = cop_lo_[i] - centre_[i], hi = cop_hi_[i] - centre_[i];
        D_(r, o + 4) = -1.0, D_(r, o + 2) = -lo.x(), dl_[r] = 0.0, du_[r] = kInf, ++r;
        D_(r, o + 4) = -1.0, D_(r, o + 2) = -hi.x(), dl_[r] = -kInf, du_[r] = 0.0, ++r;
        D_(r, o + 3) = 1.0, D_(r, o + 2) = -lo.y(), dl_[r] = 0.0, du_[r] = kInf, ++r;
        D_(r, o + 3) = 1.0, D_(r, o + 2) = -hi.y(), dl_[r] = -kInf, du_[r] = 0.0, ++r;
      }
      if (max_mx_ > 0.0) D_(r, o + 3) = 1.0, dl_[r] = -max_mx_, du_[r] = max_mx_, ++r;
    }
  }

  // f_ (wrenches at the centres, local axes) from the momentum-rate reference
  // and the wrench set-points; Zf_.rightCols(nf_ - 6): an orthonormal basis of
  // null(A) (min-torque); C_: centre -> origin (zero rows for a disabled contact).
  bool distribute(const ControlContext& ctx, const std::vector<Task*>& tasks, const std::vector<Constraint*>& constraints) {
    const auto& task = static_cast<const MotionTask&>(*tasks[com_task_]);
    Vector3 xdd = Vector3::Zero();
    const std::vector<int>& axes = task.selectedAxes();
    for (std::size_t k = 0; k < axes.size(); ++k) xdd[axes[k]] = task.vector()[k] + task.drift()[axes[k]];
    const Vector6 h = centroidalMomentum(ctx.model, ctx.data, ctx.state.q, ctx.state.v);
    const Vector3 com = ctx.data.com;
    hdot_.head<3>() = mass_ * (xdd - gravity_);
    hdot_.tail<3>() = -angular_gain_ * h.tail<3>();
    if (angular_integral_gain_ > 0.0) {
      // Integrates L once per control instant; restarts when the time goes back (a new run).
      if (ctx.time < integral_time_) angular_integral_.setZero();
      if (ctx.time != integral_time_) angular_integral_ += ctx.dt * h.tail<3>();
      integral_time_ = ctx.time;
      hdot_.tail<3>() -= angular_integral_gain_ * angular_integral_;
    }
    const auto& contacts = layout_.contacts();
    for (std::size_t i = 0; i < contacts.size(); ++i) {
      const int cc = contact_constraint_[i];
      enabled_[i] = cc < 0 || constraints[cc]->enabled();
      const int d = contacts[i].dimension, c = fo_[i];
      if (enabled_[i]) winv_eff_.segment(c, d) = winv_.segment(c, d);
      if (!enabled_[i]) {
        winv_eff_.segment(c, d).setZero();
        Amap_.middleCols(c, d).setZero();
        C_.block(c, c, d, d).setZero();
        continue;
      }
      const Transform& X = ctx.data.oMf[contacts[i].frame];
      const Matrix3& R = X.rotation;
      const Vector3 o(centre_[i].x(), centre_[i].y(), 0.0);
      const Vector3 p = X.translation + R * o - com;
      Matrix3 px;
      px << 0, -p.z(), p.y(), p.z(), 0, -p.x(), -p.y(), p.x(), 0;
      Amap_.block<3, 3>(0, c) = R;
      Amap_.block<3, 3>(3, c) = px * R;
      C_.block(c, c, d, d).setIdentity();
      if (d == 6) {
        Amap_.block<3, 3>(0, c + 3).setZero();
        Amap_.block<3, 3>(3, c + 3) = R;
        Matrix3 ox;
        ox << 0, -o.z(), o.y(), o.z(), 0, -o.x(), -o.y(), o.x(), 0;
        C_.block<3, 3>(c + 3, c) = ox;  // m_origin = m_centre + o x f
      }
    }
    // [A; E] f = [Hdot* - m g; e]: the set-point rows over f are the wrench
    // tasks' rows over the origin wrenches times C; a row that touches a
    // disabled contact is dropped (its slot: a zero row, 1 on the Gram diagonal).
    Aaug_.topRows(6) = Amap_;
    rhs_.head<6>() = hdot_;
    int r = 6;
    for (const int t : setpoint_tasks_) {
      const Task& w = *tasks[t];
      for (int k = 0; k < w.dimension(); ++k, ++r) {
        const auto row = w.matrix().row(k).segment(layout_.wrenchOffset(), nw_);
        bool live = w.weight() > 0.0;
        for (std::size_t i = 0; live && i < contacts.size(); ++i)
          if (!enabled_[i] && solvers::maxAbsEntry(row.segment(fo_[i], contacts[i].dimension)) != 0.0) live = false;
        if (live) {
          Aaug_.row(r).noalias() = row * C_;
          rhs_[r] = w.vector()[k];
        } else {
          Aaug_.row(r).setZero();
          rhs_[r] = 0.0;
        }
      }
    }
    // f = W^-1 [A; E]^T ([A; E] W^-1 [A; E]^T)^-1 [Hdot* - m g; e].
    AW_ = Aaug_ * winv_eff_.asDiagonal();
    gram_.noalias() = AW_ * Aaug_.transpose();
    for (int k = 6; k < 6 + ne_; ++k)
      if (solvers::maxAbsEntry(Aaug_.row(k)) == 0.0) gram_(k, k) = 1.0;
    gram_ldlt_.compute(gram_);
    lambda_ = gram_ldlt_.solve(rhs_);
    f_.noalias() = AW_.transpose() * lambda_;
    residual_.noalias() = Aaug_ * f_;
    residual_ -= rhs_;
    if (!f_.allFinite() || !(solvers::maxAbsEntry(residual_) <= 1e-6 * (1.0 + solvers::maxAbsEntry(rhs_)))) return false;
    if (mode_ == Distribution::MinTorque) {
      Zf_.setIdentity();
      Awork_ = Amap_;
      solvers::eliminateRowSpace(Awork_.block(0, 0, 6, nf_), Zf_.block(0, 0, nf_, nf_), 1e-12, order_f_, scratch_f_);
    }
    return true;
  }

  // Replaces the exact f_ by the admissible wrenches closest to Hdot* (the
  // same bounds as the torque QP, a disabled contact's rows free).
  bool saturateMomentumRate() {
    sat_l_ = dl_;
    sat_u_ = du_;
    for (std::size_t i = 0; i < enabled_.size(); ++i)
      if (!enabled_[i]) {
        sat_l_.segment(rows_per_contact_ * i, rows_per_contact_).setConstant(-kInf);
        sat_u_.segment(rows_per_contact_ * i, rows_per_contact_).setConstant(kInf);
      }
    return saturation_->solve(Amap_, hdot_, D_, sat_l_, sat_u_, f_);
  }

  // After the recursion (q'' fixed): z = argmin |tau0 + G z|^2 subject to the
  // inequalities, G = T_f C Z. q'' is unchanged: A Z z = 0 leaves the total
  // wrench, hence the floating-base rows of the equation of motion, unchanged.
  bool minimizeTorque() {
    tau0_.noalias() = T_ * y_;
    tau0_ += t_;
    const auto Z = Zf_.rightCols(nz_);
    CZ_.noalias() = C_ * Z;
    G_.noalias() = T_.rightCols(nw_) * CZ_;
    QpProblem& p = qp_problem_;
    p.H.noalias() = G_.transpose() * G_;
    p.H.diagonal().array() += 1e-9;
    p.g.noalias() = G_.transpose() * tau0_;
    if (n_in_ > 0) {
      p.A.noalias() = D_ * Z;
      dd_.noalias() = D_ * f_;
      p.l = dl_ - dd_;
      p.u = du_ - dd_;
      for (std::size_t i = 0; i < enabled_.size(); ++i)
        if (!enabled_[i]) {
          p.l.segment(rows_per_contact_ * i, rows_per_contact_).setConstant(-kInf);
          p.u.segment(rows_per_contact_ * i, rows_per_contact_).setConstant(kInf);
        }
    }
    const QpStatus status = qp_->solve(p, qp_result_);
    if (status != QpStatus::Optimal) return false;
    df_.noalias() = Z * qp_result_.x;
    f_ += df_;
    y_.tail(nw_).noalias() += C_ * df_;
    return true;
  }

 public:
  // For tests: the last distribution (wrenches at the centres, local axes),
  // the centroidal map A and the momentum-rate reference minus gravity.
  const VectorX& distributedWrenches() const { return f_; }
  const MatrixX& centroidalMap() const { return Amap_; }
  const Vector6& momentumRateTarget() const { return hdot_; }
  double saturationShortfall() const { return saturation_ ? saturation_->lastShortfall() : 0.0; }

 private:
  static constexpr double kInf = std::numeric_limits<double>::infinity();
  const VariableLayout& layout_;
  Distribution mode_ = Distribution::None;
  std::string com_task_name_;
  int com_task_ = -1, nf_ = 0, nz_ = 0, n_in_ = 0, ne_ = 0, rows_per_contact_ = 0;
  std::vector<int> fo_, contact_constraint_, setpoint_tasks_;
  std::vector<char> enabled_;
  MatrixX Aaug_, AW_, gram_;
  VectorX rhs_, lambda_, residual_, winv_eff_;
  Eigen::LDLT<MatrixX> gram_ldlt_;
  double angular_integral_gain_ = 0.0, integral_time_ = -kInf;
  Vector3 angular_integral_ = Vector3::Zero();  // the integral of L since the first solve, N m s
  double angular_gain_ = 1.0, moment_weight_ = 1e4, mu_ = 0.0, min_normal_ = 0.0, max_mx_ = 0.0, mass_ = 0.0;
  bool use_cop_ = false;
  Vector3 gravity_ = Vector3::Zero();
  std::vector<Eigen::Vector2d> centre_, cop_lo_, cop_hi_;
  MatrixX Amap_, Awork_, Zf_, C_, D_, G_, CZ_;
  VectorX winv_, f_, dl_, du_, dd_, tau0_, df_, scratch_f_;
  Vector6 hdot_ = Vector6::Zero();
  std::vector<int> order_f_;
  std::unique_ptr<QpBackend> qp_;
  std::unique_ptr<solvers::MomentumRateSaturation> saturation_;
  VectorX sat_l_, sat_u_;
  QpProblem qp_problem_;
  QpResult qp_result_;
  double rank_tolerance_ = 1e-9;
  int nv_ = 0, na_ = 0, nw_ = 0, nx_ = 0, ny_ = 0, n_eq_ = 0, eom_ = -1;
  bool configured_ = false;
  std::vector<std::vector<int>> stages_;
  MatrixX T_, Ay_, B_, Z_;
  VectorX t_, by_, c_, ay_, y_, scratch_;
  solvers::SingleEntryRows stage_rows_;  // the structure of the current stage's rows (step())
  std::vector<int> order_;
  solvers::RowSpaceReflectors reflectors_;  // of the current stage (step())
  VectorX coordinates_;
  MatrixX inverse_;  // the last stage's R^-1 (full_rank_least_squares.hpp)
  solvers::SelectionLeastSquares selection_;  // the last stage as a posture (selection_least_squares.hpp)
};

}  // namespace
}  // namespace hierarch

HIERARCH_PLUGIN("solver-tsid", registrar) {
  registrar.addSolver("tsid", [](const hierarch::SolverSetup& setup) {
    return std::make_unique<hierarch::TsidSolver>(setup);
  });
}
