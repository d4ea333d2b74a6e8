#pragma once
// A figure-eight (lemniscate of Gerono) reference for a position task:
//   s = 2 pi (t - t0) / period
//   p(t) = center + [ax sin s, ay sin(2s)/2, az sin(2s)/2]
// with its exact first and second time derivatives (the task's feed-forward).
// With `sinusoid` set: p(t) = center + amplitude sin s on every axis (the
// CoM sway of the balancing experiments), same derivatives.
#include "hierarch/spatial/transform.hpp"

namespace hierarch::sandbox {

struct LemniscateTrajectory {
  Vector3 center = Vector3::Zero();
  Vector3 amplitude = Vector3::Zero();
  double period = 1.0;
  double start_time = 0.0;
  bool sinusoid = false;

  /// Position, velocity and acceleration at time t. Allocation-free.
  void evaluate(double t, Vector3& p, Vector3& v, Vector3& a) const;
};

}  // namespace hierarch::sandbox
