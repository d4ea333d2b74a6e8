// Scenario H1 of issue 6 on the real iCub model (iCubGenova04, ../shared/models/icub_genova04,
// read where it is, never copied), shortened: sandbox/scenarios/icub/h1_table_push_{t008,t003}.yaml
// in closed loop against Bullet, iCub standing on its sole boxes and pushing with 30 N on a table
// on a spring with the palm boxes of robot_colliders (the model's collision geometry is meshes
// only), under the quasi-static GHC. 8.4 s: the right hand's contact and release and the left
// hand's contact. Skipped when the shared models are absent.
// Measured over the full 11 s (docs/results.md, H1, iCub): force rms error 1.60 N (0.08 s) and
// 1.74 N (0.03 s) in steady contact, peaks after the rearrangements 23.2 N and 24.8 N, foot slip
// 0.4 mm, CoM rms 3.9 / 3.8 mm, no fall.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>

#include "hierarch/sandbox/simulation_runner.hpp"
#include "support/scenario_run.hpp"
#include "support/table_push_expectations.hpp"
#include "support/test_models.hpp"

namespace {

using hierarch::sandbox::RunResult;

RunResult run(const std::string& scenario, double duration) {
  return hierarch::test::runShippedScenario("icub/" + scenario, duration);
}

void expectPushesAndStands(const std::string& scenario) {
  const RunResult r = run(scenario, ICUB_H1_SECONDS);
  const auto& m = r.metrics;
  EXPECT_EQ(r.failed_steps, 0) << scenario << ": " << r.first_failure;
  EXPECT_TRUE(hierarch::test::enteredState(r, "rh_contact")) << scenario;
  EXPECT_TRUE(hierarch::test::enteredState(r, "rh_release")) << scenario;
  EXPECT_TRUE(hierarch::test::enteredState(r, "lh_contact")) << scenario;
  EXPECT_FALSE(m.fell) << scenario;
  EXPECT_LT(m.max_foot_slip, 2e-3) << scenario;     // measured 0.4 mm
  EXPECT_LT(m.com_rms_error, 8e-3) << scenario;     // measured 3.8-3.9 mm (the CoM is moved 3 cm forward first)
  ASSERT_TRUE(m.has_force_tasks);
  EXPECT_GT(m.force_steady_time, 3.0) << scenario;  // both hands reached steady contact (2.0 + 2.0 s)
  EXPECT_LT(m.force_rms_error, 3.0) << scenario;    // measured 1.6-1.7 N on 30 N
  EXPECT_GT(m.force_peak_error_after_transition, 5.0) << scenario;   // the rearrangement's transient is seen ...
  EXPECT_LT(m.force_peak_error_after_transition, 40.0) << scenario;  // ... and bounded (measured 23-25 N)
}

TEST(IcubTablePushH1, GradualRearrangementPushesWithThirtyNewtonsAndStands) {
  SKIP_WITHOUT_ICUB();
  expectPushesAndStands("h1_table_push_t008");
}

TEST(IcubTablePushH1, FastRearrangementPushesWithThirtyNewtonsAndStands) {
  SKIP_WITHOUT_ICUB();
  expectPushesAndStands("h1_table_push_t003");
}

// The same under the dynamic ghc (icub/h1_table_push_ghc_t008.yaml: the palm's
// point contact and 30 N wrench set-point, the position task deleted over
// 0.08 s), 2.6 s: reaching and 0.97 s of the right palm's contact. Measured over
// these 2.6 s: force rms 0.52 N (0.67 s steady), peak 12.5 N, slip 0.07 mm,
// CoM rms 7.1 mm (its ramp forward dominates); over 11 s: docs/results.md.
TEST(IcubTablePushH1, DynamicGhcPushesThroughTheContactSetPointAndStands) {
  SKIP_WITHOUT_ICUB();
  hierarch::test::expectPushThroughSetPoint(run("h1_table_push_ghc_t008", 2.6), {1.2e-2, 1.5, 25.0});
}

}  // namespace
