// Accuracy of the active-set backend on ill-conditioned Hessians: the rows of
// the working set must hold at the returned x to 1e-10, scaled as the
// backends scale violations (|a^T x - b| / max(1, |a| + |b|)), for cond(H)
// 1e6 and 1e8, cold and hotstarted. Without the final refinement on the
// working set they drifted to ~1e-9 (1e6) and ~1e-7 (1e8) while the solve
// reported Optimal.
#include <gtest/gtest.h>

#include <Eigen/QR>
#include <cmath>
#include <random>
#include <vector>

#include "hierarch/qp/active_set_qp.hpp"
#include "qp/random_qp.hpp"

namespace hierarch {
namespace {

// The scaled residual of constraint `id` (ActiveSetQp's identifiers) at x.
double scaledResidual(const QpProblem& p, int id, const Eigen::VectorXd& x) {
  const int n_eq = p.numEqualities(), n_in = p.numInequalities();
  double ax, b, norm;
  if (id < n_eq) {
    ax = p.A_eq.row(id).dot(x);
    b = p.b_eq(id);
    norm = p.A_eq.row(id).norm();
  } else if (id < n_eq + 2 * n_in) {
    const int i = (id - n_eq) / 2;
    ax = p.A.row(i).dot(x);
    b = (id - n_eq) % 2 == 0 ? p.l(i) : p.u(i);
    norm = p.A.row(i).norm();
  } else {
    const int j = (id - n_eq - 2 * n_in) / 2;
    ax = x(j);
    b = (id - n_eq - 2 * n_in) % 2 == 0 ? p.lb(j) : p.ub(j);
    norm = 1.0;
  }
  return std::abs(ax - b) / std::max(1.0, norm + std::abs(b));
}

// A random known QP whose H is replaced by V diag(1 .. 1/cond) V^T (V random
// orthogonal), scaled to a largest eigenvalue `scale`; g is moved so that x*
// stays the solution.
test::KnownQp illConditionedQp(std::mt19937& rng, double cond, double scale) {
  test::RandomQpSpec spec;
  spec.n = 40;
  spec.n_eq = 4;
  spec.n_in = 40;
  spec.active_fraction = 0.5;
  test::KnownQp known = test::randomKnownQp(rng, spec);
  std::normal_distribution<double> normal(0.0, 1.0);
  Eigen::MatrixXd B(spec.n, spec.n);
  for (int j = 0; j < spec.n; ++j)
    for (int i = 0; i < spec.n; ++i) B(i, j) = normal(rng);
  const Eigen::MatrixXd V = Eigen::HouseholderQR<Eigen::MatrixXd>(B).householderQ();
  Eigen::VectorXd eigenvalues(spec.n);
  for (int j = 0; j < spec.n; ++j) eigenvalues(j) = scale * std::pow(cond, -static_cast<double>(j) / (spec.n - 1));
  Eigen::MatrixXd H = V * eigenvalues.asDiagonal() * V.transpose();
  H = 0.5 * (H + H.transpose()).eval();
  QpProblem& p = known.problem;
  p.g += p.H * known.x_star - H * known.x_star;
  p.H = H;
  return known;
}

double worstActiveResidual(const ActiveSetQp& qp, const QpProblem& p, const Eigen::VectorXd& x) {
  double worst = 0.0;
  for (int id : qp.activeSet()) worst = std::max(worst, scaledResidual(p, id, x));
  return worst;
}

void checkActiveRows(double cond) {
  std::mt19937 rng(static_cast<unsigned>(std::log10(cond)));
  double worst_cold = 0.0, worst_hot = 0.0;
  for (int trial = 0; trial < 10; ++trial) {
    test::KnownQp known = illConditionedQp(rng, cond, trial % 2 == 0 ? 1.0 : 1e3);
    ActiveSetQp qp;
    QpResult result;
    ASSERT_EQ(qp.solve(known.problem, result), QpStatus::Optimal) << result.message;
    worst_cold = std::max(worst_cold, worstActiveResidual(qp, known.problem, result.x));
    EXPECT_LE(qpConstraintViolation(known.problem, result.x), 1e-9) << trial;
    QpProblem next = known.problem;  // A neighbour, hotstarted.
    next.g += 1e-3 * Eigen::VectorXd::Random(next.numVariables());
    ASSERT_EQ(qp.solve(next, result), QpStatus::Optimal) << result.message;
    EXPECT_EQ(qp.startCounts().hot, 1);
    worst_hot = std::max(worst_hot, worstActiveResidual(qp, next, result.x));
    EXPECT_LE(qpConstraintViolation(next, result.x), 1e-9) << trial;
  }
  EXPECT_LE(worst_cold, 1e-10) << "cond(H) " << cond;
  EXPECT_LE(worst_hot, 1e-10) << "cond(H) " << cond;
  std::cout << "cond(H) " << cond << ": worst scaled residual of the active rows, cold " << worst_cold
            << ", hot " << worst_hot << "\n";
}

TEST(ActiveSetQpAccuracy, ActiveRowsHoldAtCondition1e6) { checkActiveRows(1e6); }
TEST(ActiveSetQpAccuracy, ActiveRowsHoldAtCondition1e8) { checkActiveRows(1e8); }

}  // namespace
}  // namespace hierarch
