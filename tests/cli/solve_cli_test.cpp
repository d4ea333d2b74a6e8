// `hierarch solve` on the example configurations: its JSON, the solver and
// QP overrides, and errors naming file, line and key.
#include <gtest/gtest.h>

#include "support/cli_runner.hpp"

namespace {

using hierarch::test::CliRun;
using hierarch::test::runCli;
using hierarch::test::writeTempFile;

const std::string kKuka = std::string(HIERARCH_CONFIGS_DIR) + "/kuka_lwr4.yaml";
const std::string kHumanoid = std::string(HIERARCH_CONFIGS_DIR) + "/humanoid32_standing.yaml";

TEST(SolveCli, JsonHasTheDocumentedKeys) {
  const CliRun run = runCli("solve " + kKuka + " --json");
  EXPECT_EQ(run.exit_code, 0) << run.output;
  for (const char* key : {"\"tau\"", "\"qdd\"", "\"wrenches\"", "\"tasks\"", "\"name\": \"end_effector\"", "\"residual\"",
                          "\"objective_residual\"", "\"error\"", "\"level\": 0", "\"status\": \"optimal\"", "\"iterations\"", "\"solve_time_us\""})
    EXPECT_NE(run.output.find(key), std::string::npos) << key << "\n" << run.output;
}

TEST(SolveCli, HumanoidStandsOnBothFeet) {
  const CliRun run = runCli("solve " + kHumanoid + " --json");
  EXPECT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("\"status\": \"optimal\""), std::string::npos) << run.output;
}

TEST(SolveCli, StateFileAndQpOverride) {
  const std::string state = writeTempFile("state.yaml", "joints: {lwr_joint_2: 0.3, lwr_joint_4: -0.8}\nv: [0, 0.1, 0, 0, 0, 0, 0]\n");
  for (const char* qp : {"active-set", "ipopt", "nlopt"}) {
    const CliRun run = runCli("solve " + kKuka + " --state " + state + " --qp " + qp);
    EXPECT_EQ(run.exit_code, 0) << qp << "\n" << run.output;
    EXPECT_NE(run.output.find("status optimal"), std::string::npos) << qp << "\n" << run.output;
  }
}

TEST(SolveCli, UnknownSolverIsBlamedOnTheCommandLine) {
  const CliRun run = runCli("solve " + kKuka + " --solver wieghted");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.output.find("--solver: unknown solver type 'wieghted' (did you mean 'weighted'?); known solver types: "),
            std::string::npos)
      << run.output;
  EXPECT_NE(run.output.find("ghc, ghc-quasistatic, hqp, tsid, weighted"), std::string::npos) << run.output;
  // Not on a line of the YAML file, which names another solver.
  EXPECT_EQ(run.output.find("kuka_lwr4.yaml:"), std::string::npos) << run.output;
}

TEST(SolveCli, UnknownQpBackendIsBlamedOnTheCommandLine) {
  const CliRun run = runCli("solve " + kKuka + " --qp activeset");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.output.find("--qp: unknown QP backend type 'activeset' (did you mean 'active-set'?); known QP backend "
                            "types: "),
            std::string::npos)
      << run.output;
  EXPECT_EQ(run.output.find("kuka_lwr4.yaml:"), std::string::npos) << run.output;
}

TEST(SolveCli, SandboxRunBlamesAnUnknownSolverOnTheCommandLine) {
  if (!HIERARCH_CLI_HAS_SANDBOX) GTEST_SKIP() << "this build has no sandbox";
  const CliRun run = runCli("sandbox run " + std::string(HIERARCH_SCENARIOS_DIR) + "/k1_priority_switching.yaml --solver ghq");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.output.find("--solver: unknown solver type 'ghq' (did you mean 'ghc'?); known solver types: "),
            std::string::npos)
      << run.output;
  EXPECT_EQ(run.output.find(".yaml:"), std::string::npos) << run.output;
}

TEST(SolveCli, BadStateFileNamesFileAndKey) {
  const std::string state = writeTempFile("bad_state.yaml", "joints:\n  lwr_joint_22: 0.3\n");
  const CliRun run = runCli("solve " + kKuka + " --state " + state);
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.output.find("hierarch_cli_test_bad_state.yaml:2"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("unknown joint 'lwr_joint_22'"), std::string::npos) << run.output;
}

TEST(SolveCli, MalformedYamlNamesFileAndLine) {
  const std::string config = writeTempFile("malformed.yaml", "robot:\n  urdf: [unclosed\n");
  const CliRun run = runCli("solve " + config);
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.output.find("hierarch_cli_test_malformed.yaml:"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("YAML syntax error"), std::string::npos) << run.output;
}

}  // namespace
