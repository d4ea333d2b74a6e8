// A shortened K1 run (3 s): the hard limits hold in closed loop and
// metrics.json has exactly the documented keys.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "hierarch/sandbox/simulation_runner.hpp"

namespace {

TEST(K1Run, LimitsHoldAndMetricsHaveTheDocumentedKeys) {
  hierarch::sandbox::RunOptions options;
  options.duration = 3.0;
  options.plots = false;
  options.out_dir = (std::filesystem::temp_directory_path() / "hierarch_k1_run_test").string();
  const auto r = hierarch::sandbox::runScenario(std::string(HIERARCH_SCENARIOS_DIR) + "/k1_priority_switching.yaml", options);
  const auto& m = r.metrics;
  EXPECT_EQ(r.failed_steps, 0) << r.first_failure;
  EXPECT_EQ(m.solver, "ghc");
  EXPECT_DOUBLE_EQ(m.sim_time, 3.0);
  EXPECT_GE(m.min_obstacle_distance, 0.02 - 1e-3);
  EXPECT_LE(m.max_abs_joint_velocity, 1.0 + 1e-3);
  EXPECT_LE(m.max_torque_violation, 1e-6);
  EXPECT_GE(m.max_torque_violation, 0.0);
  EXPECT_TRUE(std::isnan(m.contact_force_rms_error));
  ASSERT_EQ(m.phases.size(), 1u);  // only the t = 0 hierarchy event falls in 3 s
  EXPECT_EQ(m.phases[0].phase.hierarchy, "elbow\u25B7end_effector\u25B7posture");

  std::ifstream f(r.metrics_json);
  std::stringstream text;
  text << f.rdbuf();
  // Top-level keys: the lines indented by exactly two spaces.
  std::vector<std::string> keys;
  std::istringstream lines(text.str());
  const std::regex top("^  \"([a-z0-9_]+)\": ");
  for (std::string line; std::getline(lines, line);) {
    std::smatch match;
    if (std::regex_search(line, match, top)) keys.push_back(match[1]);
  }
  const std::vector<std::string> expected = {"scenario", "solver", "sim_time", "wall_time", "mean_step_time_us",
                                             "max_step_time_us", "p99_step_time_us", "max_qp_iterations", "min_obstacle_distance", "max_abs_joint_velocity",
                                             "max_torque_violation", "max_position_violation", "failed_steps",
                                             "relaxed_steps", "fallback_steps", "integrated_jerk_total",
                                             "contact_force_rms_error", "phases"};
  EXPECT_EQ(keys, expected) << text.str();
  for (const char* k : {"\"name\"", "\"hierarchy\"", "\"t_start\"", "\"t_end\"", "\"steady_state_error\""})
    EXPECT_NE(text.str().find(k), std::string::npos) << k;
  EXPECT_TRUE(std::filesystem::exists(r.log_csv));
}

}  // namespace
