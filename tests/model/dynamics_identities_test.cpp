// Physical identities the rigid-body algorithms must satisfy on every model:
// forward/inverse dynamics round trip, velocity-quadratic Coriolis terms,
// left-invariance of M in the base pose, gravity as the robot's weight,
// conservation of centroidal momentum in free flight.
#include <gtest/gtest.h>

#include "hierarch/model.hpp"
#include "support/test_models.hpp"

namespace hierarch {
namespace {

VectorX randomVector(int n, double amplitude, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-amplitude, amplitude);
  VectorX x(n);
  for (int i = 0; i < n; ++i) x[i] = u(rng);
  return x;
}

/// JVRC-1's fingers are <mimic> joints, refused by default: the identities
/// hold for them as independent joints.
UrdfModelOptions independentMimicJoints() {
  UrdfModelOptions options;
  options.mimic_joints = UrdfModelOptions::MimicJoints::Independent;
  return options;
}

/// Models by short name: the test robot, the project's models and, when
/// present, the public ones.
std::string modelPath(const std::string& name) {
  if (name == "three_link") return test::testDataFile("three_link.urdf");
  for (const test::ModelFile& m : test::sharedModels())
    if (m.name == name) return m.path;
  return test::projectModel(name);
}

class DynamicsIdentities : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override { model_ = buildModelFromUrdfFile(modelPath(GetParam()), independentMimicJoints()); }
  Model model_;
};

class FloatingBaseIdentities : public DynamicsIdentities {
 protected:
  void SetUp() override {
    DynamicsIdentities::SetUp();
    ASSERT_EQ(model_.base, BaseType::Floating) << GetParam();
  }
};

TEST_P(DynamicsIdentities, InverseDynamicsUndoesForwardDynamics) {
  Data data(model_);
  std::mt19937 rng(11);
  for (int s = 0; s < 50; ++s) {
    const VectorX q = randomConfiguration(model_, rng);
    const VectorX v = randomVector(model_.nv, 2.0, rng);
    VectorX tau = randomVector(model_.nv, 10.0, rng);
    if (model_.base == BaseType::Floating) tau.head<6>().setZero();
    ASSERT_TRUE(forwardDynamics(model_, data, q, v, tau));
    const VectorX qdd = data.ddq;
    EXPECT_LT((rnea(model_, data, q, v, qdd) - tau).cwiseAbs().maxCoeff(), 1e-9 * (1 + tau.cwiseAbs().maxCoeff()));
  }
}

TEST_P(DynamicsIdentities, VelocityTermsAreQuadraticInVelocity) {
  Data data(model_);
  std::mt19937 rng(12);
  for (int s = 0; s < 50; ++s) {
    const VectorX q = randomConfiguration(model_, rng);
    const VectorX v = randomVector(model_.nv, 2.0, rng);
    const VectorX g = generalizedGravity(model_, data, q);
    const VectorX c1 = nonLinearEffects(model_, data, q, v) - g;
    const VectorX c3 = nonLinearEffects(model_, data, q, 3.0 * v) - g;
    EXPECT_LT((c3 - 9.0 * c1).cwiseAbs().maxCoeff(), 1e-10 * (1 + c3.cwiseAbs().maxCoeff()));
    // M a + h = rnea: inverse dynamics is affine in the acceleration.
    const VectorX a = randomVector(model_.nv, 3.0, rng);
    const MatrixX m = crba(model_, data, q);
    const VectorX h = nonLinearEffects(model_, data, q, v);
    EXPECT_LT((rnea(model_, data, q, v, a) - (m * a + h)).cwiseAbs().maxCoeff(), 1e-10 * (1 + h.norm()));
  }
}

TEST_P(FloatingBaseIdentities, MassMatrixDoesNotDependOnTheBasePose) {
  Data data(model_);
  std::mt19937 rng(13);
  for (int s = 0; s < 20; ++s) {
    VectorX q1 = randomConfiguration(model_, rng);
    VectorX q2 = randomConfiguration(model_, rng);
    q2.tail(model_.nq - 7) = q1.tail(model_.nq - 7);  // same joints, other base pose
    const MatrixX m1 = crba(model_, data, q1);
    const MatrixX m2 = crba(model_, data, q2);
    EXPECT_LT((m1 - m2).cwiseAbs().maxCoeff(), 1e-12 * m1.cwiseAbs().maxCoeff());
  }
}

TEST_P(FloatingBaseIdentities, GravityOnTheBaseIsTheRobotsWeight) {
  Data data(model_);
  std::mt19937 rng(14);
  for (int s = 0; s < 20; ++s) {
    const VectorX q = randomConfiguration(model_, rng);
    const VectorX g = generalizedGravity(model_, data, q);
    const Transform base = basePose(model_, q);
    const Vector3 weight_support = -model_.totalMass() * model_.gravity;  // world
    const Vector3 com = centerOfMass(model_, data, q);
    const Vector3 moment = (com - base.translation).cross(weight_support);
    EXPECT_LT((g.head<3>() - base.rotation.transpose() * weight_support).norm(), 1e-10 * weight_support.norm());
    EXPECT_LT((g.segment<3>(3) - base.rotation.transpose() * moment).norm(), 1e-10 * weight_support.norm());
  }
}

TEST_P(FloatingBaseIdentities, CentroidalMomentumRateIsTheWeightInFreeFlight) {
  Data data(model_);
  std::mt19937 rng(15);
  for (int s = 0; s < 20; ++s) {
    const VectorX q = randomConfiguration(model_, rng);
    const VectorX v = randomVector(model_.nv, 1.0, rng);
    ASSERT_TRUE(forwardDynamics(model_, data, q, v, VectorX::Zero(model_.nv)));
    const VectorX qdd = data.ddq;
    // h_G_dot = A_G qdd + A_G_dot v: the total weight, no moment about the CoM.
    const Vector6 rate = centroidalMomentumMatrix(model_, data, q) * qdd + centroidalMomentumDrift(model_, data, q, v);
    const double scale = model_.totalMass() * model_.gravity.norm();
    EXPECT_LT((rate.head<3>() - model_.totalMass() * model_.gravity).norm(), 1e-9 * scale);
    EXPECT_LT(rate.tail<3>().norm(), 1e-9 * scale);
    // ... and the CoM falls with g.
    const Vector3 com_acc = jacobianCenterOfMass(model_, data, q) * qdd + centerOfMassDrift(model_, data, q, v);
    EXPECT_LT((com_acc - model_.gravity).norm(), 1e-9 * model_.gravity.norm());
  }
}

TEST_P(DynamicsIdentities, CentreOfMassIsTheMassWeightedMeanOfLinkCentres) {
  Data data(model_);
  std::mt19937 rng(16);
  const VectorX q = randomConfiguration(model_, rng);
  forwardKinematics(model_, data, q);
  Vector3 sum = Vector3::Zero();
  for (int f = 0; f < model_.numFrames(); ++f)
    sum += model_.frames[f].link_inertia.mass * data.oMf[f].actPoint(model_.frames[f].link_inertia.com);
  EXPECT_LT((centerOfMass(model_, data, q) - sum / model_.totalMass()).norm(), 1e-13);
}

std::vector<std::string> allModels() {
  std::vector<std::string> names{"three_link"};
  for (const test::ModelFile& m : test::projectModels()) names.push_back(m.name);
  for (const test::ModelFile& m : test::sharedModels()) names.push_back(m.name);
  return names;
}

/// Floating-base models: humanoid32, and the public humanoids when present.
std::vector<std::string> floatingModels() {
  std::vector<std::string> names{"humanoid32"};
  for (const test::ModelFile& m : test::sharedModels())
    if (buildModelFromUrdfFile(m.path, independentMimicJoints()).base == BaseType::Floating) names.push_back(m.name);
  return names;
}

INSTANTIATE_TEST_SUITE_P(Models, DynamicsIdentities, ::testing::ValuesIn(allModels()),
                         [](const auto& info) { return info.param; });
INSTANTIATE_TEST_SUITE_P(Models, FloatingBaseIdentities, ::testing::ValuesIn(floatingModels()),
                         [](const auto& info) { return info.param; });

}  // namespace
}  // namespace hierarch
