// GHC's filtered regularisation (solvers/ghc/filtered_regularization.hpp)
// against the formula built densely: H - w A^T (A A^T + s^2 I)^-1 A, for
// random rows, for coordinate-selecting rows (the diagonal fast path), for
// rows scaled by sqrt(e) of a fading task, and the profile it gives along
// the singular directions of A (w s^2 / (sigma^2 + s^2) plus sigma^2 from
// the objective, w on the unseen directions).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <random>

#include "../../solvers/ghc/filtered_regularization.hpp"

namespace hierarch::ghc {
namespace {

Eigen::MatrixXd denseFiltered(const Eigen::MatrixXd& H, const Eigen::MatrixXd& A, double w, double s) {
  const Eigen::MatrixXd G = A * A.transpose() + s * s * Eigen::MatrixXd::Identity(A.rows(), A.rows());
  return H - w * A.transpose() * G.ldlt().solve(A);
}

Eigen::MatrixXd filtered(const Eigen::MatrixXd& H, const std::vector<Eigen::MatrixXd>& tasks,
                         const std::vector<double>& e, double w, double s) {
  FilteredRegularization f;
  int rows = 0;
  for (const auto& t : tasks) rows += static_cast<int>(t.rows());
  f.configure(static_cast<int>(H.rows()), rows);
  f.clear();
  for (std::size_t k = 0; k < tasks.size(); ++k) f.add(tasks[k], e[k]);
  Eigen::MatrixXd out = H;
  f.subtractSeen(out, w, s);
  return out;
}

TEST(GhcFilteredRegularization, EqualsTheDenseFormula) {
  std::mt19937 gen(3);
  std::normal_distribution<double> n;
  const int nv = 9;
  for (int trial = 0; trial < 20; ++trial) {
    Eigen::MatrixXd A1(3, nv), A2(2, nv);
    for (int i = 0; i < A1.size(); ++i) A1.data()[i] = n(gen);
    for (int i = 0; i < A2.size(); ++i) A2.data()[i] = n(gen);
    const Eigen::MatrixXd H = Eigen::MatrixXd::Identity(nv, nv);
    const double e2 = 0.3;
    Eigen::MatrixXd A(5, nv);
    A << A1, std::sqrt(e2) * A2;
    const Eigen::MatrixXd got = filtered(H, {A1, A2}, {1.0, e2}, 0.02, 0.1);
    EXPECT_LT((got - denseFiltered(H, A, 0.02, 0.1)).cwiseAbs().maxCoeff(), 1e-13) << "trial " << trial;
  }
}

TEST(GhcFilteredRegularization, CoordinateRowsTakeTheDiagonalPathWithTheSameResult) {
  const int nv = 8;
  Eigen::MatrixXd S = Eigen::MatrixXd::Zero(5, nv);  // a posture over coordinates 3..7, one scaled
  for (int i = 0; i < 5; ++i) S(i, 3 + i) = i == 2 ? 0.5 : 1.0;
  Eigen::MatrixXd H = Eigen::MatrixXd::Identity(nv, nv);
  H(0, 1) = H(1, 0) = 0.25;
  const Eigen::MatrixXd got = filtered(H, {S}, {0.64}, 0.02, 0.1);
  EXPECT_LT((got - denseFiltered(H, 0.8 * S, 0.02, 0.1)).cwiseAbs().maxCoeff(), 1e-15);
  // Two non-zeros in one row, or two rows on one column: the general path, same formula.
  Eigen::MatrixXd T = S;
  T(1, 3) = 0.2;
  EXPECT_LT((filtered(H, {T}, {1.0}, 0.02, 0.1) - denseFiltered(H, T, 0.02, 0.1)).cwiseAbs().maxCoeff(), 1e-13);
  Eigen::MatrixXd U = S;
  U.row(1) = S.row(0);
  EXPECT_LT((filtered(H, {U}, {1.0}, 0.02, 0.1) - denseFiltered(H, U, 0.02, 0.1)).cwiseAbs().maxCoeff(), 1e-13);
}

TEST(GhcFilteredRegularization, ProfileAlongTheSingularDirections) {
  // The Hessian block of the solver: A^T A + w I, then filtered.
  const int nv = 6;
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(2, nv);
  A(0, 0) = 2.0;   // sigma = 2: seen, far from singular
  A(1, 1) = 0.01;  // sigma = s: half the regularisation
  const double w = 0.01, s = 0.01;
  const Eigen::MatrixXd H = A.transpose() * A + w * Eigen::MatrixXd::Identity(nv, nv);
  const Eigen::MatrixXd got = filtered(H, {A}, {1.0}, w, s);
  EXPECT_NEAR(got(0, 0), 4.0 + w * s * s / (4.0 + s * s), 1e-15);
  EXPECT_NEAR(got(1, 1), 1e-4 + w * 0.5, 1e-15);
  for (int j = 2; j < nv; ++j) EXPECT_DOUBLE_EQ(got(j, j), w);  // unseen: the paper's w
}

}  // namespace
}  // namespace hierarch::ghc
