// The balancing scenarios of issue 6 (H2a, H3) in closed loop against Bullet,
// shortened: humanoid32 on both feet under the TSID force distribution.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "hierarch/sandbox/lemniscate_trajectory.hpp"
#include "hierarch/sandbox/simulation_runner.hpp"
#include "support/scenario_run.hpp"

namespace {

using hierarch::Vector3;
using hierarch::sandbox::RunResult;

RunResult run(const std::string& scenario, double duration) { return hierarch::test::runShippedScenario(scenario, duration); }

// The sinusoid trajectory: position, velocity and acceleration consistent.
TEST(SinusoidTrajectory, DerivativesMatchFiniteDifferences) {
  hierarch::sandbox::LemniscateTrajectory tr{Vector3(0.1, 0.2, 0.3), Vector3(0, 0.05, 0.01), 6.0, 0.5, true};
  Vector3 p, v, a, pp, vp, ap, pm, vm, am;
  const double h = 1e-5;
  for (const double t : {0.5, 1.3, 2.7, 5.0}) {
    tr.evaluate(t, p, v, a);
    tr.evaluate(t + h, pp, vp, ap);
    tr.evaluate(t - h, pm, vm, am);
    EXPECT_LT(((pp - pm) / (2 * h) - v).norm(), 1e-8);
    EXPECT_LT(((vp - vm) / (2 * h) - a).norm(), 1e-8);
    EXPECT_NEAR(p.y(), 0.2 + 0.05 * std::sin(2 * M_PI * (t - 0.5) / 6.0), 1e-12);
    EXPECT_DOUBLE_EQ(p.x(), 0.1);
  }
}

// H2(a): the humanoid balances on both feet while its CoM follows the 2 cm,
// 0.15 Hz transverse sinusoid (momentum-based force distribution + TSID).
// Measured over the full 20 s: CoM rms error 1.3e-4 m, slip 0.8 mm, no fall,
// mean |tau| 6.2 N m; over 8 s (this test) the same orders. The local CoP of
// each foot (from Bullet's contact points, which sit at the sole's corners)
// never leaves its sole; it reaches the border (margin 0) when Bullet keeps
// only one edge's points in a step, hence >= 0 and not > 0.
TEST(BalanceH2a, StandsTracksTheCoMAndKeepsTheFeet) {
  const RunResult r = run("h2a_com_sinusoid", 8.0);
  const auto& m = r.metrics;
  EXPECT_EQ(r.failed_steps, 0) << r.first_failure;
  EXPECT_FALSE(m.fell);
  EXPECT_LE(m.max_foot_slip, 1e-3);
  EXPECT_LT(m.com_rms_error, COM_RMS_BOUND);
  EXPECT_GE(m.min_cop_margin, -1e-9);
}

// H3 (Arslan): the CoM on the lateral sinusoid of 0.05 m at 1 rad/s, 5.5 s
// of it (both extremes, at 2.07 s and 5.21 s), f0 = 0 against min-torque with
// the CoP inside the soles and min-torque with friction, CoP and |M_x| <= 4.
// f0 = 0 and min-torque fell at 1.5 s in the upright stance: there the CoM is
// 3.1 cm behind the sole centres, f0 = 0 shares the 9 N m pitch moment equally
// and the unloaded foot's CoP reached its heel; the controllers now stand with a
// 0.065 rad ankle lean (CoM above the sole centres), and the unconstrained
// min-torque optimum, which leaves the unloaded sole from a CoM 3.7 cm to the
// side on, has the sole rectangles as bounds (docs/results.md, H3). The arms
// stand off their URDF lower limits and Bullet's end stops are on. Measured
// over 20 s: mean |tau| 11.08 (f0), 8.02, 8.02 N m; max |M_x| 0.16, 5.07,
// 4.00 N m; CoM rms error 3.4e-4 m in all three; slip <= 2.7 mm; over the
// 5.5 s here: 11.11, 7.91, 7.93 N m.
TEST(BalanceH3, MinTorqueLowersTheTorqueAndHoldsTheMomentBound) {
  const double T = 5.5;
  const RunResult f0 = run("h3_min_torque_f0", T);
  const RunResult qp = run("h3_min_torque_min_torque", T);
  const RunResult bounded = run("h3_min_torque_min_torque_bounded", T);
  for (const RunResult* r : {&f0, &qp, &bounded}) {
    const auto& m = r->metrics;
    EXPECT_EQ(r->failed_steps, 0) << m.scenario << ": " << r->first_failure;
    EXPECT_FALSE(m.fell) << m.scenario;
    EXPECT_LT(m.com_rms_error, H3_COM_RMS_BOUND) << m.scenario;
    EXPECT_LE(m.max_foot_slip, 4e-3) << m.scenario;
    EXPECT_GE(m.min_cop_margin, -1e-9) << m.scenario;  // Bullet's CoP never outside a sole
  }
  // The torque minimisation: clearly below f0 = 0 (measured ratio ~0.7).
  EXPECT_LT(qp.metrics.mean_torque_norm, 0.85 * f0.metrics.mean_torque_norm);
  EXPECT_LT(bounded.metrics.mean_torque_norm, 0.85 * f0.metrics.mean_torque_norm);
  EXPECT_LT(qp.metrics.max_torque_norm, f0.metrics.max_torque_norm);
  // Without the bound the optimum uses more than 4 N m; with it, it holds.
  EXPECT_GT(qp.metrics.max_abs_foot_moment_x, 4.2);
  EXPECT_LE(bounded.metrics.max_abs_foot_moment_x, 4.0 + 1e-6);
}

}  // namespace
