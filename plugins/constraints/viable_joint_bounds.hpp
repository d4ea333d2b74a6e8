#pragma once
// Joint acceleration bounds that keep a joint's position and velocity limits
// jointly viable in discrete time (after Del Prete, "Joint position and
// velocity bounds in discrete-time acceleration/torque control of robot
// manipulators", RA-L 2018).
//
// Over one control period dt with the acceleration a held constant,
//   v+ = v + a dt,   q+ = q + v dt + a dt^2 / 2.
// The one-period bound keeps q+ inside [lower, upper]. It alone is not
// enough: near a limit it lets the joint arrive at a speed that no available
// deceleration can stop, and the next period's bound then asks for an
// impossible acceleration (the QP turns infeasible). The viable bound keeps
// the next state stoppable with the deceleration `braking` (rad/s^2 or m/s^2):
//   v+^2 <= 2 braking (upper - q+)      (moving up; mirrored at the lower limit)
// which, solved for a, is the upper root of
//   dt^2 a^2 + dt (2 v + braking dt) a + v^2 - 2 braking (upper - q - v dt) <= 0.
// From a viable state, a = -braking always satisfies it (and lands in a viable
// state), so the bounds below never ask for more than `braking` and never
// cross while the range is wider than the distance covered in a period.
// Intersected with the velocity limit |v+| <= vmax and with the position
// inside the period (the apex of the parabola, when the joint turns round
// within it). From a state that is no longer viable (pushed, or started
// beyond a limit) the bounds ask for `braking` at most, so they stay feasible
// whenever the actuators can brake that hard.
#include <algorithm>
#include <cmath>

namespace hierarch::constraints {

struct JointBoundLimits {
  double lower, upper;  ///< Position limits (margin applied).
  double velocity;      ///< |v| limit, > 0 (infinity: none).
  double braking;       ///< Deceleration the joint can always produce, > 0.
};

struct AccelerationBounds {
  double lower, upper;
};

/// The one-period bounds of GHC §III.B: q+ exactly on a limit at either bound.
inline AccelerationBounds onePeriodBounds(double q, double v, double dt, double lower, double upper) {
  const double next = q + v * dt;  // where a = 0 leads
  const double scale = 2.0 / (dt * dt);
  return {scale * (lower - next), scale * (upper - next)};
}

namespace detail {

/// Largest a keeping the joint below `room` (> 0 ahead of it, distance to the
/// limit) with speed `v` towards it: end of period, inside the period, and
/// stoppable afterwards by `braking`.
inline double boundTowardsLimit(double room, double v, double dt, double braking) {
  const double end_of_period = 2.0 * (room - v * dt) / (dt * dt);
  double bound = end_of_period;
  // Turning round inside the period (a < -v/dt) peaks at v^2 / (2 |a|).
  if (v > 0.0 && end_of_period < -v / dt && room > 0.0) bound = std::min(-v * v / (2.0 * room), -v / dt);
  const double b = 2.0 * v + braking * dt;
  const double disc = braking * braking * dt * dt - 4.0 * braking * v * dt + 8.0 * braking * room;
  const double viable = disc >= 0.0 ? (-b + std::sqrt(disc)) / (2.0 * dt) : -braking;
  return std::min(bound, viable);
}

}  // namespace detail

/// The viable bounds (see the file's comment). `lower <= upper` always holds.
inline AccelerationBounds viableBounds(double q, double v, double dt, const JointBoundLimits& limits) {
  double upper = detail::boundTowardsLimit(limits.upper - q, v, dt, limits.braking);
  double lower = -detail::boundTowardsLimit(q - limits.lower, -v, dt, limits.braking);
  if (std::isfinite(limits.velocity)) {
    upper = std::min(upper, (limits.velocity - v) / dt);
    lower = std::max(lower, (-limits.velocity - v) / dt);
  }
  // Never ask for more deceleration than the joint has.
  upper = std::max(upper, -limits.braking);
  lower = std::min(lower, limits.braking);
  if (lower > upper) lower = upper = 0.5 * (lower + upper);  // a range too small for one period
  return {lower, upper};
}

}  // namespace hierarch::constraints
