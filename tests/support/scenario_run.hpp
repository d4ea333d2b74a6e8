#pragma once
// Runs a shipped scenario (sandbox/scenarios/NAME.yaml, NAME may be in a
// subfolder, e.g. "icub/h2a_com_sinusoid") for the sandbox tests: no plots, a
// given duration, outputs in the temporary directory (one per test). And the skip of the
// scenarios on the real iCub when ../shared/models is absent.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "hierarch/sandbox/simulation_runner.hpp"
#include "support/test_models.hpp"

namespace hierarch::test {

inline sandbox::RunResult runShippedScenario(const std::string& scenario, double duration,
                                            const sandbox::ScenarioOverrides& overrides = {}) {
  sandbox::RunOptions options;
  options.plots = false;
  options.overrides = overrides;
  options.duration = duration;
  // One directory per test: ctest runs tests of the same scenario at once.
  const ::testing::TestInfo* test = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string out = "hierarch_" + scenario;
  if (test != nullptr) out += std::string("_") + test->test_suite_name() + "_" + test->name();
  for (char& c : out)
    if (c == '/') c = '_';
  options.out_dir = (std::filesystem::temp_directory_path() / out).string();
  return sandbox::runScenario(std::string(HIERARCH_SCENARIOS_DIR) + "/" + scenario + ".yaml", options);
}

/// The real iCub model (read where it is, never copied into the project).
inline std::string icubModel() { return sharedModelsDir() + "/icub_genova04/model.urdf"; }

}  // namespace hierarch::test

/// Skips the calling test when the iCub model is absent.
#define SKIP_WITHOUT_ICUB()                                                                          \
  if (!std::filesystem::exists(hierarch::test::icubModel()))                                         \
  GTEST_SKIP() << "the iCub model " << hierarch::test::icubModel()                                   \
               << " is absent (../shared/models beside the project); the iCub scenarios are skipped"
