// `hierarch sandbox sweep` (docs/sandbox.md, "Sweeps") and the overrides it is
// made of (`sandbox run --set`, sandbox/yaml_overrides.hpp): a 2 x 2 grid of a
// cut-short K1 run in two processes, a bad override path, a failing case.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "hierarch/sandbox/yaml_overrides.hpp"
#include "support/cli_runner.hpp"

namespace {

namespace fs = std::filesystem;
using hierarch::sandbox::OverrideError;
using hierarch::sandbox::YamlOverride;
using hierarch::test::CliRun;
using hierarch::test::runCli;

const std::string kK1 = std::string(HIERARCH_SCENARIOS_DIR) + "/k1_priority_switching.yaml";

fs::path freshDirectory(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("hierarch_sweep_cli_test_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::vector<std::vector<std::string>> readCsv(const fs::path& path) {
  // The test's fields have no quotes or commas but the case names and commands.
  std::vector<std::vector<std::string>> rows;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> row;
    std::string field;
    bool quoted = false;
    for (const char c : line) {
      if (c == '"') quoted = !quoted;
      else if (c == ',' && !quoted) row.push_back(field), field.clear();
      else field += c;
    }
    row.push_back(field);
    rows.push_back(row);
  }
  return rows;
}

std::string readFile(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(SandboxSweepCli, AGridOfTwoByTwoRunsInTwoProcessesIntoOneTable) {
  const fs::path dir = freshDirectory("grid");
  std::ofstream(dir / "sweep.yaml") << "scenario: " << kK1 << "\n"
                                    << "grid:\n"
                                    << "  scenario.duration: [0.05, 0.1]\n"
                                    << "  controller.solver.type: [ghc, hqp]\n"
                                    << "metrics: [sim_time, solver, integrated_jerk_total, phases.2▷1▷3.t_end]\n"
                                    << "jobs: 2\n"
                                    << "output: " << (dir / "out").string() << "\n";
  const CliRun r = runCli("sandbox sweep " + (dir / "sweep.yaml").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("4 of 4 cases ok"), std::string::npos) << r.output;
  const auto rows = readCsv(dir / "out" / "sweep.csv");
  ASSERT_EQ(rows.size(), 5u) << readFile(dir / "out" / "sweep.csv");
  const std::vector<std::string> header{"case", "status", "scenario.duration", "controller.solver.type", "sim_time",
                                        "solver", "integrated_jerk_total", "phases.2▷1▷3.t_end", "message", "command"};
  EXPECT_EQ(rows[0], header);
  // The first grid key outermost, in the file's order of values.
  const char* durations[] = {"0.05", "0.05", "0.1", "0.1"};
  const char* solvers[] = {"ghc", "hqp", "ghc", "hqp"};
  for (int i = 0; i < 4; ++i) {
    const auto& row = rows[i + 1];
    ASSERT_EQ(row.size(), header.size());
    EXPECT_EQ(row[0].substr(0, 4), "00" + std::to_string(i) + "_");
    EXPECT_EQ(row[1], "ok") << row[8];
    EXPECT_EQ(row[2], durations[i]);
    EXPECT_EQ(row[3], solvers[i]);
    EXPECT_NEAR(std::stod(row[4]), std::stod(durations[i]), 1e-9);  // the duration override took effect
    EXPECT_EQ(row[5], solvers[i]);                                   // and the solver override
    EXPECT_NEAR(std::stod(row[7]), std::stod(durations[i]), 1e-9);   // a list element by its name
    EXPECT_TRUE(fs::exists(dir / "out" / row[0] / "metrics.json"));
    EXPECT_FALSE(fs::exists(dir / "out" / row[0] / "replay.html"));
  }
  // The solvers move differently: the jerk differs between ghc and hqp, and with the duration.
  EXPECT_NE(rows[1][6], rows[2][6]);
  EXPECT_NE(rows[1][6], rows[3][6]);
  const std::string md = readFile(dir / "out" / "sweep.md");
  EXPECT_NE(md.find("| case | status | `scenario.duration` | `controller.solver.type` | `sim_time` |"), std::string::npos) << md;
  int md_rows = 0;
  for (std::size_t at = md.find("\n| 00"); at != std::string::npos; at = md.find("\n| 00", at + 1)) ++md_rows;
  EXPECT_EQ(md_rows, 4) << md;
  // Each case's command reproduces it.
  EXPECT_NE(readFile(dir / "out" / rows[2][0] / "command.txt").find("--set controller.solver.type=hqp"), std::string::npos);
}

TEST(SandboxSweepCli, AListOfScenariosIsTheOutermostAxis) {
  const fs::path dir = freshDirectory("scenarios");
  std::ofstream(dir / "sweep.yaml") << "scenario: [" << kK1 << ", " << HIERARCH_SCENARIOS_DIR << "/k3_ghc_vs_hqp.yaml]\n"
                                    << "grid: {scenario.duration: [0.02, 0.03]}\n"
                                    << "metrics: [scenario, sim_time]\n";
  const CliRun r = runCli("sandbox sweep " + (dir / "sweep.yaml").string() + " --out " + (dir / "out").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto rows = readCsv(dir / "out" / "sweep.csv");
  ASSERT_EQ(rows.size(), 5u);
  EXPECT_EQ(rows[0][2], "scenario");
  const char* names[] = {"k1_priority_switching", "k1_priority_switching", "k3_ghc_vs_hqp", "k3_ghc_vs_hqp"};
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(rows[i + 1][1], "ok");
    EXPECT_NE(rows[i + 1][2].find(names[i]), std::string::npos) << rows[i + 1][2];
    EXPECT_EQ(rows[i + 1][4], names[i]);  // metrics.json's own `scenario`
    EXPECT_EQ(rows[i + 1][0].substr(4, std::string(names[i]).size()), names[i]);
  }
}

TEST(SandboxSweepCli, AnOverridePathThatDoesNotExistIsAnErrorNamingItAndItsLine) {
  const fs::path dir = freshDirectory("bad_path");
  std::ofstream(dir / "sweep.yaml") << "scenario: " << kK1 << "\n"
                                    << "grid:\n"
                                    << "  scenario.duration: [0.05]\n"
                                    << "  controller.tasks.9.kp: [1, 2]\n"
                                    << "metrics: [sim_time]\n";
  const CliRun r = runCli("sandbox sweep " + (dir / "sweep.yaml").string() + " --out " + (dir / "out").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("sweep.yaml:4: override 'controller.tasks.9.kp': index 9 is out of range"), std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(dir / "out" / "sweep.csv"));

  std::ofstream(dir / "typo.yaml") << "scenario: " << kK1 << "\n"
                                   << "cases:\n"
                                   << "  - {scenario.duration: 0.05}\n"
                                   << "  - {controller.solver.ghc.regularisation: 0.01}\n"
                                   << "  - {controller.solver.gcc.regularization: 0.01}\n"
                                   << "metrics: [sim_time]\n";
  const CliRun typo = runCli("sandbox sweep " + (dir / "typo.yaml").string() + " --out " + (dir / "out").string());
  EXPECT_EQ(typo.exit_code, 2) << typo.output;
  EXPECT_NE(typo.output.find("typo.yaml:4: override 'controller.solver.ghc.regularisation': a new key 'regularisation'"),
            std::string::npos)
      << typo.output;
  EXPECT_NE(typo.output.find("did you mean 'regularization'?"), std::string::npos) << typo.output;

  std::ofstream(dir / "deep.yaml") << "scenario: " << kK1 << "\n"
                                   << "grid: {controller.solver.hqp.rank_tolerance: [0.1]}\n"
                                   << "metrics: [sim_time]\n";
  const CliRun deep = runCli("sandbox sweep " + (dir / "deep.yaml").string() + " --out " + (dir / "out").string());
  EXPECT_EQ(deep.exit_code, 2) << deep.output;
  EXPECT_NE(deep.output.find("deep.yaml:2: override 'controller.solver.hqp.rank_tolerance': no key 'hqp' in "
                             "'controller.solver'"),
            std::string::npos)
      << deep.output;

  const CliRun run = runCli("sandbox run " + kK1 + " --set scenario.durations=1 --out " + (dir / "run").string());
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_NE(run.output.find("unknown key 'durations' (did you mean 'duration'?)"), std::string::npos) << run.output;
}

TEST(SandboxSweepCli, AFailingCaseIsARowOfTheTableNotTheEndOfTheSweep) {
  const fs::path dir = freshDirectory("failing_case");
  std::ofstream(dir / "sweep.yaml") << "scenario: " << kK1 << "\n"
                                    << "grid:\n"
                                    << "  scenario.duration: [0.05]\n"
                                    << "  controller.tasks.0.kp: [30, -1]\n"
                                    << "metrics: [sim_time]\n";
  const CliRun r = runCli("sandbox sweep " + (dir / "sweep.yaml").string() + " --jobs 2 --out " + (dir / "out").string());
  EXPECT_EQ(r.exit_code, 1) << r.output;
  const auto rows = readCsv(dir / "out" / "sweep.csv");
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[1][1], "ok");
  EXPECT_EQ(rows[1][4], "0.050000000000000003");
  EXPECT_EQ(rows[2][1], "error");
  EXPECT_EQ(rows[2][4], "");
  EXPECT_NE(rows[2][5].find("key 'kp'"), std::string::npos) << rows[2][5];
  EXPECT_NE(readFile(dir / "out" / "sweep.md").find("| error |"), std::string::npos);
}

TEST(SandboxSweepCli, SandboxRunSetReplacesAValueOfTheScenario) {
  const fs::path dir = freshDirectory("set");
  const CliRun r = runCli("sandbox run " + kK1 + " --set scenario.duration=0.02 --set controller.solver.type=hqp --no-plots --no-replay --out " +
                          dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("solver hqp: 0.020 s simulated"), std::string::npos) << r.output;
}

YamlOverride override_(const std::string& path, const std::string& value) {
  return {path, YAML::Load(value), "here"};
}

TEST(YamlOverrides, ReplaceOrAddTheLastSegmentOnly) {
  YAML::Node root = YAML::Load("a: {b: [1, {c: 2}], d: x}\n");
  hierarch::sandbox::applyOverride(root, override_("controller.a.b.1.c", "3"), "f.yaml");
  hierarch::sandbox::applyOverride(root, override_("controller.a.e", "[1, 2]"), "f.yaml");  // a new key of a map
  hierarch::sandbox::applyOverride(root, override_("controller.a.b.0", "{k: v}"), "f.yaml");
  EXPECT_EQ(hierarch::sandbox::overrideValueText(root), "{a: {b: [{k: v}, {c: 3}], d: x, e: [1, 2]}}");
  EXPECT_THROW(hierarch::sandbox::applyOverride(root, override_("controller.a.f.g", "1"), "f.yaml"), OverrideError);
  EXPECT_THROW(hierarch::sandbox::applyOverride(root, override_("controller.a.d.g", "1"), "f.yaml"), OverrideError);
  EXPECT_THROW(hierarch::sandbox::applyOverride(root, override_("controller.a.b.2", "1"), "f.yaml"), OverrideError);
  EXPECT_THROW(hierarch::sandbox::applyOverride(root, override_("controller.a", "1"), "f.yaml"), OverrideError);
  hierarch::sandbox::ScenarioOverrides overrides;
  EXPECT_THROW(hierarch::sandbox::addOverride(overrides, "duration", YAML::Load("1"), "here"), OverrideError);
  EXPECT_THROW(hierarch::sandbox::addOverride(overrides, "scenario..duration", YAML::Load("1"), "here"), OverrideError);
  EXPECT_THROW(hierarch::sandbox::parseOverrideAssignment("scenario.duration", "--set"), OverrideError);
}

}  // namespace
