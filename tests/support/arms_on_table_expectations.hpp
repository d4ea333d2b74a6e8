#pragma once
// What the H2(b) tests (arms on a table, humanoid32 and the real iCub) assert
// of a run: the state machine reached a single-arm state and S5, no failed
// step, no fall, Bullet's CoPs inside the soles, the feet in place, bounded
// joint velocities and final posture error, the CoM held, each arm's force
// regulated, and each of the four contacts' estimated force close to
// Bullet's. The frames and bounds are the caller's (tests/CMakeLists.txt).
#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

#include "hierarch/sandbox/simulation_runner.hpp"

namespace hierarch::test {

struct ArmsOnTableFrames {
  std::string feet[2], arms[2];  ///< as named in the scenario's estimation and arm force entries
};

struct ArmsOnTableBounds {
  double com_rms, slip, joint_velocity, posture, arm_force, foot_estimation, arm_estimation, pooled_estimation;
};

/// The value of `frame` in a per-contact list, -1 when absent.
inline double perContact(const std::vector<std::pair<std::string, double>>& v, const std::string& frame) {
  for (const auto& [f, e] : v)
    if (f == frame) return e;
  return -1.0;
}

inline void expectArmsOnTable(const sandbox::RunResult& r, const ArmsOnTableFrames& frames, const ArmsOnTableBounds& b) {
  const auto& m = r.metrics;
  EXPECT_EQ(r.failed_steps, 0) << m.scenario << ": " << r.first_failure;
  bool single = false, both = false;
  for (const auto& e : r.events) {
    if (e.text == "state 'S3_right_arm'" || e.text == "state 'S4_left_arm'") single = true;
    if (e.text == "state 'S5_both_arms'") both = true;
  }
  EXPECT_TRUE(single) << m.scenario << ": no single-arm state";
  EXPECT_TRUE(both) << m.scenario << ": never reached S5";
  EXPECT_FALSE(m.fell) << m.scenario;
  EXPECT_GE(m.min_cop_margin, -1e-9) << m.scenario;  // Bullet's CoPs never outside a sole
  EXPECT_LE(m.max_foot_slip, b.slip) << m.scenario;
  EXPECT_LT(m.com_rms_error, b.com_rms) << m.scenario;
  EXPECT_LT(m.max_abs_joint_velocity, b.joint_velocity) << m.scenario;
  bool posture_seen = false;
  for (const auto& [task, error] : m.phases.back().steady_state_error)
    if (task == "posture") {
      posture_seen = true;
      EXPECT_LT(error, b.posture) << m.scenario;
    }
  EXPECT_TRUE(posture_seen) << m.scenario;
  ASSERT_TRUE(m.has_arm_forces) << m.scenario;
  EXPECT_LT(m.arm_force_rms_error, b.arm_force) << m.scenario;
  ASSERT_TRUE(m.has_wrench_estimation) << m.scenario;
  ASSERT_EQ(m.wrench_estimation_per_contact.size(), 4u) << m.scenario;
  for (const std::string& arm : frames.arms) {
    const double force = perContact(m.arm_force_per_contact, arm);
    EXPECT_GE(force, 0.0) << arm;
    EXPECT_LT(force, b.arm_force) << arm;
    const double estimation = perContact(m.wrench_estimation_per_contact, arm);
    EXPECT_GE(estimation, 0.0) << arm;
    EXPECT_LT(estimation, b.arm_estimation) << arm;
  }
  for (const std::string& foot : frames.feet) {
    const double estimation = perContact(m.wrench_estimation_per_contact, foot);
    EXPECT_GE(estimation, 0.0) << foot;
    EXPECT_LT(estimation, b.foot_estimation) << foot;
  }
  EXPECT_LT(m.wrench_estimation_rms_error, b.pooled_estimation) << m.scenario;
}

}  // namespace hierarch::test
