// The strict-hierarchy solvers (hqp, tsid) against each other, against brute
// force, and the weighted solver's approach to them, on random problems of the
// KUKA arm (fixed base) and the humanoid (floating base, two planar feet):
// random Cartesian tasks on random frames, a posture task, random targets,
// gains and states; fixed seeds.
#include <gtest/gtest.h>

#include <Eigen/SVD>
#include <random>
#include <sstream>

#include "hierarch/model.hpp"
#include "hierarch/problem/controller.hpp"
#include "hierarch/qp/active_set_qp.hpp"
#include "hierarch/registry/plugin_registry.hpp"
#include "support/cli_runner.hpp"
#include "support/test_models.hpp"

namespace hierarch {
namespace {

constexpr int kProblems = 50;

struct Random {
  explicit Random(unsigned seed) : rng(seed) {}
  double uniform(double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); }
  int integer(int a, int b) { return std::uniform_int_distribution<int>(a, b)(rng); }
  std::mt19937 rng;
};

struct ProblemSpec {
  bool humanoid = false;
  std::string constraints;  // beyond the equation of motion (and the feet)
  std::string solver = "hqp";
  double regularization = 1e-8;
  // hqp's singularity-robust damping (docs/solvers.md): < 0 keeps the solver's
  // defaults (on); 0 makes every level exact, as the lexicographic-optimality
  // references assume.
  double singular_damping = -1.0, singular_threshold = -1.0;
  int max_cartesian = 3;
  bool wrench_task = false;
  double control_period = 0.0;  // > 0: written to the YAML (the default is 1 ms)
  bool warm_start = true;       // of the active-set backend
};

struct Problem {
  std::unique_ptr<Controller> controller;
  RobotState state;
  int num_tasks = 0;
};

std::string vec(const std::vector<double>& v) {
  std::ostringstream s;
  s.precision(17);
  s << "[";
  for (std::size_t i = 0; i < v.size(); ++i) s << (i ? ", " : "") << v[i];
  s << "]";
  return s.str();
}

std::vector<std::string> candidateFrames(const Model& model, bool humanoid) {
  std::vector<std::string> out;
  for (const Frame& f : model.frames)
    if (f.name.find("root") == std::string::npos && f.name != "world" && f.name.find("base") == std::string::npos &&
        (!humanoid || f.name.find("sole") == std::string::npos))
      out.push_back(f.name);
  return out;
}

std::string makeYaml(const ProblemSpec& spec, Random& rnd, int& num_tasks, int num_cartesian = -1) {
  const std::string model_name = spec.humanoid ? "humanoid32" : "kuka_lwr4";
  const Model model = buildModelFromUrdfFile(test::projectModel(model_name));
  const std::vector<std::string> frames = candidateFrames(model, spec.humanoid);
  std::ostringstream y;
  y.precision(17);
  y << "robot: {urdf: " << test::projectModel(model_name) << ", base: " << (spec.humanoid ? "floating" : "fixed") << "}\n";
  if (spec.humanoid) y << "initial_state: {base_pose: [0, 0, 0.62, 0, 0, 0, 1]}\n";
  if (spec.control_period > 0.0) y << "control_period: " << spec.control_period << "\n";
  y << "tasks:\n";
  const int n = num_cartesian >= 0 ? num_cartesian : rnd.integer(1, spec.max_cartesian);
  std::vector<std::string> names;
  if (spec.wrench_task) {
    y << "  - {name: force, type: wrench, contact: left_foot, target: "
      << vec({rnd.uniform(-20, 20), rnd.uniform(-20, 20), rnd.uniform(100, 200), rnd.uniform(-2, 2), rnd.uniform(-2, 2),
              rnd.uniform(-2, 2)})
      << "}\n";
    names.push_back("force");
  }
  for (int i = 0; i < n; ++i) {
    const double kp = rnd.uniform(10, 100);
    y << "  - {name: c" << i << ", type: cartesian, frame: " << frames[rnd.integer(0, frames.size() - 1)]
      << ", mode: position, target: " << vec({rnd.uniform(-0.5, 0.5), rnd.uniform(-0.5, 0.5), rnd.uniform(0.1, 1.0)})
      << ", kp: " << kp << ", kd: " << rnd.uniform(2, 20) << ", weight: " << rnd.uniform(0.5, 2) << "}\n";
    names.push_back("c" + std::to_string(i));
  }
  std::vector<double> posture;
  const int first = spec.humanoid ? 7 : 0;
  for (int k = first; k < model.nq; ++k)
    posture.push_back(std::isfinite(model.lower_position[k]) ? rnd.uniform(model.lower_position[k], model.upper_position[k])
                                                             : rnd.uniform(-1, 1));
  y << "  - {name: posture, type: posture, target: " << vec(posture) << ", kp: " << rnd.uniform(5, 50) << "}\n";
  names.push_back("posture");
  y << "constraints:\n  - {name: dynamics, type: equation-of-motion}\n";
  if (spec.humanoid)
    y << "  - {name: left_foot, type: contact, frame: l_sole, contact_type: planar}\n"
         "  - {name: right_foot, type: contact, frame: r_sole, contact_type: planar}\n";
  y << spec.constraints;
  y << "levels: [";
  for (std::size_t i = 0; i < names.size(); ++i) y << (i ? ", " : "") << "[" << names[i] << "]";
  y << "]\nsolver: {type: " << spec.solver;
  if (spec.solver != "tsid") {
    y << ", " << spec.solver << ": {regularization: " << spec.regularization;
    if (spec.singular_damping >= 0.0) y << ", singular_damping: " << spec.singular_damping;
    if (spec.singular_threshold > 0.0) y << ", singular_threshold: " << spec.singular_threshold;
    y << "}";
  }
  y << "}\nqp: {type: active-set, max_iterations: 2000" << (spec.warm_start ? "" : ", warm_start: false") << "}\n";
  num_tasks = static_cast<int>(names.size());
  return y.str();
}

RobotState randomState(const Controller& c, bool humanoid, Random& rnd) {
  const Model& model = c.model();
  RobotState s = c.initialState();
  const int first = humanoid ? 7 : 0;
  for (int k = first; k < model.nq; ++k) {
    const double lo = std::max(model.lower_position[k], -2.0), hi = std::min(model.upper_position[k], 2.0);
    s.q[k] = humanoid ? std::clamp(s.q[k] + rnd.uniform(-0.3, 0.3), lo, hi) : rnd.uniform(lo + 0.05, hi - 0.05);
  }
  for (int k = 0; k < model.nv; ++k) s.v[k] = rnd.uniform(-0.5, 0.5);
  return s;
}

Problem makeProblem(const ProblemSpec& spec, Random& rnd, const std::string& solver_override = "") {
  Problem p;
  const std::string yaml = makeYaml(spec, rnd, p.num_tasks);
  p.controller = Controller::fromConfig(ConfigNode::loadString(yaml, "random.yaml"), {solver_override, ""});
  p.state = randomState(*p.controller, spec.humanoid, rnd);
  return p;
}

std::vector<double> residuals(const Command& cmd) {
  std::vector<double> r;
  for (const TaskReport& t : cmd.tasks) r.push_back(t.residual);
  return r;
}

VectorX solutionOf(const Controller& c, const Command& cmd) {
  const VariableLayout& L = c.layout();
  VectorX x(L.size());
  x << cmd.qdd, cmd.tau, cmd.wrenches;
  return x;
}

// Whether an inequality of constraint `name` is active at x.
int activeRows(Controller& c, const std::string& name, const VectorX& x) {
  Constraint& k = c.constraint(name);
  int active = 0;
  const VectorX ax = k.inequalityMatrix() * x;
  for (int i = 0; i < k.numInequalities(); ++i) {
    const double tol = 1e-6 * (1.0 + std::abs(ax[i]));
    if (std::abs(ax[i] - k.lowerBound()[i]) < tol || std::abs(k.upperBound()[i] - ax[i]) < tol) ++active;
    EXPECT_GE(ax[i], k.lowerBound()[i] - 1e-6 * (1.0 + std::abs(ax[i])));
    EXPECT_LE(ax[i], k.upperBound()[i] + 1e-6 * (1.0 + std::abs(ax[i])));
  }
  return active;
}

struct ModelCase {
  const char* name;
  bool humanoid;
};
const ModelCase kModels[] = {{"kuka_lwr4", false}, {"humanoid32", true}};

// --- HQP strictness ---------------------------------------------------------

void checkStrictness(const ProblemSpec& base_spec, unsigned seed, const std::vector<std::string>& limited,
                     int* problems_with_active) {
  Random rnd(seed);
  for (int trial = 0; trial < kProblems; ++trial) {
    Problem p = makeProblem(base_spec, rnd);
    Controller& c = *p.controller;
    const Command& cmd0 = c.update(p.state, 0.0);
    ASSERT_EQ(cmd0.status, SolveStatus::Optimal) << trial << ": " << cmd0.message;
    int active = 0;
    for (const std::string& name : limited) active += activeRows(c, name, solutionOf(c, cmd0));
    if (active > 0) ++*problems_with_active;
    std::vector<double> before = residuals(cmd0);
    auto expectSame = [&](const std::vector<double>& now, int up_to, const char* what) {
      for (int i = 0; i < up_to; ++i)
        ASSERT_NEAR(now[i], before[i], 1e-9 * std::max(1.0, before[i])) << what << ", trial " << trial << ", task " << c.task(i).name();
    };
    // Change a lower task: target and gains of a random task below the top.
    const int j = rnd.integer(1, p.num_tasks - 1);
    Task& t = c.task(j);
    VectorX target = t.target();
    for (int k = 0; k < target.size(); ++k) target[k] += rnd.uniform(-0.2, 0.2);
    ASSERT_TRUE(t.setTarget(target));
    if (auto* m = dynamic_cast<MotionTask*>(&t)) {
      const VectorX kp = VectorX::Constant(m->fullDimension(), rnd.uniform(5, 200));
      m->setGains(kp, 2.0 * kp.cwiseSqrt());
    }
    std::vector<double> now = residuals(c.update(p.state, 0.0));
    expectSame(now, j, "changed a lower task");
    before = now;
    // Add a task at a new lowest level.
    c.addTask(ConfigNode::loadString("{name: extra, type: cartesian, frame: " + c.model().frames.back().name +
                                         ", target: [0.3, -0.2, 0.5], kp: 40}",
                                     "add.yaml"),
              p.num_tasks);
    const Command& cmd_add = c.update(p.state, 0.0);
    ASSERT_EQ(cmd_add.status, SolveStatus::Optimal) << cmd_add.message;
    now = residuals(cmd_add);
    expectSame(now, p.num_tasks, "added a lowest task");
    // Remove the posture (then the added task).
    before = now;
    c.removeTask("posture");
    now = residuals(c.update(p.state, 0.0));
    expectSame(now, p.num_tasks - 1, "removed the posture");
    before = now;
    c.removeTask("extra");
    now = residuals(c.update(p.state, 0.0));
    expectSame(now, p.num_tasks - 1, "removed the added task");
  }
}

TEST(Hqp, StrictnessWithEqualitiesOnly) {
  for (const ModelCase& m : kModels) {
    SCOPED_TRACE(m.name);
    ProblemSpec spec;
    spec.humanoid = m.humanoid;
    int unused = 0;
    checkStrictness(spec, 11, {}, &unused);
  }
}

// Realistic limits that are active at the optimum on most problems: the URDF
// torque limits, and joint-velocity limits of 0.6 rad/s over a 10 ms period
// (|v| <= 0.5 in the random states, so |qdd| is bounded by 10..110 on one side,
// the order of the task accelerations).
const char* kLimits =
    "  - {name: limits, type: torque-limits}\n"
    "  - {name: vlimits, type: joint-velocity-limits, limit: 0.55}\n";

ProblemSpec limitedSpec(bool humanoid) {
  ProblemSpec spec;
  spec.humanoid = humanoid;
  spec.control_period = 0.02;
  spec.regularization = 1e-9;  // the solver's default
  // Cold level QPs: adding or removing a task reconfigures the cascade, which
  // restarts every level's backend cold; a warm-started active-set solve of an
  // ill-conditioned level (humanoid posture with active limits) reaches the
  // same optimum only to ~7e-9 relative (measured: 1.6e-6 on a residual of 247),
  // above the 1e-9 asked here, so both sides of each comparison start cold.
  spec.warm_start = false;
  spec.constraints = kLimits;
  if (humanoid)
    spec.constraints += "  - {name: lf, type: friction-cone, contact: left_foot, mu: 0.5}\n"
                        "  - {name: rf, type: friction-cone, contact: right_foot, mu: 0.5}\n";
  return spec;
}

// One test per model (each well under the CI budget of ~20 s per test).
class HqpProperties : public ::testing::TestWithParam<ModelCase> {};

// Issue 4 (fixed; see below). Measured (seed 23): limits active in 48 of 50
// (kuka_lwr4) and 50 of 50 (humanoid32) problems; every higher residual
// unchanged to 1e-9 x max(1, residual) when a lower task is changed, added or
// removed. Before: the backend's false `infeasible` aborted humanoid32 at
// trial 4. With warm-started level QPs the humanoid posture residual differs
// between a warm and a cold (reconfigured) cascade by up to 6.5e-9 relative,
// hence the cold specs (limitedSpec).
TEST_P(HqpProperties, StrictnessWithActiveInequalities) {
  const ModelCase& m = GetParam();
  int active = 0;
  checkStrictness(limitedSpec(m.humanoid), 23, {"limits", "vlimits"}, &active);
  std::printf("[ %s ] torque or velocity limits active at the optimum in %d of %d problems\n", m.name, active,
              kProblems);
  EXPECT_GE(active, kProblems * 8 / 10);
}

// The same with the singularity-robust damping of every level's seen
// directions switched on everywhere (threshold 1: every direction seen more
// weakly than the level's largest is damped): strictness does not depend on a
// level being exact. That the damping is active is checked by comparing with
// the exact cascade: the top residual differs (measured: in 22 of 50 KUKA and
// 30 of 50 humanoid problems; where it does not, the top task is reached).
TEST_P(HqpProperties, StrictnessWithActiveInequalitiesAndSingularDamping) {
  const ModelCase& m = GetParam();
  ProblemSpec spec = limitedSpec(m.humanoid);
  spec.singular_damping = 0.3;
  spec.singular_threshold = 1.0;
  int active = 0;
  checkStrictness(spec, 23, {"limits", "vlimits"}, &active);
  EXPECT_GE(active, kProblems * 8 / 10);
  ProblemSpec exact = spec;
  exact.singular_damping = 0.0;
  Random rnd(24), copy(24);
  int differs = 0;
  for (int trial = 0; trial < kProblems; ++trial) {
    Problem damped = makeProblem(spec, rnd), undamped = makeProblem(exact, copy);
    const double a = damped.controller->update(damped.state, 0.0).tasks[0].residual;
    const double b = undamped.controller->update(undamped.state, 0.0).tasks[0].residual;
    if (std::abs(a - b) > 1e-6 * std::max(1.0, b)) ++differs;
  }
  std::printf("[ %s ] damping changed the top residual in %d of %d problems\n", m.name, differs, kProblems);
  EXPECT_GE(differs, kProblems / 4);
}

// --- HQP is lexicographically optimal ----------------------------------------

MatrixX levelMatrix(Controller& c, const std::vector<int>& level, VectorX& b) {
  const int n = c.layout().size();
  int rows = 0;
  for (const int t : level) rows += c.task(t).dimension();
  MatrixX A(rows, n);
  b.resize(rows);
  int r = 0;
  for (const int t : level) {
    const Task& task = c.task(t);
    A.middleRows(r, task.dimension()) = std::sqrt(task.weight()) * task.matrix();
    b.segment(r, task.dimension()) = std::sqrt(task.weight()) * task.vector();
    r += task.dimension();
  }
  return A;
}

// Independent reference without inequalities: nested null-space least squares
// by SVD in the full x: x = C^+ d, N = null(C); per level
// x += N (A N)^+ (b - A x), N <- N null(A N). Ranks decided by an absolute
// threshold on the singular values (1e-9 x the largest entry of the matrix,
// at least 1e-9), not relative to the largest singular value of A N, which
// would count numerically-zero directions of a weakly seen level as seen and
// blow the pseudo-inverse up.
std::vector<double> nullSpaceResiduals(Controller& c, const std::vector<std::string>& eq_constraints) {
  const int n = c.layout().size();
  int rows = 0;
  for (const std::string& name : eq_constraints) rows += c.constraint(name).numEqualities();
  MatrixX C(rows, n);
  VectorX d(rows);
  rows = 0;
  for (const std::string& name : eq_constraints) {
    const Constraint& k = c.constraint(name);
    C.middleRows(rows, k.numEqualities()) = k.equalityMatrix();
    d.segment(rows, k.numEqualities()) = k.equalityVector();
    rows += k.numEqualities();
  }
  auto rankOf = [](const Eigen::JacobiSVD<MatrixX>& s, const MatrixX& M) {
    const double tol = 1e-9 * std::max(1.0, M.cwiseAbs().maxCoeff());
    int r = 0;
    for (int i = 0; i < s.singularValues().size(); ++i) r += s.singularValues()[i] > tol;
    return r;
  };
  auto pinvSolve = [](const Eigen::JacobiSVD<MatrixX>& s, int rank, const VectorX& rhs) {
    const VectorX y = s.matrixU().leftCols(rank).transpose() * rhs;
    return VectorX(s.matrixV().leftCols(rank) * y.cwiseQuotient(s.singularValues().head(rank)));
  };
  Eigen::JacobiSVD<MatrixX> svd(C, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const int rc = rankOf(svd, C);
  VectorX x = pinvSolve(svd, rc, d);
  MatrixX N = svd.matrixV().rightCols(n - rc);
  std::vector<double> out;
  for (const auto& level : c.priorities().levels) {
    VectorX b;
    const MatrixX A = levelMatrix(c, level, b);
    if (N.cols() > 0) {
      const MatrixX AN = A * N;
      Eigen::JacobiSVD<MatrixX> s(AN, Eigen::ComputeFullU | Eigen::ComputeFullV);
      const int r = rankOf(s, A);
      x += N * pinvSolve(s, r, b - A * x);
      N = MatrixX(N * s.matrixV().rightCols(N.cols() - r));
    }
    for (const int t : level) out.push_back((c.task(t).matrix() * x - c.task(t).vector()).norm());
  }
  return out;
}

// Independent reference with inequalities: the textbook cascade, solved by
// another backend (ipopt, interior point) in the null space of everything
// fixed so far, computed here by SVD (no code shared with the hqp solver):
// x = x* + N y with N an orthonormal basis of null([C; A_0; ...; A_{k-1}])
// (hard equalities and higher levels: A_j x = A_j x*_j stays exact), and
// level k minimises |s|^2 over (y, s), s = A_k N y - (b_k - A_k x*), under
// every inequality (the slack s keeps H exactly diagonal and semi-definite);
// unregularised (the residual is unique even where y is not), but for a tiny
// |y|^2 on the last stage. Eliminating the equalities (n - rank variables,
// m equality rows instead of n + m and n_eq + rank + m) makes it ~4x cheaper
// than the full-x formulation.
std::vector<double> cascadeResiduals(Controller& c, QpBackend& qp, const std::vector<std::string>& names) {
  const int n = c.layout().size();
  int n_eq = 0, n_in = 0;
  std::vector<Constraint*> cons;
  for (const std::string& name : names) cons.push_back(&c.constraint(name));
  for (Constraint* k : cons) n_eq += k->numEqualities(), n_in += k->numInequalities();
  MatrixX fixed_A(n_eq, n), Ain(n_in, n);
  VectorX d(n_eq), lo(n_in), hi(n_in);
  int e = 0, q = 0;
  for (Constraint* k : cons) {
    fixed_A.middleRows(e, k->numEqualities()) = k->equalityMatrix();
    d.segment(e, k->numEqualities()) = k->equalityVector();
    Ain.middleRows(q, k->numInequalities()) = k->inequalityMatrix();
    lo.segment(q, k->numInequalities()) = k->lowerBound();
    hi.segment(q, k->numInequalities()) = k->upperBound();
    e += k->numEqualities(), q += k->numInequalities();
  }
  // x* = C^+ d.
  Eigen::JacobiSVD<MatrixX> svd0(fixed_A, Eigen::ComputeFullU | Eigen::ComputeFullV);
  svd0.setThreshold(1e-12);
  VectorX x = svd0.solve(d);
  std::vector<double> out;
  const std::size_t num_levels = c.priorities().levels.size();
  for (std::size_t l = 0; l < num_levels; ++l) {
    const auto& level = c.priorities().levels[l];
    VectorX b;
    const MatrixX A = levelMatrix(c, level, b);
    const int m = static_cast<int>(A.rows());
    Eigen::JacobiSVD<MatrixX> svd(fixed_A, Eigen::ComputeFullV);
    svd.setThreshold(1e-12);
    const MatrixX N = svd.matrixV().rightCols(n - svd.rank());
    const int nn = static_cast<int>(N.cols());
    bool done = nn == 0;
    if (!done) {
      // The unconstrained least-squares step (minimum norm, SVD) is the stage's
      // optimum whenever it meets every inequality: ipopt only otherwise.
      const MatrixX AN = A * N;
      Eigen::JacobiSVD<MatrixX> ls(AN, Eigen::ComputeThinU | Eigen::ComputeThinV);
      ls.setThreshold(1e-12);
      const VectorX step = N * ls.solve(VectorX(b - A * x));
      const VectorX ax = Ain * (x + step);
      done = ((ax - lo).array() >= -1e-10 * (1.0 + ax.array().abs())).all() &&
             ((hi - ax).array() >= -1e-10 * (1.0 + ax.array().abs())).all();
      if (done) x += step;
    }
    if (!done) {
      QpProblem p;
      p.resize(nn + m, m, n_in);
      p.H.diagonal().tail(m).setConstant(2.0);
      if (l + 1 == num_levels) p.H.diagonal().head(nn).setConstant(2e-12);
      p.A_eq.leftCols(nn) = A * N;  // A N y - s = b - A x*
      p.A_eq.rightCols(m) = -MatrixX::Identity(m, m);
      p.b_eq = b - A * x;
      p.A.leftCols(nn) = Ain * N;
      p.A.rightCols(m).setZero();
      const VectorX ax = Ain * x;
      p.l = lo - ax;
      p.u = hi - ax;
      // A row the fixed directions leave without freedom: x* meets it only to
      // ipopt's accuracy, which must not make this stage infeasible.
      for (int i = 0; i < n_in; ++i)
        if (p.A.row(i).norm() <= 1e-9 * (1.0 + Ain.row(i).norm())) {
          p.l[i] = std::min(p.l[i], 0.0);
          p.u[i] = std::max(p.u[i], 0.0);
        }
      QpResult r;
      const QpStatus status = qp.solve(p, r);
      // Ipopt stops with Search_Direction_Becomes_Too_Small, or fails its
      // restoration phase, when it cannot improve any further in double
      // precision (once or twice in 50 humanoid problems), and on the last
      // level (H = 2e-12 I on the free directions: nearly semi-definite) it
      // may run out of iterations while creeping along them (once in 50 KUKA
      // problems): the point is kept when it is feasible to 1e-9 (the
      // comparisons below then judge it).
      const bool stalled = r.message.find("Search_Direction_Becomes_Too_Small") != std::string::npos ||
                           r.message.find("Restoration_Failed") != std::string::npos ||
                           r.message.find("Maximum_Iterations_Exceeded") != std::string::npos;
      const bool converged = status == QpStatus::Optimal || (stalled && qpConstraintViolation(p, r.x) <= 1e-9);
      EXPECT_TRUE(converged) << "level " << l << ": " << r.message << ", violation " << qpConstraintViolation(p, r.x);
      x += N * r.x.head(nn);
    }
    MatrixX F(fixed_A.rows() + m, n);
    F << fixed_A, A;
    fixed_A = F;
    for (const int t : level) out.push_back((c.task(t).matrix() * x - c.task(t).vector()).norm());
  }
  return out;
}

// Issue 4 (fixed). Both references are independent of the hqp solver's code:
// an SVD nested null space for equality-only stacks, and an ipopt cascade in
// the SVD null space of the fixed rows with active limits. Measured (Release,
// 2 shared cores): worst relative residual gap, null-space reference 3.1e-13
// (kuka_lwr4) and 1.8e-12 (humanoid32); ipopt cascade 9.1e-12 (kuka, limits
// active in 49 of 50) and 6.2e-8 (humanoid, limits active in 50 of 50).
// What was wrong on humanoid32: (a) the active-set backend reported a level QP
// `infeasible` at a degenerate vertex (a violated constraint depending on the
// active ones, within their amplified tolerances: now waived and re-checked);
// (b) the unseen-direction damping biased the top residual by ~2e-6 through
// coupled limits (now removed by proximal-point re-solves); (c) the 2.2e-4
// level-2 gap is no longer seen (worst 6.2e-8; presumably the same bias, not
// isolated); (d) 26 s for both models in one test,
// now one test per model and part, the ipopt stages ~4x smaller (equalities
// eliminated) and skipped when the least-squares step is feasible.
TEST_P(HqpProperties, LexicographicallyOptimalWithoutInequalitiesAgainstNullSpaceReference) {
  const ModelCase& m = GetParam();
  {
    Random rnd(5);
    double worst_ns = 0.0, largest = 0.0;
    for (int trial = 0; trial < kProblems; ++trial) {
      ProblemSpec spec;
      spec.humanoid = m.humanoid;
      spec.regularization = 1e-10;
      spec.singular_damping = 0.0;  // exact levels
      Problem p = makeProblem(spec, rnd);
      const Command& cmd = p.controller->update(p.state, 0.0);
      ASSERT_EQ(cmd.status, SolveStatus::Optimal) << cmd.message;
      const std::vector<double> hqp = residuals(cmd);
      std::vector<std::string> eq = {"dynamics"};
      if (m.humanoid) eq.push_back("left_foot"), eq.push_back("right_foot");
      const std::vector<double> ref = nullSpaceResiduals(*p.controller, eq);
      for (std::size_t i = 0; i < hqp.size(); ++i) {
        largest = std::max(largest, ref[i]);
        worst_ns = std::max(worst_ns, std::abs(hqp[i] - ref[i]) / std::max(1.0, ref[i]));
        EXPECT_NEAR(hqp[i], ref[i], 1e-6 * std::max(1.0, ref[i])) << "trial " << trial << " level " << i;
      }
    }
    std::printf("[ %s ] worst relative residual gap against the null-space reference %.2e; largest residual %.3g\n",
                m.name, worst_ns, largest);
  }
}

TEST_P(HqpProperties, LexicographicallyOptimalWithActiveLimitsAgainstIpopt) {
  std::unique_ptr<QpBackend> ipopt =
      PluginRegistry::global().createQpBackend("ipopt", ConfigNode::loadString("{tolerance: 1.0e-10}", "qp.yaml"));
  const ModelCase& m = GetParam();
  {
    double worst_qp = 0.0, largest = 0.0;
    Random rnd2(6);
    int with_active = 0;
    for (int trial = 0; trial < kProblems; ++trial) {
      ProblemSpec spec = limitedSpec(m.humanoid);
      spec.singular_damping = 0.0;  // exact levels
      Problem p = makeProblem(spec, rnd2);
      const Command& cmd = p.controller->update(p.state, 0.0);
      ASSERT_EQ(cmd.status, SolveStatus::Optimal) << cmd.message;
      const VectorX x = solutionOf(*p.controller, cmd);
      if (activeRows(*p.controller, "limits", x) + activeRows(*p.controller, "vlimits", x) > 0) ++with_active;
      const std::vector<double> hqp = residuals(cmd);
      std::vector<std::string> names = {"dynamics", "limits", "vlimits"};
      if (m.humanoid) names.insert(names.end(), {"left_foot", "right_foot", "lf", "rf"});
      const std::vector<double> ref = cascadeResiduals(*p.controller, *ipopt, names);
      for (std::size_t i = 0; i < hqp.size(); ++i) {
        largest = std::max(largest, ref[i]);
        worst_qp = std::max(worst_qp, std::abs(hqp[i] - ref[i]) / std::max(1.0, ref[i]));
        EXPECT_NEAR(hqp[i], ref[i], 1e-6 * std::max(1.0, ref[i])) << "trial " << trial << " level " << i;
      }
    }
    std::printf("[ %s ] worst relative residual gap against the ipopt cascade %.2e (limits active in %d of %d); "
                "largest residual %.3g\n",
                m.name, worst_qp, with_active, kProblems, largest);
    EXPECT_GE(with_active, kProblems * 8 / 10);
  }
}

INSTANTIATE_TEST_SUITE_P(Models, HqpProperties, ::testing::ValuesIn(kModels),
                         [](const ::testing::TestParamInfo<ModelCase>& info) { return std::string(info.param.name); });

// --- No level QP is rejected as invalid input ----------------------------------

// A level that sees a direction only barely above the rank threshold (here a
// posture task of weight w_p sharing the level with a Cartesian task: the
// directions the Cartesian task does not see are seen with singular value
// sqrt(w_p) ~ 1.5e-7, the rank threshold being 1e-7) has a curvature 2 w_p ~
// 4.5e-14 in H = 2 L^T L, below the active-set backend's Cholesky pivot
// threshold (1e-13 x the largest diagonal entry): before the fix the level QP
// was rejected (`numerical-error: invalid-input`, H not positive definite), as
// seen in closed loop near a kinematic singularity. Weights from 1e-16 to 1e-12
// sweep the window, on both models; with and without limits.
TEST(Hqp, BarelySeenDirectionsNeverMakeALevelQpInvalid) {
  for (const ModelCase& m : kModels) {
    SCOPED_TRACE(m.name);
    Random rnd(31);
    for (int trial = 0; trial < 10; ++trial) {
      for (const bool limited : {false, true}) {
        ProblemSpec spec = limited ? limitedSpec(m.humanoid) : ProblemSpec{};
        spec.humanoid = m.humanoid;
        int num_tasks = 0;
        std::string yaml = makeYaml(spec, rnd, num_tasks, 1);  // [c0], [posture]
        const std::size_t at = yaml.find("levels: [");
        yaml.replace(at, yaml.find(']', yaml.find(']', at) + 1) - at + 1, "levels: [[c0, posture]");
        auto c = Controller::fromConfig(ConfigNode::loadString(yaml, "weak.yaml"));
        const RobotState s = randomState(*c, m.humanoid, rnd);
        for (double w = 1e-16; w <= 1e-12 * 1.01; w *= std::sqrt(10.0)) {
          c->setTaskWeight("posture", w);
          const Command& cmd = c->update(s, 0.0);
          ASSERT_EQ(cmd.status, SolveStatus::Optimal) << "trial " << trial << " w " << w << ": " << cmd.message;
        }
      }
    }
  }
}

// Non-finite task inputs are refused where they enter (a weight, a target),
// so a level QP never sees them; the controller keeps solving.
TEST(Hqp, NonFiniteTaskInputsAreRefusedBeforeAnyQp) {
  Random rnd(32);
  ProblemSpec spec;
  int num_tasks = 0;
  auto c = Controller::fromConfig(ConfigNode::loadString(makeYaml(spec, rnd, num_tasks, 1), "nan.yaml"));
  const RobotState s = randomState(*c, false, rnd);
  EXPECT_THROW(c->setTaskWeight("posture", INFINITY), ConfigError);
  VectorX target = c->task("c0").target();
  target[0] = INFINITY;
  EXPECT_FALSE(c->task("c0").setTarget(target));
  const Command& cmd = c->update(s, 0.0);
  EXPECT_EQ(cmd.status, SolveStatus::Optimal) << cmd.message;
  EXPECT_TRUE(cmd.tau.allFinite());
}

// --- TSID equals HQP level by level ------------------------------------------

TEST(Tsid, EqualsHqpLevelByLevelWithoutInequalities) {
  for (const ModelCase& m : kModels) {
    SCOPED_TRACE(m.name);
    Random rnd(7);
    double worst = 0.0;
    for (int trial = 0; trial < kProblems; ++trial) {
      ProblemSpec spec;
      spec.humanoid = m.humanoid;
      spec.regularization = 1e-10;
      spec.singular_damping = 0.0;  // tsid's truncated pseudo-inverses are undamped
      spec.wrench_task = m.humanoid && trial % 2 == 0;
      Random copy = rnd;
      Problem h = makeProblem(spec, rnd);
      Problem t = makeProblem(spec, copy, "tsid");
      const std::vector<double> rh = residuals(h.controller->update(h.state, 0.0));
      const Command& ct = t.controller->update(t.state, 0.0);
      ASSERT_EQ(ct.status, SolveStatus::Optimal) << ct.message;
      // The output obeys the equation of motion.
      const Constraint& eom = t.controller->constraint("dynamics");
      const VectorX x = solutionOf(*t.controller, ct);
      ASSERT_LT((eom.equalityMatrix() * x - eom.equalityVector()).cwiseAbs().maxCoeff(), 1e-7 * (1 + x.cwiseAbs().maxCoeff()));
      const std::vector<double> rt = residuals(ct);
      for (std::size_t i = 0; i < rt.size(); ++i) {
        worst = std::max(worst, std::abs(rt[i] - rh[i]) / (1.0 + rh[i]));
        EXPECT_NEAR(rt[i], rh[i], 1e-6 * (1.0 + rh[i])) << "trial " << trial << " task " << i;
      }
    }
    std::printf("[ %s ] worst relative TSID-HQP residual gap %.2e\n", m.name, worst);
  }
}

// --- Weighted tends to HQP ------------------------------------------------------

TEST(Weighted, TopResidualFallsMonotonicallyTowardsHqpAsTheWeightRatioGrows) {
  for (const ModelCase& m : kModels) {
    SCOPED_TRACE(m.name);
    Random rnd(9);
    for (int trial = 0; trial < kProblems; ++trial) {
      ProblemSpec spec;
      spec.humanoid = m.humanoid;
      spec.solver = "weighted";
      spec.regularization = 1e-6;
      spec.constraints = m.humanoid ? "" : "  - {name: limits, type: torque-limits, limit: 8}\n";
      int num_tasks = 0;
      const std::string yaml = makeYaml(spec, rnd, num_tasks, 1);  // [c0] above [posture]
      auto weighted = Controller::fromConfig(ConfigNode::loadString(yaml, "w.yaml"));
      // HQP with its own (tiny, relative) damping, the default of its block (the file has only
      // solver.weighted): the weighted solver needs 1e-6 to stay well conditioned at ratio 1e6.
      // Its singularity-robust damping off: the strict optimum is the limit of the weights.
      std::string hqp_yaml = yaml;
      hqp_yaml.replace(hqp_yaml.find("solver: {type: weighted"), 23, "solver: {type: weighted, hqp: {singular_damping: 0}");
      auto hqp = Controller::fromConfig(ConfigNode::loadString(hqp_yaml, "w.yaml"), {"hqp", ""});
      const RobotState s = randomState(*weighted, m.humanoid, rnd);
      const Command& hqp_cmd = hqp->update(s, 0.0);
      ASSERT_EQ(hqp_cmd.status, SolveStatus::Optimal) << hqp_cmd.message;
      const double r_hqp = hqp_cmd.tasks[0].residual;
      double previous = INFINITY, first = 0.0;
      for (double ratio = 1e1; ratio <= 1e6 * 1.01; ratio *= 10) {
        weighted->setTaskWeight("c0", ratio);
        weighted->setTaskWeight("posture", 1.0);
        const Command& cmd = weighted->update(s, 0.0);
        ASSERT_EQ(cmd.status, SolveStatus::Optimal) << cmd.message;
        const double r = cmd.tasks[0].residual;
        if (ratio == 1e1) first = r;
        EXPECT_LE(r, previous * (1 + 1e-9) + 1e-12) << "trial " << trial << " ratio " << ratio;
        EXPECT_GE(r, r_hqp * (1 - 1e-6) - 1e-9) << "trial " << trial << " ratio " << ratio;
        previous = r;
      }
      // The gap closes (what remains at 1e6 is the weighted solver's own |x|^2
      // regularisation trading against the task where torque limits are active).
      EXPECT_LT(previous - r_hqp, 0.5 * (first - r_hqp) + 1e-6) << "trial " << trial;
    }
  }
}

// --- The example stacks under the CLI ----------------------------------------------

TEST(SolverCli, ExampleStacksRunUnderHqpAndTsid) {
  for (const char* config : {"kuka_lwr4.yaml", "humanoid32_standing.yaml"})
    for (const char* solver : {"hqp", "tsid"}) {
      const test::CliRun run =
          test::runCli(std::string("solve ") + HIERARCH_CONFIGS_DIR + "/" + config + " --solver " + solver);
      EXPECT_EQ(run.exit_code, 0) << config << " " << solver << "\n" << run.output;
      EXPECT_NE(run.output.find("status optimal"), std::string::npos) << config << " " << solver << "\n" << run.output;
    }
}

}  // namespace
}  // namespace hierarch
