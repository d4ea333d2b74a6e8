// The `ghc` solver on random problems (fixed seeds): 50 per model on the KUKA
// LWR4 (fixed base) and humanoid32 (floating base, two planar foot contacts):
// strictness, continuity in alpha, deletion through alpha_ii, a dense
// reference formulation solved by another QP backend, and the comparisons
// with the `hqp` solver (top level equal, HQP better at the first level that
// differs). Controllers are built from YAML strings.
#include <gtest/gtest.h>

#include <Eigen/SVD>
#include <iostream>
#include <random>
#include <sstream>

#include "hierarch/model.hpp"
#include "hierarch/problem/controller.hpp"
#include "support/test_models.hpp"

namespace hierarch {
namespace {

constexpr int kProblems = 50;

struct TaskSpec {
  std::string name, yaml;  // yaml: one entry of `tasks`
};

struct Robot {
  std::string model;
  bool humanoid = false;
};

// How gtest (and ctest's test list) prints a parameter.
void PrintTo(const Robot& r, std::ostream* os) { *os << r.model; }

const Robot kKuka{"kuka_lwr4", false};
const Robot kHumanoid{"humanoid32", true};

std::vector<TaskSpec> robotTasks(const Robot& r) {
  if (!r.humanoid)
    return {{"ee", "{name: ee, type: cartesian, frame: lwr_ee, mode: position, kp: 30, kd: 20}"},
            {"elbow", "{name: elbow, type: cartesian, frame: lwr_elbow, mode: position, kp: 30, kd: 20}"},
            {"posture", "{name: posture, type: posture, kp: 30, kd: 20}"},
            {"ee_orientation", "{name: ee_orientation, type: cartesian, frame: lwr_ee, mode: orientation, kp: 30, kd: 20}"}};
  return {{"l_hand", "{name: l_hand, type: cartesian, frame: l_hand, mode: position, kp: 30, kd: 12}"},
          {"r_hand", "{name: r_hand, type: cartesian, frame: r_hand, mode: position, kp: 30, kd: 12}"},
          {"com", "{name: com, type: com, kp: 30, kd: 12}"},
          {"posture", "{name: posture, type: posture, kp: 10, kd: 6}"},
          {"head", "{name: head, type: cartesian, frame: head, mode: orientation, kp: 20, kd: 9}"}};
}

std::string constraintsYaml(const Robot& r, bool inequalities) {
  std::string c = "  - {name: dynamics, type: equation-of-motion}\n";
  if (r.humanoid) {
    c += "  - {name: left_foot, type: contact, frame: l_sole, contact_type: planar}\n"
         "  - {name: right_foot, type: contact, frame: r_sole, contact_type: planar}\n";
    if (inequalities)
      c += "  - {name: lf, type: friction-cone, contact: left_foot, mu: 0.3, facets: 4}\n"
           "  - {name: rf, type: friction-cone, contact: right_foot, mu: 0.3, facets: 4}\n"
           "  - {name: lc, type: cop, contact: left_foot, x: [-0.03, 0.03], y: [-0.01, 0.01]}\n"
           "  - {name: rc, type: cop, contact: right_foot, x: [-0.03, 0.03], y: [-0.01, 0.01]}\n"
           "  - {name: velocities, type: joint-velocity-limits, limit: 0.302}\n";
  } else if (inequalities) {
    c += "  - {name: velocities, type: joint-velocity-limits, limit: 0.302}\n"
         "  - {name: torques, type: torque-limits}\n";
  }
  return c;
}

/// tasks: indices into robotTasks(r), one level each in this order.
std::unique_ptr<Controller> build(const Robot& r, const std::vector<int>& tasks, const std::string& solver,
                                  bool inequalities, double regularization, const std::string& extra_solver = "") {
  const auto specs = robotTasks(r);
  std::string yaml = "robot: {urdf: " + test::projectModel(r.model) + ", base: " + (r.humanoid ? "floating" : "fixed") +
                     "}\ncontrol_period: 0.001\ntasks:\n";
  std::string levels;
  for (const int t : tasks) {
    yaml += "  - " + specs[t].yaml + "\n";
    levels += (levels.empty() ? "[" : ", [") + specs[t].name + "]";
  }
  yaml += "constraints:\n" + constraintsYaml(r, inequalities);
  std::ostringstream reg;
  reg.precision(17);
  reg << regularization;
  yaml += "levels: [" + levels + "]\n";
  yaml += "solver: {type: " + solver + ", " + solver + ": {regularization: " + reg.str() + extra_solver + "}}\n";
  return Controller::fromConfig(ConfigNode::loadString(yaml, "test.yaml"));
}

/// A random state and random task targets (seeded).
struct RandomProblem {
  RobotState state;
  std::map<std::string, VectorX> targets;
};

RandomProblem randomProblem(const Controller& c, const Robot& r, unsigned seed) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const Model& m = c.model();
  RandomProblem p;
  p.state = c.initialState();
  const int off = r.humanoid ? 7 : 0;
  if (r.humanoid) p.state.q.head(3) << 0.0, 0.0, 0.62;
  for (int k = off; k < m.nq; ++k) {
    double q = (r.humanoid ? 0.25 : 0.8) * u(gen);
    const int vk = k - (r.humanoid ? 1 : 0);
    if (std::isfinite(m.lower_position[vk])) q = std::max(q, m.lower_position[vk] + 0.05);
    if (std::isfinite(m.upper_position[vk])) q = std::min(q, m.upper_position[vk] - 0.05);
    p.state.q[k] = q;
  }
  for (int k = 0; k < m.nv; ++k) p.state.v[k] = 0.3 * u(gen);
  Data d(m);
  forwardKinematics(m, d, p.state.q);
  auto around = [&](const std::string& frame, double radius) {
    Vector3 x = d.oMf[m.frameIndex(frame)].translation;
    for (int k = 0; k < 3; ++k) x[k] += radius * u(gen);
    return VectorX(x);
  };
  if (!r.humanoid) {
    p.targets["ee"] = around("lwr_ee", 0.2);
    p.targets["elbow"] = around("lwr_elbow", 0.2);
    p.targets["ee_orientation"] = Eigen::Vector4d(0.3 * u(gen), 0.3 * u(gen), 0.3 * u(gen), 1.0).normalized();
    VectorX posture(7);
    for (int k = 0; k < 7; ++k) posture[k] = u(gen);
    p.targets["posture"] = posture;
  } else {
    p.targets["l_hand"] = around("l_hand", 0.15);
    p.targets["r_hand"] = around("r_hand", 0.15);
    Vector3 com = centerOfMass(m, d, p.state.q);
    for (int k = 0; k < 3; ++k) com[k] += 0.03 * u(gen);
    p.targets["com"] = com;
    p.targets["head"] = Eigen::Vector4d(0.2 * u(gen), 0.2 * u(gen), 0.2 * u(gen), 1.0).normalized();
    VectorX posture(m.nv - 6);
    for (int k = 0; k < posture.size(); ++k) posture[k] = 0.4 * u(gen);
    p.targets["posture"] = posture;
  }
  return p;
}

const Command& solveProblem(Controller& c, const RandomProblem& p) {
  for (int k = 0; k < c.numTasks(); ++k) {
    Task& t = c.task(k);
    auto it = p.targets.find(t.name());
    if (it != p.targets.end()) {
      EXPECT_TRUE(t.setTarget(it->second)) << t.name();
    }
  }
  return c.update(p.state, 0.0);
}

VectorX xOf(const Command& cmd) {
  VectorX x(cmd.qdd.size() + cmd.tau.size() + cmd.wrenches.size());
  x << cmd.qdd, cmd.tau, cmd.wrenches;
  return x;
}

std::vector<double> residuals(const Command& cmd) {
  std::vector<double> r;
  for (const auto& t : cmd.tasks) r.push_back(t.residual);
  return r;
}

/// Each task's residual on its own variable qdd'_k (TaskReport::objective_residual).
std::vector<double> ownResiduals(const Command& cmd) {
  std::vector<double> r;
  for (const auto& t : cmd.tasks) r.push_back(t.objective_residual);
  return r;
}

class GhcProperties : public ::testing::TestWithParam<Robot> {};

std::vector<int> fullStack(const Robot& r) { return r.humanoid ? std::vector<int>{0, 1, 2, 3} : std::vector<int>{0, 1, 2}; }

// 2. Adding, removing or changing the lowest task leaves every higher residual unchanged.
TEST_P(GhcProperties, LowerTasksNeverChangeHigherResiduals) {
  const Robot r = GetParam();
  for (const bool inequalities : {false, true}) {
    std::vector<int> stack = fullStack(r);
    std::vector<int> removed(stack.begin(), stack.end() - 1);
    std::vector<int> added = stack;
    added.push_back(static_cast<int>(robotTasks(r).size()) - 1);
    const double wr = 1e-12;
    auto full = build(r, stack, "ghc", inequalities, wr);
    auto less = build(r, removed, "ghc", inequalities, wr);
    auto more = build(r, added, "ghc", inequalities, wr);
    int constrained = 0;
    double worst = 0.0, top_worst = 0.0, own_worst = 0.0;
    for (int s = 0; s < kProblems; ++s) {
      const RandomProblem p = randomProblem(*full, r, 1000 + s);
      RandomProblem changed = p;
      changed.targets["posture"] = randomProblem(*full, r, 5000 + s).targets["posture"];
      const Command& ca = solveProblem(*full, p);
      ASSERT_EQ(ca.status, SolveStatus::Optimal) << ca.message;
      const auto a = residuals(ca), a_own = ownResiduals(ca);
      const Command& cb = solveProblem(*less, p);
      const auto b = residuals(cb), b_own = ownResiduals(cb);
      const Command& cc = solveProblem(*more, p);
      const auto c = residuals(cc), c_own = ownResiduals(cc);
      const Command& cd = solveProblem(*full, changed);
      const auto d = residuals(cd), d_own = ownResiduals(cd);
      if (a[0] > 1e-6) ++constrained;
      // Every higher task's own objective |J_k qdd'_k + Jdot_k v - xdd*_k|
      // (what the QP minimises, Appendix A of the GHC paper) is protected, at
      // every level, with or without active inequalities.
      for (std::size_t k = 0; k + 1 < stack.size(); ++k) {
        const double tol = 1e-9 * std::max(1.0, a_own[k]);
        EXPECT_NEAR(a_own[k], b_own[k], tol) << "seed " << s << " level " << k << " (lowest removed)";
        EXPECT_NEAR(a_own[k], c_own[k], tol) << "seed " << s << " level " << k << " (a lower task added)";
        EXPECT_NEAR(a_own[k], d_own[k], tol) << "seed " << s << " level " << k << " (lowest changed)";
        own_worst = std::max({own_worst, std::abs(a_own[k] - b_own[k]), std::abs(a_own[k] - c_own[k]),
                              std::abs(a_own[k] - d_own[k])});
      }
      // The top level's task residual J_1 qdd (P_1 = I) is protected exactly.
      EXPECT_NEAR(a[0], b[0], 1e-9) << "seed " << s << " (lowest removed)";
      EXPECT_NEAR(a[0], c[0], 1e-9) << "seed " << s << " (a lower task added)";
      EXPECT_NEAR(a[0], d[0], 1e-9) << "seed " << s << " (lowest changed)";
      top_worst = std::max({top_worst, std::abs(a[0] - b[0]), std::abs(a[0] - c[0]), std::abs(a[0] - d[0])});
      // The task residual J_k qdd of a middle level k also holds J_k P_j qdd'_j
      // of the higher tasks j, whose free directions (unseen by J_j) are set by
      // the regularisation and by the multipliers of the coupling constraints
      // (floating-base rows of the equation of motion, contacts, active
      // inequalities), which the lowest task changes. Without such coupling
      // (fixed base, no inequalities: tau is eliminated, see ghc_solver.cpp)
      // it is protected too; otherwise it is measured and printed.
      for (std::size_t k = 1; k + 1 < stack.size(); ++k) {
        if (!r.humanoid && !inequalities) {
          EXPECT_NEAR(a[k], b[k], 1e-9) << "seed " << s << " level " << k;
          EXPECT_NEAR(a[k], c[k], 1e-9) << "seed " << s << " level " << k;
          EXPECT_NEAR(a[k], d[k], 1e-9) << "seed " << s << " level " << k;
        }
        worst = std::max({worst, std::abs(a[k] - b[k]), std::abs(a[k] - c[k]), std::abs(a[k] - d[k])});
      }
    }
    std::cout << "[ghc] " << r.model << (inequalities ? " with" : " without")
              << " inequalities: worst change of a higher task's own objective " << own_worst
              << ", of the top residual " << top_worst << ", of a middle level's task residual " << worst
              << "; top task constrained in " << constrained << "/" << kProblems << "\n";
  }
}

// The paper's formulation (19) exactly: one QP, w_r on every component.
const std::string kPaperFormulation = ", under_active_bounds: paper, regularization_profile: uniform";

// The inequality rows of c's constraints at their bound at cmd's solution
// (to 1e-7 x max(1, |row| + |bound|)).
int activeInequalities(Controller& c, const Command& cmd) {
  const VectorX x = xOf(cmd);
  int active = 0;
  for (int i = 0; i < c.numConstraints(); ++i) {
    const Constraint& k = c.constraint(i);
    for (int r = 0; r < k.numInequalities(); ++r) {
      const double v = k.inequalityMatrix().row(r).dot(x), n = k.inequalityMatrix().row(r).norm();
      for (const double bound : {k.lowerBound()[r], k.upperBound()[r]})
        if (std::isfinite(bound) && std::abs(v - bound) <= 1e-7 * std::max(1.0, n + std::abs(bound))) ++active;
    }
  }
  return active;
}

// 3. Under active bounds, at the paper's w_r = 0.01: with the strict cascade
// (the default) a lower task added below the stack, or the lowest task's
// target changed, never raises a higher task's own objective; the paper's
// single QP does (the lower task pushes on a shared active bound), which
// shows the problems exercise the property.
TEST_P(GhcProperties, StrictCascadeKeepsHigherObjectivesUnderActiveBounds) {
  const Robot r = GetParam();
  const std::vector<int> stack = fullStack(r);
  std::vector<int> added = stack;
  added.push_back(static_cast<int>(robotTasks(r).size()) - 1);
  const double wr = 0.01;
  for (const bool strict : {true, false}) {
    const std::string formulation = strict ? "" : kPaperFormulation;
    auto full = build(r, stack, "ghc", true, wr, formulation);
    auto more = build(r, added, "ghc", true, wr, formulation);
    int moved = 0, bounded = 0;
    double worst_growth = 0.0;
    for (int s = 0; s < kProblems; ++s) {
      RandomProblem p = randomProblem(*full, r, 6000 + s);
      // Every KUKA joint 2 mrad/s short of its velocity bound: |qdd| <= 2
      // rad/s^2 towards it for one period (the humanoid's bounds are active
      // without it).
      if (!r.humanoid) p.state.v = 0.3 * p.state.v.cwiseSign();
      RandomProblem changed = p;
      changed.targets["posture"] = randomProblem(*full, r, 7000 + s).targets["posture"];
      const Command& ca = solveProblem(*full, p);
      ASSERT_EQ(ca.status, SolveStatus::Optimal) << ca.message;
      ASSERT_STREQ(ca.message.c_str(), "") << "seed " << s;
      const auto a = ownResiduals(ca);
      bounded += activeInequalities(*full, ca) > 0 ? 1 : 0;
      const Command& cc = solveProblem(*more, p);
      EXPECT_STREQ(cc.message.c_str(), "") << "seed " << s;
      const auto c = ownResiduals(cc);
      const Command& cd = solveProblem(*full, changed);
      EXPECT_STREQ(cd.message.c_str(), "") << "seed " << s;
      const auto d = ownResiduals(cd);
      bool any = false;
      for (std::size_t k = 0; k + 1 < stack.size(); ++k) {
        const double growth = std::max(c[k] - a[k], d[k] - a[k]);
        worst_growth = std::max(worst_growth, growth);
        any = any || std::abs(c[k] - a[k]) > 1e-6 * std::max(1.0, a[k]) ||
              std::abs(d[k] - a[k]) > 1e-6 * std::max(1.0, a[k]);
        if (strict) {
          const double tol = 1e-9 * std::max(1.0, a[k]);
          EXPECT_LE(c[k], a[k] + tol) << "seed " << s << " level " << k << " (a lower task added)";
          EXPECT_NEAR(d[k], a[k], tol) << "seed " << s << " level " << k << " (lowest changed)";
        }
      }
      moved += any ? 1 : 0;
    }
    std::cout << "[ghc] " << r.model << (strict ? " strict cascade" : " paper single QP")
              << ", w_r = 0.01, bounds on: worst growth of a higher task's objective " << worst_growth << "; "
              << moved << "/" << kProblems << " problems where one moved by > 1e-6, an inequality active in "
              << bounded << "/" << kProblems << "\n";
    EXPECT_GE(bounded, kProblems / 2) << "the problems no longer have active bounds";
    if (!strict) EXPECT_GE(moved, 1) << "the paper's single QP no longer shows the trade through a bound";
  }
}

// 6. Continuity in alpha: 100 equal steps of a swap of the two top tasks.
TEST_P(GhcProperties, SolutionIsContinuousAlongATransition) {
  const Robot r = GetParam();
  // KUKA without inequalities: with the tight velocity bounds its active set
  // changes along the path (kinks, steps of up to ~20x the mean).
  auto c = build(r, fullStack(r), "ghc", r.humanoid, 1e-6);
  double worst_ratio = 0.0;
  for (int s = 0; s < kProblems; ++s) {
    const RandomProblem p = randomProblem(*c, r, 2000 + s);
    std::vector<double> steps;
    VectorX previous;
    for (int k = 1; k <= 99; ++k) {  // alpha_01 from 0.01 to 0.99: origin constant inside
      ASSERT_TRUE(c->solver().setPriority(0, 1, k / 100.0));
      const Command& cmd = solveProblem(*c, p);
      ASSERT_EQ(cmd.status, SolveStatus::Optimal) << cmd.message;
      const VectorX x = xOf(cmd);
      if (previous.size()) steps.push_back((x - previous).norm());
      previous = x;
    }
    double mean = 0.0, largest = 0.0;
    for (const double d : steps) mean += d / steps.size(), largest = std::max(largest, d);
    worst_ratio = std::max(worst_ratio, largest / (mean + 1e-12));
    EXPECT_LT(largest, 6.0 * mean + 1e-9) << "seed " << s << ": a jump along the transition";
    ASSERT_TRUE(c->solver().setPriority(0, 1, 0.0));
  }
  std::cout << "[ghc] " << r.model << ": largest step / mean step along a transition " << worst_ratio << "\n";
}

// 7. alpha_ii = 1 with alpha_ki = 0 for every k: the same solution as without task i.
TEST_P(GhcProperties, DeletionByAlphaEqualsRemovingTheTask) {
  const Robot r = GetParam();
  const std::vector<int> stack = fullStack(r);
  for (const int i : {0, 1}) {
    std::vector<int> without;
    for (const int t : stack)
      if (t != stack[i]) without.push_back(t);
    auto all = build(r, stack, "ghc", true, 1e-6);
    auto removed = build(r, without, "ghc", true, 1e-6);
    ASSERT_TRUE(all->solver().setPriority(i, i, 1.0));
    for (int k = 0; k < all->numTasks(); ++k)
      if (k != i) {
        ASSERT_TRUE(all->solver().setPriority(k, i, 0.0));
      }
    for (int s = 0; s < kProblems; ++s) {
      const RandomProblem p = randomProblem(*all, r, 3000 + s);
      const Command& a = solveProblem(*all, p);
      ASSERT_EQ(a.status, SolveStatus::Optimal) << a.message;
      const VectorX xa = xOf(a);
      const Command& b = solveProblem(*removed, p);
      ASSERT_EQ(b.status, SolveStatus::Optimal) << b.message;
      const VectorX xb = xOf(b);
      EXPECT_LT((xa - xb).cwiseAbs().maxCoeff(), 1e-6 * (1.0 + xb.cwiseAbs().maxCoeff())) << "seed " << s;
    }
  }
}

// 8. The optimum equals an independent dense formulation (SVD null-space
// projectors, the QP over [qdd'_1 .. qdd'_m | tau | w] built densely, tau kept
// as a variable and unregularised as in the solver, where it is eliminated)
// solved by the ipopt backend.
TEST_P(GhcProperties, OptimumEqualsADenseReferenceSolvedByIpopt) {
  const Robot r = GetParam();
  const std::vector<int> stack = fullStack(r);
  const double wr = 1e-3;
  auto c = build(r, stack, "ghc", true, wr, kPaperFormulation);
  const VariableLayout& layout = c->layout();
  const int nv = layout.nv(), nx = layout.size(), nt = c->numTasks(), nr = nx - nv;
  std::unique_ptr<QpBackend> ipopt =
      PluginRegistry::global().createQpBackend("ipopt", ConfigNode::loadString("{tolerance: 1.0e-10}", "qp.yaml"));
  const int nz = nt * nv + nr;
  const int na = layout.numActuated();
  for (int s = 0; s < kProblems; ++s) {
    const RandomProblem p = randomProblem(*c, r, 4000 + s);
    const Command& cmd = solveProblem(*c, p);
    ASSERT_EQ(cmd.status, SolveStatus::Optimal) << cmd.message;
    const VectorX x = xOf(cmd);
    // Projectors: P_k = I - pinv(J_<k) J_<k (strict levels, one task each).
    std::vector<MatrixX> P(nt, MatrixX::Identity(nv, nv));
    MatrixX higher(0, nv);
    for (int k = 0; k < nt; ++k) {
      if (higher.rows() > 0) {
        Eigen::JacobiSVD<MatrixX> svd(higher, Eigen::ComputeFullV);
        const int rank = (svd.singularValues().array() > 1e-9).count();
        const MatrixX V = svd.matrixV().leftCols(rank);
        P[k] -= V * V.transpose();
      }
      const MatrixX Jk = c->task(k).matrix().leftCols(nv);
      MatrixX stacked(higher.rows() + Jk.rows(), nv);
      stacked << higher, Jk;
      higher = stacked;
    }
    QpProblem qp;
    int n_eq = 0, n_in = 0;
    std::vector<const Constraint*> constraints;
    for (const std::string name : {"dynamics", "left_foot", "right_foot", "lf", "rf", "lc", "rc", "velocities", "torques"}) {
      try {
        constraints.push_back(&c->constraint(name));
      } catch (const ConfigError&) {
      }
    }
    for (const Constraint* k : constraints) n_eq += k->numEqualities(), n_in += k->numInequalities();
    qp.resize(nz, n_eq, n_in);
    qp.H.diagonal().setConstant(2.0 * wr);
    qp.H.diagonal().segment(nt * nv, na).setZero();
    for (int k = 0; k < nt; ++k) {
      const MatrixX A = c->task(k).matrix().leftCols(nv);
      qp.H.block(k * nv, k * nv, nv, nv) += 2.0 * A.transpose() * A;
      qp.g.segment(k * nv, nv) = -2.0 * A.transpose() * c->task(k).vector();
    }
    int e = 0, i = 0;
    for (const Constraint* k : constraints) {
      for (int row = 0; row < k->numEqualities(); ++row, ++e) {
        for (int t = 0; t < nt; ++t) qp.A_eq.block(e, t * nv, 1, nv) = k->equalityMatrix().row(row).head(nv) * P[t];
        qp.A_eq.row(e).tail(nr) = k->equalityMatrix().row(row).tail(nr);
        qp.b_eq[e] = k->equalityVector()[row];
      }
      for (int row = 0; row < k->numInequalities(); ++row, ++i) {
        for (int t = 0; t < nt; ++t) qp.A.block(i, t * nv, 1, nv) = k->inequalityMatrix().row(row).head(nv) * P[t];
        qp.A.row(i).tail(nr) = k->inequalityMatrix().row(row).tail(nr);
        qp.l[i] = k->lowerBound()[row];
        qp.u[i] = k->upperBound()[row];
      }
    }
    QpResult res;
    ASSERT_EQ(ipopt->solve(qp, res), QpStatus::Optimal) << res.message;
    VectorX ref = VectorX::Zero(nx);
    for (int t = 0; t < nt; ++t) ref.head(nv) += P[t] * res.x.segment(t * nv, nv);
    ref.tail(nr) = res.x.tail(nr);
    EXPECT_LT((x - ref).cwiseAbs().maxCoeff(), 1e-6 * (1.0 + ref.cwiseAbs().maxCoeff())) << "seed " << s;
  }
}

// humanoid32 standing at rest, every task at its target (CoM, both hands'
// positions and orientations, posture hold): q'' = 0 with the feet carrying
// the weight solves every task exactly. With the contact wrenches regularised
// like the accelerations (w_r = 1e-6 on both), the optimum trades a fall for
// smaller normal forces through the tasks' free directions (each costs only
// w_r); wrench_regularization 1e-12 removes that (docs/solvers.md, ghc).
std::unique_ptr<Controller> standingHumanoid(const std::string& wrench_regularization,
                                             const std::string& solver = "ghc") {
  std::ostringstream y;
  y << "robot: {urdf: " << test::projectModel("humanoid32") << ", base: floating}\n"
    << "control_period: 0.001\n"
    << "initial_state: {base_pose: [0, 0, 0.62, 0, 0, 0, 1], joints: {r_shoulder_pitch: -0.3, r_elbow: 1.0,"
    << " l_shoulder_pitch: -0.3, l_elbow: 1.0}}\n"
    << "tasks:\n"
    << "  - {name: com, type: com, horizontal: true, kp: 40, kd: 13}\n"
    << "  - {name: rh, type: cartesian, frame: r_hand, mode: position, kp: 100, kd: 20}\n"
    << "  - {name: lh, type: cartesian, frame: l_hand, mode: position, kp: 100, kd: 20}\n"
    << "  - {name: rh_ori, type: cartesian, frame: r_hand, mode: orientation, kp: 100, kd: 20}\n"
    << "  - {name: posture, type: posture, target: hold, kp: 20, kd: 9}\n"
    << "constraints:\n"
    << "  - {name: dynamics, type: equation-of-motion}\n"
    << "  - {name: left_foot, type: contact, frame: l_sole, contact_type: planar}\n"
    << "  - {name: right_foot, type: contact, frame: r_sole, contact_type: planar}\n"
    << "  - {name: left_friction, type: friction-cone, contact: left_foot, mu: 0.6, facets: 4}\n"
    << "  - {name: right_friction, type: friction-cone, contact: right_foot, mu: 0.6, facets: 4}\n"
    << "levels: [[com], [rh, lh], [rh_ori], [posture]]\n"
    << "solver: {type: " << solver << ", " << solver << ": {regularization: 1.0e-6"
    << wrench_regularization << "}}\n";
  return Controller::fromConfig(ConfigNode::loadString(y.str(), "standing.yaml"));
}

// The same set-up under the weighted solver (its wrench_regularization,
// docs/solvers.md): there q̈ itself is regularised and every task sees all of
// it, so the default does not unload the feet either; both hold the robot.
class FloatingBaseWrenchRegularization : public ::testing::TestWithParam<std::string> {};

TEST_P(FloatingBaseWrenchRegularization, SmallWrenchRegularizationKeepsAStandingRobotAtRest) {
  const std::string solver = GetParam();
  for (const bool small : {false, true}) {
    auto c = standingHumanoid(small ? ", wrench_regularization: 1.0e-12" : "", solver);
    const Command& cmd = c->update(c->initialState(), 0.0);
    ASSERT_EQ(cmd.status, SolveStatus::Optimal) << cmd.message;
    double fz = 0.0;
    for (const ContactVariable& cv : c->layout().contacts()) fz += cmd.wrenches[cv.offset - c->layout().wrenchOffset() + 2];
    const double weight = c->model().totalMass() * c->model().gravity.norm();
    double worst_hand = 0.0;  // the realised hand residual |J qdd - b|
    for (const char* hand : {"rh", "lh"}) {
      const Task& t = c->task(hand);
      worst_hand = std::max(worst_hand, (t.matrix().leftCols(c->model().nv) * cmd.qdd - t.vector()).norm());
    }
    if (small || solver == "weighted") {
      EXPECT_LT(cmd.qdd.cwiseAbs().maxCoeff(), 1e-3);
      EXPECT_NEAR(fz, weight, 1e-3 * weight);
      EXPECT_LT(worst_hand, 1e-3);
    } else {  // the fall the default buys (measured: |qdd| 70 rad/s^2, 89 % of the weight, hands 29 m/s^2)
      EXPECT_GT(cmd.qdd.cwiseAbs().maxCoeff(), 10.0);
      EXPECT_LT(fz, 0.95 * weight);
      EXPECT_GT(worst_hand, 1.0);
    }
  }
  EXPECT_THROW(standingHumanoid(", wrench_regularization: 0", solver), ConfigError);
}

INSTANTIATE_TEST_SUITE_P(Solvers, FloatingBaseWrenchRegularization, ::testing::Values("ghc", "weighted"));

INSTANTIATE_TEST_SUITE_P(Models, GhcProperties, ::testing::Values(kKuka, kHumanoid),
                         [](const ::testing::TestParamInfo<Robot>& info) { return info.param.model; });

TEST(GhcConfig, AlphaMatrixIsCheckedWithFileAndLine) {
  const Robot r = kKuka;
  auto expectError = [&](const std::string& alpha, const std::string& what) {
    try {
      build(r, {0, 1, 2}, "ghc", false, 1e-6, ",\n  alpha: " + alpha);
      ADD_FAILURE() << "no error for " << alpha;
    } catch (const ConfigError& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find("test.yaml:"), std::string::npos) << m;
      EXPECT_NE(m.find(what), std::string::npos) << m;
    }
  };
  expectError("[[0, 1], [0, 0]]", "there are 3 tasks");
  expectError("[[0, 0, 0], [1, 0, 0], [1, 1, 2]]", "outside [0, 1]");
  expectError("[[0, 0.3, 0], [0.3, 0, 0], [1, 1, 0]]", "must be 1 - alpha");
  auto ok = build(r, {0, 1, 2}, "ghc", false, 1e-6, ",\n  alpha: [[0, 0.5, 0], [0.5, 0, 0], [1, 1, 0]]");
  EXPECT_EQ(ok->update(ok->initialState(), 0.0).status, SolveStatus::Optimal);
  EXPECT_FALSE(ok->solver().setPriority(0, 5, 0.5));
  EXPECT_FALSE(ok->solver().setPriority(0, 1, 1.5));
  EXPECT_FALSE(ok->solver().scheduleTransition(0, 1, 1.0, 2.0, 1.0));
}

// The cosine schedule reaches its end values: a transition over [0, 1] s that
// swaps the two top tasks ends as the swapped strict hierarchy.
TEST(GhcConfig, ScheduledTransitionEndsAtTheSwappedHierarchy) {
  const Robot r = kKuka;
  auto c = build(r, {0, 1, 2}, "ghc", false, 1e-6);
  auto swapped = build(r, {1, 0, 2}, "ghc", false, 1e-6);
  const RandomProblem p = randomProblem(*c, r, 77);
  ASSERT_TRUE(c->solver().scheduleTransition(0, 1, 1.0, 0.0, 1.0));
  for (int k = 0; k <= 10; ++k) c->update(p.state, 0.1 * k);
  solveProblem(*c, p);
  const VectorX x = xOf(c->update(p.state, 1.5));
  RandomProblem q = p;
  const VectorX y = xOf(solveProblem(*swapped, q));
  EXPECT_LT((x - y).cwiseAbs().maxCoeff(), 1e-8 * (1.0 + y.cwiseAbs().maxCoeff()));
}

// --- Comparisons with HQP ----------------------------------------------------

class GhcVersusHqp : public ::testing::TestWithParam<Robot> {};

// 1. The top level: the same residual as HQP's (equality constraints only).
TEST_P(GhcVersusHqp, TopLevelResidualEqualsHqps) {
  const Robot r = GetParam();
  const double wr = 1e-11;  // larger: the regularisation of tau moves the top residual above 1e-6
  auto ghc = build(r, fullStack(r), "ghc", false, wr);
  auto hqp = build(r, fullStack(r), "hqp", false, 1e-10, ", singular_damping: 0");  // exact levels
  for (int s = 0; s < kProblems; ++s) {
    const RandomProblem p = randomProblem(*ghc, r, 6000 + s);
    const auto a = residuals(solveProblem(*ghc, p));
    const auto b = residuals(solveProblem(*hqp, p));
    EXPECT_NEAR(a[0], b[0], 1e-6) << "seed " << s;
  }
}

// 3. At the first level where the residuals differ, HQP's is the smaller.
TEST_P(GhcVersusHqp, HqpIsBetterAtTheFirstLevelThatDiffers) {
  const Robot r = GetParam();
  for (const bool inequalities : {false, true}) {
    auto ghc = build(r, fullStack(r), "ghc", inequalities, 1e-11);
    auto hqp = build(r, fullStack(r), "hqp", inequalities, 1e-10, ", singular_damping: 0");  // exact levels
    bool recorded = false;
    int hqp_failures = 0;
    for (int s = 0; s < kProblems; ++s) {
      const RandomProblem p = randomProblem(*ghc, r, 7000 + s);
      const Command& cg = solveProblem(*ghc, p);
      ASSERT_EQ(cg.status, SolveStatus::Optimal);
      const auto a = residuals(cg);
      const Command& ch = solveProblem(*hqp, p);
      if (ch.status != SolveStatus::Optimal) {  // counted and printed, not GHC's to judge
        ++hqp_failures;
        continue;
      }
      const auto b = residuals(ch);
      for (std::size_t k = 0; k < a.size(); ++k) {
        if (std::abs(a[k] - b[k]) <= 1e-6 * (1.0 + b[k])) continue;
        EXPECT_LT(b[k], a[k]) << "seed " << s << " level " << k;
        if (!recorded && k > 0) {
          recorded = true;
          std::cout << "[ghc vs hqp] " << r.model << (inequalities ? " with" : " without")
                    << " inequalities, seed " << 7000 + s << ": residuals";
          for (std::size_t j = 0; j < a.size(); ++j) std::cout << "  " << cg.tasks[j].name << " ghc " << a[j] << " hqp " << b[j];
          std::cout << "\n";
        }
        break;
      }
    }
    if (hqp_failures > 0) std::cout << "[ghc vs hqp] " << r.model << ": hqp did not solve " << hqp_failures << " problems\n";
    EXPECT_LT(hqp_failures, kProblems / 5);
  }
}

INSTANTIATE_TEST_SUITE_P(Models, GhcVersusHqp, ::testing::Values(kKuka, kHumanoid),
                         [](const ::testing::TestParamInfo<Robot>& info) { return info.param.model; });

}  // namespace
}  // namespace hierarch
