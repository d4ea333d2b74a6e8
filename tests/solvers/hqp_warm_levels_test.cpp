// hqp over neighbouring states with its level QPs hot (a control loop), the
// humanoid's levels saturating their velocity bounds (20-30 of 32 variables
// on bounds: bench/hqp_warm_benchmarks.cpp's `free` case). The active set's
// null-space check (the default) takes those levels; its results are compared
// with the range-space hotstart (null_space_check: false) and with cold level
// QPs (warm_start: false), step by step.
#include <gtest/gtest.h>

#include <random>
#include <sstream>

#include "hierarch/model.hpp"
#include "hierarch/problem/controller.hpp"
#include "support/test_models.hpp"

namespace hierarch {
namespace {

std::unique_ptr<Controller> saturatedHumanoid(const std::string& qp_options) {
  std::mt19937 rng(2026);
  auto U = [&](double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); };
  const char* frames[] = {"l_hand", "r_hand", "head", "l_forearm"};
  std::ostringstream y;
  y.precision(17);
  y << "robot: {urdf: " << test::projectModel("humanoid32") << ", base: floating}\n"
    << "initial_state: {base_pose: [0, 0, 0.62, 0, 0, 0, 1]}\ncontrol_period: 0.02\ntasks:\n";
  for (int k = 0; k < 4; ++k)
    y << "  - {name: t" << k << ", type: cartesian, frame: " << frames[k] << ", mode: position, target: [" << U(-0.4, 0.4)
      << ", " << U(-0.4, 0.4) << ", " << U(0.3, 1.0) << "], kp: " << U(10, 100) << ", kd: 10}\n";
  y << "  - {name: posture, type: posture, kp: 30, kd: 10}\n"
    << "constraints:\n  - {name: dynamics, type: equation-of-motion}\n"
    << "  - {name: torques, type: torque-limits}\n"
    << "  - {name: velocities, type: joint-velocity-limits, limit: 0.55}\n"
    << "levels: [[t0], [t1], [t2], [t3], [posture]]\nsolver: {type: hqp}\n"
    << "qp: {type: active-set" << qp_options << "}\n";
  return Controller::fromConfig(ConfigNode::loadString(y.str(), "saturated.yaml"));
}

VectorX solution(const Command& c) {
  VectorX x(c.qdd.size() + c.tau.size());
  x << c.qdd, c.tau;
  return x;
}

TEST(HqpWarmLevels, NullSpaceCheckGivesTheRangeSpaceHotstartsAndTheColdResults) {
  auto checked = saturatedHumanoid("");
  auto range = saturatedHumanoid(", null_space_check: false");
  auto cold = saturatedHumanoid(", warm_start: false");
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  RobotState s = checked->initialState();
  for (int k = 7; k < s.q.size(); ++k) s.q[k] += 0.3 * u(rng);
  for (int k = 0; k < s.v.size(); ++k) s.v[k] = 0.4 * u(rng);
  const VectorX drift = VectorX::NullaryExpr(s.v.size(), [&] { return 0.05 * u(rng); });
  double worst_range = 0.0, worst_cold = 0.0;
  int differing = 0, saturated = 0;
  for (int step = 0; step < 64; ++step) {
    const double t = 1e-3 * step;
    const Command& a = checked->update(s, t);
    const Command& b = range->update(s, t);
    const Command& c = cold->update(s, t);
    ASSERT_EQ(a.status, SolveStatus::Optimal) << step << ": " << a.message;
    ASSERT_EQ(b.status, SolveStatus::Optimal) << step << ": " << b.message;
    ASSERT_EQ(c.status, SolveStatus::Optimal) << step << ": " << c.message;
    const VectorX xa = solution(a), xb = solution(b), xc = solution(c);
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
    integrate(checked->model(), s.q, s.v, 1e-3, s.q);
    s.v += 1e-3 * drift;
  }
  std::printf("[ humanoid32, 64 steps ] largest relative gap: %.2e against the range-space hotstart, %.2e against cold "
              "level QPs; %d steps not bitwise equal to the range-space hotstart; %d steps with >= 20 joints on a bound\n",
              worst_range, worst_cold, differing, saturated);
  EXPECT_GE(saturated, 60);    // the levels' working sets nearly fill them (the check's case)
  EXPECT_GE(differing, 32);    // the check was taken (another rounding than the rebuild's)
  EXPECT_LT(worst_range, 1e-8);  // (measured 1.9e-10)
  EXPECT_LT(worst_cold, 1e-8);   // (measured 1.2e-9)
}

}  // namespace
}  // namespace hierarch
