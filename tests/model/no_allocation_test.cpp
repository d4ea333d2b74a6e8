// After Data is constructed, no rigid-body algorithm touches the heap: the
// control loop can call them at 1 kHz (tests/support/allocation_counter.cpp
// interposes the C allocator).
#include <gtest/gtest.h>


#include "hierarch/model.hpp"
#include "support/allocation_counter.hpp"
#include "support/test_models.hpp"

namespace hierarch {
namespace {

void runEveryAlgorithm(const Model& model, Data& data, const VectorX& q, const VectorX& v, const VectorX& a,
                       VectorX& q_next, Matrix6X& jacobian, double& sink) {
  forwardKinematics(model, data, q);
  forwardKinematics(model, data, q, v);
  forwardKinematics(model, data, q, v, a);
  forwardKinematicsZeroAcceleration(model, data, q, v);
  for (int f = 0; f < model.numFrames(); ++f) {
    sink += frameAccelerationDrift(model, data, f, ReferenceFrame::Local)[0];
    sink += frameAccelerationDrift(model, data, f, ReferenceFrame::LocalWorldAligned)[0];
    sink += frameVelocity(model, data, f, ReferenceFrame::Local)[0];
  }
  computeJointJacobians(model, data, q);
  for (int f = 0; f < model.numFrames(); ++f) {
    frameJacobian(model, data, f, ReferenceFrame::Local, jacobian);
    frameJacobian(model, data, f, ReferenceFrame::LocalWorldAligned, jacobian);
  }
  sink += crba(model, data, q)(0, 0);
  sink += rnea(model, data, q, v, a)[0];
  sink += nonLinearEffects(model, data, q, v)[0];
  sink += generalizedGravity(model, data, q)[0];
  sink += forwardDynamics(model, data, q, v, a) ? data.ddq[0] : 0.0;
  sink += articulatedBodyForwardDynamics(model, data, q, v, a) ? data.ddq[0] : 0.0;
  sink += crbaUpperTriangle(model, data, q)(0, 0);
  sink += factorizeMassMatrixLtl(data) ? data.M_ltl(0, 0) : 0.0;
  solveMassMatrixLtl(data, data.rhs);
  sink += centerOfMass(model, data, q)[0];
  sink += jacobianCenterOfMass(model, data, q)(0, 0);
  sink += centerOfMassDrift(model, data, q, v)[0];
  sink += centroidalMomentumMatrix(model, data, q)(0, 0);
  sink += centroidalMomentum(model, data, q, v)[0];
  sink += centroidalMomentumDrift(model, data, q, v)[0];
  sink += kineticEnergy(model, data, q, v);
  integrate(model, q, v, 0.001, q_next);
}

TEST(NoAllocation, EveryAlgorithmRunsWithoutTouchingTheHeap) {
  for (const test::ModelFile& file : test::projectModels()) {
    const Model model = buildModelFromUrdfFile(file.path);
    Data data(model);
    std::mt19937 rng(3);
    const VectorX q = randomConfiguration(model, rng);
    const VectorX v = VectorX::Constant(model.nv, 0.3);
    const VectorX a = VectorX::Constant(model.nv, -0.2);
    VectorX q_next(model.nq);
    Matrix6X jacobian(6, model.nv);
    double sink = 0.0;
    runEveryAlgorithm(model, data, q, v, a, q_next, jacobian, sink);  // warm-up
    test::startCountingAllocations();
    runEveryAlgorithm(model, data, q, v, a, q_next, jacobian, sink);
    EXPECT_EQ(test::stopCountingAllocations(), 0) << file.name;
    EXPECT_TRUE(std::isfinite(sink));
  }
}

// The counter itself works: a vector that grows is seen.
TEST(NoAllocation, CounterSeesAnAllocation) {
  test::startCountingAllocations();
  VectorX grown = VectorX::Zero(100);
  EXPECT_GE(test::stopCountingAllocations(), 1);
  EXPECT_EQ(grown.size(), 100);
}

}  // namespace
}  // namespace hierarch

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
