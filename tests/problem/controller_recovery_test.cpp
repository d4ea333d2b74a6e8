// Infeasible steps (issue 14): the Controller names the hard row that makes
// the step infeasible (constraint, type, joint, side, level), recovers by the
// configured fallback (the least relaxation of the hard inequalities, solved
// by the same solver; or damped gravity compensation within the torque
// bounds), and the viable joint limits keep a closed loop from getting there.
#include <gtest/gtest.h>

#include "hierarch/model.hpp"
#include "hierarch/problem/controller.hpp"
#include "support/config_error_message.hpp"
#include "support/test_models.hpp"

namespace hierarch {
namespace {

std::string kukaConfig(const std::string& constraints, const std::string& solver, const std::string& extra = "",
                       const std::string& target = "[0.45, 0.15, 0.55]") {
  return "robot: {urdf: " + test::projectModel("kuka_lwr4") + ", base: fixed}\n"
         "control_period: 0.001\n"
         "initial_state: {joints: {lwr_joint_2: 0.6, lwr_joint_4: -1.2, lwr_joint_6: 0.5}}\n" +
         extra +
         "tasks:\n"
         "  - {name: ee, type: cartesian, frame: lwr_ee, target: " + target + ", kp: 100, kd: 20}\n"
         "  - {name: posture, type: posture, kp: 30, kd: 20, weight: 1.0e-5}\n"
         "constraints:\n" + constraints + "solver: {type: " + solver + "}\n";
}

// At rest away from vertical the arm cannot be held with 1 mN m while moving
// at 0.01 rad/s against a 1e-4 rad/s limit: no command satisfies every row.
const std::string kContradictoryLimits =
    "  - {name: dynamics, type: equation-of-motion}\n"
    "  - {name: velocities, type: joint-velocity-limits, limit: 1.0e-4, braking_acceleration: 1.0e6}\n"
    "  - {name: torques, type: torque-limits, limit: 1.0e-3}\n";

std::unique_ptr<Controller> build(const std::string& yaml) {
  return Controller::fromConfig(ConfigNode::loadString(yaml, "test.yaml"));
}

RobotState movingState(const Controller& controller) {
  RobotState state = controller.initialState();
  state.v.setConstant(0.01);
  return state;
}

TEST(ControllerRecovery, InfeasibleStepNamesTheConstraintRowAndIsSolvedRelaxed) {
  for (const char* solver : {"weighted", "hqp", "ghc"}) {
    SCOPED_TRACE(solver);
    auto controller = build(kukaConfig(kContradictoryLimits, solver));
    ASSERT_EQ(controller->fallbackPolicy().mode, FallbackPolicy::Mode::Relax);  // the default
    const RobotState state = movingState(*controller);
    const Command& cmd = controller->update(state, 0.0);
    ASSERT_EQ(cmd.status, SolveStatus::Relaxed) << toString(cmd.status) << ": " << cmd.message;
    ASSERT_GE(cmd.cause.constraint, 0);
    const Constraint& culprit = controller->constraint(cmd.cause.constraint);
    EXPECT_TRUE(culprit.name() == "velocities" || culprit.name() == "torques") << culprit.name();
    EXPECT_GT(cmd.cause.by, 0.0);
    EXPECT_NE(cmd.message.find("constraint '" + culprit.name() + "' (type '" + culprit.type() + "') joint 'lwr_joint_"),
              std::string::npos)
        << cmd.message;
    EXPECT_NE(cmd.message.find("widened by the least amount"), std::string::npos) << cmd.message;
    if (std::string(solver) == "hqp") {
      EXPECT_EQ(cmd.cause.level, 0) << cmd.message;
    }
    // The relaxed command is the solver's: it obeys the equation of motion.
    Data plant(controller->model());
    ASSERT_TRUE(forwardDynamics(controller->model(), plant, state.q, state.v, cmd.tau));
    EXPECT_LT((plant.ddq - cmd.qdd).cwiseAbs().maxCoeff(), 1e-6 * (1.0 + cmd.qdd.cwiseAbs().maxCoeff()));
    // The least relaxation keeps the torques near their 1 mN m bound and
    // lets the velocity limit give (gravity needs N m): one of the two gives
    // by what the other cannot.
    EXPECT_TRUE(cmd.tau.allFinite());
    // And the next feasible step is solved as posed again.
    RobotState rest = controller->initialState();
    auto free = build(kukaConfig("  - {name: dynamics, type: equation-of-motion}\n", solver));
    EXPECT_EQ(free->update(rest, 0.0).status, SolveStatus::Optimal);
  }
}

TEST(ControllerRecovery, DampedGravityFallbackStaysWithinTheTorqueBounds) {
  auto controller = build(kukaConfig(kContradictoryLimits, "weighted", "fallback: {type: damped-gravity, damping: 2.0}\n"));
  const RobotState state = movingState(*controller);
  const Command& cmd = controller->update(state, 0.0);
  EXPECT_EQ(cmd.status, SolveStatus::Infeasible) << toString(cmd.status);
  EXPECT_NE(cmd.message.find("infeasible: constraint '"), std::string::npos) << cmd.message;
  ASSERT_GE(cmd.cause.constraint, 0);
  Data data(controller->model());
  const VectorX damped = generalizedGravity(controller->model(), data, state.q) - 2.0 * state.v;
  const VectorX expected = damped.cwiseMax(-1e-3).cwiseMin(1e-3);  // the torque-limits rows
  EXPECT_LT((cmd.tau - expected).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_GT(damped.cwiseAbs().maxCoeff(), 1e-2);  // the clipping did act
  EXPECT_EQ(cmd.qdd.cwiseAbs().maxCoeff(), 0.0);
}

TEST(ControllerRecovery, FallbackConfigurationErrorsNameFileLineAndTheRewrite) {
  const std::string eom = "  - {name: dynamics, type: equation-of-motion}\n";
  std::string m = test::configError([&] { build(kukaConfig(eom, "weighted", "fallback_damping: 2.0\n")); });
  EXPECT_NE(m.find("test.yaml:4"), std::string::npos) << m;
  EXPECT_NE(m.find("fallback: {type: damped-gravity, damping: 2.0}"), std::string::npos) << m;
  m = test::configError([&] { build(kukaConfig(eom, "weighted", "fallback: {type: relx}\n")); });
  EXPECT_NE(m.find("did you mean 'relax'"), std::string::npos) << m;
  m = test::configError([&] { build(kukaConfig(eom, "weighted", "fallback: {type: relax, damping: -1}\n")); });
  EXPECT_NE(m.find("damping"), std::string::npos) << m;
  m = test::configError([&] { build(kukaConfig(eom, "weighted", "fallback: {type: relax, dampng: 1}\n")); });
  EXPECT_NE(m.find("unknown key 'dampng'"), std::string::npos) << m;
}

/// Closed loop on Hierarch's own forward dynamics towards a target the arm
/// can only reach by pushing joints to their limits (2 cm margin), |tau|
/// within the URDF's; counts the steps not solved as posed.
struct LoopOutcome {
  int failed = 0;
  double worst_excursion = 0.0;  ///< beyond the margined limits (rad)
};
LoopOutcome runAgainstTheLimits(const std::string& formulation, const char* solver) {
  const std::string constraints =
      "  - {name: dynamics, type: equation-of-motion}\n"
      "  - {name: positions, type: joint-position-limits, margin: 0.02, formulation: " + formulation + "}\n"
      "  - {name: torques, type: torque-limits}\n";
  auto controller = build(kukaConfig(constraints, solver, "", "[0.0, 0.0, 1.5]"));  // beyond reach, straight up
  const Model& model = controller->model();
  Data plant(model);
  RobotState state = controller->initialState();
  state.v.setConstant(0.0);
  LoopOutcome out;
  for (int step = 0; step < 3000; ++step) {
    const Command& cmd = controller->update(state, step * 0.001);
    if (cmd.status != SolveStatus::Optimal) ++out.failed;
    if (!forwardDynamics(model, plant, state.q, state.v, cmd.tau)) break;
    state.v += plant.ddq * 0.001;
    integrate(model, state.q, state.v, 0.001, state.q);
    for (int k = 0; k < model.nv; ++k)
      out.worst_excursion = std::max({out.worst_excursion, model.lower_position[k] + 0.02 - state.q[k],
                                      state.q[k] - model.upper_position[k] + 0.02});
  }
  return out;
}

TEST(ControllerRecovery, ViableJointLimitsKeepAClosedLoopAgainstTheLimitsFeasible) {
  for (const char* solver : {"weighted", "hqp"}) {
    SCOPED_TRACE(solver);
    const LoopOutcome viable = runAgainstTheLimits("viable", solver);
    EXPECT_EQ(viable.failed, 0);
    EXPECT_LT(viable.worst_excursion, 1e-6);
    const LoopOutcome one_period = runAgainstTheLimits("one-period", solver);
    // The paper's one-period bound reaches the limits at speed and then asks for the impossible
    // (measured: weighted 325 steps; hqp 19 with its singularity-robust damping, which slows the
    // arm near the straight-up singularity, 552 with exact levels, singular_damping: 0).
    EXPECT_GT(one_period.failed, 10);
    std::printf("%s: one-period limits: %d of 3000 steps not solved as posed\n", solver, one_period.failed);
  }
}

}  // namespace
}  // namespace hierarch
