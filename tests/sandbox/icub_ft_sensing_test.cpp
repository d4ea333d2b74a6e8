// Scenario H4 of issue 6 on the real iCub model (iCubGenova04, ../shared/models/icub_genova04,
// read where it is, never copied): sandbox/scenarios/icub/h4_forearm_press.yaml, fixed base, the
// right forearm (a cylinder added with robot_colliders: the model's collision geometry is meshes
// only) pressing on a box; iCub's six F/T sensors (the URDF's *_ft_sensor fixed joints) simulated
// from Bullet's state, ContactWrenchEstimator on r_arm_ft_sensor against Bullet's contact force.
// Skipped when the shared models are absent. Numbers: docs/results.md (H4, iCub).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "hierarch/sandbox/simulation_runner.hpp"
#include "support/scenario_run.hpp"
#include "support/test_models.hpp"

namespace {

// The value of column `name` in the last row of a log.csv.
double lastValue(const std::string& csv_path, const std::string& name) {
  std::ifstream csv(csv_path);
  std::string header, line, last;
  std::getline(csv, header);
  while (std::getline(csv, line))
    if (!line.empty()) last = line;
  std::vector<std::string> names, values;
  for (std::stringstream h(header); std::getline(h, line, ',');) names.push_back(line);
  for (std::stringstream v(last); std::getline(v, line, ',');) values.push_back(line);
  for (size_t k = 0; k < names.size() && k < values.size(); ++k)
    if (names[k] == name) return std::stod(values[k]);
  ADD_FAILURE() << "no column " << name << " in " << csv_path;
  return 0.0;
}

// Measured over the 4 s: first contact at 1.22 s; Bullet's contact force at 4 s (-0.85, -1.63,
// 23.67) N, estimated (-0.86, -1.64, 23.67) N; wrench_estimation_rms_error 0.0196 N from 1 s
// after the first contact (0.024 N at rest from 2 s: the contact points lie along the forearm
// from the estimator's point).
TEST(IcubFtSensingH4, EstimatedForearmForceMatchesBulletsContactForce) {
  SKIP_WITHOUT_ICUB();
  const auto r = hierarch::test::runShippedScenario("icub/h4_forearm_press", -1.0);  // its own 4 s
  EXPECT_EQ(r.failed_steps, 0) << r.first_failure;
  ASSERT_TRUE(r.metrics.has_wrench_estimation);
  EXPECT_LE(r.metrics.wrench_estimation_rms_error, 0.1);  // 0.5 % of the press
  const double pressed = lastValue(r.log_csv, "bullet_force_z");
  EXPECT_GT(pressed, 15.0);  // the forearm presses on the box (measured 23.7 N)
  EXPECT_NEAR(lastValue(r.log_csv, "estimated_force_z"), pressed, 0.1);
}

}  // namespace
