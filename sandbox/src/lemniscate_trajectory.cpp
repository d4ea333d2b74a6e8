#include "hierarch/sandbox/lemniscate_trajectory.hpp"

#include <cmath>

namespace hierarch::sandbox {

void LemniscateTrajectory::evaluate(double t, Vector3& p, Vector3& v, Vector3& a) const {
  const double w = 2.0 * M_PI / period;
  const double s = w * (t - start_time);
  if (sinusoid) {
    p = center + amplitude * std::sin(s);
    v = amplitude * (w * std::cos(s));
    a = amplitude * (-w * w * std::sin(s));
    return;
  }
  const Vector3 shape(std::sin(s), 0.5 * std::sin(2 * s), 0.5 * std::sin(2 * s));
  const Vector3 rate(w * std::cos(s), w * std::cos(2 * s), w * std::cos(2 * s));
  const Vector3 curvature(-w * w * std::sin(s), -2 * w * w * std::sin(2 * s), -2 * w * w * std::sin(2 * s));
  p = center + amplitude.cwiseProduct(shape);
  v = amplitude.cwiseProduct(rate);
  a = amplitude.cwiseProduct(curvature);
}

}  // namespace hierarch::sandbox
