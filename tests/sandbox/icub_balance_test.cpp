// The balancing scenarios of issue 6 on the real iCub model (iCubGenova04,
// ../shared/models/icub_genova04, read where it is, never copied):
// sandbox/scenarios/icub/{h2a_com_sinusoid, h3_min_torque_*}.yaml shortened and
// icub/h2b_arms_on_table.yaml, in closed loop against Bullet, the feet standing
// on the scenarios' sole boxes (robot_colliders: the model's collision geometry
// is meshes only). Skipped when the shared models are absent. Numbers over
// 20 s: docs/results.md (iCub; H2(b) on iCub).
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "hierarch/sandbox/simulation_runner.hpp"
#include "support/arms_on_table_expectations.hpp"
#include "support/scenario_run.hpp"
#include "support/test_models.hpp"

namespace {

using hierarch::sandbox::RunResult;

RunResult run(const std::string& scenario, double duration) {
  return hierarch::test::runShippedScenario("icub/" + scenario, duration);
}

void expectStood(const RunResult& r, double com_rms_bound) {
  const auto& m = r.metrics;
  EXPECT_EQ(r.failed_steps, 0) << m.scenario << ": " << r.first_failure;
  EXPECT_FALSE(m.fell) << m.scenario;
  EXPECT_LT(m.com_rms_error, com_rms_bound) << m.scenario;
  EXPECT_LE(m.max_foot_slip, ICUB_SLIP_BOUND) << m.scenario;
  // Bullet's CoP of each foot inside the rectangle inscribed in its sole box.
  EXPECT_GE(m.min_cop_margin, -1e-9) << m.scenario;
}

// H2(a): iCub on both feet, the CoM on the 2 cm, 0.15 Hz transverse sinusoid.
// Measured over these 4 s: CoM rms 2.9e-4 m, slip 0.19 mm, mean |tau| 8.7 N m;
// Bullet's CoPs on a sole border only at the first step (margin 0: the first
// manifold has one or two corner points), >= 3 cm inside after 0.6 s.
TEST(IcubBalanceH2a, StandsTracksTheCoMAndKeepsTheFeet) {
  SKIP_WITHOUT_ICUB();
  const RunResult r = run("h2a_com_sinusoid", ICUB_H2A_SECONDS);
  expectStood(r, ICUB_COM_RMS_BOUND);
}

// H3: the CoM on the 5 cm lateral sinusoid at 1 rad/s up to the first
// extreme (CoM y = 0.05 m at t = 0.5 + pi/2 = 2.07 s), the three force
// distributions; the torque minimisation below f0 = 0. Measured over these
// 2.5 s: mean |tau| 14.18 (f0), 10.16, 10.31 N m; max |tau| 20.99, 12.76,
// 13.26 N m; max |M_x| 0.17, 6.68, 4.00 N m; CoM rms 9.7e-4 m (the start,
// where the reference velocity steps to 0.05 m/s); slip <= 0.1 mm.
TEST(IcubBalanceH3, MinTorqueLowersTheTorqueAndHoldsTheMomentBound) {
  SKIP_WITHOUT_ICUB();
  const double T = ICUB_H3_SECONDS;
  const RunResult f0 = run("h3_min_torque_f0", T);
  const RunResult qp = run("h3_min_torque_min_torque", T);
  const RunResult bounded = run("h3_min_torque_min_torque_bounded", T);
  for (const RunResult* r : {&f0, &qp, &bounded}) expectStood(*r, ICUB_H3_COM_RMS_BOUND);
  EXPECT_LT(qp.metrics.mean_torque_norm, ICUB_TORQUE_RATIO * f0.metrics.mean_torque_norm);
  EXPECT_LT(bounded.metrics.mean_torque_norm, ICUB_TORQUE_RATIO * f0.metrics.mean_torque_norm);
  EXPECT_LT(qp.metrics.max_torque_norm, f0.metrics.max_torque_norm);
  // Without the bound the optimum uses more than 4 N m (6.7 N m); with it, it holds.
  EXPECT_GT(qp.metrics.max_abs_foot_moment_x, 4.2);
  EXPECT_LE(bounded.metrics.max_abs_foot_moment_x, 4.0 + 1e-6);
}

// H2(b): iCub on both feet puts its forearms on a table; the state machine
// S1 ... S5 enables each forearm's point contact (at its lowest skin taxel)
// when Bullet reports it on the table and regulates its normal force to 15 N
// through the TSID momentum distribution's set-points, while the feet keep
// the balance. The four contact forces are estimated together from iCub's six
// F/T sensors. 15 s of the paper's 20 (bounds and measured values:
// tests/CMakeLists.txt).
TEST(IcubBalanceH2b, ArmsRegulateTheirForceOnTheTableWhileTheFeetBalance) {
  SKIP_WITHOUT_ICUB();
  // The bounds include the posture's: a contact point on the pronation axis let it grow to
  // 1.57 rad (docs/results.md).
  hierarch::test::expectArmsOnTable(
      run("h2b_arms_on_table", ICUB_H2B_SECONDS), {{"l_sole", "r_sole"}, {"r_forearm_skin_8", "l_forearm_skin_13"}},
      {ICUB_H2B_COM_RMS_BOUND, ICUB_H2B_SLIP_BOUND, ICUB_H2B_JOINT_VELOCITY_BOUND, ICUB_H2B_POSTURE_BOUND,
       ICUB_H2B_ARM_FORCE_BOUND, ICUB_H2B_FOOT_ESTIMATION_BOUND, ICUB_H2B_ARM_ESTIMATION_BOUND,
       ICUB_H2B_ARM_ESTIMATION_BOUND});
}

}  // namespace
