// solvers/selection_least_squares.hpp: tsid's posture shortcut against the
// QR shortcut (full_rank_least_squares.hpp) and a complete orthogonal
// decomposition, to 1e-10 relative, on selections of the rows of random
// orthonormal bases (fixed seeds, rows in random order, as tsid's stages see
// them on blocks of bigger matrices); refused when the rows are not such a
// selection or the normal equations would be ill-conditioned;
// allocation-free once reserved (the allocation counter: its own main).
#include <gtest/gtest.h>

#include <Eigen/QR>
#include <algorithm>
#include <array>
#include <cstdio>
#include <numeric>
#include <random>

#include "../../solvers/full_rank_least_squares.hpp"
#include "../../solvers/selection_least_squares.hpp"
#include "support/allocation_counter.hpp"

namespace hierarch::solvers {
namespace {

MatrixX randomMatrix(int rows, int cols, std::mt19937& rng) {
  std::normal_distribution<double> g(0.0, 1.0);
  return MatrixX::NullaryExpr(rows, cols, [&] { return g(rng); });
}

MatrixX orthonormalColumns(int n, int r, std::mt19937& rng) {
  return randomMatrix(n, r, rng).householderQr().householderQ() * MatrixX::Identity(n, r);
}

// m rows d e_{j_i}^T over n coordinates, the j_i distinct, in random order.
MatrixX selectionRows(int m, int n, double d, std::mt19937& rng) {
  std::vector<int> columns(n);
  std::iota(columns.begin(), columns.end(), 0);
  std::shuffle(columns.begin(), columns.end(), rng);
  MatrixX A = MatrixX::Zero(m, n);
  for (int i = 0; i < m; ++i) A(i, columns[i]) = d;
  return A;
}

struct Case {
  SingleEntryRows rows;
  SelectionLeastSquares selection;
  MatrixX B;
  VectorX c, u;
  explicit Case(int n) {
    rows.reserve(n, n, n);
    selection.reserve(n, n);
    B = MatrixX::Zero(n, n);
    c = VectorX::Zero(n);
    u = VectorX::Zero(n);
  }
  // The stage as tsid forms it: B = A Z, c given.
  bool solve(const MatrixX& A, const MatrixX& Z, const VectorX& c0, double tol) {
    const int m = static_cast<int>(A.rows()), r = static_cast<int>(Z.cols());
    rows.analyse(A);
    rows.multiply(A, Z, B.topLeftCorner(m, r));
    c.head(m) = c0;
    return selection.solve(rows, Z, B.topLeftCorner(m, r), c.head(m), tol, u.head(r));
  }
};

TEST(SelectionLeastSquares, EqualsTheQrAndACompleteOrthogonalDecomposition) {
  std::mt19937 rng(31);
  Case k(40);
  MatrixX inverse = MatrixX::Zero(40, 40);
  VectorX work = VectorX::Zero(81);
  double worst = 0.0;
  int solved = 0, cases = 0;
  for (const auto& [n, m, r] : std::vector<std::array<int, 3>>{{38, 32, 20}, {38, 32, 29}, {38, 38, 20}, {20, 18, 12}, {8, 7, 2}}) {
    for (int trial = 0; trial < 30; ++trial) {
      const double d = trial % 3 == 0 ? 1.0 : std::exp(std::normal_distribution<double>(0.0, 2.0)(rng));
      const MatrixX Z = orthonormalColumns(n, r, rng), A = selectionRows(m, n, d, rng);
      const VectorX c0 = randomMatrix(m, 1, rng);
      ++cases;
      if (!k.solve(A, Z, c0, 1e-9)) continue;  // an ill-conditioned draw: refused (below)
      ++solved;
      const MatrixX B0 = A * Z;
      MatrixX B = B0;
      VectorX c = c0;
      ASSERT_TRUE(solveFullRankLeastSquares(B.block(0, 0, m, r), c, 1e-9, inverse, work));
      const VectorX reference = B0.completeOrthogonalDecomposition().solve(c0);
      const double size = 1.0 + reference.cwiseAbs().maxCoeff();
      EXPECT_LT((k.u.head(r) - c.head(r)).cwiseAbs().maxCoeff(), 1e-10 * size) << n << " " << m << " " << r;
      EXPECT_LT((k.u.head(r) - reference).cwiseAbs().maxCoeff(), 1e-10 * size) << n << " " << m << " " << r;
      worst = std::max(worst, (k.u.head(r) - c.head(r)).cwiseAbs().maxCoeff() / size);
    }
  }
  EXPECT_GE(solved, cases * 8 / 10);
  char text[32];
  std::snprintf(text, sizeof text, "%.2e", worst);
  RecordProperty("worst_relative_difference", text);
  RecordProperty("solved", std::to_string(solved) + " of " + std::to_string(cases));
}

TEST(SelectionLeastSquares, RefusesWhatIsNotAWellConditionedSelection) {
  std::mt19937 rng(32);
  Case k(40);
  const int n = 38, m = 32, r = 20;
  const MatrixX Z = orthonormalColumns(n, r, rng);
  const VectorX c0 = randomMatrix(m, 1, rng);
  MatrixX A = selectionRows(m, n, 2.0, rng);
  ASSERT_TRUE(k.solve(A, Z, c0, 1e-9));
  MatrixX unequal = A;  // one row scaled differently
  for (int j = 0; j < n; ++j) unequal(5, j) *= 1.5;
  EXPECT_FALSE(k.solve(unequal, Z, c0, 1e-9));
  MatrixX dense = A;  // one row on two variables
  dense.row(3).setConstant(0.1);
  EXPECT_FALSE(k.solve(dense, Z, c0, 1e-9));
  MatrixX repeated = A;  // two rows on the same variable
  repeated.row(7) = A.row(8);
  EXPECT_FALSE(k.solve(repeated, Z, c0, 1e-9));
  MatrixX zero = A;
  zero.row(0).setZero();
  EXPECT_FALSE(k.solve(zero, Z, c0, 1e-9));
  // Too many coordinates left out for the directions (k >= r), and too few rows.
  EXPECT_FALSE(k.solve(selectionRows(18, n, 2.0, rng), Z, c0.head(18), 1e-9));
  EXPECT_FALSE(k.solve(selectionRows(r - 1, n, 2.0, rng), Z, c0.head(r - 1), 1e-9));
  // A direction almost entirely on the coordinates left out: I - U U^T nearly
  // singular (rank deficient B, or only ill-conditioned).
  for (const double leak : {0.0, 1e-3, 1e-2}) {
    std::vector<int> rest;
    for (int j = 0; j < n; ++j)
      if (A.col(j).isZero()) rest.push_back(j);
    MatrixX Zs = randomMatrix(n, r, rng);
    Zs.col(0) *= leak;
    for (const int j : rest) Zs(j, 0) = 1.0;
    const MatrixX Q = Zs.householderQr().householderQ() * MatrixX::Identity(n, r);
    EXPECT_FALSE(k.solve(A, Q, c0, 1e-9)) << leak;
  }
}

TEST(SelectionLeastSquares, DoesNotAllocate) {
  std::mt19937 rng(33);
  Case k(40);
  // Blocks of bigger matrices, as in tsid: the rightmost 20 columns of a basis.
  const MatrixX Z = orthonormalColumns(38, 38, rng);
  MatrixX A = MatrixX::Zero(40, 40);
  A.topLeftCorner(32, 38) = selectionRows(32, 38, 1.0, rng);
  k.rows.analyse(A.topLeftCorner(32, 38));
  k.rows.multiply(A.topLeftCorner(32, 38), Z.rightCols(20), k.B.topLeftCorner(32, 20));
  k.c.head(32) = randomMatrix(32, 1, rng);
  test::startCountingAllocations();
  const bool solved = k.selection.solve(k.rows, Z.rightCols(20), k.B.topLeftCorner(32, 20), k.c.head(32), 1e-9, k.u.head(20));
  EXPECT_EQ(test::stopCountingAllocations(), 0);
  EXPECT_TRUE(solved);
}

}  // namespace
}  // namespace hierarch::solvers

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
