// The active-set QP backend does not touch the heap in solve() after
// reserve(n, n_eq, n_in), for any problem up to those sizes (cold, hot,
// refactorised, fallen back, infeasible, at the iteration limit, dense or
// profile factorisation), provided the QpResult is
// reused (tests/support/allocation_counter.cpp interposes the C allocator).
#include <gtest/gtest.h>

#include <limits>
#include <vector>

#include "hierarch/qp/active_set_qp.hpp"
#include "qp/random_qp.hpp"
#include "support/allocation_counter.hpp"


namespace hierarch {
namespace {

struct Case {
  QpProblem problem;
  QpResult result;
  QpStatus expected;
};

std::vector<Case> cases() {
  std::vector<Case> out;
  std::mt19937 rng(17);
  // Sizes up to the reserved (300, 30, 150): the largest, medium ones, a small one.
  const int sizes[][3] = {{300, 30, 150}, {120, 12, 100}, {60, 5, 60}, {8, 1, 6}, {300, 0, 0}};
  for (const auto& s : sizes) {
    test::RandomQpSpec spec;
    spec.n = s[0];
    spec.n_eq = s[1];
    spec.n_in = s[2];
    Case c{test::randomKnownQp(rng, spec).problem, QpResult(), QpStatus::Optimal};
    out.push_back(c);
  }
  // Perturbed copies (warm-started re-solves).
  for (std::size_t k = 0, count = out.size(); k < count; ++k) {
    Case c = out[k];
    c.problem.g *= 1.001;
    out.push_back(c);
  }
  // Infeasible: bounds against an equality.
  Case bad;
  bad.problem.resize(50, 1, 0);
  bad.problem.H.setIdentity();
  bad.problem.A_eq.setOnes();
  bad.problem.b_eq << 100.0;
  bad.problem.lb.setZero();
  bad.problem.ub.setOnes();
  bad.expected = QpStatus::Infeasible;
  out.push_back(bad);
  for (Case& c : out) {
    c.result.x.resize(c.problem.numVariables());
    c.result.message.reserve(256);
  }
  return out;
}

TEST(QpNoAllocation, ActiveSetSolveDoesNotAllocateAfterReserve) {
  std::vector<Case> all = cases();
  ActiveSetQp qp;
  qp.reserve(300, 30, 150);
  hierarch::test::startCountingAllocations();
  for (int round = 0; round < 2; ++round)
    for (Case& c : all) qp.solve(c.problem, c.result);
  EXPECT_EQ(hierarch::test::stopCountingAllocations(), 0);
  for (const Case& c : all) EXPECT_EQ(c.result.status, c.expected) << c.result.message;
}

TEST(QpNoAllocation, IterationLimitAndColdStartsToo) {
  std::vector<Case> all = cases();
  ActiveSetQp qp;
  qp.reserve(300, 30, 150);
  qp.warm_start = false;
  qp.options.max_iterations = 5;
  hierarch::test::startCountingAllocations();
  for (Case& c : all) qp.solve(c.problem, c.result);
  EXPECT_EQ(hierarch::test::stopCountingAllocations(), 0);
  EXPECT_EQ(all.front().result.status, QpStatus::IterationLimit);
}

// The hotstart paths: for each size, a sequence of neighbours with the same
// matrices (hot), with H and A moved (refactorised), an infeasible one (the
// hotstart falls back to the cold solve), with dense and profile (diagonal H)
// factorisations, and working sets that nearly fill the variables (the
// null-space check takes them); all after reserve().
TEST(QpNoAllocation, HotstartPathsDoNotAllocate) {
  std::mt19937 rng(23);
  std::vector<Case> sequence;
  const int sizes[][4] = {{300, 30, 150, 50}, {100, 18, 76, 50}, {40, 4, 40, 50}, {40, 0, 80, 95}};  // % active
  for (const auto& s : sizes) {
    for (bool diagonal : {false, true}) {
      test::RandomQpSpec spec;
      spec.n = s[0];
      spec.n_eq = s[1];
      spec.n_in = s[2];
      spec.diagonal_hessian = diagonal;
      spec.active_fraction = 0.01 * s[3];
      Case c{test::randomKnownQp(rng, spec).problem, QpResult(), QpStatus::Optimal};
      for (int k = 0; k < 4; ++k) {
        sequence.push_back(c);
        c.problem.g *= 1.001;
        c.problem.l.array() += 1e-3;
        c.problem.u.array() += 1e-3;
      }
      c.problem.H.diagonal() *= 1.001;
      c.problem.A *= 1.0001;
      sequence.push_back(c);
      Case bad = c;  // Bounds against the equalities: the hotstart fails, then the cold solve.
      bad.problem.lb.setConstant(-1e-3);
      bad.problem.ub.setConstant(1e-3);
      bad.problem.b_eq.setConstant(100.0);
      bad.expected = QpStatus::Infeasible;
      sequence.push_back(bad);
      sequence.push_back(c);
      sequence.push_back(c);
    }
  }
  for (Case& c : sequence) {
    c.result.x.resize(c.problem.numVariables());
    c.result.message.reserve(256);
  }
  ActiveSetQp qp;
  qp.reserve(300, 30, 150);
  hierarch::test::startCountingAllocations();
  for (Case& c : sequence) qp.solve(c.problem, c.result);
  EXPECT_EQ(hierarch::test::stopCountingAllocations(), 0);
  for (const Case& c : sequence) EXPECT_EQ(c.result.status, c.expected) << c.result.message;
  EXPECT_GE(qp.startCounts().hot, 6 * 4);
  EXPECT_GE(qp.startCounts().refactorised, 6);
  EXPECT_GE(qp.startCounts().fallbacks, 6);
  EXPECT_GE(qp.startCounts().null_space, 2);
}

// A bigger problem than reserved still solves (it reserves, once).
TEST(QpNoAllocation, BiggerThanReservedReservesLazily) {
  std::mt19937 rng(2);
  test::RandomQpSpec spec;
  spec.n = 40;
  spec.n_in = 30;
  const test::KnownQp known = test::randomKnownQp(rng, spec);
  ActiveSetQp qp;
  qp.reserve(10, 1, 5);
  QpResult result;
  ASSERT_EQ(qp.solve(known.problem, result), QpStatus::Optimal);
  EXPECT_LE((result.x - known.x_star).lpNorm<Eigen::Infinity>(), 1e-9);
  hierarch::test::startCountingAllocations();
  qp.solve(known.problem, result);
  EXPECT_EQ(hierarch::test::stopCountingAllocations(), 0);
}

// The counter itself works.
TEST(QpNoAllocation, CounterSeesAnAllocation) {
  hierarch::test::startCountingAllocations();
  Eigen::VectorXd grown = Eigen::VectorXd::Zero(100);
  EXPECT_GE(hierarch::test::stopCountingAllocations(), 1);
  EXPECT_EQ(grown.size(), 100);
}

}  // namespace
}  // namespace hierarch

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
