// The ghc and ghc-quasistatic solvers do not touch the heap in solve(): the
// controller's update on the KUKA (limits, obstacle) and on the humanoid
// standing on two feet (contacts, friction cones, CoP), during a scheduled
// priority transition.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "hierarch/model.hpp"
#include "hierarch/problem/controller.hpp"
#include "support/allocation_counter.hpp"

namespace hierarch {
namespace {

std::unique_ptr<Controller> withSolver(const std::string& file, const std::string& solver) {
  ControllerOverrides o;
  o.solver = solver;
  return Controller::fromFile(std::string(HIERARCH_CONFIGS_DIR) + "/" + file, o);
}

long allocationsOfTenUpdates(Controller& controller) {
  RobotState state = controller.initialState();
  controller.update(state, 0.0);
  state.v.setConstant(0.05);
  controller.update(state, 0.001);
  EXPECT_TRUE(controller.solver().scheduleTransition(0, 1, 1.0, 0.002, 0.008) ||
              std::string(controller.solver().type()) == "none");
  test::startCountingAllocations();
  for (int k = 0; k < 10; ++k) {
    state.v[0] += 0.001;
    controller.update(state, 0.002 + 0.001 * k);
  }
  controller.solver().setPriority(1, 0, 0.3);
  controller.update(state, 0.02);
  return test::stopCountingAllocations();
}

TEST(GhcNoAllocation, Kuka) {
  for (const char* solver : {"ghc", "ghc-quasistatic"}) {
    auto c = withSolver("kuka_lwr4.yaml", solver);
    EXPECT_EQ(allocationsOfTenUpdates(*c), 0) << solver;
  }
}

TEST(GhcNoAllocation, HumanoidStandingOnTwoFeet) {
  for (const char* solver : {"ghc", "ghc-quasistatic"}) {
    auto c = withSolver("humanoid32_standing.yaml", solver);
    const Command& cmd = c->update(c->initialState(), 0.0);
    EXPECT_EQ(cmd.status, SolveStatus::Optimal) << solver << ": " << cmd.message;
    EXPECT_EQ(allocationsOfTenUpdates(*c), 0) << solver;
  }
}

// The strict cascade (K1's controller, joints 1 and 6 1 mrad/s short of
// their velocity bound): the stages run, allocation-free. That they ran shows in
// the solution, which differs from the paper's single QP's.
TEST(GhcNoAllocation, StrictCascadeUnderActiveBounds) {
  const std::string file = std::string(HIERARCH_CONFIGS_DIR) + "/../scenarios/k1_controller.yaml";
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  std::string paper_yaml = text.str();
  const std::size_t ghc = paper_yaml.find("  ghc:\n");
  ASSERT_NE(ghc, std::string::npos);
  paper_yaml.insert(ghc + 7, "    under_active_bounds: paper\n");
  auto strict = Controller::fromFile(file);
  auto paper = Controller::fromConfig(ConfigNode::loadString(paper_yaml, file));
  RobotState state = strict->initialState();
  state.v[0] = state.v[5] = 0.999;
  strict->update(state, 0.0);
  double difference = 0.0;
  for (int k = 0; k < 10; ++k) {
    state.v[5] -= 0.0001;
    test::startCountingAllocations();
    const Command& cmd = strict->update(state, 0.001 * (k + 1));
    EXPECT_EQ(test::stopCountingAllocations(), 0) << "update " << k;
    EXPECT_EQ(cmd.status, SolveStatus::Optimal) << cmd.message;
    EXPECT_EQ(cmd.message, "");
    const Command& reference = paper->update(state, 0.001 * (k + 1));
    difference = std::max(difference, (cmd.tau - reference.tau).cwiseAbs().maxCoeff());
  }
  EXPECT_GT(difference, 1e-6) << "the cascade did not run: the bounds are not active";
}

// The H1 controller (docs/results.md): force tasks fed a measurement every
// period, wrench tasks on the soles' moments, a posture with per-joint gains.
TEST(GhcNoAllocation, TablePushControllerWithForceMeasurements) {
  auto c = Controller::fromFile(std::string(HIERARCH_CONFIGS_DIR) + "/../scenarios/h1_controller.yaml");
  RobotState state = c->initialState();
  VectorX force = VectorX::Constant(1, 12.0);
  const int rh = c->taskIndex("rh_force");
  ASSERT_GE(rh, 0);
  c->update(state, 0.0);
  test::startCountingAllocations();
  for (int k = 0; k < 10; ++k) {
    force[0] += 1.0;
    EXPECT_TRUE(c->task(rh).setMeasurement(force));
    state.v[7] += 0.001;
    const Command& cmd = c->update(state, 0.001 * (k + 1));
    EXPECT_EQ(cmd.status, SolveStatus::Optimal);
  }
  EXPECT_EQ(test::stopCountingAllocations(), 0);
}

}  // namespace
}  // namespace hierarch

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
