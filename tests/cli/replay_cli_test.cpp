// `hierarch replay OUT_DIR` on good and bad input: the page of a run
// directory, and exit code 2 with a message naming what is missing.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "support/cli_runner.hpp"

namespace {

namespace fs = std::filesystem;
using hierarch::test::CliRun;
using hierarch::test::runCli;

fs::path freshDirectory(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

/// HIERARCH_REPLAY_ASSETS=DIR with a stand-in template and script.
std::string standInAssets() {
  const fs::path dir = freshDirectory("hierarch_replay_cli_test_assets");
  std::ofstream(dir / "page.html") << "<script>/*HIERARCH_REPLAY_DATA*/</script><script>/*HIERARCH_REPLAY_SCRIPT*/</script>";
  std::ofstream(dir / "replay.js") << "1;";
  return "HIERARCH_REPLAY_ASSETS=" + dir.string();
}

TEST(ReplayCli, WritesThePageOfARunDirectory) {
  const fs::path run = freshDirectory("hierarch_replay_cli_test_run");
  std::ofstream(run / "log.csv") << "time,q_a\n0,1\n0.005,2\n0.01,3\n";
  std::ofstream(run / "scene.json") << "{}";
  const CliRun r = runCli("replay " + run.string() + " --rate 100", standInAssets());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("replay.html: 2 log rows"), std::string::npos) << r.output;  // t = 0 and 0.01
  EXPECT_TRUE(fs::exists(run / "replay.html"));
}

TEST(ReplayCli, ADirectoryWithoutALogExitsTwoNamingIt) {
  const fs::path empty = freshDirectory("hierarch_replay_cli_test_empty");
  const CliRun r = runCli("replay " + empty.string(), standInAssets());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find((empty / "log.csv").string() + ": no such file"), std::string::npos) << r.output;
  const CliRun missing = runCli("replay /nonexistent/run", standInAssets());
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.output.find("/nonexistent/run: not a directory"), std::string::npos) << missing.output;
}

TEST(ReplayCli, BadArgumentsAreUsageErrors) {
  const CliRun none = runCli("replay", standInAssets());
  EXPECT_EQ(none.exit_code, 2);
  EXPECT_NE(none.output.find("expects exactly one run directory"), std::string::npos) << none.output;
  const CliRun rate = runCli("replay /tmp --rate fast", standInAssets());
  EXPECT_EQ(rate.exit_code, 2);
  EXPECT_NE(rate.output.find("--rate expects a number"), std::string::npos) << rate.output;
}

}  // namespace
