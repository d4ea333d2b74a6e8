// The controller end to end: the weighted solver in closed loop on the KUKA
// model (integrated with Hierarch's own forward dynamics), run-time changes,
// failure statuses with their documented fallback, configuration errors.
#include <gtest/gtest.h>

#include "hierarch/model.hpp"
#include "hierarch/problem/controller.hpp"
#include "support/test_models.hpp"

namespace hierarch {
namespace {

std::string kukaConfig(const std::string& tasks, const std::string& constraints, const std::string& solver = "weighted",
                       const std::string& extra = "") {
  return "robot: {urdf: " + test::projectModel("kuka_lwr4") + ", base: fixed}\n"
         "control_period: 0.001\n"
         "initial_state: {joints: {lwr_joint_2: 0.6, lwr_joint_4: -1.2, lwr_joint_6: 0.5}}\n" +
         extra + "tasks:\n" + tasks + "constraints:\n" + constraints + "solver: {type: " + solver +
         ", " + solver + ": {regularization: 1.0e-6}}\n";
}

const std::string kReachTasks =
    "  - {name: ee, type: cartesian, frame: lwr_ee, target: [0.45, 0.15, 0.55], kp: 100, kd: 20}\n"
    "  - {name: posture, type: posture, kp: 30, kd: 20, weight: 1.0e-5}\n";
const std::string kArmConstraints =
    "  - {name: dynamics, type: equation-of-motion}\n"
    "  - {name: positions, type: joint-position-limits}\n"
    "  - {name: velocities, type: joint-velocity-limits, limit: 1.0}\n"
    "  - {name: torques, type: torque-limits}\n";

std::unique_ptr<Controller> build(const std::string& yaml) {
  return Controller::fromConfig(ConfigNode::loadString(yaml, "test.yaml"));
}

TEST(Controller, WeightedReachesTheTargetInClosedLoopWithinEveryConstraint) {
  auto controller = build(kukaConfig(kReachTasks, kArmConstraints));
  const Model& model = controller->model();
  Data plant(model);
  RobotState state = controller->initialState();
  const double dt = controller->controlPeriod();
  double max_speed = 0.0, max_torque_ratio = 0.0;
  for (int step = 0; step < 3000; ++step) {
    const Command& cmd = controller->update(state, step * dt);
    ASSERT_EQ(cmd.status, SolveStatus::Optimal) << "step " << step << ": " << cmd.message;
    // The command obeys the equation of motion of the plant...
    ASSERT_TRUE(forwardDynamics(model, plant, state.q, state.v, cmd.tau));
    ASSERT_LT((plant.ddq - cmd.qdd).cwiseAbs().maxCoeff(), 1e-6 * (1.0 + cmd.qdd.cwiseAbs().maxCoeff())) << step;
    // ... and its bounds.
    for (int k = 0; k < model.nv; ++k) {
      ASSERT_LE(std::abs(cmd.tau[k]), model.effort_limit[k] * (1 + 1e-9)) << step;
      max_torque_ratio = std::max(max_torque_ratio, std::abs(cmd.tau[k]) / model.effort_limit[k]);
    }
    state.v += plant.ddq * dt;  // semi-implicit Euler, as the discrete-time bounds assume
    integrate(model, state.q, state.v, dt, state.q);
    for (int k = 0; k < model.nv; ++k) {
      ASSERT_LE(std::abs(state.v[k]), 1.0 + 1e-9) << "joint " << k << " step " << step;
      ASSERT_GE(state.q[k], model.lower_position[k] - 1e-9);
      ASSERT_LE(state.q[k], model.upper_position[k] + 1e-9);
      max_speed = std::max(max_speed, std::abs(state.v[k]));
    }
  }
  Data data(model);
  forwardKinematics(model, data, state.q);
  const Vector3 ee = data.oMf[model.frameIndex("lwr_ee")].translation;
  EXPECT_LT((ee - Vector3(0.45, 0.15, 0.55)).norm(), 1e-4);
  EXPECT_GT(max_speed, 0.5);  // the velocity bound was approached, not trivially far
}

TEST(Controller, RunTimeWeightsLevelsAndTaskSetChanges) {
  auto controller = build(kukaConfig(kReachTasks, "  - {name: dynamics, type: equation-of-motion}\n"));
  const RobotState state = controller->initialState();
  const VectorX tau_before = controller->update(state, 0.0).tau;
  controller->setTaskWeight("posture", 1.0);
  const VectorX tau_heavy_posture = controller->update(state, 0.0).tau;
  EXPECT_GT((tau_before - tau_heavy_posture).norm(), 1e-3);
  controller->removeTask("posture");
  EXPECT_EQ(controller->numTasks(), 1);
  EXPECT_EQ(controller->update(state, 0.0).status, SolveStatus::Optimal);
  EXPECT_EQ(controller->update(state, 0.0).tasks.size(), 1u);
  controller->addTask(ConfigNode::loadString("{name: elbow, type: cartesian, frame: lwr_elbow, weight: 0.1}", "add.yaml"), 1);
  const Command& cmd = controller->update(state, 0.0);
  ASSERT_EQ(cmd.tasks.size(), 2u);
  EXPECT_EQ(cmd.tasks[1].name, "elbow");
  EXPECT_EQ(cmd.tasks[1].level, 1);
  controller->setTaskLevel("elbow", 0);
  EXPECT_EQ(controller->update(state, 0.0).tasks[1].level, 0);
  EXPECT_THROW(controller->removeTask("nope"), ConfigError);
}

// setConstraintEnabled: a disabled contact gives a zero wrench, enabled again
// a rigid contact (the frame's acceleration is the drift's opposite); unknown
// names and constraints that cannot be switched throw ConfigError.
TEST(Controller, ConstraintsSwitchedAtRunTime) {
  auto controller = build(kukaConfig(
      kReachTasks,
      "  - {name: dynamics, type: equation-of-motion}\n"
      "  - {name: tip, type: contact, frame: lwr_ee, contact_type: point, enabled: false}\n"));
  const RobotState state = controller->initialState();
  const Command& off = controller->update(state, 0.0);
  ASSERT_EQ(off.status, SolveStatus::Optimal) << off.message;
  EXPECT_LE(off.wrenches.norm(), 1e-9);  // w = 0 to the QP's precision
  EXPECT_FALSE(controller->constraint("tip").enabled());
  controller->setConstraintEnabled("tip", true);
  const Command& on = controller->update(state, 0.0);
  ASSERT_EQ(on.status, SolveStatus::Optimal) << on.message;
  EXPECT_GT(on.wrenches.norm(), 1e-6);  // the ee task pushes against the contact
  controller->setConstraintEnabled("tip", false);
  EXPECT_LE(controller->update(state, 0.0).wrenches.norm(), 1e-9);
  try {
    controller->setConstraintEnabled("tipp", true);
    ADD_FAILURE() << "no throw";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("did you mean 'tip'"), std::string::npos) << e.what();
  }
  try {
    controller->setConstraintEnabled("dynamics", false);
    ADD_FAILURE() << "no throw";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot be enabled or disabled"), std::string::npos) << e.what();
  }
}

TEST(Controller, InvalidStateGivesZeroTorqueAndStatus) {
  auto controller = build(kukaConfig(kReachTasks, kArmConstraints));
  RobotState state = controller->initialState();
  state.v[2] = std::nan("");
  const Command& nan_cmd = controller->update(state, 0.0);
  EXPECT_EQ(nan_cmd.status, SolveStatus::InvalidState);
  EXPECT_TRUE(nan_cmd.tau.allFinite());
  EXPECT_EQ(nan_cmd.tau.cwiseAbs().maxCoeff(), 0.0);
  EXPECT_NE(nan_cmd.message.find("non-finite"), std::string::npos);
  state = controller->initialState();
  state.q.resize(3);
  EXPECT_EQ(controller->update(state, 0.0).status, SolveStatus::InvalidState);
  // And it recovers on the next good state.
  EXPECT_EQ(controller->update(controller->initialState(), 0.0).status, SolveStatus::Optimal);
}

TEST(Controller, InfeasibleConstraintsGiveGravityCompensationAndStatus) {
  // The arm at rest away from vertical cannot be held with 1 mN m, nor
  // allowed to move at more than 1e-4 rad/s: no command satisfies both.
  auto controller = build(kukaConfig(kReachTasks,
                                     "  - {name: dynamics, type: equation-of-motion}\n"
                                     "  - {name: velocities, type: joint-velocity-limits, limit: 1.0e-4}\n"
                                     "  - {name: torques, type: torque-limits, limit: 1.0e-3}\n",
                                     "weighted", "fallback: {type: damped-gravity, damping: 2.0}\n"));
  RobotState state = controller->initialState();
  state.v.setConstant(0.01);
  const Command& cmd = controller->update(state, 0.0);
  EXPECT_EQ(cmd.status, SolveStatus::Infeasible) << toString(cmd.status);
  Data data(controller->model());
  // Damped gravity compensation, within the torque-limits rows.
  const VectorX expected =
      (generalizedGravity(controller->model(), data, state.q) - 2.0 * state.v).cwiseMax(-1e-3).cwiseMin(1e-3);
  EXPECT_LT((cmd.tau - expected).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_EQ(cmd.qdd.cwiseAbs().maxCoeff(), 0.0);
}

std::string errorOf(const std::string& yaml) {
  try {
    build(yaml);
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

TEST(Controller, ConfigurationErrorsNameFileLineAndKey) {
  const std::string good_tasks = "  - {name: ee, type: cartesian, frame: lwr_ee}\n";
  const std::string eom = "  - {name: dynamics, type: equation-of-motion}\n";
  std::string m = errorOf(kukaConfig(good_tasks, eom) + "sovler: {}\n");
  EXPECT_NE(m.find("test.yaml:9: unknown key 'sovler' (did you mean 'solver'?)"), std::string::npos) << m;
  m = errorOf(kukaConfig("  - {name: ee, type: cartesain, frame: lwr_ee}\n", eom));
  EXPECT_NE(m.find("test.yaml:5: task 'ee': key 'type'"), std::string::npos) << m;
  EXPECT_NE(m.find("unknown task type 'cartesain' (did you mean 'cartesian'?)"), std::string::npos) << m;
  EXPECT_NE(m.find("known task types: cartesian, com, force, momentum, posture, wrench"), std::string::npos) << m;
  m = errorOf(kukaConfig(good_tasks + good_tasks, eom));
  EXPECT_NE(m.find("duplicate task name 'ee'"), std::string::npos) << m;
  m = errorOf(kukaConfig(good_tasks, eom, "hqq"));
  EXPECT_NE(m.find("unknown solver type 'hqq'"), std::string::npos) << m;
  m = errorOf("control_period: 0.001\ntasks: []\n");
  EXPECT_NE(m.find("missing required key 'robot'"), std::string::npos) << m;
  m = errorOf("robot: {urdf: /nowhere/robot.urdf}\nsolver: {type: weighted}\n");
  EXPECT_NE(m.find("test.yaml:1: robot: key 'urdf': /nowhere/robot.urdf: cannot open the file"), std::string::npos) << m;
  std::string bad_period = kukaConfig(good_tasks, eom);
  bad_period.replace(bad_period.find("control_period: 0.001"), 21, "control_period: -1");
  m = errorOf(bad_period);
  EXPECT_NE(m.find("test.yaml:2: key 'control_period': must be positive"), std::string::npos) << m;
  m = errorOf("levels: [[ef]]\n" + kukaConfig(good_tasks, eom));
  EXPECT_NE(m.find("test.yaml:1: key 'levels': unknown task 'ef' (did you mean 'ee'?)"), std::string::npos) << m;
  m = errorOf("robot: [1, 2\n");
  EXPECT_NE(m.find("test.yaml:"), std::string::npos) << m;
  EXPECT_NE(m.find("YAML syntax error"), std::string::npos) << m;
  m = errorOf(kukaConfig(good_tasks, eom) + "qp: {type: quadprog}\n");
  EXPECT_NE(m.find("unknown QP backend type 'quadprog'"), std::string::npos) << m;
  m = errorOf(kukaConfig(good_tasks, eom) .replace(kukaConfig(good_tasks, eom).find("initial_state:"), 14, "initial_state: {v: [1, 2]}\nunused:"));
  EXPECT_NE(m.find("expected 7 numbers, got 2"), std::string::npos) << m;
}

}  // namespace
}  // namespace hierarch
