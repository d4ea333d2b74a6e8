// Contact wrenches and joint torques from F/T sensors, against an independent
// computation: the robot's forward dynamics under known torques and contact
// wrenches, and the sensor readings read off an RNEA.
#include <gtest/gtest.h>

#include <cstdio>
#include <random>

#include "estimation/humanoid_sensors.hpp"
#include "hierarch/estimation/contact_wrench_estimator.hpp"
#include "hierarch/model.hpp"

namespace hierarch {
namespace {

/// A simulated instant: the true torques and contact wrenches, the resulting
/// qdd, and the exact sensor readings.
struct Instant {
  VectorX q, v, qdd, tau;
  std::vector<Vector6> wrenches;  ///< Per contact, contact-frame axes.
  Matrix6X sensors;
};

bool isOutboard(const Model& model, int body, int ancestor) {
  for (int b = body; b >= 0; b = model.bodies[b].parent)
    if (b == ancestor) return true;
  return false;
}

Instant simulate(const Model& model, const std::vector<ContactSpec>& contacts,
                 const std::vector<Vector6>& wrenches, std::mt19937& rng) {
  std::normal_distribution<double> normal;
  Data data(model);
  Instant s;
  s.q = randomConfiguration(model, rng);
  s.v = VectorX(model.nv);
  s.tau = VectorX::Zero(model.nv);
  for (int k = 0; k < model.nv; ++k) s.v[k] = normal(rng);
  for (int k = model.actuatedOffset(); k < model.nv; ++k) s.tau[k] = 5.0 * normal(rng);
  s.wrenches = wrenches;
  // M qdd + h = tau + sum J_c^T w_c.
  VectorX generalized = s.tau;
  computeJointJacobians(model, data, s.q);
  Matrix6X jac(6, model.nv);
  for (std::size_t c = 0; c < contacts.size(); ++c) {
    frameJacobian(model, data, model.frameIndex(contacts[c].frame), ReferenceFrame::Local, jac);
    generalized += jac.transpose() * wrenches[c];
  }
  EXPECT_TRUE(forwardDynamics(model, data, s.q, s.v, generalized));
  s.qdd = data.ddq;
  // Sensor reading: the joint wrench an RNEA (no contacts) transmits to the
  // sensor body, minus the contact wrenches outboard of it.
  rnea(model, data, s.q, s.v, s.qdd);
  forwardKinematics(model, data, s.q);
  const std::vector<std::string>& joints = test::humanoidSensorJoints();
  s.sensors = Matrix6X(6, joints.size());
  for (std::size_t k = 0; k < joints.size(); ++k) {
    int body = -1;
    for (int i = 0; i < model.numBodies(); ++i)
      if (model.bodies[i].joint_name == joints[k]) body = i;
    Vector6 w = data.f[body];
    for (std::size_t c = 0; c < contacts.size(); ++c) {
      const int frame = model.frameIndex(contacts[c].frame);
      if (!isOutboard(model, model.frames[frame].body, body)) continue;
      const Transform sensor_m_contact = data.oMi[body].inverse() * data.oMf[frame];
      w -= sensor_m_contact.actForce(wrenches[c]);
    }
    s.sensors.col(k) = w;
  }
  return s;
}

Vector6 randomWrench(std::mt19937& rng, double force, double moment) {
  std::normal_distribution<double> normal;
  Vector6 w;
  for (int k = 0; k < 3; ++k) w[k] = force * normal(rng), w[k + 3] = moment * normal(rng);
  return w;
}

class ContactWrenchEstimatorTest : public ::testing::Test {
 protected:
  Model model = test::humanoidWithSensors(true);
};

TEST_F(ContactWrenchEstimatorTest, RecoversContactWrenchesAndJointTorques) {
  const Vector3 push(0.3, -0.2, 0.93);
  const std::vector<ContactSpec> contacts = {
      {"l_sole", ContactType::Wrench, Vector3::UnitZ()},
      {"r_sole", ContactType::Wrench, Vector3::UnitZ()},
      {"l_forearm", ContactType::Force, Vector3::UnitZ()},
      {"r_hand", ContactType::NormalForce, push},
  };
  ContactWrenchEstimator estimator(model, test::humanoidSensorJoints(), contacts);
  EXPECT_EQ(estimator.numUnknowns(), 16);
  std::mt19937 rng(11);
  std::normal_distribution<double> normal;
  double worst_wrench = 0.0, worst_tau = 0.0;
  for (int trial = 0; trial < 100; ++trial) {
    std::vector<Vector6> truth = {randomWrench(rng, 150.0, 10.0), randomWrench(rng, 150.0, 10.0),
                                  randomWrench(rng, 20.0, 0.0), Vector6::Zero()};
    truth[3].head<3>() = 15.0 * normal(rng) * push.normalized();
    const Instant s = simulate(model, contacts, truth, rng);
    estimator.estimate(s.q, s.v, s.qdd, s.sensors);
    for (int c = 0; c < 4; ++c)
      worst_wrench = std::max(worst_wrench,
                              (estimator.contactWrench(c) - truth[c]).cwiseAbs().maxCoeff());
    worst_tau = std::max(worst_tau, (estimator.jointTorques() - s.tau).cwiseAbs().maxCoeff());
    for (int t = 0; t < estimator.subTrees().numSubTrees(); ++t)
      EXPECT_LE(estimator.residual(t), 1e-9);
  }
  RecordProperty("worst_wrench_error", std::to_string(worst_wrench));
  RecordProperty("worst_torque_error", std::to_string(worst_tau));
  std::printf("worst contact-wrench error %.3g, worst torque error %.3g\n", worst_wrench, worst_tau);
  EXPECT_LE(worst_wrench, 1e-9);
  EXPECT_LE(worst_tau, 1e-9);  // includes the six base entries: zero
  // One wrench per foot sub-tree, one force per arm: each exactly determined.
  EXPECT_EQ(estimator.rank(estimator.contactSubTree(0)), 6);
  EXPECT_EQ(estimator.rank(estimator.contactSubTree(2)), 3);
  EXPECT_EQ(estimator.rank(estimator.contactSubTree(3)), 1);
}

TEST_F(ContactWrenchEstimatorTest, TwoForcesAtOnePointShareTheLoadEvenly) {
  // Two pure forces at the same point: only their sum is observable; the
  // minimum-norm solution splits it in two equal halves.
  const std::vector<ContactSpec> contacts = {
      {"l_sole", ContactType::Wrench, Vector3::UnitZ()},
      {"r_sole", ContactType::Wrench, Vector3::UnitZ()},
      {"l_hand", ContactType::Force, Vector3::UnitZ()},
      {"l_hand", ContactType::Force, Vector3::UnitZ()},
  };
  ContactWrenchEstimator estimator(model, test::humanoidSensorJoints(), contacts);
  std::mt19937 rng(3);
  for (int trial = 0; trial < 20; ++trial) {
    Vector6 f1 = randomWrench(rng, 20.0, 0.0), f2 = randomWrench(rng, 20.0, 0.0);
    const Instant s = simulate(
        model, contacts,
        {randomWrench(rng, 150.0, 10.0), randomWrench(rng, 150.0, 10.0), f1, f2}, rng);
    estimator.estimate(s.q, s.v, s.qdd, s.sensors);
    const Vector6 half = 0.5 * (f1 + f2);
    EXPECT_LE((estimator.contactWrench(2) - half).cwiseAbs().maxCoeff(), 1e-9);
    EXPECT_LE((estimator.contactWrench(3) - half).cwiseAbs().maxCoeff(), 1e-9);
    EXPECT_EQ(estimator.rank(estimator.contactSubTree(2)), 3);
    EXPECT_LE(estimator.residual(estimator.contactSubTree(2)), 1e-9);
    // The torques depend on the sum only: still exact.
    EXPECT_LE((estimator.jointTorques() - s.tau).cwiseAbs().maxCoeff(), 1e-9);
  }
}

TEST_F(ContactWrenchEstimatorTest, InconsistentReadingsGiveTheLeastSquaresFit) {
  // A normal force cannot explain a tangential push: the residual reports it,
  // and the estimate is the projection of the balance onto the normal column.
  const std::vector<ContactSpec> truth_contacts = {{"l_sole", ContactType::Wrench, Vector3::UnitZ()},
                                                   {"r_sole", ContactType::Wrench, Vector3::UnitZ()},
                                                   {"l_hand", ContactType::Force, Vector3::UnitZ()}};
  std::mt19937 rng(5);
  const Vector6 force = (Vector6() << 10.0, 0.0, 30.0, 0.0, 0.0, 0.0).finished();
  const Instant s = simulate(model, truth_contacts,
                             {randomWrench(rng, 150.0, 10.0), randomWrench(rng, 150.0, 10.0), force},
                             rng);
  ContactWrenchEstimator estimator(model, test::humanoidSensorJoints(),
                                   {{"l_sole", ContactType::Wrench, Vector3::UnitZ()},
                                    {"r_sole", ContactType::Wrench, Vector3::UnitZ()},
                                    {"l_hand", ContactType::NormalForce, Vector3::UnitZ()}});
  estimator.estimate(s.q, s.v, s.qdd, s.sensors);
  const int hand = estimator.contactSubTree(2);
  EXPECT_GT(estimator.residual(hand), 1.0);
  EXPECT_LE(estimator.residual(estimator.contactSubTree(0)), 1e-9);
  EXPECT_NEAR(estimator.contactWrench(2)[0], 0.0, 1e-12);
  EXPECT_NEAR(estimator.contactWrench(2)[1], 0.0, 1e-12);
}

TEST_F(ContactWrenchEstimatorTest, SubTreeWithoutContactsReportsItsImbalance) {
  const std::vector<ContactSpec> contacts = {{"l_sole", ContactType::Wrench, Vector3::UnitZ()},
                                             {"r_sole", ContactType::Wrench, Vector3::UnitZ()}};
  ContactWrenchEstimator estimator(model, test::humanoidSensorJoints(), contacts);
  std::mt19937 rng(8);
  Instant s = simulate(model, contacts,
                       {randomWrench(rng, 150.0, 10.0), randomWrench(rng, 150.0, 10.0)}, rng);
  estimator.estimate(s.q, s.v, s.qdd, s.sensors);
  for (int t = 0; t < estimator.subTrees().numSubTrees(); ++t)
    EXPECT_LE(estimator.residual(t), 1e-9);
  s.sensors(2, 0) += 4.0;  // 4 N more on the left arm sensor (sensor 0)
  estimator.estimate(s.q, s.v, s.qdd, s.sensors);
  const SensorSubTrees& trees = estimator.subTrees();
  // The arm below the sensor has no contact to explain it: its balance is off
  // by exactly the 4 N; the root sub-tree by 4 N and its moment.
  EXPECT_NEAR(estimator.residual(trees.subTreeOfBody(trees.sensors()[0].body)), 4.0, 1e-9);
  EXPECT_GT(estimator.residual(0), 4.0);
  EXPECT_NEAR(estimator.jointTorques().head<6>().norm(), estimator.residual(0), 1e-9);
}

TEST_F(ContactWrenchEstimatorTest, BadInputsAreReported) {
  const std::vector<std::string>& sensors = test::humanoidSensorJoints();
  try {
    ContactWrenchEstimator e(model, sensors, {{"l_sloe", ContactType::Wrench, Vector3::UnitZ()}});
    FAIL() << "expected ModelError";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("l_sloe"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("l_sole"), std::string::npos) << e.what();
  }
  EXPECT_THROW(ContactWrenchEstimator(model, {"l_elbow"}, {}), ModelError);
  try {
    ContactWrenchEstimator e(model, sensors, {{"l_sole", ContactType::NormalForce, Vector3::Zero()}});
    FAIL() << "expected invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("normal is not a direction"), std::string::npos) << e.what();
  }
  ContactWrenchEstimator estimator(model, sensors, {{"l_sole", ContactType::Wrench, Vector3::UnitZ()}});
  const VectorX q = neutralConfiguration(model);
  const VectorX v = VectorX::Zero(model.nv);
  const Matrix6X readings = Matrix6X::Zero(6, 6);
  try {
    estimator.estimate(q.head(model.nq - 1), v, v, readings);
    FAIL() << "expected invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("q has size"), std::string::npos) << e.what();
  }
  EXPECT_THROW(estimator.estimate(q, v.head(3), v, readings), std::invalid_argument);
  EXPECT_THROW(estimator.estimate(q, v, v.head(3), readings), std::invalid_argument);
  try {
    estimator.estimate(q, v, v, Matrix6X::Zero(6, 5));
    FAIL() << "expected invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("one per sensor expected (6)"), std::string::npos) << e.what();
  }
  // Fixed base: the root sub-tree also holds the world's reaction.
  const Model kuka = buildModelFromUrdfFile(test::projectModel("kuka_lwr4"));
  EXPECT_THROW(ContactWrenchEstimator(kuka, {}, {{kuka.frames.back().name, ContactType::Force,
                                                  Vector3::UnitZ()}}),
               std::invalid_argument);
}

}  // namespace
}  // namespace hierarch
