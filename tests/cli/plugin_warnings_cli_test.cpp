// The command line reports what the plugin registry met while loading (a
// library that failed to load, a type registered twice) as warnings on
// stderr, and still runs: the test plugins of tests/registry on the search path.
#include <gtest/gtest.h>

#include "support/cli_runner.hpp"

namespace {

using hierarch::test::CliRun;
using hierarch::test::runCli;

const std::string kKuka = std::string(HIERARCH_CONFIGS_DIR) + "/kuka_lwr4.yaml";
const std::string kWithTestPlugins = std::string("HIERARCH_PLUGIN_PATH=") + HIERARCH_TEST_PLUGIN_DIR;

TEST(PluginWarningsCli, LoadProblemsAreWarningsAndTheSolveRuns) {
  const CliRun run = runCli("solve " + kKuka, kWithTestPlugins);
  EXPECT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("status optimal"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("warning: duplicate task type 'shared-task' in hierarch-plugin-test-dup-b.so "
                            "(already registered by hierarch-plugin-test-dup-a.so)"),
            std::string::npos)
      << run.output;
  EXPECT_NE(run.output.find("warning: plugin '" + std::string(HIERARCH_TEST_PLUGIN_DIR) +
                            "/hierarch-plugin-test-abi999.so' was built against plugin ABI 999"),
            std::string::npos)
      << run.output;
  EXPECT_NE(run.output.find("hierarch-plugin-test-no-entry.so' has no entry point"), std::string::npos) << run.output;
}

TEST(PluginWarningsCli, NoWarningWithoutProblems) {
  // (under hqp: the file's own weighted solver warns that it does not use the levels)
  const CliRun run = runCli("solve " + kKuka + " --solver hqp");
  EXPECT_EQ(run.exit_code, 0) << run.output;
  EXPECT_EQ(run.output.find("warning:"), std::string::npos) << run.output;
}

TEST(PluginWarningsCli, WhatTheSolverDoesNotHonourIsAWarning) {
  const CliRun run = runCli("solve " + kKuka);
  EXPECT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("warning: weighted has no strict levels: the 3 levels are not used"), std::string::npos)
      << run.output;
  const CliRun tsid = runCli("solve " + kKuka + " --solver tsid --json");
  EXPECT_NE(tsid.output.find("warning: tsid enforces no inequality: the limits of 'joint_positions', 'joint_velocities', "
                             "'torques', 'obstacle' are checked, not enforced"),
            std::string::npos)
      << tsid.output;
  EXPECT_NE(tsid.output.find("\"warnings\": [\n    \"tsid enforces no inequality"), std::string::npos) << tsid.output;
  EXPECT_EQ(tsid.exit_code, 0);  // within every limit at this state (stack_config_test has a violation)
}

}  // namespace
