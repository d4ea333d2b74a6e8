// H2(b) (issue 6; Nori et al., four non-coplanar contacts): humanoid32 on both
// feet puts its forearms on a table; the state machine S1 ... S5 enables each
// forearm's point contact when Bullet reports it on the table and regulates
// its normal force to 15 N through the TSID momentum distribution's set-points,
// while the feet keep the balance. The four contact forces are estimated
// together from the six F/T sensors and compared with Bullet's. The full 20 s
// of the paper's Fig. 9: the posture stays bounded (it diverged at 3.2 s with
// straight knees and the angular momentum only damped, docs/results.md).
#include <gtest/gtest.h>

#include "support/arms_on_table_expectations.hpp"
#include "support/scenario_run.hpp"

namespace {

TEST(BalanceH2b, ArmsRegulateTheirForceOnTheTableWhileTheFeetBalance) {
  hierarch::test::expectArmsOnTable(
      hierarch::test::runShippedScenario("h2b_arms_on_table", H2B_DURATION),
      {{"l_foot_link", "r_foot_link"}, {"r_forearm_bottom", "l_forearm_bottom"}},
      {H2B_COM_RMS_BOUND, H2B_SLIP_BOUND, H2B_JOINT_VELOCITY_BOUND, H2B_POSTURE_BOUND, H2B_ARM_FORCE_BOUND,
       H2B_FOOT_ESTIMATION_BOUND, H2B_ARM_ESTIMATION_BOUND, H2B_FOOT_ESTIMATION_BOUND});
}

}  // namespace
