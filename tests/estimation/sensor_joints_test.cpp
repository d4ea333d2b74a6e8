// UrdfModelOptions::sensor_joints: fixed joints kept as zero-DoF joints
// between two bodies leave kinematics and dynamics unchanged.
#include <gtest/gtest.h>

#include <random>

#include "estimation/humanoid_sensors.hpp"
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

TEST(SensorJoints, SensorsInTheChainCarryTheLinksBeyondThem) {
  const Model split = test::humanoidWithSensors(true);
  // The child side of the foot sensor holds the sole; the sensor links are
  // massless, so the foot keeps its whole mass.
  const int foot = split.frames[split.frameIndex("l_foot_ft")].body;
  EXPECT_EQ(split.frames[split.frameIndex("l_sole")].body, foot);
  EXPECT_EQ(split.bodies[foot].inertia.mass, 0.0);
  EXPECT_NEAR(split.bodies[split.bodies[foot].parent].inertia.mass, 0.5832, 1e-15);
  // The elbow and the hip yaw hang from the arm and leg sensors.
  for (const char* side : {"l", "r"}) {
    const std::string s(side);
    const int elbow = split.frames[split.frameIndex(s + "_elbow_link")].body;
    EXPECT_EQ(split.bodies[split.bodies[elbow].parent].joint_name, s + "_arm_ft_joint");
    const int thigh = split.frames[split.frameIndex(s + "_thigh_link")].body;
    EXPECT_EQ(split.bodies[split.bodies[thigh].parent].joint_name, s + "_leg_ft_joint");
  }
  // Poses at q = 0 as before the re-attachment (docs/models.md, URDF header).
  Data d(split);
  forwardKinematics(split, d, neutralConfiguration(split));
  auto at = [&](const char* frame) { return d.oMf[split.frameIndex(frame)].translation; };
  EXPECT_LE((at("l_sole") - Vector3(0.02, 0.07, -0.62)).norm(), 1e-12);
  EXPECT_LE((at("r_sole") - Vector3(0.02, -0.07, -0.62)).norm(), 1e-12);
  EXPECT_LE((at("r_elbow_link") - at("r_upper_arm_link") - Vector3(0, 0, -0.159)).norm(), 1e-12);
  EXPECT_LE((at("r_arm_ft") - at("r_upper_arm_link") - Vector3(0, 0, -0.08)).norm(), 1e-12);
  EXPECT_LE((at("l_thigh_link") - at("l_hip_roll_link") - Vector3(0, 0, -0.089)).norm(), 1e-12);
  EXPECT_LE((at("l_foot_ft") - at("l_foot_link") - Vector3(0, 0, -0.03)).norm(), 1e-12);
}

TEST(SensorJoints, SubTreesOfTheHumanoid) {
  const Model model = test::humanoidWithSensors(true);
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
