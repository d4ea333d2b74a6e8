// solvers/full_rank_least_squares.hpp: tsid's last-stage shortcut against the
// general path (row-pivoted LQ, least squares over the dependent rows,
// rotated coordinates) and a complete orthogonal decomposition, on random
// tall blocks (fixed seeds); refused when the rank is not certainly full.
#include <gtest/gtest.h>

#include <Eigen/QR>
#include <array>
#include <random>

#include "../../solvers/full_rank_least_squares.hpp"
#include "../../solvers/row_space_elimination.hpp"

namespace hierarch::solvers {
namespace {

MatrixX randomMatrix(int rows, int cols, std::mt19937& rng) {
  std::normal_distribution<double> g(0.0, 1.0);
  return MatrixX::NullaryExpr(rows, cols, [&] { return g(rng); });
}

// u of the general path (tsid's step() without the shortcut).
VectorX generalPath(const MatrixX& B0, const VectorX& c0, double tol) {
  const int m = static_cast<int>(B0.rows()), r = static_cast<int>(B0.cols());
  MatrixX B = B0;
  std::vector<int> order(m);
  RowSpaceReflectors q;
  q.reserve(r, std::min(m, r));
  VectorX work = VectorX::Zero(std::max(m, r) + 1 + m);
  const int rank = factorRowSpace(B.block(0, 0, m, r), tol, order, q, work);
  VectorX c(m);
  for (int i = 0; i < m; ++i) c[i] = c0[order[i]];
  solveInEliminatedRowSpace(B.block(0, 0, m, rank), c, rank, work);
  VectorX u = VectorX::Zero(r);
  u.head(rank) = c.head(rank);
  rotateCoordinates(q, u);
  return u;
}

TEST(FullRankLeastSquares, EqualsTheGeneralPath) {
  std::mt19937 rng(21);
  MatrixX inverse = MatrixX::Zero(40, 40);
  VectorX work = VectorX::Zero(81);
  double worst = 0.0;
  for (const auto& [m, r] : std::vector<std::array<int, 2>>{{32, 20}, {32, 29}, {20, 20}, {38, 5}, {7, 1}}) {
    for (int trial = 0; trial < 30; ++trial) {
      // Rows of an orthonormal basis as tsid's posture sees them, or plain random rows.
      MatrixX B0 = randomMatrix(m, r, rng);
      if (trial % 2 == 0) {
        const MatrixX Q = randomMatrix(m + 6, r, rng).householderQr().householderQ() * MatrixX::Identity(m + 6, r);
        B0 = Q.topRows(m);
      }
      const VectorX c0 = randomMatrix(m, 1, rng);
      MatrixX B = B0;
      VectorX c = c0;
      ASSERT_TRUE(solveFullRankLeastSquares(B.block(0, 0, m, r), c, 1e-9, inverse, work)) << m << " x " << r;
      const VectorX general = generalPath(B0, c0, 1e-9);
      const VectorX reference = B0.completeOrthogonalDecomposition().solve(c0);
      const double size = 1.0 + reference.cwiseAbs().maxCoeff();
      EXPECT_LT((c.head(r) - general).cwiseAbs().maxCoeff(), 1e-10 * size);
      EXPECT_LT((c.head(r) - reference).cwiseAbs().maxCoeff(), 1e-10 * size);
      worst = std::max(worst, (c.head(r) - general).cwiseAbs().maxCoeff() / size);
    }
  }
  RecordProperty("worst_relative_difference", std::to_string(worst));
}

TEST(FullRankLeastSquares, RefusesWhatIsNotCertainlyFullRank) {
  std::mt19937 rng(22);
  MatrixX inverse = MatrixX::Zero(40, 40);
  VectorX work = VectorX::Zero(81);
  const int m = 32, r = 20;
  for (int trial = 0; trial < 10; ++trial) {
    MatrixX B = randomMatrix(m, r - 1, rng) * randomMatrix(r - 1, r, rng);  // rank r - 1
    VectorX c = randomMatrix(m, 1, rng);
    EXPECT_FALSE(solveFullRankLeastSquares(B.block(0, 0, m, r), c, 1e-9, inverse, work));
  }
  // A column tiny against the threshold, a zero column, too few rows.
  MatrixX B = randomMatrix(m, r, rng);
  B.col(3) *= 1e-9;
  VectorX c = randomMatrix(m, 1, rng);
  EXPECT_FALSE(solveFullRankLeastSquares(B.block(0, 0, m, r), c, 1e-9, inverse, work));
  B = randomMatrix(m, r, rng);
  B.col(7).setZero();
  EXPECT_FALSE(solveFullRankLeastSquares(B.block(0, 0, m, r), c, 1e-9, inverse, work));
  B = randomMatrix(m, r, rng);
  EXPECT_FALSE(solveFullRankLeastSquares(B.block(0, 0, 10, r), c.head(10), 1e-9, inverse, work));
}

}  // namespace
}  // namespace hierarch::solvers
