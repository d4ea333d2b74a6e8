// H4: Bullet's F/T readings (SimulationWorld::addFtSensor, joint feedback of
// the sensor's fixed link) on humanoid32 with a fixed base and gravity. The
// right arm is held by a joint PD plus gravity compensation, first free, then
// pressing its forearm down on a static box:
//  (a) free and at rest, every sensor reads the gravity wrench of the part
//      below it, the SDK's prediction (the joint wrench of rnea(q, 0, 0));
//  (b) pressing, ContactWrenchEstimator (a pure force at r_forearm) fed with
//      the Bullet readings recovers the force Bullet's contact manifolds
//      report between the forearm link and the box.
// WORK IN PROGRESS (H4, issue 6 open): DISABLED. Free arm at rest, Bullet reads
// r_arm f_z 17.64 N vs 10.48 N predicted, l_arm 11.13 vs 10.48, legs 42.30 vs
// 40.67. Likely cause: the known defect of btMultiBody's joint feedback with
// torque-controlled joints (bullet3 issues #2966, #4451, #4604: readings off,
// applied joint torques counted twice), fixed upstream by bullet3 PR #4583
// (2024), after the Debian package's 3.24. To check first with zero joint
// torques on a single fixed-joint chain.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "estimation/humanoid_sensors.hpp"
#include "hierarch/estimation/contact_wrench_estimator.hpp"
#include "hierarch/model.hpp"
#include "hierarch/sandbox/simulation_runner.hpp"
#include "hierarch/sandbox/simulation_world.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

#ifndef HIERARCH_SCENARIOS_DIR
#define HIERARCH_SCENARIOS_DIR HIERARCH_PROJECT_MODELS_DIR "/../scenarios"
#endif

namespace hierarch {
namespace {

using sandbox::SceneObjectSpec;
using sandbox::SimulationOptions;
using sandbox::SimulationWorld;

struct Rig {
  Model model = [] {
    UrdfModelOptions options;
    options.base = UrdfModelOptions::Base::Fixed;
    options.sensor_joints = test::humanoidSensorJoints();
    return buildModelFromUrdfFile(test::projectModel("humanoid32"), options);
  }();
  Data data{model};
  SimulationWorld world{model, test::projectModel("humanoid32"), SimulationOptions{}};
  RobotState state;
  VectorX target;
  VectorX inertia;  ///< diag M(q0): per-joint gains omega^2 M_ii, 2 omega M_ii (light wrist links)
  double omega = 30.0;

  Rig() {
    for (const std::string& j : test::humanoidSensorJoints()) world.addFtSensor(j);
    state.q = neutralConfiguration(model);
    state.v = VectorX::Zero(model.nv);
    state.q[model.bodies[model.jointBodyIndex("r_elbow")].idx_q] = M_PI / 2;  // forearm forward, level
    target = state.q;
    inertia = crba(model, data, state.q).diagonal();
    world.setRobotState(state);
  }
  int idx(const char* joint) const { return model.bodies[model.jointBodyIndex(joint)].idx_v; }
  /// Joint PD about `target` plus the SDK's gravity torques, one Bullet step.
  void step() {
    world.readRobotState(state);
    const VectorX g = rnea(model, data, state.q, VectorX::Zero(model.nv), VectorX::Zero(model.nv));
    world.setTorques(g + inertia.cwiseProduct(omega * omega * (target - state.q) - 2 * omega * state.v));
    world.step();
    world.readRobotState(state);
  }
  Matrix6X readings() const {
    Matrix6X r(6, world.numFtSensors());
    for (int k = 0; k < world.numFtSensors(); ++k) r.col(k) = world.ftReading(k);
    return r;
  }
};

TEST(FtSensing, DISABLED_FreeArmAtRestReadsTheGravityWrenchOfEachSubTree) {
  Rig rig;
  for (int i = 0; i < 1000; ++i) rig.step();
  const Matrix6X bullet = rig.readings();
  rnea(rig.model, rig.data, rig.state.q, VectorX::Zero(rig.model.nv), VectorX::Zero(rig.model.nv));
  const SensorSubTrees trees(rig.model, test::humanoidSensorJoints());
  double worst_force = 0.0, worst_moment = 0.0;
  for (int k = 0; k < trees.numSensors(); ++k) {
    const Vector6 predicted = rig.data.f[trees.sensors()[k].body];
    const Vector6 e = bullet.col(k) - predicted;
    std::printf("%-16s bullet f=(%.6f %.6f %.6f) m=(%.6f %.6f %.6f) | sdk f=(%.6f %.6f %.6f) m=(%.6f %.6f %.6f)\n",
                trees.sensors()[k].joint.c_str(), bullet(0, k), bullet(1, k), bullet(2, k), bullet(3, k),
                bullet(4, k), bullet(5, k), predicted[0], predicted[1], predicted[2], predicted[3], predicted[4],
                predicted[5]);
    worst_force = std::max(worst_force, e.head<3>().norm());
    worst_moment = std::max(worst_moment, e.tail<3>().norm());
  }
  std::printf("free arm: worst force error %.3e N, worst moment error %.3e N m, max |v| %.3e\n", worst_force,
              worst_moment, rig.state.v.cwiseAbs().maxCoeff());
  EXPECT_LE(worst_force, 1e-6);
  EXPECT_LE(worst_moment, 1e-6);
}

TEST(FtSensing, DISABLED_EstimatedForearmForceMatchesBulletsContactForce) {
  Rig rig;
  // A narrow static box under the middle of the forearm (r_forearm), 1 mm below
  // its cylinder (radius 0.022 m), centred on the frame along the forearm.
  forwardKinematics(rig.model, rig.data, rig.state.q);
  const Vector3 p = rig.data.oMf[rig.model.frameIndex("r_forearm")].translation;
  SceneObjectSpec box;
  box.type = SceneObjectSpec::Type::Box;
  box.name = "box";
  box.size = Vector3(0.02, 0.08, 0.04);
  box.pose = Transform(Matrix3::Identity(), p - Vector3(0, 0, 0.022 + 0.001 + box.size.z() / 2));
  const int object = rig.world.addObject(box);
  const int forearm = rig.world.robotLink("r_forearm_link");
  for (int i = 0; i < 500; ++i) rig.step();
  EXPECT_EQ(rig.world.contactForce(SimulationWorld::kAllLinks, object).norm(), 0.0);
  // Press: the elbow target 0.3 rad below the level forearm.
  rig.target[rig.idx("r_elbow")] -= 0.3;
  ContactWrenchEstimator estimator(rig.model, test::humanoidSensorJoints(), {{"r_forearm", ContactType::Force}});
  const VectorX zero = VectorX::Zero(rig.model.nv);
  double sum_sq = 0.0, sum_force = 0.0, worst = 0.0, worst_total_gap = 0.0;
  Vector3 mean_centroid_offset = Vector3::Zero();
  int n = 0;
  for (int i = 0; i < 3000; ++i) {
    rig.step();
    if (i < 1500) continue;  // impact and settling
    estimator.estimate(rig.state.q, rig.state.v, zero, rig.readings());
    forwardKinematics(rig.model, rig.data, rig.state.q);
    const Transform& frame = rig.data.oMf[rig.model.frameIndex("r_forearm")];
    const Vector3 estimated = frame.rotation * estimator.contactWrench(0).head<3>();
    Vector3 centroid;
    const Vector3 bullet = rig.world.contactForce(forearm, object, &centroid);
    worst_total_gap = std::max(worst_total_gap,
                               (rig.world.contactForce(SimulationWorld::kAllLinks, object) - bullet).norm());
    const double e = (estimated - bullet).norm();
    sum_sq += e * e;
    worst = std::max(worst, e);
    sum_force += bullet.norm();
    mean_centroid_offset += frame.rotation.transpose() * (centroid - frame.translation);
    ++n;
    if (i == 2999)
      std::printf("last: estimated (%.4f %.4f %.4f) bullet (%.4f %.4f %.4f) N, |v| %.2e\n", estimated.x(),
                  estimated.y(), estimated.z(), bullet.x(), bullet.y(), bullet.z(), rig.state.v.norm());
  }
  const double rms = std::sqrt(sum_sq / n), mean_force = sum_force / n;
  mean_centroid_offset /= n;
  std::printf("pressing: mean |F| %.4f N, rms error %.4e N (%.3e relative), worst %.4e N, other links %.2e N, "
              "contact centroid in r_forearm (%.4f %.4f %.4f) m\n",
              mean_force, rms, rms / mean_force, worst, worst_total_gap, mean_centroid_offset.x(),
              mean_centroid_offset.y(), mean_centroid_offset.z());
  EXPECT_GT(mean_force, 5.0);
  EXPECT_LE(worst_total_gap, 1e-9);  // only the forearm touches the box
  EXPECT_LE(rms, 0.02 * mean_force);
}

// The scenario of the same run under the GHC controller (elbow task above a
// whole-body posture): the F/T columns are logged and the metric is there.
TEST(FtSensing, DISABLED_ForearmPressScenarioReportsTheEstimationError) {
  sandbox::RunOptions options;
  options.plots = false;
  options.out_dir = (std::filesystem::temp_directory_path() / "hierarch_h4_forearm_press").string();
  const auto r = sandbox::runScenario(std::string(HIERARCH_SCENARIOS_DIR) + "/h4_forearm_press.yaml", options);
  EXPECT_EQ(r.failed_steps, 0) << r.first_failure;
  ASSERT_TRUE(r.metrics.has_wrench_estimation);
  std::printf("scenario: wrench_estimation_rms_error %.4e N\n", r.metrics.wrench_estimation_rms_error);
  EXPECT_LE(r.metrics.wrench_estimation_rms_error, 0.5);
  std::ifstream csv(r.log_csv);
  std::string header;
  std::getline(csv, header);
  for (const char* c : {"ft_r_arm_ft_joint_fz", "ft_l_foot_ft_joint_mz", "estimated_force_z", "bullet_force_z"})
    EXPECT_NE(header.find(c), std::string::npos) << c;
  std::stringstream json;
  json << std::ifstream(r.metrics_json).rdbuf();
  EXPECT_NE(json.str().find("\"wrench_estimation_rms_error\""), std::string::npos);
}

}  // namespace
}  // namespace hierarch
