// Controller::update does not touch the heap after its first call, on the
// KUKA arm (limits, obstacle plane) and on the humanoid standing on two feet
// (contacts, friction cones, CoP), including a failing (invalid) state.
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>

#include "hierarch/model.hpp"
#include "hierarch/problem/controller.hpp"
#include "support/allocation_counter.hpp"

namespace hierarch {
namespace {

long allocationsOfTenUpdates(Controller& controller, RobotState state) {
  controller.update(state, 0.0);  // first call: may size lazily
  state.v.setConstant(0.05);
  controller.update(state, 0.001);
  RobotState bad = state;
  bad.q[0] = std::nan("");
  test::startCountingAllocations();
  for (int k = 0; k < 10; ++k) {
    state.v[0] += 0.001;
    controller.update(state, 0.002 + 0.001 * k);
  }
  controller.update(bad, 0.02);
  return test::stopCountingAllocations();
}

TEST(ControllerNoAllocation, KukaWithLimitsAndObstacle) {
  auto controller = Controller::fromFile(std::string(HIERARCH_CONFIGS_DIR) + "/kuka_lwr4.yaml");
  EXPECT_EQ(allocationsOfTenUpdates(*controller, controller->initialState()), 0);
}

TEST(ControllerNoAllocation, HumanoidStandingOnTwoFeet) {
  auto controller = Controller::fromFile(std::string(HIERARCH_CONFIGS_DIR) + "/humanoid32_standing.yaml");
  const Command& cmd = controller->update(controller->initialState(), 0.0);
  ASSERT_EQ(cmd.status, SolveStatus::Optimal) << cmd.message;
  EXPECT_EQ(allocationsOfTenUpdates(*controller, controller->initialState()), 0);
}

// An infeasible step, named and relaxed (the default fallback) or answered
// with damped gravity compensation, in every QP-based solver.
TEST(ControllerNoAllocation, InfeasibleStepsAreNamedAndRecoveredWithoutAllocating) {
  const std::string base = "robot: {urdf: " + std::string(HIERARCH_CONFIGS_DIR) +
                           "/../models/kuka_lwr4.urdf, base: fixed}\n"
                           "initial_state: {joints: {lwr_joint_2: 0.6, lwr_joint_4: -1.2}}\n"
                           "tasks:\n  - {name: ee, type: cartesian, frame: lwr_ee, target: [0.4, 0.1, 0.6]}\n"
                           "  - {name: posture, type: posture, weight: 1.0e-5}\n"
                           "constraints:\n  - {name: dynamics, type: equation-of-motion}\n"
                           "  - {name: velocities, type: joint-velocity-limits, limit: 1.0e-4, braking_acceleration: 1.0e6}\n"
                           "  - {name: torques, type: torque-limits, limit: 1.0e-3}\n";
  for (const char* fallback : {"relax", "damped-gravity"})
    for (const char* solver : {"weighted", "hqp", "ghc"}) {
      SCOPED_TRACE(std::string(solver) + " " + fallback);
      auto controller = Controller::fromConfig(ConfigNode::loadString(
          base + "solver: {type: " + solver + "}\nfallback: {type: " + fallback + ", damping: 1.0}\n", "test.yaml"));
      RobotState state = controller->initialState();
      state.v.setConstant(0.01);
      const Command& cmd = controller->update(state, 0.0);
      ASSERT_TRUE(cmd.status == SolveStatus::Relaxed || cmd.status == SolveStatus::Infeasible) << toString(cmd.status);
      EXPECT_GE(cmd.cause.constraint, 0) << cmd.message;
      EXPECT_EQ(allocationsOfTenUpdates(*controller, state), 0);
    }
}

// The run-time hierarchy runs inside update(): alpha ramps (ghc), weight and
// target ramps (weighted, hqp), a limit the solver ignores (tsid), all
// allocation-free once scheduled.
TEST(ControllerNoAllocation, RunTimeHierarchyRampsInEverySolver) {
  for (const char* solver : {"ghc", "ghc-quasistatic", "weighted", "hqp", "tsid"}) {
    SCOPED_TRACE(solver);
    auto controller = Controller::fromFile(std::string(HIERARCH_CONFIGS_DIR) + "/kuka_lwr4.yaml", {solver, ""});
    controller->update(controller->initialState(), 0.0);
    controller->setHierarchy({{"elbow"}, {"end_effector"}, {"posture"}}, 0.002, 0.1);
    controller->deleteTask("posture", 0.002, 0.1);
    controller->rampWeight("elbow", 0.5, 0.002, 0.1);
    VectorX target(3);
    target << 0.4, 0.1, 0.5;
    controller->rampTarget("end_effector", target, 0.002, 0.1);
    controller->setPriority("elbow", "end_effector", 0.5, 0.002, 0.1);
    EXPECT_EQ(allocationsOfTenUpdates(*controller, controller->initialState()), 0);
  }
}

// hqp and tsid blend a level switch with a second solver instance,
// configured by setHierarchy: its very first update does not allocate either.
TEST(ControllerNoAllocation, BlendedLevelSwitchFromItsFirstUpdate) {
  const std::string path = std::string(HIERARCH_CONFIGS_DIR) + "/kuka_lwr4.yaml";
  std::ifstream in(path);
  const std::string yaml((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  for (const char* solver : {"hqp", "tsid"}) for (const char* mode : {"blend", "references"}) {
    SCOPED_TRACE(std::string(solver) + ", level_switches: " + mode);
    auto controller =
        Controller::fromConfig(ConfigNode::loadString(yaml + "\nlevel_switches: " + mode + "\n", path), {solver, ""});
    RobotState state = controller->initialState();
    controller->update(state, 0.0);
    controller->update(state, 0.001);
    controller->setHierarchy({{"elbow"}, {"end_effector"}, {"posture"}}, 0.002, 0.1);
    test::startCountingAllocations();
    const Command& cmd = controller->update(state, 0.002);
    controller->update(state, 0.05);
    EXPECT_EQ(test::stopCountingAllocations(), 0);
    EXPECT_EQ(cmd.status, SolveStatus::Optimal);
  }
}

}  // namespace
}  // namespace hierarch

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
