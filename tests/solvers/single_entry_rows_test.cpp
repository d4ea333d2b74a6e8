// solvers/single_entry_rows.hpp: A Z and A x with copies for the rows on one
// variable against the plain products, on random blocks mixing single-entry,
// zero and dense rows (few and many dense rows: both product paths), and
// allocation-free once reserved (the allocation counter: its own main).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <random>

#include "../../solvers/single_entry_rows.hpp"
#include "support/allocation_counter.hpp"

namespace hierarch::solvers {
namespace {

// m rows over n variables: `dense` rows random, the others one random entry
// (every 5th of them all zero).
MatrixX mixedRows(int m, int n, int dense, std::mt19937& rng) {
  std::normal_distribution<double> g(0.0, 1.0);
  MatrixX A = MatrixX::Zero(m, n);
  std::vector<int> rows(m);
  for (int i = 0; i < m; ++i) rows[i] = i;
  std::shuffle(rows.begin(), rows.end(), rng);
  for (int k = 0; k < m; ++k) {
    const int i = rows[k];
    if (k < dense) {
      for (int j = 0; j < n; ++j) A(i, j) = g(rng);
    } else if (k % 5 != 0) {
      A(i, static_cast<int>(rng() % n)) = g(rng);
    }
  }
  return A;
}

MatrixX randomMatrix(int rows, int cols, std::mt19937& rng) {
  std::normal_distribution<double> g(0.0, 1.0);
  return MatrixX::NullaryExpr(rows, cols, [&] { return g(rng); });
}

// A Z and A x by `rows` (analysed on A; outputs prefilled with 7) and by the plain products.
struct Products {
  MatrixX AZ, AZ_ref;
  VectorX Ax, Ax_ref;
};
Products products(SingleEntryRows& rows, const MatrixX& A, const MatrixX& Z, const VectorX& x) {
  Products p{MatrixX::Constant(A.rows(), Z.cols(), 7.0), A * Z, VectorX::Constant(A.rows(), 7.0), A * x};
  rows.multiply(A, Z, p.AZ);
  rows.multiply(A, x, p.Ax);
  return p;
}

TEST(SingleEntryRows, ProductsEqualThePlainOnes) {
  std::mt19937 rng(13);
  SingleEntryRows rows;
  rows.reserve(80, 70, 70);
  for (const auto& [m, n, r, dense] : std::vector<std::array<int, 4>>{
           {70, 70, 32, 0}, {70, 70, 20, 3}, {70, 70, 29, 12}, {32, 38, 20, 0}, {3, 38, 32, 3}, {38, 38, 20, 38}, {5, 5, 5, 2}}) {
    for (int trial = 0; trial < 20; ++trial) {
      const MatrixX A = mixedRows(m, n, dense, rng), Z = randomMatrix(n, r, rng);
      const VectorX x = randomMatrix(n, 1, rng);
      rows.analyse(A);
      EXPECT_EQ(rows.numRows(), m);
      EXPECT_EQ(rows.numDense(), dense);
      const auto [AZ, AZ_ref, Ax, Ax_ref] = products(rows, A, Z, x);
      EXPECT_LT((AZ - AZ_ref).cwiseAbs().maxCoeff(), 1e-13 * (1.0 + AZ_ref.cwiseAbs().maxCoeff()));
      EXPECT_LT((Ax - Ax_ref).cwiseAbs().maxCoeff(), 1e-13 * (1.0 + Ax_ref.cwiseAbs().maxCoeff()));
      for (int i = 0; i < m; ++i) {
        EXPECT_NEAR(rows.rowNorm(A, i), A.row(i).norm(), 1e-15 * (1.0 + A.row(i).norm()));
        if ((A.row(i).array() != 0.0).count() <= 1) {  // a copy: bitwise the product's row
          EXPECT_EQ((AZ.row(i) - AZ_ref.row(i)).cwiseAbs().maxCoeff(), 0.0);
          EXPECT_EQ(Ax[i], Ax_ref[i]);
        }
      }
    }
  }
}

// Rows of 2 to 4 nonzeros (friction facets, CoP bounds) among many dense
// rows: their rows of A Z are sums of their terms, equal to the product's to
// rounding; mixed with single-entry, zero and long rows, and the
// classification counted.
TEST(SingleEntryRows, ShortRowsAreSumsOfTheirTerms) {
  std::mt19937 rng(15);
  std::normal_distribution<double> g(0.0, 1.0);
  SingleEntryRows rows;
  rows.reserve(80, 82, 70);
  int many = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const int m = 8 + static_cast<int>(rng() % 60), n = 10 + static_cast<int>(rng() % 73), r = 1 + static_cast<int>(rng() % 40);
    MatrixX A = MatrixX::Zero(m, n);
    int shorts = 0, longs = 0;
    for (int i = 0; i < m; ++i) {
      const int kind = static_cast<int>(rng() % 6);  // 0 zero, 1 single, 2-4 short, 5 long
      const int entries = kind == 5 ? n : kind;
      for (int e = 0; e < entries; ++e) A(i, kind == 5 ? e : static_cast<int>(rng() % n)) = g(rng);
      const int count = static_cast<int>((A.row(i).array() != 0.0).count());
      shorts += count >= 2 && count <= 4, longs += count > 4;
    }
    const MatrixX Z = randomMatrix(n, r, rng);
    const VectorX x = randomMatrix(n, 1, rng);
    rows.analyse(A);
    EXPECT_EQ(rows.numShort(), shorts);
    EXPECT_EQ(rows.numDense(), shorts + longs);
    many += rows.numDense() > 6 && shorts > 0;
    const auto [AZ, AZ_ref, Ax, Ax_ref] = products(rows, A, Z, x);
    for (int i = 0; i < m; ++i) {
      const double scale = A.row(i).cwiseAbs().sum() * Z.cwiseAbs().maxCoeff();
      EXPECT_LE((AZ.row(i) - AZ_ref.row(i)).cwiseAbs().maxCoeff(), 4e-16 * scale) << "row " << i;
      EXPECT_LE(std::abs(Ax[i] - Ax_ref[i]), 4e-16 * A.row(i).cwiseAbs().sum() * x.cwiseAbs().maxCoeff()) << "row " << i;
    }
  }
  EXPECT_GT(many, 20);  // the short rows' own path (more than kFewRows dense rows), not the per-row products
}

// On blocks of a bigger matrix, as the solvers call it (outer strides).
TEST(SingleEntryRows, WorksOnBlocksAndDoesNotAllocate) {
  std::mt19937 rng(14);
  SingleEntryRows rows;
  rows.reserve(40, 70, 70);
  MatrixX A = MatrixX::Zero(40, 70), Z = randomMatrix(70, 70, rng), out = MatrixX::Zero(40, 70);
  VectorX x = randomMatrix(70, 1, rng), ax = VectorX::Zero(40);
  for (const int dense : {0, 4, 20, 32}) {
    A.topRows(32) = mixedRows(32, 70, dense, rng);
    for (int i = 0; i < dense / 2; ++i) A.row(i).tail(66).setZero();  // short rows among the dense ones
    test::startCountingAllocations();
    rows.analyse(A.topRows(32));
    rows.multiply(A.topRows(32), Z.rightCols(25), out.topLeftCorner(32, 25));
    rows.multiply(A.topRows(32), x, ax.head(32));
    EXPECT_EQ(test::stopCountingAllocations(), 0) << dense << " dense rows";
    const MatrixX ref = A.topRows(32) * Z.rightCols(25);
    EXPECT_LT((out.topLeftCorner(32, 25) - ref).cwiseAbs().maxCoeff(), 1e-13 * (1.0 + ref.cwiseAbs().maxCoeff()));
    const VectorX ref_x = A.topRows(32) * x;
    EXPECT_LT((ax.head(32) - ref_x).cwiseAbs().maxCoeff(), 1e-13 * (1.0 + ref_x.cwiseAbs().maxCoeff()));
  }
}

}  // namespace
}  // namespace hierarch::solvers

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
