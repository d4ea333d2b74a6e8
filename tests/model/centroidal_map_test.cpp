// The centroidal map A_G from the composite-inertia pass against the
// centroidal momentum summed body by body (centroidalMomentum, from forward
// kinematics velocities): A_G e_k is the momentum of unit velocity k.
#include "model/every_model_fixture.hpp"

namespace hierarch {
namespace {

using test::EveryModel;

TEST_P(EveryModel, CentroidalMapColumnsAreTheMomentaOfUnitVelocities) {
  Data data(model_);
  Data reference(model_);
  for (int s = 0; s < 5; ++s) {
    const VectorX q = randomQ();
    const Matrix6X ag = centroidalMomentumMatrix(model_, data, q);
    EXPECT_LT((data.com - centerOfMass(model_, reference, q)).norm(), 1e-12 * (1 + data.com.norm()));
    const double scale = ag.cwiseAbs().maxCoeff();
    for (int k = 0; k < model_.nv; ++k) {
      const Vector6 h = centroidalMomentum(model_, reference, q, VectorX::Unit(model_.nv, k));
      ASSERT_LT((ag.col(k) - h).cwiseAbs().maxCoeff(), 1e-12 * scale) << "column " << k;
    }
    const VectorX v = randomVector(model_.nv, 2.0);
    EXPECT_LT((ag * v - centroidalMomentum(model_, reference, q, v)).cwiseAbs().maxCoeff(), 1e-11 * scale * (1 + v.norm()));
  }
}

INSTANTIATE_TEST_SUITE_P(Models, EveryModel, ::testing::ValuesIn(test::everyModel()), test::modelName);

}  // namespace
}  // namespace hierarch
