// `hierarch solve` on the example configurations: its JSON, the solver and
// QP overrides, and errors naming file, line and key.
#include <gtest/gtest.h>

#include <sstream>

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

// An infeasible instant: exit 1, the message and "cause" name the constraint
// row; under every QP solver the default fallback solves it relaxed.
TEST(SolveCli, InfeasibleInstantNamesItsCauseAndIsSolvedRelaxed) {
  const std::string config = std::string(HIERARCH_CONFIGS_DIR) + "/kuka_lwr4_infeasible.yaml";
  for (const char* solver : {"hqp", "weighted", "ghc"}) {
    const CliRun run = runCli("solve " + config + " --json --solver " + solver);
    EXPECT_EQ(run.exit_code, 1) << solver << "\n" << run.output;
    EXPECT_NE(run.output.find("\"status\": \"relaxed\""), std::string::npos) << solver << "\n" << run.output;
    const std::size_t cause = run.output.find("\"cause\": {");
    ASSERT_NE(cause, std::string::npos) << solver << "\n" << run.output;
    EXPECT_NE(run.output.find("\"constraint\": \"velocities\"", cause), std::string::npos) << run.output;
    EXPECT_NE(run.output.find("\"type\": \"joint-velocity-limits\"", cause), std::string::npos) << run.output;
    EXPECT_NE(run.output.find("\"side\": \"lower\"", cause), std::string::npos) << run.output;
    EXPECT_NE(run.output.find("infeasible: constraint 'velocities' (type 'joint-velocity-limits') joint 'lwr_joint_"),
              std::string::npos)
        << solver << "\n" << run.output;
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

TEST(SolveCli, AnUnknownKeyInTheStateFileIsRejected) {
  // `joint:` for `joints:` used to solve at the neutral state without a word.
  const std::string state = writeTempFile("typo_state.yaml", "joint:\n  lwr_joint_2: 0.3\n");
  const CliRun run = runCli("solve " + kKuka + " --state " + state);
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_NE(run.output.find("hierarch_cli_test_typo_state.yaml:1: unknown key 'joint' (did you mean 'joints'?)"),
            std::string::npos) << run.output;
}

TEST(SolveCli, ADirectoryAsTheConfigurationIsNamedAsSuch) {
  const std::string dir = HIERARCH_CONFIGS_DIR;
  CliRun run = runCli("solve " + dir);
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_NE(run.output.find(dir + ": is a directory, not a YAML file"), std::string::npos) << run.output;
  run = runCli("solve " + kKuka + " --state " + dir);
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_NE(run.output.find(dir + ": is a directory, not a YAML file"), std::string::npos) << run.output;
}

TEST(SolveCli, AHugeFrictionConeFacetCountIsAConfigurationError) {
  // 2147483647 facets crashed the command (a negative resize after overflow).
  std::ifstream in(std::string(HIERARCH_CONFIGS_DIR) + "/humanoid32_standing.yaml");
  std::stringstream text;
  text << in.rdbuf();
  std::string yaml = text.str();
  const std::size_t at = yaml.find("facets: 4");
  ASSERT_NE(at, std::string::npos);
  yaml.replace(at, 9, "facets: 2147483647");
  const std::size_t urdf = yaml.find("../models/");
  ASSERT_NE(urdf, std::string::npos);
  yaml.replace(urdf, 10, std::string(HIERARCH_CONFIGS_DIR) + "/../models/");
  const std::string config = writeTempFile("facets.yaml", yaml);
  const CliRun run = runCli("solve " + config);
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_NE(run.output.find("constraint 'left_friction': key 'facets': must be between 3 and 64, got 2147483647"),
            std::string::npos) << run.output;
}

}  // namespace
