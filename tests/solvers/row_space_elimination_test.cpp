// The row-space elimination pieces (solvers/row_space_elimination.hpp) and
// hqp's torque-eliminated null space (solvers/hqp/torque_eliminated_null_space.hpp)
// against dense references on random matrices (fixed seeds).
#include <gtest/gtest.h>

#include <Eigen/QR>
#include <Eigen/SVD>
#include <random>

#include "../../solvers/hqp/torque_eliminated_null_space.hpp"
#include "../../solvers/row_space_elimination.hpp"

namespace hierarch::solvers {
namespace {

MatrixX randomMatrix(int rows, int cols, std::mt19937& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  MatrixX A(rows, cols);
  for (int j = 0; j < cols; ++j)
    for (int i = 0; i < rows; ++i) A(i, j) = n(rng);
  return A;
}

// m rows of rank `rank` over r columns.
MatrixX rankDeficient(int m, int r, int rank, std::mt19937& rng) {
  return randomMatrix(m, rank, rng) * randomMatrix(rank, r, rng);
}

TEST(RowSpaceElimination, KeptReflectionsRotateZAsTheImmediateOnes) {
  std::mt19937 rng(5);
  for (const auto& [m, r, rank] : std::vector<std::array<int, 3>>{{3, 20, 3}, {32, 20, 20}, {12, 30, 7}, {6, 38, 6}}) {
    const MatrixX B0 = rankDeficient(m, r, rank, rng), Z0 = randomMatrix(40, r, rng);
    MatrixX B1 = B0, Z1 = Z0, B2 = B0, Z2 = Z0;
    std::vector<int> order1(m), order2(m);
    VectorX work = VectorX::Zero(std::max(m, 40) + 1 + m);
    const int k1 = eliminateRowSpace(B1.block(0, 0, m, r), Z1.block(0, 0, 40, r), 1e-9, order1, work);
    RowSpaceReflectors q;
    q.reserve(r, std::min(m, r));
    const int k2 = factorRowSpace(B2.block(0, 0, m, r), 1e-9, order2, q, work);
    applyReflectorsOnTheRight(q, Z2.block(0, 0, 40, r), work);
    EXPECT_EQ(k1, rank);
    EXPECT_EQ(k2, k1);
    EXPECT_EQ(order1, order2);
    EXPECT_EQ((B1 - B2).cwiseAbs().maxCoeff(), 0.0);
    EXPECT_LT((Z1 - Z2).cwiseAbs().maxCoeff(), 1e-13);
    // Q u given on the rotated directions: Z0 (Q u) = (Z0 Q) u.
    const VectorX u = randomMatrix(r, 1, rng);
    VectorX qu = u;
    rotateCoordinates(q, qu);
    EXPECT_LT((Z0 * qu - Z1 * u).cwiseAbs().maxCoeff(), 1e-12);
    // The rows in pivot order are [L 0] in the rotated directions.
    MatrixX P = MatrixX::Zero(m, m);
    for (int i = 0; i < m; ++i) P(i, order1[i]) = 1.0;
    MatrixX Q = MatrixX::Identity(r, r);
    applyReflectorsOnTheRight(q, Q.block(0, 0, r, r), work);
    EXPECT_LT((P * B0 * Q - B1).cwiseAbs().maxCoeff(), 1e-12);
  }
}

// Least squares over dependent rows (rank < m) equals the minimum-norm least
// squares of a complete orthogonal decomposition.
TEST(RowSpaceElimination, LeastSquaresOverDependentRowsIsExact) {
  std::mt19937 rng(6);
  for (const auto& [m, r, rank] : std::vector<std::array<int, 3>>{{32, 20, 20}, {32, 29, 29}, {10, 30, 4}, {5, 5, 5}}) {
    const MatrixX B0 = rankDeficient(m, r, rank, rng);
    const VectorX c0 = randomMatrix(m, 1, rng);
    MatrixX B = B0, Z = MatrixX::Identity(r, r);
    std::vector<int> order(m);
    VectorX work = VectorX::Zero(std::max(m, r) + 1 + m);
    ASSERT_EQ(eliminateRowSpace(B.block(0, 0, m, r), Z.block(0, 0, r, r), 1e-9, order, work), rank);
    VectorX c(m);
    for (int i = 0; i < m; ++i) c[i] = c0[order[i]];
    solveInEliminatedRowSpace(B.block(0, 0, m, rank), c, rank, work);
    const VectorX x = Z.leftCols(rank) * c.head(rank);
    const VectorX reference = B0.completeOrthogonalDecomposition().solve(c0);
    EXPECT_LT((x - reference).cwiseAbs().maxCoeff(), 1e-10 * (1.0 + reference.cwiseAbs().maxCoeff()))
        << m << " x " << r << ", rank " << rank;
  }
}

// Rows shaped like the equation of motion over x = [qdd | tau | w] (the
// actuated rows have -I on tau; the floating-base rows none) and contact rows
// over qdd; optionally rows with several torques (a torque limit as an equality).
struct EomRows {
  MatrixX C;
  VectorX d;
};

EomRows eomRows(int nv, int na, int nw, int contacts, std::mt19937& rng) {
  const int nx = nv + na + nw, off = nv - na;
  EomRows e;
  e.C = MatrixX::Zero(nv + contacts, nx);
  const MatrixX M = randomMatrix(nv, nv, rng);
  e.C.topLeftCorner(nv, nv) = M * M.transpose() + MatrixX::Identity(nv, nv);
  e.C.block(off, nv, na, na) = -MatrixX::Identity(na, na);
  e.C.block(0, nv + na, nv, nw) = -randomMatrix(nv, nw, rng);
  if (contacts > 0) {
    e.C.block(nv, 0, contacts, nv) = randomMatrix(contacts, nv, rng);
    e.C.block(nv + contacts - 1, 0, 1, nv) = e.C.block(nv, 0, 1, nv);  // a dependent contact row
  }
  e.d = randomMatrix(nv + contacts, 1, rng);
  if (contacts > 0) e.d[nv + contacts - 1] = e.d[nv];
  return e;
}

TEST(TorqueEliminatedNullSpace, GivesTheMinimumNormSolutionAndAnOrthonormalNullSpaceBasis) {
  std::mt19937 rng(7);
  struct Size {
    int nv, na, nw, contacts;
  };
  for (const Size s : {Size{38, 32, 12, 12}, Size{38, 32, 0, 0}, Size{7, 7, 0, 0}, Size{12, 6, 6, 4}}) {
    const EomRows e = eomRows(s.nv, s.na, s.nw, s.contacts, rng);
    const int nx = s.nv + s.na + s.nw, rows = static_cast<int>(e.C.rows());
    TorqueEliminatedNullSpace t;
    t.reserve(s.nv, s.na, s.nw, rows);
    MatrixX Z = MatrixX::Identity(nx, nx);
    VectorX x = VectorX::Zero(nx);
    const double tol = 1e-9 * e.C.cwiseAbs().maxCoeff();
    const int rank = t.eliminate(e.C, e.d, tol, Z, x);
    const Eigen::JacobiSVD<MatrixX> svd(e.C, Eigen::ComputeFullU | Eigen::ComputeFullV);
    const int reference_rank = static_cast<int>((svd.singularValues().array() > tol).count());
    ASSERT_EQ(rank, reference_rank);
    const auto N = Z.rightCols(nx - rank);
    EXPECT_LT((N.transpose() * N - MatrixX::Identity(nx - rank, nx - rank)).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_LT((e.C * N).cwiseAbs().maxCoeff(), 1e-10 * e.C.cwiseAbs().maxCoeff());
    const VectorX reference = e.C.completeOrthogonalDecomposition().solve(e.d);
    EXPECT_LT((x - reference).cwiseAbs().maxCoeff(), 1e-10 * (1.0 + reference.cwiseAbs().maxCoeff()));
  }
}

TEST(TorqueEliminatedNullSpace, DeclinesRowsThatDefineNoTorqueAlone) {
  std::mt19937 rng(8);
  EomRows e = eomRows(12, 6, 6, 0, rng);
  e.C.block(0, 12, 12, 6) = randomMatrix(12, 6, rng);  // every row mixes every torque
  TorqueEliminatedNullSpace t;
  t.reserve(12, 6, 6, 12);
  MatrixX Z = MatrixX::Identity(24, 24);
  VectorX x = VectorX::Zero(24);
  EXPECT_EQ(t.eliminate(e.C, e.d, 1e-9, Z, x), -1);
}

}  // namespace
}  // namespace hierarch::solvers
