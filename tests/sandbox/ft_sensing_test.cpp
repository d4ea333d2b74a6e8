// H4: F/T readings in Bullet (SimulationWorld::addFtSensor / ftReading) on
// humanoid32 with a fixed base and gravity. The right arm is held by a joint
// PD plus gravity compensation, first free, then pressing its forearm down on
// a static box:
//  (a) free and at rest, every sensor reads the gravity wrench of the part
//      below it, the SDK's prediction (the joint wrench of rnea(q, 0, 0));
//  (b) released limp, the first step agrees with Bullet's joint feedback
//      (the one case where Bullet 3.24's feedback is right);
//  (c) pressing, ContactWrenchEstimator (a pure force at r_forearm) fed with
//      the readings recovers the force Bullet's contact manifolds report
//      between the forearm link and the box, at rest and through the impact;
//  (d) the h4_forearm_press scenario's wrench_estimation_rms_error.
// The readings are SimulationWorld's simulated sensor (Newton–Euler over the
// Bullet links beyond the sensor, docs/estimation.md §5), not Bullet's joint
// feedback: Bullet 3.24 counts the joint torques and velocity terms twice in
// it (tests/sandbox/bullet_joint_feedback_test.cpp). At rest the feedback read
// r_arm f_z 17.64 N for 10.48 N; it is printed beside the reading for the record.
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

TEST(FtSensing, FreeArmAtRestReadsTheGravityWrenchOfEachSubTree) {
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
    const Vector6 feedback = rig.world.bulletJointFeedback(k);
    std::printf("%-16s Bullet's joint feedback f=(%.6f %.6f %.6f) m=(%.6f %.6f %.6f)\n", "", feedback[0],
                feedback[1], feedback[2], feedback[3], feedback[4], feedback[5]);
    worst_force = std::max(worst_force, e.head<3>().norm());
    worst_moment = std::max(worst_moment, e.tail<3>().norm());
  }
  std::printf("free arm: worst force error %.3e N, worst moment error %.3e N m, max |v| %.3e\n", worst_force,
              worst_moment, rig.state.v.cwiseAbs().maxCoeff());
  EXPECT_LE(worst_force, 1e-6);
  EXPECT_LE(worst_moment, 1e-6);
}

// Where Bullet's feedback is right (the first step from rest with zero joint
// torques and no contact: its second pass then adds the response to nothing
// but the O(dt) velocities of the first), the simulated sensor agrees with it
// in dynamics: the robot falls limp, links accelerating at up to ~g.
TEST(FtSensing, LimpReleaseFirstStepAgreesWithBulletsFeedback) {
  Rig rig;
  rig.world.setTorques(VectorX::Zero(rig.model.numActuated()));
  rig.world.step();
  double worst = 0.0, largest = 0.0;
  for (int k = 0; k < rig.world.numFtSensors(); ++k) {
    const Vector6 ours = rig.world.ftReading(k), bullet = rig.world.bulletJointFeedback(k);
    std::printf("%-16s reading f=(%.6f %.6f %.6f) m=(%.6f %.6f %.6f)\n%-16s feedback f=(%.6f %.6f %.6f) m=(%.6f %.6f %.6f)\n",
                rig.world.ftSensorJoint(k).c_str(), ours[0], ours[1], ours[2], ours[3], ours[4], ours[5], "",
                bullet[0], bullet[1], bullet[2], bullet[3], bullet[4], bullet[5]);
    worst = std::max(worst, (ours - bullet).norm());
    largest = std::max(largest, bullet.norm());
  }
  std::printf("limp release, first step: worst |reading - feedback| %.3e (largest |feedback| %.3f)\n", worst, largest);
  EXPECT_LE(worst, 1e-3 * largest);
}

// A narrow static box under the middle of the forearm (r_forearm), 1 mm below
// its cylinder (radius 0.022 m), centred on the frame along the forearm.
int addBoxUnderTheForearm(Rig& rig) {
  forwardKinematics(rig.model, rig.data, rig.state.q);
  const Vector3 p = rig.data.oMf[rig.model.frameIndex("r_forearm")].translation;
  SceneObjectSpec box;
  box.type = SceneObjectSpec::Type::Box;
  box.name = "box";
  box.size = Vector3(0.02, 0.08, 0.04);
  box.pose = Transform(Matrix3::Identity(), p - Vector3(0, 0, 0.022 + 0.001 + box.size.z() / 2));
  return rig.world.addObject(box);
}

TEST(FtSensing, EstimatedForearmForceMatchesBulletsContactForce) {
  Rig rig;
  const int object = addBoxUnderTheForearm(rig);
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
  // Measured: 2.9e-3 N rms on 47.4 N (6.1e-5): the estimator's pure force at
  // the r_forearm origin against Bullet's contact points 9 mm along the
  // forearm from it. A frame, sign or lever-arm error would be newtons.
  EXPECT_LE(rms, 1e-3 * mean_force);
}

// In motion and at the impact: the estimator fed with the readings and the
// measured joint accelerations (finite differences of Bullet's joint
// velocities) recovers Bullet's contact force while the forearm comes down,
// hits the box and settles — the simulated sensors hold in dynamics with
// contact, not only at rest.
TEST(FtSensing, DuringTheImpactTheEstimateFollowsBulletsContactForce) {
  Rig rig;
  const int object = addBoxUnderTheForearm(rig);
  for (int i = 0; i < 500; ++i) rig.step();
  rig.target[rig.idx("r_elbow")] -= 0.3;
  ContactWrenchEstimator estimator(rig.model, test::humanoidSensorJoints(), {{"r_forearm", ContactType::Force}});
  const VectorX zero = VectorX::Zero(rig.model.nv);
  VectorX v_before(rig.model.nv), qdd(rig.model.nv);
  double sum_sq = 0.0, sum_sq_static = 0.0, sum_force = 0.0, peak = 0.0, worst = 0.0;
  int n = 0;
  for (int i = 0; i < 600; ++i) {
    v_before = rig.state.v;
    rig.step();
    const Vector3 bullet = rig.world.contactForce(SimulationWorld::kAllLinks, object);
    if (bullet.norm() == 0.0) continue;
    qdd = (rig.state.v - v_before) / rig.world.period();
    forwardKinematics(rig.model, rig.data, rig.state.q);
    const Matrix3& r = rig.data.oMf[rig.model.frameIndex("r_forearm")].rotation;
    estimator.estimate(rig.state.q, rig.state.v, qdd, rig.readings());
    const double e = (r * estimator.contactWrench(0).head<3>() - bullet).norm();
    estimator.estimate(rig.state.q, rig.state.v, zero, rig.readings());
    const double e_static = (r * estimator.contactWrench(0).head<3>() - bullet).norm();
    sum_sq += e * e;
    sum_sq_static += e_static * e_static;
    sum_force += bullet.norm();
    peak = std::max(peak, bullet.norm());
    worst = std::max(worst, e);
    ++n;
  }
  ASSERT_GT(n, 100);
  const double rms = std::sqrt(sum_sq / n), rms_static = std::sqrt(sum_sq_static / n);
  std::printf("impact: %d contact steps, mean |F| %.3f N, peak %.3f N; rms error %.4e N with the measured qdd "
              "(worst %.4e), %.4e N with qdd = 0\n",
              n, sum_force / n, peak, rms, worst, rms_static);
  // Measured: 593 contact steps, peak 125 N, mean 47.6 N: 5.1e-3 N rms
  // (worst 0.088 N at the impact) with the measured qdd, 3.9 N with qdd = 0.
  EXPECT_LE(rms, 0.02);
}

// The scenario of the same run under the GHC controller (elbow task above a
// whole-body posture): the F/T columns are logged and the metric is there.
TEST(FtSensing, ForearmPressScenarioReportsTheEstimationError) {
  sandbox::RunOptions options;
  options.plots = false;
  options.out_dir = (std::filesystem::temp_directory_path() / "hierarch_h4_forearm_press").string();
  const auto r = sandbox::runScenario(std::string(HIERARCH_SCENARIOS_DIR) + "/h4_forearm_press.yaml", options);
  EXPECT_EQ(r.failed_steps, 0) << r.first_failure;
  ASSERT_TRUE(r.metrics.has_wrench_estimation);
  std::printf("scenario: wrench_estimation_rms_error %.4e N\n", r.metrics.wrench_estimation_rms_error);
  // Measured: 0.0219 N from 1 s after the first contact (1.18 s) to 4 s, on a
  // press of 20.5 N; at rest from 2.5 s 0.0217 N, the bias of the contact
  // point 9 mm along the forearm from the estimator's point; the rest is the
  // q̈ = 0 assumption while the elbow target ramps (1–2 s). 0.1 N = 0.5 % of
  // the press leaves a 4.5x margin and fails on any frame or sign error.
  EXPECT_LE(r.metrics.wrench_estimation_rms_error, 0.1);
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
