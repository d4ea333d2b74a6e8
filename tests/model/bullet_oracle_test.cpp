// Hierarch's dynamics against Bullet's articulated-body algorithm and against
// finite differences (sandbox::runModelCheck), on the project's models, on the
// test robot and on every public model under ../shared/models.
#include <gtest/gtest.h>

#include "hierarch/model.hpp"
#include "hierarch/sandbox/bullet_dynamics_oracle.hpp"
#include "hierarch/sandbox/model_check.hpp"
#include "support/test_models.hpp"

namespace hierarch {
namespace {

void expectModelPasses(const std::string& path, int samples) {
  sandbox::ModelCheckOptions options;
  // JVRC-1's fingers are <mimic> joints: both sides take them as independent joints.
  options.mimic_joints = UrdfModelOptions::MimicJoints::Independent;
  options.samples = samples;
  options.seed = 2026;
  const sandbox::ModelCheckReport report = sandbox::runModelCheck(path, options);
  EXPECT_EQ(report.samples, samples);
  for (const auto& [name, check] : report.table())
    EXPECT_LE(check.first, check.second) << path << ": " << name;
  EXPECT_GT(report.min_mass_eigenvalue, 0.0) << path;
  EXPECT_TRUE(report.pass) << path;
}

TEST(BulletOracle, TestRobotAgreesWithBulletAndFiniteDifferences) {
  expectModelPasses(test::testDataFile("three_link.urdf"), 100);
}

TEST(BulletOracle, KukaLwr4AgreesWithBulletAndFiniteDifferences) {
  expectModelPasses(test::projectModel("kuka_lwr4"), 100);
}

TEST(BulletOracle, Humanoid32AgreesWithBulletAndFiniteDifferences) {
  expectModelPasses(test::projectModel("humanoid32"), 100);
}

TEST(BulletOracle, EverySharedModelAgreesWithBulletAndFiniteDifferences) {
  if (!test::sharedModelsPresent())
    GTEST_SKIP() << "no public models at " << test::sharedModelsDir() << ": skipped";
  const std::vector<test::ModelFile> models = test::sharedModels();
  ASSERT_FALSE(models.empty());
  for (const test::ModelFile& m : models) {
    SCOPED_TRACE(m.name);
    expectModelPasses(m.path, 100);
  }
}

// The oracle is not a rubber stamp: a 1 % error in one link's mass shows.
TEST(BulletOracle, DetectsAOnePercentMassError) {
  const std::string path = test::projectModel("kuka_lwr4");
  Model model = buildModelFromUrdfFile(path);
  sandbox::BulletDynamicsOracle oracle(model, path);
  Model wrong = model;
  wrong.bodies[3].inertia.mass *= 1.01;
  Data data(wrong);
  std::mt19937 rng(1);
  const VectorX q = randomConfiguration(model, rng);
  const MatrixX m_ref = oracle.massMatrix(q);
  const double err = (crba(wrong, data, q) - m_ref).cwiseAbs().maxCoeff() / m_ref.cwiseAbs().maxCoeff();
  EXPECT_GT(err, 1e-4);
  Data good(model);
  EXPECT_LT((crba(model, good, q) - m_ref).cwiseAbs().maxCoeff() / m_ref.cwiseAbs().maxCoeff(), 1e-10);
}

}  // namespace
}  // namespace hierarch
