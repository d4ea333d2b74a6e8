#pragma once
// Checks shared by the H1 table-push tests (humanoid32 and the real iCub):
// whether a run entered a state of its state machine, and what a push through
// a palm contact's wrench set-point under the dynamic ghc must show.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "hierarch/sandbox/simulation_runner.hpp"

namespace hierarch::test {

inline bool enteredState(const sandbox::RunResult& r, const std::string& state) {
  return std::any_of(r.events.begin(), r.events.end(),
                     [&](const auto& e) { return e.text == "state '" + state + "'"; });
}

struct SetPointPushBounds {
  double com_rms, force_rms, peak_max;
};

/// The first contact of the right palm reached and held: no failed step, no
/// fall, feet in place, at least 0.5 s of steady force within the bounds, and
/// a transient that is seen (> 2 N) yet bounded.
inline void expectPushThroughSetPoint(const sandbox::RunResult& r, const SetPointPushBounds& b) {
  const auto& m = r.metrics;
  EXPECT_EQ(r.failed_steps, 0) << m.scenario << ": " << r.first_failure;
  EXPECT_TRUE(enteredState(r, "rh_contact")) << m.scenario;
  EXPECT_FALSE(m.fell) << m.scenario;
  EXPECT_LT(m.max_foot_slip, 1e-3) << m.scenario;
  EXPECT_LT(m.com_rms_error, b.com_rms) << m.scenario;
  ASSERT_TRUE(m.has_force_tasks) << m.scenario;
  EXPECT_GE(m.force_steady_time, 0.5) << m.scenario;
  EXPECT_LT(m.force_rms_error, b.force_rms) << m.scenario;
  EXPECT_GT(m.force_peak_error_after_transition, 2.0) << m.scenario;
  EXPECT_LT(m.force_peak_error_after_transition, b.peak_max) << m.scenario;
}

}  // namespace hierarch::test
