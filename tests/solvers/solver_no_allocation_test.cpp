// hqp and tsid: Controller::update does not touch the heap after its first
// calls, on the example stacks (KUKA with limits and obstacle; humanoid on two
// feet with friction cones and CoP).
#include <gtest/gtest.h>

#include "hierarch/config/config_node.hpp"
#include "hierarch/problem/controller.hpp"
#include "support/allocation_counter.hpp"

namespace hierarch {
namespace {

long allocations(std::unique_ptr<Controller> controller) {
  RobotState state = controller->initialState();
  EXPECT_EQ(controller->update(state, 0.0).status, SolveStatus::Optimal);
  state.v.setConstant(0.05);
  controller->update(state, 0.001);
  test::startCountingAllocations();
  for (int k = 0; k < 10; ++k) {
    state.v[0] += 0.001;
    controller->update(state, 0.002 + 0.001 * k);
  }
  return test::stopCountingAllocations();
}

long allocations(const std::string& config, const std::string& solver) {
  SCOPED_TRACE(config + " " + solver);
  return allocations(Controller::fromFile(std::string(HIERARCH_CONFIGS_DIR) + "/" + config, {solver, ""}));
}

// Both eliminations of the hard rows: the torques first (the default, on
// these stacks), and the full one (torque_elimination: false).
TEST(SolverNoAllocation, Hqp) {
  EXPECT_EQ(allocations("kuka_lwr4.yaml", "hqp"), 0);
  EXPECT_EQ(allocations("humanoid32_standing.yaml", "hqp"), 0);
}

TEST(SolverNoAllocation, HqpWithoutTorqueElimination) {
  const std::string yaml = "robot: {urdf: " + std::string(HIERARCH_CONFIGS_DIR) +
                           "/../models/humanoid32.urdf, base: floating}\n"
                           "initial_state: {base_pose: [0, 0, 0.62, 0, 0, 0, 1]}\n"
                           "tasks:\n"
                           "  - {name: hand, type: cartesian, frame: l_hand, mode: position, kp: 30, kd: 12}\n"
                           "  - {name: posture, type: posture, kp: 30, kd: 12}\n"
                           "constraints:\n  - {name: dynamics, type: equation-of-motion}\n"
                           "  - {name: torques, type: torque-limits}\n"
                           "  - {name: lf, type: contact, frame: l_sole, contact_type: planar}\n"
                           "  - {name: rf, type: contact, frame: r_sole, contact_type: planar}\n"
                           "levels: [[hand], [posture]]\nsolver: {type: hqp, hqp: {torque_elimination: false}}\n";
  EXPECT_EQ(allocations(Controller::fromConfig(ConfigNode::loadString(yaml, "full_elimination.yaml"))), 0);
}

// hqp near the straight-arm singularity of the KUKA, where the end
// effector's level is damped (singular_value_filter.hpp: the bound, the Jacobi
// SVD and the damping run at every step).
TEST(SolverNoAllocation, HqpWithSingularDampingActive) {
  const std::string yaml = "robot: {urdf: " + std::string(HIERARCH_CONFIGS_DIR) +
                           "/../models/kuka_lwr4.urdf, base: fixed}\n"
                           "tasks:\n"
                           "  - {name: ee, type: cartesian, frame: lwr_ee, mode: position, target: [0.1, 0.0, 1.5], kp: 30, kd: 20}\n"
                           "  - {name: posture, type: posture, kp: 30, kd: 20}\n"
                           "constraints:\n  - {name: dynamics, type: equation-of-motion}\n"
                           "  - {name: torques, type: torque-limits, limit: 2}\n"
                           "levels: [[ee], [posture]]\nsolver: {type: hqp}\n";
  auto controller = Controller::fromConfig(ConfigNode::loadString(yaml, "straight_arm.yaml"));
  RobotState state = controller->initialState();
  state.q.setZero();
  state.q[3] = 1e-3;
  EXPECT_EQ(controller->update(state, 0.0).status, SolveStatus::Optimal);
  controller->update(state, 0.001);
  test::startCountingAllocations();
  for (int k = 0; k < 10; ++k) {
    state.q[3] += 1e-4;
    controller->update(state, 0.002 + 0.001 * k);
  }
  EXPECT_EQ(test::stopCountingAllocations(), 0);
}

TEST(SolverNoAllocation, Tsid) {
  EXPECT_EQ(allocations("kuka_lwr4.yaml", "tsid"), 0);
  EXPECT_EQ(allocations("humanoid32_standing.yaml", "tsid"), 0);
}

// H2(b): the momentum distribution with point contacts switched on at run
// time and world-axes wrench set-points (h2b_controller.yaml).
TEST(SolverNoAllocation, TsidForceDistributionWithArmSetPoints) {
  auto controller = Controller::fromFile(std::string(HIERARCH_CONFIGS_DIR) + "/../scenarios/h2b_controller.yaml");
  RobotState state = controller->initialState();
  ASSERT_EQ(controller->update(state, 0.0).status, SolveStatus::Optimal);
  controller->setConstraintEnabled("r_forearm_contact", true);
  controller->update(state, 0.001);
  VectorX target = VectorX::Zero(3);
  target[2] = 15.0;
  const std::string left = "l_forearm_contact", right = "r_forearm_contact";
  Task& left_force = controller->task("l_arm_force");
  // The switches themselves are event handling (Controller::constraint's name
  // lookup may allocate); only the control steps are counted.
  long allocations = 0;
  for (int k = 0; k < 10; ++k) {
    state.v[0] += 0.001;
    if (k == 3) controller->setConstraintEnabled(left, true);
    if (k == 5) left_force.setTarget(target);
    if (k == 8) controller->setConstraintEnabled(right, false);
    test::startCountingAllocations();
    const SolveStatus status = controller->update(state, 0.002 + 0.001 * k).status;
    allocations += test::stopCountingAllocations();
    EXPECT_EQ(status, SolveStatus::Optimal) << k;
  }
  EXPECT_EQ(allocations, 0);
}

}  // namespace
}  // namespace hierarch

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
