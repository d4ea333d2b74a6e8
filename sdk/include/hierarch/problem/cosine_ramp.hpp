#pragma once
// The smooth profile of every run-time change (GHC's eq. 20, generalised):
// s(t) = 0.5 - 0.5 cos(pi (t - t1) / (t2 - t1)) on [t1, t2], 0 before, 1 after;
// a step at t1 when t2 <= t1.
#include <cmath>

namespace hierarch {

inline double cosineProgress(double t, double t1, double t2) {
  if (!(t2 > t1)) return t >= t1 ? 1.0 : 0.0;
  if (t <= t1) return 0.0;
  if (t >= t2) return 1.0;
  return 0.5 - 0.5 * std::cos(3.14159265358979323846 * (t - t1) / (t2 - t1));
}

/// A scalar moved from `from` to `to` over [t1, t2].
struct ScalarRamp {
  double from = 0.0, to = 0.0, t1 = 0.0, t2 = 0.0;
  bool active = false;
  double at(double t) const { return from + (to - from) * cosineProgress(t, t1, t2); }
  bool done(double t) const { return t >= t2 && t >= t1; }
};

}  // namespace hierarch
