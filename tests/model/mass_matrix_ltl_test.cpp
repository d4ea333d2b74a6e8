// The sparse LTL factorisation of M against Eigen's dense LLT, and the
// upper-triangle CRBA that feeds it against the full one, on every model.
#include "model/every_model_fixture.hpp"

namespace hierarch {
namespace {

using test::EveryModel;

TEST_P(EveryModel, UpperTriangleCrbaMatchesTheFullOne) {
  Data data(model_);
  for (int s = 0; s < 10; ++s) {
    const VectorX q = randomQ();
    const MatrixX full = crba(model_, data, q);
    EXPECT_EQ((full - full.transpose()).cwiseAbs().maxCoeff(), 0.0);
    data.M.setConstant(7.0);  // the strict lower triangle must stay as it is
    crbaUpperTriangle(model_, data, q);
    const MatrixX upper = data.M;
    for (int c = 0; c < model_.nv; ++c)
      for (int r = 0; r < model_.nv; ++r) {
        if (r <= c)
          ASSERT_EQ(upper(r, c), full(r, c)) << r << ", " << c;
        else
          ASSERT_EQ(upper(r, c), 7.0) << r << ", " << c;
      }
  }
}

TEST_P(EveryModel, LtlFactorIsExactAndSolvesLikeDenseLlt) {
  Data data(model_);
  for (int s = 0; s < 10; ++s) {
    const VectorX q = randomQ();
    crbaUpperTriangle(model_, data, q);
    const MatrixX m = data.M.selfadjointView<Eigen::Upper>();
    ASSERT_TRUE(factorizeMassMatrixLtl(data));
    const MatrixX lt = data.M_ltl.triangularView<Eigen::Upper>();
    const double scale = m.cwiseAbs().maxCoeff();
    EXPECT_LT((lt * lt.transpose() - m).cwiseAbs().maxCoeff(), 1e-12 * scale);
    // L has no fill-in: L(k, i) is zero unless i supports k.
    for (int k = 0; k < model_.nv; ++k) {
      std::vector<bool> support(model_.nv, false);
      for (int i = k; i >= 0; i = data.parent_dof[i]) support[i] = true;
      for (int i = 0; i < k; ++i)
        if (!support[i]) {
          EXPECT_EQ(m(i, k), 0.0) << i << ", " << k;
        }
    }
    const VectorX b = randomVector(model_.nv, 5.0);
    VectorX x = b;
    solveMassMatrixLtl(data, x);
    const VectorX x_llt = m.llt().solve(b);
    EXPECT_LT((x - x_llt).cwiseAbs().maxCoeff(), 1e-10 * (1 + x_llt.cwiseAbs().maxCoeff()));
    EXPECT_LT((m * x - b).cwiseAbs().maxCoeff(), 1e-10 * (1 + b.cwiseAbs().maxCoeff()));
  }
}

TEST_P(EveryModel, ParentDofsPrecedeTheirChildren) {
  const Data data(model_);
  for (int k = 0; k < model_.nv; ++k) EXPECT_LT(data.parent_dof[k], k);
}

INSTANTIATE_TEST_SUITE_P(Models, EveryModel, ::testing::ValuesIn(test::everyModel()), test::modelName);

}  // namespace
}  // namespace hierarch
