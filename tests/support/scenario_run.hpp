#pragma once
// Runs a shipped scenario (sandbox/scenarios/NAME.yaml) for the sandbox tests:
// no plots, a given duration, outputs in the temporary directory.
#include <filesystem>
#include <string>

#include "hierarch/sandbox/simulation_runner.hpp"

namespace hierarch::test {

inline sandbox::RunResult runShippedScenario(const std::string& scenario, double duration) {
  sandbox::RunOptions options;
  options.plots = false;
  options.duration = duration;
  options.out_dir = (std::filesystem::temp_directory_path() / ("hierarch_" + scenario)).string();
  return sandbox::runScenario(std::string(HIERARCH_SCENARIOS_DIR) + "/" + scenario + ".yaml", options);
}

}  // namespace hierarch::test
