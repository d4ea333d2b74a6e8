// H2(b) (issue 6; Nori et al., four non-coplanar contacts): humanoid32 on both
// feet puts its forearms on a table; the state machine S1 ... S5 enables each
// forearm's point contact when Bullet reports it on the table and regulates
// its normal force to 15 N through the TSID momentum distribution's set-points,
// while the feet keep the balance. The four contact forces are estimated
// together from the six F/T sensors and compared with Bullet's. The full 20 s
// of the paper's Fig. 9: the posture stays bounded (it diverged at 3.2 s with
// straight knees and the angular momentum only damped, docs/results.md).
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "hierarch/sandbox/simulation_runner.hpp"

namespace {

using hierarch::sandbox::RunResult;

double perContact(const std::vector<std::pair<std::string, double>>& v, const std::string& frame) {
  for (const auto& [f, e] : v)
    if (f == frame) return e;
  return -1.0;
}

TEST(BalanceH2b, ArmsRegulateTheirForceOnTheTableWhileTheFeetBalance) {
  hierarch::sandbox::RunOptions options;
  options.plots = false;
  options.duration = H2B_DURATION;
  options.out_dir = (std::filesystem::temp_directory_path() / "hierarch_h2b_arms_on_table").string();
  const RunResult r =
      hierarch::sandbox::runScenario(std::string(HIERARCH_SCENARIOS_DIR) + "/h2b_arms_on_table.yaml", options);
  const auto& m = r.metrics;
  EXPECT_EQ(r.failed_steps, 0) << r.first_failure;
  bool s3 = false, s5 = false;
  for (const auto& e : r.events) {
    if (e.text == "state 'S3_right_arm'" || e.text == "state 'S4_left_arm'") s3 = true;
    if (e.text == "state 'S5_both_arms'") s5 = true;
  }
  EXPECT_TRUE(s3) << "no single-arm state";
  EXPECT_TRUE(s5) << "never reached S5";
  EXPECT_FALSE(m.fell);
  EXPECT_GE(m.min_cop_margin, -1e-9);  // Bullet's CoPs never outside a sole
  EXPECT_LE(m.max_foot_slip, H2B_SLIP_BOUND);
  EXPECT_LT(m.max_abs_joint_velocity, H2B_JOINT_VELOCITY_BOUND);
  bool posture_seen = false;
  for (const auto& [task, error] : m.phases.back().steady_state_error)
    if (task == "posture") {
      posture_seen = true;
      EXPECT_LT(error, H2B_POSTURE_BOUND);
    }
  EXPECT_TRUE(posture_seen);
  EXPECT_LT(m.com_rms_error, H2B_COM_RMS_BOUND);
  ASSERT_TRUE(m.has_arm_forces);
  EXPECT_LT(m.arm_force_rms_error, H2B_ARM_FORCE_BOUND);
  for (const char* arm : {"r_forearm", "l_forearm"})
    EXPECT_LT(perContact(m.arm_force_per_contact, arm), H2B_ARM_FORCE_BOUND) << arm;
  ASSERT_TRUE(m.has_wrench_estimation);
  ASSERT_EQ(m.wrench_estimation_per_contact.size(), 4u);
  for (const char* foot : {"l_foot_link", "r_foot_link"}) {
    const double e = perContact(m.wrench_estimation_per_contact, foot);
    EXPECT_GE(e, 0.0) << foot;
    EXPECT_LT(e, H2B_FOOT_ESTIMATION_BOUND) << foot;
  }
  for (const char* arm : {"r_forearm", "l_forearm"}) {
    const double e = perContact(m.wrench_estimation_per_contact, arm);
    EXPECT_GE(e, 0.0) << arm;
    EXPECT_LT(e, H2B_ARM_ESTIMATION_BOUND) << arm;
  }
  EXPECT_LT(m.wrench_estimation_rms_error, H2B_FOOT_ESTIMATION_BOUND);
}

}  // namespace
