// A recorded closed-loop run replayed through Controller::update alone
// (ControllerInputTape, replayController; docs/performance.md "Controller
// replay"): the replay must give the run's torques bit for bit and read the
// run's contact forces, period by period, warm starts included; it must see a
// divergence when the controller is not the run's; and the run's metrics give
// the p99 step time and the most QP iterations of one update.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <stdexcept>
#include <string>

#include "hierarch/sandbox/controller_replay.hpp"
#include "hierarch/sandbox/simulation_runner.hpp"
#include "support/scenario_run.hpp"
#include "support/table_push_expectations.hpp"

namespace {

using hierarch::sandbox::ControllerInputTape;
using hierarch::sandbox::ReplayOptions;
using hierarch::sandbox::ReplayResult;
using hierarch::sandbox::RunOptions;
using hierarch::sandbox::RunResult;

std::string scenarioPath(const std::string& name) { return std::string(HIERARCH_SCENARIOS_DIR) + "/" + name + ".yaml"; }

RunResult record(const std::string& name, double duration, ControllerInputTape& tape, const std::string& solver = "") {
  RunOptions options;
  options.plots = false;
  options.replay = false;
  options.duration = duration;
  options.solver = solver;
  options.out_dir = (std::filesystem::temp_directory_path() / ("hierarch_replay_" + name + solver)).string();
  options.record_inputs = &tape;
  return hierarch::sandbox::runScenario(scenarioPath(name), options);
}

int maxForceReadsPerStep(const ControllerInputTape& tape) {
  int most = 0;
  for (int k = 0; k < tape.numSteps(); ++k) most = std::max(most, tape.forceEnd(k) - tape.forceBegin(k));
  return most;
}

double maxRecordedForce(const ControllerInputTape& tape) {
  double most = 0.0;
  for (int k = 0; k < tape.numSteps(); ++k)
    for (int i = tape.forceBegin(k); i < tape.forceEnd(k); ++i) most = std::max(most, tape.force(i));
  return most;
}

TEST(ControllerReplay, ReproducesTheK1RunBitForBit) {
  ControllerInputTape tape;
  const RunResult run = record("k1_priority_switching", 2.0, tape);
  ASSERT_EQ(tape.numSteps(), 2000);
  const ReplayResult replay = hierarch::sandbox::replayController(scenarioPath("k1_priority_switching"), tape);
  ASSERT_EQ(replay.step_cpu_us.size(), 2000u);
  EXPECT_EQ(replay.max_torque_difference, 0.0);
  EXPECT_EQ(replay.mismatched_steps, 0);
  EXPECT_EQ(replay.failed_steps, run.failed_steps);
  for (int k = 0; k < tape.numSteps(); ++k) ASSERT_EQ(replay.iterations[k], tape.iterations(k)) << "period " << k;
  // The run's metrics: the most QP iterations of one update, and the p99 step time.
  EXPECT_EQ(run.metrics.max_qp_iterations, replay.maxIterations());
  EXPECT_GE(run.metrics.max_qp_iterations, 1);
  EXPECT_GT(run.metrics.p99_step_time_us, 0.0);
  EXPECT_LE(run.metrics.p99_step_time_us, run.metrics.max_step_time_us);
  EXPECT_GT(replay.stepTimeQuantile(0.5), 0.0);
  EXPECT_LE(replay.stepTimeQuantile(0.5), replay.stepTimeQuantile(0.99));
  EXPECT_LE(replay.stepTimeQuantile(0.99), replay.maxStepTime());
}

// H1 under the quasi-static GHC: the state machine's on_contact condition and
// the force tasks' feedback read Bullet's contact forces; the replay gets them
// from the tape, and the contact (the hand pushing with about 30 N) is in it.
TEST(ControllerReplay, ReproducesTheH1ContactSwitchFromTheRecordedForces) {
  ControllerInputTape tape;
  const RunResult run = record("h1_table_push_t003", 3.0, tape);
  ASSERT_TRUE(hierarch::test::enteredState(run, "rh_contact"));
  EXPECT_GE(maxForceReadsPerStep(tape), 2);  // the director's and the force task's
  EXPECT_GT(maxRecordedForce(tape), 10.0);
  const ReplayResult replay = hierarch::sandbox::replayController(scenarioPath("h1_table_push_t003"), tape);
  EXPECT_EQ(replay.max_torque_difference, 0.0);
  EXPECT_EQ(replay.mismatched_steps, 0);
  EXPECT_EQ(replay.failed_steps, run.failed_steps);
}

TEST(ControllerReplay, SeesAReplayThatIsNotItsRun) {
  ControllerInputTape tape;
  record("k1_priority_switching", 0.5, tape);
  ReplayOptions other;
  other.solver = "hqp";
  const ReplayResult replay = hierarch::sandbox::replayController(scenarioPath("k1_priority_switching"), tape, other);
  EXPECT_GT(replay.max_torque_difference, 1e-6);
}

TEST(ControllerReplay, RefusesATapeOfAnotherRobot) {
  ControllerInputTape tape;
  record("k1_priority_switching", 0.01, tape);
  try {
    hierarch::sandbox::replayController(scenarioPath("h2a_com_sinusoid"), tape);
    FAIL() << "a KUKA tape replayed on the humanoid";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("nv = 7"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("nv = 38"), std::string::npos) << e.what();
  }
}

}  // namespace
