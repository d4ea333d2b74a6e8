// The hierarch command line on good and bad input: exit codes and messages
// that name what is wrong.
#include <gtest/gtest.h>

#include <vector>

#include "support/cli_runner.hpp"

#include "support/test_models.hpp"

namespace {

using hierarch::test::CliRun;
using hierarch::test::runCli;

std::string writeTemp(const std::string& name, const std::string& content) {
  return hierarch::test::writeTempFile(name, content);
}

const std::string kThreeLink = hierarch::test::testDataFile("three_link.urdf");

/// `model check` needs the Bullet sandbox (-DHIERARCH_BUILD_SANDBOX).
#define SKIP_WITHOUT_SANDBOX() \
  if (!HIERARCH_CLI_HAS_SANDBOX) GTEST_SKIP() << "this build has no sandbox: no model check"

TEST(ModelCli, InfoPrintsDofMassAndJoints) {
  const CliRun run = runCli("model info " + kThreeLink);
  EXPECT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("nq = 3, nv = 3"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("shoulder"), std::string::npos);
  EXPECT_NE(run.output.find("4.7 kg"), std::string::npos) << run.output;
}

TEST(ModelCli, InfoJsonAndFramePose) {
  const CliRun run = runCli("model info " + kThreeLink + " --json --frame tool");
  EXPECT_EQ(run.exit_code, 0) << run.output;
  for (const char* key : {"\"nv\": 3", "\"mass\": 4.7", "\"joints\"", "\"frames\"", "\"frame\""})
    EXPECT_NE(run.output.find(key), std::string::npos) << key << "\n" << run.output;
}

TEST(ModelCli, CheckJsonHasTheDocumentedKeysAndPasses) {
  SKIP_WITHOUT_SANDBOX();
  const CliRun run = runCli("model check " + kThreeLink + " --samples 5 --seed 3 --json");
  EXPECT_EQ(run.exit_code, 0) << run.output;
  for (const char* key : {"\"nv\": 3", "\"mass\"", "\"samples\": 5", "\"max_rel_err\"", "\"mass_matrix\"", "\"bias\"",
                          "\"forward_dynamics\"", "\"jacobian_fd\"", "\"com_jacobian_fd\"", "\"centroidal_fd\"",
                          "\"pass\": true"})
    EXPECT_NE(run.output.find(key), std::string::npos) << key << "\n" << run.output;
}

TEST(ModelCli, MissingFileExitsTwoNamingIt) {
  SKIP_WITHOUT_SANDBOX();
  const CliRun run = runCli("model check /nonexistent/arm.urdf");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.output.find("/nonexistent/arm.urdf"), std::string::npos) << run.output;
}

/// Runs `model <command>` on a URDF with the given content; expects exit
/// code 2 and every `expected` piece in the message.
void expectBadUrdfRejected(const std::string& command, const std::string& file, const std::string& content,
                           const std::vector<std::string>& expected) {
  const std::string path = writeTemp(file, content);
  const CliRun run = runCli("model " + command + " " + path);
  EXPECT_EQ(run.exit_code, 2) << run.output;
  for (const std::string& piece : expected) EXPECT_NE(run.output.find(piece), std::string::npos) << piece << "\n" << run.output;
}

TEST(ModelCli, MalformedXmlExitsTwoNamingTheFile) {
  expectBadUrdfRejected("info", "malformed.urdf", "<robot name='r'><link name='a'>",
                        {"hierarch_cli_test_malformed.urdf", "not a valid URDF"});
}

TEST(ModelCli, InvalidInertiaExitsTwoNamingTheLink) {
  SKIP_WITHOUT_SANDBOX();
  expectBadUrdfRejected("check", "inertia.urdf",
                        "<robot name='r'><link name='slab'><inertial><mass value='1'/><inertia ixx='0.1' ixy='0' "
                        "ixz='0' iyy='0.1' iyz='0' izz='0.9'/></inertial></link></robot>",
                        {"link 'slab'", "triangle"});
}

TEST(ModelCli, UnsupportedJointExitsTwoNamingTheJoint) {
  expectBadUrdfRejected("info", "joint.urdf",
                        "<robot name='r'><link name='a'/><link name='b'/><joint name='float_me' type='floating'>"
                        "<parent link='a'/><child link='b'/></joint></robot>",
                        {"joint 'float_me'", "not supported"});
}

TEST(ModelCli, UnknownFrameExitsTwoNamingIt) {
  const CliRun run = runCli("model info " + kThreeLink + " --frame toool");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.output.find("unknown frame 'toool'"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("did you mean 'tool'"), std::string::npos) << run.output;
}

TEST(ModelCli, BadUsageExitsTwoWithUsage) {
  SKIP_WITHOUT_SANDBOX();
  CliRun run = runCli("model check " + kThreeLink + " --samples many");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.output.find("--samples"), std::string::npos) << run.output;
  run = runCli("model check " + kThreeLink + " --bogus");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.output.find("unknown option '--bogus'"), std::string::npos) << run.output;
  run = runCli("model fly");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.output.find("unknown command"), std::string::npos) << run.output;
}

TEST(ModelCli, WithoutSandboxCheckAndRunSaySoAndExitTwo) {
  if (HIERARCH_CLI_HAS_SANDBOX) GTEST_SKIP() << "this build has the sandbox";
  for (const std::string& command : {"model check " + kThreeLink, std::string("sandbox run scenario.yaml")}) {
    const CliRun run = runCli(command);
    EXPECT_EQ(run.exit_code, 2) << command;
    EXPECT_NE(run.output.find("this build has no sandbox"), std::string::npos) << command << "\n" << run.output;
  }
  const CliRun info = runCli("model info " + kThreeLink);
  EXPECT_EQ(info.exit_code, 0) << info.output;
}

}  // namespace
