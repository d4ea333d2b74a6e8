// The joint acceleration bounds of joint-position-limits
// (plugins/constraints/viable_joint_bounds.hpp): a joint driven by any
// acceleration inside them stays inside its position and velocity limits,
// the bounds never ask for more than the braking acceleration and never
// cross; the one-period bound of the paper does not have these properties.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "viable_joint_bounds.hpp"

namespace hierarch::constraints {
namespace {

constexpr double kDt = 0.001;
const JointBoundLimits kLimits{-2.0, 2.0, 1.5, 10.0};

/// One period of the double integrator with a held.
void step(double& q, double& v, double a) {
  q += v * kDt + 0.5 * a * kDt * kDt;
  v += a * kDt;
}

TEST(ViableJointBounds, AnyAccelerationInsideKeepsTheJointInsideItsLimits) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int run = 0; run < 20; ++run) {
    double q = -1.5 + 3.0 * unit(rng), v = -1.0 + 2.0 * unit(rng);
    double q_min = q, q_max = q, v_max = std::abs(v);
    for (int k = 0; k < 20000; ++k) {
      const AccelerationBounds b = viableBounds(q, v, kDt, kLimits);
      ASSERT_LE(b.lower, b.upper) << "run " << run << " step " << k;
      ASSERT_GE(b.upper, -kLimits.braking - 1e-9);
      ASSERT_LE(b.lower, kLimits.braking + 1e-9);
      // Mostly pushed against a bound (the worst case), sometimes anywhere inside.
      const double u = unit(rng);
      const double a = u < 0.45 ? b.upper : u < 0.9 ? b.lower : b.lower + (b.upper - b.lower) * unit(rng);
      step(q, v, a);
      q_min = std::min(q_min, q), q_max = std::max(q_max, q), v_max = std::max(v_max, std::abs(v));
    }
    EXPECT_GE(q_min, kLimits.lower - 1e-9) << "run " << run;
    EXPECT_LE(q_max, kLimits.upper + 1e-9) << "run " << run;
    EXPECT_LE(v_max, kLimits.velocity + 1e-9) << "run " << run;
  }
}

TEST(ViableJointBounds, ArrivingAtTheLimitAtFullSpeedStopsWithinTheBrakingDistance) {
  // Full speed towards the upper limit from far away, pushed at the upper bound.
  double q = 0.0, v = kLimits.velocity;
  double closest = 1e9;
  for (int k = 0; k < 5000; ++k) {
    const AccelerationBounds b = viableBounds(q, v, kDt, kLimits);
    step(q, v, b.upper);
    closest = std::min(closest, kLimits.upper - q);
  }
  EXPECT_GE(closest, -1e-9);
  EXPECT_LT(closest, 1e-3);    // it does reach the limit...
  EXPECT_NEAR(v, 0.0, 0.05);   // ...and rests there
  // Where it started braking: v^2 / (2 braking) before the limit (1.5^2 / 20 = 0.1125 m).
  q = 0.0, v = kLimits.velocity;
  double brake_start = NAN;
  for (int k = 0; k < 5000 && std::isnan(brake_start); ++k) {
    const AccelerationBounds b = viableBounds(q, v, kDt, kLimits);
    if (b.upper < -1.0) brake_start = q;
    step(q, v, b.upper);
  }
  EXPECT_NEAR(kLimits.upper - brake_start, 1.5 * 1.5 / (2 * kLimits.braking), 3e-3);
}

TEST(ViableJointBounds, FarFromTheLimitsOnlyTheVelocityLimitActs) {
  const AccelerationBounds b = viableBounds(0.1, 0.3, kDt, kLimits);
  EXPECT_DOUBLE_EQ(b.upper, (kLimits.velocity - 0.3) / kDt);
  EXPECT_DOUBLE_EQ(b.lower, (-kLimits.velocity - 0.3) / kDt);
}

TEST(ViableJointBounds, OnePeriodBoundAsksTheImpossibleWhereTheViableOneDoesNot) {
  // The iiwa14 joint 4: at its margin at -0.44 rad/s.
  const double q = kLimits.lower + 1e-4, v = -0.44;
  const AccelerationBounds one = onePeriodBounds(q, v, kDt, kLimits.lower, kLimits.upper);
  EXPECT_GT(one.lower, 600.0);  // ~680 rad/s^2 of deceleration demanded at once
  // The viable bound, from the same (non-viable) state, asks for the braking acceleration at most.
  const AccelerationBounds viable = viableBounds(q, v, kDt, kLimits);
  EXPECT_LE(viable.lower, kLimits.braking + 1e-12);
  EXPECT_LE(viable.lower, viable.upper);
  // And from a viable approach it never gets there at that speed.
  double qq = 0.0, vv = -kLimits.velocity;
  for (int k = 0; k < 4000; ++k) {
    const AccelerationBounds b = viableBounds(qq, vv, kDt, kLimits);
    step(qq, vv, b.lower);
    // Never faster than the braking acceleration can stop before the limit.
    EXPECT_LE(std::abs(vv), std::sqrt(2 * kLimits.braking * std::max(0.0, qq - kLimits.lower)) + kLimits.braking * kDt)
        << "at q = " << qq;
  }
}

TEST(ViableJointBounds, BeyondALimitTheBoundsPullBackWithTheBrakingAcceleration) {
  const AccelerationBounds b = viableBounds(kLimits.upper + 0.01, 0.2, kDt, kLimits);
  EXPECT_DOUBLE_EQ(b.upper, -kLimits.braking);
  EXPECT_LE(b.lower, b.upper);
}

TEST(ViableJointBounds, OnePeriodBoundsLandOnTheLimit) {
  const AccelerationBounds b = onePeriodBounds(0.5, 0.2, kDt, -1.0, 1.0);
  EXPECT_NEAR(0.5 + 0.2 * kDt + 0.5 * b.upper * kDt * kDt, 1.0, 1e-12);
  EXPECT_NEAR(0.5 + 0.2 * kDt + 0.5 * b.lower * kDt * kDt, -1.0, 1e-12);
}

}  // namespace
}  // namespace hierarch::constraints
