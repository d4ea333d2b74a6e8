// solvers/hqp/level_point_check.hpp: hqp's refused-point decision against
// qpConstraintViolation(p, z) > limit on random problems (fixed seeds) with
// one- and two-sided rows, infinite sides, bounds and points near the limit,
// and the problem with equalities (delegated).
#include <gtest/gtest.h>

#include <limits>
#include <random>

#include "../../solvers/hqp/level_point_check.hpp"

namespace hierarch::solvers {
namespace {

TEST(LevelPointCheck, DecidesAsTheConstraintViolation) {
  std::mt19937 rng(41);
  std::normal_distribution<double> g(0.0, 1.0);
  std::uniform_int_distribution<int> side(0, 4);
  const double inf = std::numeric_limits<double>::infinity();
  Eigen::VectorXd az = Eigen::VectorXd::Zero(70);
  int refused = 0, accepted = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const int n = 1 + trial % 32, m = trial % 70;
    QpProblem p;
    p.resize(n, 0, m);
    const double scale = std::pow(10.0, g(rng));
    p.A = Eigen::MatrixXd::NullaryExpr(m, n, [&] { return scale * g(rng); });
    const Eigen::VectorXd z = Eigen::VectorXd::NullaryExpr(n, [&] { return g(rng); });
    const Eigen::VectorXd az0 = p.A * z;
    // Sides near A z: satisfied, violated by about the limit (scaled), or far.
    for (int i = 0; i < m; ++i) {
      const double size = 1.0 + p.A.row(i).norm() + std::abs(az0(i));
      const double offset = (trial % 4 == 0 ? 1e-4 : 1e-6) * size * std::exp(0.5 * g(rng));
      const int s = side(rng);
      p.l(i) = s == 0 ? -inf : az0(i) - (s == 1 ? -offset : offset);
      p.u(i) = s == 2 ? inf : az0(i) + (s == 3 ? -offset : offset);
      if (p.l(i) > p.u(i)) std::swap(p.l(i), p.u(i));
    }
    if (trial % 3 == 0)
      for (int j = 0; j < n; ++j) {
        p.lb(j) = z(j) - 1e-4 * std::exp(g(rng)) * (side(rng) == 0 ? -1.0 : 1.0);
        p.ub(j) = side(rng) == 0 ? inf : z(j) + 1.0;
      }
    if (trial % 7 == 0) p.lb.resize(0), p.ub.resize(0);
    for (const double limit : {1e-4, 1e-6}) {
      const bool expected = qpConstraintViolation(p, z) > limit;
      EXPECT_EQ(violatesBeyond(p, z, limit, az), expected) << trial << " " << limit;
      (expected ? refused : accepted) += 1;
    }
  }
  EXPECT_GT(refused, 100);
  EXPECT_GT(accepted, 100);
}

TEST(LevelPointCheck, ProblemsWithEqualitiesAreCheckedAsAWhole) {
  QpProblem p;
  p.resize(2, 1, 0);
  p.A_eq << 1.0, 1.0;
  p.b_eq << 1.0;
  Eigen::VectorXd az = Eigen::VectorXd::Zero(1);
  EXPECT_TRUE(violatesBeyond(p, Eigen::Vector2d(1.0, 1.0), 1e-4, az));
  EXPECT_FALSE(violatesBeyond(p, Eigen::Vector2d(0.5, 0.5), 1e-4, az));
}

}  // namespace
}  // namespace hierarch::solvers
