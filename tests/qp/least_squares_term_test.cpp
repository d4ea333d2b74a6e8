// addLeastSquaresTerm: the same H and g as the dense products 2 w A^T A and
// -2 w A^T b, written only over the columns A touches.
#include "hierarch/qp/least_squares_term.hpp"

#include <gtest/gtest.h>

#include <random>

namespace {

using hierarch::addLeastSquaresTerm;
using hierarch::ColumnSpan;

TEST(LeastSquaresTerm, EqualsTheDenseProductsAndWritesOnlyTheTouchedColumns) {
  std::mt19937 rng(7);
  std::normal_distribution<double> n01;
  for (int trial = 0; trial < 50; ++trial) {
    const int n = 5 + trial % 20, m = 1 + trial % 6;
    const int begin = static_cast<int>(rng() % n), size = 1 + static_cast<int>(rng() % (n - begin));
    Eigen::MatrixXd A = Eigen::MatrixXd::Zero(m, n);
    for (int j = begin; j < begin + size; ++j)
      for (int i = 0; i < m; ++i) A(i, j) = n01(rng);
    A.col(begin).setConstant(1.0);  // the span's ends are non-zero
    A.col(begin + size - 1).setConstant(-2.0);
    const Eigen::VectorXd b = Eigen::VectorXd::NullaryExpr(m, [&] { return n01(rng); });
    const double w = 0.1 + trial;
    Eigen::MatrixXd H = Eigen::MatrixXd::Constant(n, n, 3.0);
    Eigen::VectorXd g = Eigen::VectorXd::Constant(n, -1.0);
    const Eigen::MatrixXd H_dense = H + 2.0 * w * A.transpose() * A;
    const Eigen::VectorXd g_dense = g - 2.0 * w * A.transpose() * b;
    const ColumnSpan span = addLeastSquaresTerm(H, g, A, b, w);
    EXPECT_EQ(span.begin, begin) << "trial " << trial;
    EXPECT_EQ(span.size, size) << "trial " << trial;
    EXPECT_LE((H - H_dense).cwiseAbs().maxCoeff(), 1e-12 * (1.0 + H_dense.cwiseAbs().maxCoeff())) << "trial " << trial;
    EXPECT_LE((g - g_dense).cwiseAbs().maxCoeff(), 1e-12 * (1.0 + g_dense.cwiseAbs().maxCoeff())) << "trial " << trial;
    // Outside the span H and g are as they were, bit for bit.
    for (int j = 0; j < n; ++j) {
      const bool in_j = j >= begin && j < begin + size;
      if (!in_j) {
        EXPECT_EQ(g(j), -1.0);
      }
      for (int i = 0; i < n; ++i) {
        if (!in_j || i < begin || i >= begin + size) {
          EXPECT_EQ(H(i, j), 3.0);
        }
      }
    }
  }
}

TEST(LeastSquaresTerm, AZeroMatrixOrWeightAddsNothing) {
  Eigen::MatrixXd H = Eigen::MatrixXd::Identity(4, 4);
  Eigen::VectorXd g = Eigen::VectorXd::Ones(4);
  const Eigen::MatrixXd zero = Eigen::MatrixXd::Zero(2, 4);
  EXPECT_EQ(addLeastSquaresTerm(H, g, zero, Eigen::VectorXd::Ones(2), 5.0).size, 0);
  const Eigen::MatrixXd A = Eigen::MatrixXd::Ones(2, 4);
  EXPECT_EQ(addLeastSquaresTerm(H, g, A, Eigen::VectorXd::Ones(2), 0.0).size, 0);
  EXPECT_EQ(H, Eigen::MatrixXd::Identity(4, 4));
  EXPECT_EQ(g, Eigen::VectorXd::Ones(4));
}

}  // namespace
