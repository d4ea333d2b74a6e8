// The QP backends: "active-set" (built in), "ipopt" and "nlopt" (plugins,
// reached through the registry like any user would).
//
// Agreement: every backend must find the known solution x* of random QPs
// (built from the KKT conditions, see random_qp.hpp) to
//   ||x - x*||_inf <= 1e-6 * max(1, ||x*||_inf),
// which also bounds the disagreement between any two backends by 2e-6 on the
// same scale (x* has entries in [-1, 1], so this is an absolute 1e-6).
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <iostream>
#include <limits>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "hierarch/config/config_error.hpp"
#include "hierarch/qp/active_set_qp.hpp"
#include "hierarch/registry/plugin_registry.hpp"
#include "qp/random_qp.hpp"

namespace hierarch {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
const std::vector<std::string> kBackends = {"active-set", "ipopt", "nlopt"};

std::unique_ptr<QpBackend> create(const std::string& type, const ConfigNode& options = ConfigNode()) {
  return PluginRegistry::global().createQpBackend(type, options);
}

double relativeError(const Eigen::VectorXd& x, const Eigen::VectorXd& x_star) {
  return (x - x_star).lpNorm<Eigen::Infinity>() / std::max(1.0, x_star.lpNorm<Eigen::Infinity>());
}

TEST(QpProblem, ResizeAndStatusNames) {
  QpProblem p;
  p.resize(3, 1, 2);
  EXPECT_EQ(p.numVariables(), 3);
  EXPECT_EQ(p.numEqualities(), 1);
  EXPECT_EQ(p.numInequalities(), 2);
  EXPECT_EQ(p.H.rows(), 3);
  EXPECT_EQ(p.A_eq.cols(), 3);
  EXPECT_EQ(p.A.rows(), 2);
  EXPECT_TRUE(p.H.isZero());
  EXPECT_EQ(p.l(1), -kInf);
  EXPECT_EQ(p.u(0), kInf);
  EXPECT_EQ(p.lb(2), -kInf);
  EXPECT_EQ(p.ub(2), kInf);
  EXPECT_STREQ(toString(QpStatus::Optimal), "optimal");
  EXPECT_STREQ(toString(QpStatus::Infeasible), "infeasible");
  EXPECT_STREQ(toString(QpStatus::IterationLimit), "iteration-limit");
  EXPECT_STREQ(toString(QpStatus::InvalidInput), "invalid-input");
  EXPECT_STREQ(toString(QpStatus::NumericalError), "numerical-error");
}

TEST(QpRegistry, EveryBackendIsRegisteredAndReadsItsOptions) {
  PluginRegistry& reg = PluginRegistry::global();
  for (const std::string& type : kBackends) {
    std::unique_ptr<QpBackend> qp = reg.createQpBackend(type, ConfigNode());
    ASSERT_NE(qp, nullptr) << type;
    EXPECT_EQ(std::string(qp->name()), type);
    const ConfigNode options = ConfigNode::loadString("max_iterations: 77\ntolerance: 1e-7\n");
    std::unique_ptr<QpBackend> tuned = reg.createQpBackend(type, options);
    EXPECT_EQ(tuned->options.max_iterations, 77) << type;
    EXPECT_DOUBLE_EQ(tuned->options.tolerance, 1e-7) << type;
    EXPECT_THROW(reg.createQpBackend(type, ConfigNode::loadString("max_iteration: 5\n")), ConfigError) << type;
    EXPECT_THROW(reg.createQpBackend(type, ConfigNode::loadString("tolerance: -1\n")), ConfigError) << type;
  }
  EXPECT_TRUE(create("active-set")->realTimeSafe());
  EXPECT_EQ(reg.providerOf("qp", "active-set"), "built-in");
  EXPECT_THROW(reg.createQpBackend("no-such-backend", ConfigNode()), RegistryError);
}

// >= 200 random QPs with equalities, active two-sided rows, active and fixed
// bounds; sizes mostly small and medium, a few at 300 variables.
TEST(QpBackends, AllAgreeWithTheKnownSolutionOfRandomQps) {
  std::vector<std::unique_ptr<QpBackend>> backends;
  for (const std::string& type : kBackends) backends.push_back(create(type));
  std::map<std::string, double> worst, seconds;
  double worst_pair = 0.0;
  int problems = 0, active_total = 0;
  std::mt19937 rng(20261213);
  for (int k = 0; k < 206; ++k) {
    test::RandomQpSpec spec;
    if (k < 3) {
      spec.n = 300;  // Large.
      spec.n_eq = 20 + 10 * k;
      spec.n_in = 60;
    } else if (k < 18) {
      spec.n = 60 + 10 * (k - 3);  // Medium: 60..200.
      spec.n_eq = spec.n / 10;
      spec.n_in = spec.n / 2;
    } else {
      spec.n = std::uniform_int_distribution<int>(1, 40)(rng);
      spec.n_eq = std::uniform_int_distribution<int>(0, spec.n / 3)(rng);
      spec.n_in = std::uniform_int_distribution<int>(0, 2 * spec.n)(rng);
    }
    spec.bounds = k % 5 != 1;
    spec.diagonal_hessian = k % 9 == 4;
    spec.active_fraction = 0.3 + 0.5 * (k % 4) / 3.0;
    const test::KnownQp known = test::randomKnownQp(rng, spec);
    ++problems;
    active_total += known.active_inequalities;
    std::vector<Eigen::VectorXd> solutions;
    for (const auto& qp : backends) {
      QpResult result;
      const auto start = std::chrono::steady_clock::now();
      const QpStatus status = qp->solve(known.problem, result);
      seconds[qp->name()] += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      ASSERT_EQ(status, QpStatus::Optimal) << qp->name() << " problem " << k << " (n = " << spec.n
                                           << "): " << result.message;
      EXPECT_EQ(result.status, status);
      ASSERT_EQ(result.x.size(), spec.n);
      const double error = relativeError(result.x, known.x_star);
      EXPECT_LE(error, 1e-6) << qp->name() << " problem " << k << " (n = " << spec.n << ")";
      worst[qp->name()] = std::max(worst[qp->name()], error);
      EXPECT_NEAR(result.objective, qpObjective(known.problem, known.x_star),
                  1e-6 * std::max(1.0, std::abs(result.objective)))
          << qp->name() << " problem " << k;
      EXPECT_LE(qpConstraintViolation(known.problem, result.x), 1e-8) << qp->name() << " problem " << k;
      solutions.push_back(result.x);
    }
    for (std::size_t a = 0; a < solutions.size(); ++a)
      for (std::size_t b = a + 1; b < solutions.size(); ++b)
        worst_pair = std::max(worst_pair, relativeError(solutions[a], solutions[b]));
  }
  EXPECT_GE(problems, 200);
  EXPECT_GT(active_total, 1000);  // The inequalities do bind.
  std::cout << problems << " QPs, " << active_total << " active inequalities in all\n";
  for (const std::string& type : kBackends)
    std::cout << "  " << type << ": max error " << worst[type] << ", " << seconds[type] << " s\n";
  std::cout << "  max disagreement between two backends " << worst_pair << "\n";
  EXPECT_LE(worst_pair, 2e-6);
}

// Degenerate problems: active rows duplicated (scaled), plus rows through x*
// with a zero multiplier, so that more constraints are active than the rank.
// Ipopt alone converges only as sqrt(tolerance) on the weakly active rows;
// the plugins' active-set polish must restore full accuracy.
TEST(QpBackends, DegenerateProblems) {
  std::vector<std::unique_ptr<QpBackend>> backends;
  for (const std::string& type : kBackends) backends.push_back(create(type));
  std::mt19937 rng(3);
  std::normal_distribution<double> normal(0.0, 1.0);
  for (int k = 0; k < 20; ++k) {
    test::RandomQpSpec spec;
    spec.n = 5 + 3 * k;
    spec.n_eq = spec.n / 5;
    spec.n_in = spec.n;
    test::KnownQp known = test::randomKnownQp(rng, spec);
    QpProblem& p = known.problem;
    std::vector<int> active;
    for (int i = 0; i < p.numInequalities(); ++i) {
      const double ax = p.A.row(i).dot(known.x_star);
      if (p.l(i) != p.u(i) && (std::abs(ax - p.l(i)) < 1e-12 || std::abs(ax - p.u(i)) < 1e-12)) active.push_back(i);
    }
    const int rows = p.numInequalities();
    const int copies = std::min<int>(static_cast<int>(active.size()), 5);
    const int extra = copies + 3;
    p.A.conservativeResize(rows + extra, Eigen::NoChange);
    p.l.conservativeResize(rows + extra);
    p.u.conservativeResize(rows + extra);
    for (int c = 0; c < copies; ++c) {
      p.A.row(rows + c) = 2.0 * p.A.row(active[c]);
      p.l(rows + c) = 2.0 * p.l(active[c]);
      p.u(rows + c) = 2.0 * p.u(active[c]);
    }
    for (int r = rows + copies; r < rows + extra; ++r) {
      for (int j = 0; j < spec.n; ++j) p.A(r, j) = normal(rng);
      p.l(r) = p.A.row(r).dot(known.x_star);  // Active, zero multiplier.
      p.u(r) = kInf;
    }
    for (const auto& qp : backends) {
      QpResult result;
      ASSERT_EQ(qp->solve(p, result), QpStatus::Optimal) << qp->name() << " problem " << k << ": " << result.message;
      EXPECT_LE(relativeError(result.x, known.x_star), 1e-8) << qp->name() << " problem " << k;
    }
  }
}

// Badly scaled data: rows and equalities multiplied by 1e-3 .. 1e4, H and g
// by 1e3. Tolerances are scale aware (per constraint, |a| + |b|), so nothing
// may turn infeasible or lose accuracy.
TEST(QpBackends, BadlyScaledProblems) {
  std::vector<std::unique_ptr<QpBackend>> backends;
  for (const std::string& type : kBackends) backends.push_back(create(type));
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> exponent(-3.0, 4.0);
  for (int k = 0; k < 30; ++k) {
    test::RandomQpSpec spec;
    spec.n = 5 + k;
    spec.n_eq = spec.n / 5;
    spec.n_in = spec.n;
    test::KnownQp known = test::randomKnownQp(rng, spec);
    QpProblem& p = known.problem;
    p.H *= 1e3;
    p.g *= 1e3;
    for (int i = 0; i < p.numInequalities(); ++i) {
      const double scale = std::pow(10.0, exponent(rng));
      p.A.row(i) *= scale;
      p.l(i) *= scale;
      p.u(i) *= scale;
    }
    for (int i = 0; i < p.numEqualities(); ++i) {
      const double scale = std::pow(10.0, exponent(rng));
      p.A_eq.row(i) *= scale;
      p.b_eq(i) *= scale;
    }
    for (const auto& qp : backends) {
      QpResult result;
      ASSERT_EQ(qp->solve(p, result), QpStatus::Optimal) << qp->name() << " problem " << k << ": " << result.message;
      EXPECT_LE(relativeError(result.x, known.x_star), 1e-8) << qp->name() << " problem " << k;
    }
  }
}

TEST(ActiveSetQp, FindsTheKnownActiveSet) {
  std::mt19937 rng(5);
  test::RandomQpSpec spec;
  spec.n = 30;
  spec.n_eq = 4;
  spec.n_in = 40;
  const test::KnownQp known = test::randomKnownQp(rng, spec);
  ActiveSetQp qp;
  QpResult result;
  ASSERT_EQ(qp.solve(known.problem, result), QpStatus::Optimal) << result.message;
  EXPECT_LE(relativeError(result.x, known.x_star), 1e-10);
  // Equalities (A_eq, l == u rows, fixed bounds) plus the active inequality sides.
  EXPECT_EQ(static_cast<int>(qp.activeSet().size()), spec.n_eq + known.equality_like + known.active_inequalities);
  EXPECT_GE(result.iterations, static_cast<int>(qp.activeSet().size()));
  EXPECT_TRUE(result.message.empty());
}

TEST(ActiveSetQp, SimpleProblemsByHand) {
  ActiveSetQp qp;
  QpResult result;
  // min 1/2 |x|^2 - x0 - x1  s.t. x0 + x1 <= 1 (row), x0 <= 0.2 (bound).
  QpProblem p;
  p.resize(2, 0, 1);
  p.H.setIdentity();
  p.g << -1.0, -1.0;
  p.A << 1.0, 1.0;
  p.u << 1.0;
  p.ub << 0.2, kInf;
  ASSERT_EQ(qp.solve(p, result), QpStatus::Optimal);
  EXPECT_NEAR(result.x(0), 0.2, 1e-12);
  EXPECT_NEAR(result.x(1), 0.8, 1e-12);
  EXPECT_NEAR(result.objective, 0.5 * (0.04 + 0.64) - 1.0, 1e-12);
  // No constraints at all; empty bound vectors mean no bounds.
  QpProblem free;
  free.resize(2, 0, 0);
  free.H.setIdentity();
  free.g << 1.0, -2.0;
  free.lb.resize(0);
  free.ub.resize(0);
  ASSERT_EQ(qp.solve(free, result), QpStatus::Optimal);
  EXPECT_NEAR(result.x(0), -1.0, 1e-14);
  EXPECT_NEAR(result.x(1), 2.0, 1e-14);
  EXPECT_EQ(result.iterations, 0);
  // Zero variables, consistent constraints: nothing to do.
  QpProblem empty;
  empty.resize(0, 0, 0);
  ASSERT_EQ(qp.solve(empty, result), QpStatus::Optimal);
  EXPECT_EQ(result.x.size(), 0);
}

TEST(QpBackends, RedundantConsistentEqualitiesAreSkipped) {
  // x0 + x1 = 1 three times (scaled), x0 - x1 = 0, and x0 = 0.5 as a fixed bound.
  QpProblem p;
  p.resize(3, 4, 1);
  p.H.setIdentity();
  p.g << 1.0, 2.0, -1.0;
  p.A_eq << 1, 1, 0,  //
      2, 2, 0,        //
      1, -1, 0,       //
      -3, -3, 0;
  p.b_eq << 1, 2, 0, -3;
  p.A << 1, 1, 1;
  p.l << 1.0;
  p.u << 1.0;  // x0 + x1 + x2 = 1, so x2 = 0 ...
  p.lb(0) = p.ub(0) = 0.5;  // ... and x0 = 0.5 again.
  for (const std::string& type : kBackends) {
    auto qp = create(type);
    QpResult result;
    ASSERT_EQ(qp->solve(p, result), QpStatus::Optimal) << type << ": " << result.message;
    EXPECT_NEAR(result.x(0), 0.5, 1e-7) << type;
    EXPECT_NEAR(result.x(1), 0.5, 1e-7) << type;
    EXPECT_NEAR(result.x(2), 0.0, 1e-7) << type;
  }
}

// ---------------------------------------------------------------- infeasible

QpProblem baseProblem(int n, int n_eq, int n_in) {
  QpProblem p;
  p.resize(n, n_eq, n_in);
  p.H.setIdentity();
  p.g.setConstant(0.1);
  return p;
}

std::vector<std::pair<std::string, QpProblem>> infeasibleProblems() {
  std::vector<std::pair<std::string, QpProblem>> out;
  {  // Dependent, inconsistent equalities.
    QpProblem p = baseProblem(3, 3, 0);
    p.A_eq << 1, 1, 0,  //
        0, 1, 1,        //
        1, 2, 1;        // = row 0 + row 1
    p.b_eq << 1, 1, 3;  // but 1 + 1 != 3
    out.emplace_back("contradictory equalities", p);
  }
  {  // The same equality twice with different right-hand sides.
    QpProblem p = baseProblem(2, 2, 0);
    p.A_eq << 1, -1,  //
        -2, 2;
    p.b_eq << 1, 0;
    out.emplace_back("parallel equalities", p);
  }
  {  // Two rows with disjoint ranges: x0 + x1 >= 1 and x0 + x1 <= 0.
    QpProblem p = baseProblem(2, 0, 2);
    p.A << 1, 1,  //
        1, 1;
    p.l(0) = 1.0;
    p.u(1) = 0.0;
    out.emplace_back("disjoint half-planes", p);
  }
  {  // An empty triangle: x0 >= 0, x1 >= 0, x0 + x1 <= -1 (all rows, two-sided style).
    QpProblem p = baseProblem(3, 0, 3);
    p.A << 1, 0, 0,  //
        0, 1, 0,     //
        1, 1, 0;
    p.l << 0.0, 0.0, -5.0;
    p.u << 4.0, kInf, -1.0;
    out.emplace_back("empty triangle", p);
  }
  {  // Bounds against an equality: sum x = 10 with 0 <= x <= 1 (n = 5).
    QpProblem p = baseProblem(5, 1, 0);
    p.A_eq.setOnes();
    p.b_eq << 10.0;
    p.lb.setZero();
    p.ub.setOnes();
    out.emplace_back("bounds vs equality", p);
  }
  {  // A fixed variable against an equality.
    QpProblem p = baseProblem(2, 1, 0);
    p.A_eq << 1, 0;
    p.b_eq << 2.0;
    p.lb(0) = p.ub(0) = 1.0;
    out.emplace_back("fixed bound vs equality", p);
  }
  {  // A row against a bound: x0 - x1 >= 3 with x in [0, 1]^2.
    QpProblem p = baseProblem(2, 0, 1);
    p.A << 1, -1;
    p.l << 3.0;
    p.lb.setZero();
    p.ub.setOnes();
    out.emplace_back("row vs bounds", p);
  }
  {  // Crossed bounds on a row and on a variable.
    QpProblem p = baseProblem(2, 0, 1);
    p.A << 1, 1;
    p.l << 2.0;
    p.u << 1.0;
    out.emplace_back("l > u", p);
    QpProblem q = baseProblem(2, 0, 0);
    q.lb(1) = 1.0;
    q.ub(1) = 0.0;
    out.emplace_back("lb > ub", q);
  }
  {  // A larger random problem made infeasible by one extra row.
    std::mt19937 rng(11);
    test::RandomQpSpec spec;
    spec.n = 25;
    spec.n_eq = 3;
    spec.n_in = 20;
    test::KnownQp known = test::randomKnownQp(rng, spec);
    QpProblem& p = known.problem;
    const int rows = p.numInequalities();
    p.A.conservativeResize(rows + 2, Eigen::NoChange);
    p.l.conservativeResize(rows + 2);
    p.u.conservativeResize(rows + 2);
    p.A.row(rows).setOnes();
    p.A.row(rows + 1).setConstant(-1.0);
    p.l(rows) = 50.0;  // sum x >= 50 and sum x <= 10
    p.u(rows) = kInf;
    p.l(rows + 1) = -10.0;
    p.u(rows + 1) = kInf;
    out.emplace_back("random problem plus disjoint rows", p);
  }
  return out;
}

TEST(QpBackends, InfeasibleProblemsAreReportedInfeasible) {
  for (const std::string& type : kBackends) {
    auto qp = create(type);
    for (const auto& [what, problem] : infeasibleProblems()) {
      QpResult result;
      const QpStatus status = qp->solve(problem, result);
      EXPECT_EQ(status, QpStatus::Infeasible)
          << type << ", " << what << ": got " << toString(status) << " (" << result.message << ")";
      EXPECT_FALSE(result.message.empty()) << type << ", " << what;
      EXPECT_EQ(result.x.size(), problem.numVariables()) << type << ", " << what;
    }
  }
}

// ------------------------------------------------------------- invalid input

std::vector<std::pair<std::string, QpProblem>> invalidProblems() {
  std::vector<std::pair<std::string, QpProblem>> out;
  const QpProblem good = [] {
    QpProblem p = baseProblem(3, 1, 2);
    p.A_eq << 1, 1, 1;
    p.b_eq << 1;
    p.A.setOnes();
    p.l.setConstant(-1.0);
    return p;
  }();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  QpProblem p = good;
  p.H.resize(3, 2);
  p.H.setZero();
  out.emplace_back("H not square", p);
  p = good;
  p.g.resize(4);
  p.g.setZero();
  out.emplace_back("g too long", p);
  p = good;
  p.A_eq.resize(1, 2);
  p.A_eq.setOnes();
  out.emplace_back("A_eq with the wrong columns", p);
  p = good;
  p.b_eq.resize(2);
  p.b_eq.setZero();
  out.emplace_back("b_eq too long", p);
  p = good;
  p.A.resize(3, 3);
  p.A.setOnes();
  out.emplace_back("A rows != size of l", p);
  p = good;
  p.u.resize(1);
  out.emplace_back("u too short", p);
  p = good;
  p.lb.resize(2);
  out.emplace_back("lb too short", p);
  p = good;
  p.H(1, 1) = nan;
  out.emplace_back("NaN in H", p);
  p = good;
  p.g(0) = nan;
  out.emplace_back("NaN in g", p);
  p = good;
  p.A(1, 2) = nan;
  out.emplace_back("NaN in A", p);
  p = good;
  p.A_eq(0, 0) = kInf;
  out.emplace_back("inf in A_eq", p);
  p = good;
  p.b_eq(0) = nan;
  out.emplace_back("NaN in b_eq", p);
  p = good;
  p.l(0) = nan;
  out.emplace_back("NaN in l", p);
  p = good;
  p.ub(2) = nan;
  out.emplace_back("NaN in ub", p);
  p = good;
  p.l(1) = kInf;
  out.emplace_back("l = +inf", p);
  p = good;
  p.H(0, 1) = 0.5;
  out.emplace_back("H not symmetric", p);
  p = good;
  p.H(2, 2) = -1.0;
  out.emplace_back("H indefinite", p);
  return out;
}

TEST(QpBackends, InvalidInputIsReportedNeverACrash) {
  for (const std::string& type : kBackends) {
    auto qp = create(type);
    for (const auto& [what, problem] : invalidProblems()) {
      QpResult result;
      const QpStatus status = qp->solve(problem, result);
      EXPECT_EQ(status, QpStatus::InvalidInput)
          << type << ", " << what << ": got " << toString(status) << " (" << result.message << ")";
      EXPECT_FALSE(result.message.empty()) << type << ", " << what;
      EXPECT_EQ(result.x.size(), problem.g.size()) << type << ", " << what;
    }
    // Still works afterwards.
    QpProblem p = baseProblem(2, 0, 0);
    QpResult result;
    EXPECT_EQ(qp->solve(p, result), QpStatus::Optimal) << type;
    EXPECT_NEAR(result.x(0), -0.1, 1e-7) << type;
  }
}

TEST(ActiveSetQp, SemiDefiniteHessianIsInvalidInput) {
  QpProblem p = baseProblem(3, 0, 0);
  p.H(2, 2) = 0.0;
  ActiveSetQp qp;
  QpResult result;
  EXPECT_EQ(qp.solve(p, result), QpStatus::InvalidInput);
  EXPECT_NE(result.message.find("positive definite"), std::string::npos) << result.message;
  // The interior-point backend takes it (x2 is held by a bound).
  p.lb(2) = -1.0;
  auto ipopt = create("ipopt");
  EXPECT_EQ(ipopt->solve(p, result), QpStatus::Optimal) << result.message;
  EXPECT_NEAR(result.x(2), -1.0, 1e-6);
}

// ------------------------------------------------------------- limits

TEST(ActiveSetQp, IterationLimitIsReported) {
  std::mt19937 rng(8);
  test::RandomQpSpec spec;
  spec.n = 40;
  spec.n_in = 40;
  const test::KnownQp known = test::randomKnownQp(rng, spec);
  ActiveSetQp qp;
  qp.options.max_iterations = 3;
  QpResult result;
  EXPECT_EQ(qp.solve(known.problem, result), QpStatus::IterationLimit);
  EXPECT_EQ(result.iterations, 3);
  EXPECT_EQ(result.x.size(), spec.n);
  EXPECT_TRUE(result.x.allFinite());
}

TEST(QpBackends, IterationLimitIsReportedByEveryBackend) {
  std::mt19937 rng(12);
  test::RandomQpSpec spec;
  spec.n = 60;
  spec.n_eq = 5;
  spec.n_in = 60;
  const test::KnownQp known = test::randomKnownQp(rng, spec);
  for (const std::string& type : kBackends) {
    auto qp = create(type, ConfigNode::loadString("max_iterations: 2\n"));
    QpResult result;
    EXPECT_EQ(qp->solve(known.problem, result), QpStatus::IterationLimit) << type << ": " << result.message;
    EXPECT_EQ(result.x.size(), spec.n) << type;
    EXPECT_TRUE(result.x.allFinite()) << type;
  }
}

// ------------------------------------------------------------- warm start

// Re-solving a slightly perturbed problem (as a controller does every tick)
// takes fewer iterations when hotstarted from the previous working set, and
// gives the same solution (tests/qp/active_set_hotstart_test.cpp for more).
TEST(ActiveSetQp, WarmStartReducesIterations) {
  std::mt19937 rng(21);
  std::normal_distribution<double> noise(0.0, 1e-3);
  int cold_total = 0, warm_total = 0;
  for (int trial = 0; trial < 10; ++trial) {
    test::RandomQpSpec spec;
    spec.n = 40 + 10 * trial;
    spec.n_eq = 4;
    spec.n_in = spec.n;
    spec.active_fraction = 0.6;
    const test::KnownQp known = test::randomKnownQp(rng, spec);
    QpProblem perturbed = known.problem;
    for (int j = 0; j < spec.n; ++j) perturbed.g(j) += noise(rng);
    for (int i = 0; i < spec.n_in; ++i) {
      const double shift = noise(rng);
      perturbed.l(i) += shift;
      perturbed.u(i) += shift;
    }

    ActiveSetQp warm;
    QpResult first, warm_result;
    ASSERT_EQ(warm.solve(known.problem, first), QpStatus::Optimal);
    ASSERT_EQ(warm.solve(perturbed, warm_result), QpStatus::Optimal);

    ActiveSetQp cold;
    cold.warm_start = false;
    QpResult cold_result;
    ASSERT_EQ(cold.solve(perturbed, cold_result), QpStatus::Optimal);
    EXPECT_LE((warm_result.x - cold_result.x).lpNorm<Eigen::Infinity>(), 1e-10) << trial;
    EXPECT_LE(warm_result.iterations, cold_result.iterations) << trial;
    cold_total += cold_result.iterations;
    warm_total += warm_result.iterations;
  }
  std::cout << "iterations on perturbed re-solves: cold " << cold_total << ", warm " << warm_total << "\n";
  EXPECT_LT(warm_total, cold_total);
  EXPECT_LT(warm_total, 0.9 * cold_total);
}

TEST(ActiveSetQp, WarmStartIsForgottenWhenTheSizeChanges) {
  std::mt19937 rng(4);
  ActiveSetQp qp;
  QpResult result;
  for (int n : {20, 21, 20, 35}) {
    test::RandomQpSpec spec;
    spec.n = n;
    spec.n_in = n;
    const test::KnownQp known = test::randomKnownQp(rng, spec);
    ASSERT_EQ(qp.solve(known.problem, result), QpStatus::Optimal);
    EXPECT_LE(relativeError(result.x, known.x_star), 1e-9);
  }
  // A different problem of the same size: the remembered set is wrong, the answer is not.
  test::RandomQpSpec spec;
  spec.n = 35;
  spec.n_in = 35;
  const test::KnownQp other = test::randomKnownQp(rng, spec);
  ASSERT_EQ(qp.solve(other.problem, result), QpStatus::Optimal);
  EXPECT_LE(relativeError(result.x, other.x_star), 1e-9);
}

}  // namespace
}  // namespace hierarch
