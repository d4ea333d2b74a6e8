// The articulated-body algorithm against the CRBA route (M by CRBA, h by RNEA,
// then M^-1 (tau - h) by the LTL factorisation and by Eigen's dense LLT), on
// random states of every model.
#include "model/every_model_fixture.hpp"

namespace hierarch {
namespace {

using test::EveryModel;

double maxAbs(const VectorX& x) { return x.cwiseAbs().maxCoeff(); }

TEST_P(EveryModel, ArticulatedBodyEqualsCrbaForwardDynamics) {
  Data data(model_);
  for (int s = 0; s < 30; ++s) {
    const VectorX q = randomQ();
    const VectorX v = randomVector(model_.nv, 2.0);
    const VectorX tau = randomVector(model_.nv, 10.0);
    ASSERT_TRUE(articulatedBodyForwardDynamics(model_, data, q, v, tau));
    const VectorX qdd_aba = data.ddq;
    const MatrixX m = crba(model_, data, q);
    const VectorX h = nonLinearEffects(model_, data, q, v);
    const VectorX qdd_llt = m.llt().solve(tau - h);
    EXPECT_LT(maxAbs(qdd_aba - qdd_llt), 1e-10 * (1 + maxAbs(qdd_llt))) << "sample " << s;
    ASSERT_TRUE(forwardDynamics(model_, data, q, v, tau));
    EXPECT_LT(maxAbs(data.ddq - qdd_llt), 1e-10 * (1 + maxAbs(qdd_llt))) << "sample " << s;
    // And ABA's accelerations realise tau under inverse dynamics.
    EXPECT_LT(maxAbs(rnea(model_, data, q, v, qdd_aba) - tau), 1e-9 * (1 + maxAbs(tau))) << "sample " << s;
  }
}

TEST_P(EveryModel, ArticulatedBodyRefusesAMasslessSubtree) {
  Model massless = model_;
  massless.bodies.back().inertia = SpatialInertia::Zero();
  if (massless.bodies.back().nv == 0) GTEST_SKIP() << "last body has no DoF";
  Data data(massless);
  const VectorX q = randomQ();
  EXPECT_FALSE(articulatedBodyForwardDynamics(massless, data, q, VectorX::Zero(massless.nv), VectorX::Ones(massless.nv)));
  EXPECT_EQ(maxAbs(data.ddq), 0.0);
  EXPECT_FALSE(forwardDynamics(massless, data, q, VectorX::Zero(massless.nv), VectorX::Ones(massless.nv)));
}

INSTANTIATE_TEST_SUITE_P(Models, EveryModel, ::testing::ValuesIn(test::everyModel()), test::modelName);

}  // namespace
}  // namespace hierarch
