// Scenario H1 of issue 6 (Liu & Padois) in closed loop against Bullet:
// humanoid32 standing, the hands pushing in turn with 30 N on a table on a
// spring, under the quasi-static GHC, with the force tasks inserted and
// raised above the hand position tasks on contact. 8.4 s: the right hand's
// contact and release and the left hand's contact, for both hierarchy
// rearrangement periods (0.08 s, 0.03 s). And the same table push under the
// dynamic GHC, where the force is a contact's wrench set-point (2.6 s).
// Measured over the full 11 s (docs/results.md, H1): force rms error 0.97 N
// (0.08 s) and 0.87 N (0.03 s) in steady contact, peaks after the
// rearrangements 21.6 N and 22.4 N, foot slip 0.4 mm, CoM rms 3.1 mm, no fall.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>

#include "hierarch/sandbox/simulation_runner.hpp"
#include "support/scenario_run.hpp"
#include "support/table_push_expectations.hpp"

namespace {

using hierarch::sandbox::RunResult;

RunResult run(const std::string& scenario, double duration) { return hierarch::test::runShippedScenario(scenario, duration); }

void expectPushesAndStands(const std::string& scenario) {
  const RunResult r = run(scenario, 8.4);
  const auto& m = r.metrics;
  EXPECT_EQ(r.failed_steps, 0) << r.first_failure;
  EXPECT_TRUE(hierarch::test::enteredState(r, "rh_contact"));
  EXPECT_TRUE(hierarch::test::enteredState(r, "rh_release"));
  EXPECT_TRUE(hierarch::test::enteredState(r, "lh_contact"));
  EXPECT_FALSE(m.fell);
  EXPECT_LT(m.max_foot_slip, 2e-3);       // measured 0.4 mm
  EXPECT_LT(m.com_rms_error, 6e-3);       // measured 3.1 mm (the CoM is moved 1 cm forward first)
  ASSERT_TRUE(m.has_force_tasks);
  EXPECT_GT(m.force_steady_time, 3.0);    // both hands reached steady contact (2.3 + 2.0 s)
  EXPECT_LT(m.force_rms_error, 2.5);      // measured about 1 N on 30 N
  EXPECT_GT(m.force_peak_error_after_transition, 5.0);  // the rearrangement's transient is seen ...
  EXPECT_LT(m.force_peak_error_after_transition, 40.0); // ... and bounded (measured about 22 N)
}

TEST(TablePushH1, GradualRearrangementPushesWithThirtyNewtonsAndStands) { expectPushesAndStands("h1_table_push_t008"); }

TEST(TablePushH1, FastRearrangementPushesWithThirtyNewtonsAndStands) { expectPushesAndStands("h1_table_push_t003"); }

// H1 under the dynamic `ghc` (h1_table_push_ghc_t008.yaml): the palm's point
// contact enabled on contact, the position task deleted over 0.08 s, the
// hand's wrench set-point ramped to 30 N. 2.6 s: reaching and 0.9 s of the
// right hand's contact. Measured over these 2.6 s: force rms 0.12 N (0.6 s
// steady), peak 7.1 N in the first 0.3 s, slip 0.12 mm, CoM rms 6.2 mm (its
// 1 cm ramp forward dominates); over the full 11 s: docs/results.md (H1).
TEST(TablePushH1, DynamicGhcPushesThroughTheContactSetPointAndStands) {
  hierarch::test::expectPushThroughSetPoint(run("h1_table_push_ghc_t008", 2.6), {1e-2, 1.0, 20.0});
}

}  // namespace
