// hqp over neighbouring states with its level QPs hot (a control loop), the
// humanoid's levels saturating their velocity bounds (20-30 of 32 variables
// on bounds: bench/hqp_warm_benchmarks.cpp's `free` case, the same stack and
// states: saturated_humanoid_stack.hpp). The active set's
// null-space check (the default) takes those levels; its results are compared
// with the range-space hotstart (null_space_check: false) and with cold level
// QPs (warm_start: false), step by step.
#include <gtest/gtest.h>

#include "solvers/saturated_humanoid_stack.hpp"
#include "support/command_solution.hpp"
#include "support/test_models.hpp"

namespace hierarch {
namespace {

std::unique_ptr<Controller> saturatedHumanoid(const std::string& qp_options) {
  return test::saturatedHumanoid(test::projectModel("humanoid32"), test::SaturatedCase::Free,
                                 "qp: {type: active-set" + qp_options + "}\n");
}

TEST(HqpWarmLevels, NullSpaceCheckGivesTheRangeSpaceHotstartsAndTheColdResults) {
  auto checked = saturatedHumanoid("");
  auto range = saturatedHumanoid(", null_space_check: false");
  auto cold = saturatedHumanoid(", warm_start: false");
  const std::vector<RobotState> states = test::neighbouringStates(*checked, 64);
  double worst_range = 0.0, worst_cold = 0.0;
  int differing = 0, saturated = 0;
  for (int step = 0; step < 64; ++step) {
    const RobotState& s = states[static_cast<std::size_t>(step)];
    const double t = 1e-3 * step;
    const Command& a = checked->update(s, t);
    const Command& b = range->update(s, t);
    const Command& c = cold->update(s, t);
    ASSERT_EQ(a.status, SolveStatus::Optimal) << step << ": " << a.message;
    ASSERT_EQ(b.status, SolveStatus::Optimal) << step << ": " << b.message;
    ASSERT_EQ(c.status, SolveStatus::Optimal) << step << ": " << c.message;
    const VectorX xa = test::stackedSolution(a), xb = test::stackedSolution(b), xc = test::stackedSolution(c);
    const double scale = std::max(1.0, xc.cwiseAbs().maxCoeff());
    worst_range = std::max(worst_range, (xa - xb).cwiseAbs().maxCoeff() / scale);
    worst_cold = std::max(worst_cold, (xa - xc).cwiseAbs().maxCoeff() / scale);
    if ((xa.array() != xb.array()).any()) ++differing;
    // The velocity bounds held at the step's solution: q'' within (+-0.55 - v) / 0.02.
    int on_bounds = 0;
    for (int j = 6; j < s.v.size(); ++j) {
      const double lo = (-0.55 - s.v[j]) / 0.02, hi = (0.55 - s.v[j]) / 0.02;
      EXPECT_GE(a.qdd[j], lo - 1e-6) << step;
      EXPECT_LE(a.qdd[j], hi + 1e-6) << step;
      if (a.qdd[j] < lo + 1e-6 || a.qdd[j] > hi - 1e-6) ++on_bounds;
    }
    if (on_bounds >= 20) ++saturated;
  }
  std::printf("[ humanoid32, 64 steps ] largest relative gap: %.2e against the range-space hotstart, %.2e against cold "
              "level QPs; %d steps not bitwise equal to the range-space hotstart; %d steps with >= 20 joints on a bound\n",
              worst_range, worst_cold, differing, saturated);
  EXPECT_GE(saturated, 60);    // the levels' working sets nearly fill them (the check's case)
  EXPECT_GE(differing, 32);    // the check was taken (another rounding than the rebuild's)
  EXPECT_LT(worst_range, 1e-8);  // (measured 4.0e-10)
  EXPECT_LT(worst_cold, 1e-8);   // (measured 2.9e-9)
}

}  // namespace
}  // namespace hierarch
