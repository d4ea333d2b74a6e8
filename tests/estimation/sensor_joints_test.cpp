// UrdfModelOptions::sensor_joints: fixed joints kept as zero-DoF joints
// between two bodies leave kinematics and dynamics unchanged.
#include <gtest/gtest.h>

#include <random>

#include "estimation/ft_humanoid.hpp"
#include "hierarch/estimation/sensor_sub_trees.hpp"
#include "hierarch/model.hpp"

namespace hierarch {
namespace {

void expectSameDynamics(const Model& merged, const Model& split) {
  ASSERT_EQ(merged.nq, split.nq);
  ASSERT_EQ(merged.nv, split.nv);
  ASSERT_EQ(merged.numFrames(), split.numFrames());
  EXPECT_NEAR(merged.totalMass(), split.totalMass(), 1e-12);
  EXPECT_EQ(merged.velocity_names, split.velocity_names);
  Data dm(merged), ds(split);
  std::mt19937 rng(7);
  std::normal_distribution<double> normal;
  for (int trial = 0; trial < 50; ++trial) {
    const VectorX q = randomConfiguration(merged, rng);
    VectorX v(merged.nv), a(merged.nv);
    for (int k = 0; k < merged.nv; ++k) v[k] = normal(rng), a[k] = normal(rng);
    const MatrixX m_merged = crba(merged, dm, q);
    const MatrixX m_split = crba(split, ds, q);
    EXPECT_LE((m_merged - m_split).cwiseAbs().maxCoeff(), 1e-12);
    const VectorX h_merged = nonLinearEffects(merged, dm, q, v);
    const VectorX h_split = nonLinearEffects(split, ds, q, v);
    EXPECT_LE((h_merged - h_split).cwiseAbs().maxCoeff(), 1e-12);
    const VectorX t_merged = rnea(merged, dm, q, v, a);
    const VectorX t_split = rnea(split, ds, q, v, a);
    EXPECT_LE((t_merged - t_split).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_NEAR(kineticEnergy(merged, dm, q, v), kineticEnergy(split, ds, q, v), 1e-12);
    forwardKinematics(merged, dm, q);
    forwardKinematics(split, ds, q);
    for (const Frame& f : merged.frames) {
      const Transform& pm = dm.oMf[merged.frameIndex(f.name)];
      const Transform& ps = ds.oMf[split.frameIndex(f.name)];
      EXPECT_LE((pm.translation - ps.translation).norm(), 1e-12) << f.name;
      EXPECT_LE((pm.rotation - ps.rotation).norm(), 1e-12) << f.name;
    }
    computeJointJacobians(merged, dm, q);
    computeJointJacobians(split, ds, q);
    Matrix6X jm(6, merged.nv), js(6, split.nv);
    for (const char* frame : {"l_sole", "r_hand", "l_foot_ft", "r_arm_ft", "head"}) {
      frameJacobian(merged, dm, merged.frameIndex(frame), ReferenceFrame::Local, jm);
      frameJacobian(split, ds, split.frameIndex(frame), ReferenceFrame::Local, js);
      EXPECT_LE((jm - js).cwiseAbs().maxCoeff(), 1e-12) << frame;
    }
  }
}

TEST(SensorJoints, ShippedHumanoidSplitAtItsSensorFramesKeepsItsDynamics) {
  const Model merged = buildModelFromUrdfFile(test::projectModel("humanoid32"));
  UrdfModelOptions options;
  options.sensor_joints = test::humanoidSensorJoints();
  const Model split = buildModelFromUrdfFile(test::projectModel("humanoid32"), options);
  EXPECT_EQ(split.numBodies(), merged.numBodies() + 6);
  const int arm = split.frames[split.frameIndex("l_arm_ft")].body;
  EXPECT_EQ(split.bodies[arm].joint, JointType::Fixed);
  EXPECT_EQ(split.bodies[arm].joint_name, "l_arm_ft_joint");
  EXPECT_EQ(split.bodies[arm].name, "l_arm_ft");
  EXPECT_EQ(split.bodies[arm].nv, 0);
  EXPECT_EQ(split.frames[split.frameIndex("l_arm_ft")].kind, FrameKind::Body);
  expectSameDynamics(merged, split);
}

TEST(SensorJoints, SensorsInTheChainSplitTheInertiaAndKeepTheDynamics) {
  const Model merged = test::humanoidWithSensorsInChain(false);
  const Model split = test::humanoidWithSensorsInChain(true);
  // The child side of the foot sensor holds the sole and its own mass.
  const int foot = split.frames[split.frameIndex("l_foot_ft")].body;
  EXPECT_EQ(split.frames[split.frameIndex("l_sole")].body, foot);
  EXPECT_NEAR(split.bodies[foot].inertia.mass, 0.3, 1e-15);
  EXPECT_NEAR(split.bodies[split.bodies[foot].parent].inertia.mass, 0.5832, 1e-15);
  // Same poses as the shipped model at q = 0 (the re-attached joints kept their place).
  const Model shipped = buildModelFromUrdfFile(test::projectModel("humanoid32"));
  Data d0(shipped), d1(split);
  const VectorX q = neutralConfiguration(shipped);
  forwardKinematics(shipped, d0, q);
  forwardKinematics(split, d1, q);
  for (const Frame& f : shipped.frames)
    EXPECT_LE((d0.oMf[shipped.frameIndex(f.name)].translation -
               d1.oMf[split.frameIndex(f.name)].translation).norm(), 1e-12) << f.name;
  expectSameDynamics(merged, split);
}

TEST(SensorJoints, SubTreesOfTheHumanoid) {
  const Model model = test::humanoidWithSensorsInChain(true);
  const SensorSubTrees trees(model, test::humanoidSensorJoints());
  ASSERT_EQ(trees.numSensors(), 6);
  ASSERT_EQ(trees.numSubTrees(), 7);
  const SubTree& root = trees.subTrees()[0];
  EXPECT_EQ(root.root, 0);
  EXPECT_EQ(root.root_sensor, -1);
  EXPECT_EQ(root.leaf_sensors.size(), 4u);  // both arms, both legs
  const int l_foot = trees.subTreeOfBody(model.frames[model.frameIndex("l_sole")].body);
  EXPECT_EQ(trees.subTrees()[l_foot].bodies.size(), 1u);
  const int l_hand = trees.subTreeOfBody(model.frames[model.frameIndex("l_hand")].body);
  EXPECT_EQ(trees.subTrees()[l_hand].bodies.size(), 5u);  // arm_ft, elbow, prosup, pitch, yaw
  EXPECT_TRUE(trees.subTrees()[l_hand].leaf_sensors.empty());
  int bodies = 0;
  for (const SubTree& s : trees.subTrees()) bodies += static_cast<int>(s.bodies.size());
  EXPECT_EQ(bodies, model.numBodies());
}

TEST(SensorJoints, BadNamesAreReported) {
  const std::string path = test::projectModel("humanoid32");
  auto load = [&](std::vector<std::string> joints) {
    UrdfModelOptions options;
    options.sensor_joints = std::move(joints);
    return buildModelFromUrdfFile(path, options);
  };
  try {
    load({"l_arm_ft_jiont"});
    FAIL() << "expected ModelError";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("'l_arm_ft_jiont': no joint of that name"), std::string::npos) << e.what();
  }
  try {
    load({"l_elbow"});
    FAIL() << "expected ModelError";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("'l_elbow' is not a fixed joint"), std::string::npos) << e.what();
  }
  EXPECT_THROW(load({"l_arm_ft_joint", "l_arm_ft_joint"}), ModelError);
  // A sensor joint the model was not split at.
  const Model merged = buildModelFromUrdfFile(path);
  try {
    SensorSubTrees trees(merged, {"l_arm_ft_joint"});
    FAIL() << "expected ModelError";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("'l_arm_ft_joint' is not a sensor joint"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace hierarch
