#include "hierarch/estimation/center_of_pressure.hpp"

#include <cmath>

namespace hierarch {

PlanarPoint centerOfPressure(const Vector6& w, double min_normal_force) {
  PlanarPoint p;
  const double fz = w[2];
  if (!(fz > min_normal_force) || !w.allFinite()) return p;  // also rejects NaN
  p.status = PlanarPointStatus::Ok;
  p.point = Vector3(-w[4] / fz, w[3] / fz, 0.0);
  return p;
}

PlanarPoint footRotationIndicator(const Vector6& non_contact_wrench, double min_normal_force) {
  return centerOfPressure(-non_contact_wrench, min_normal_force);
}

PlanarPoint globalCenterOfPressure(const std::vector<PlanarContact>& contacts,
                                   double min_normal_force, double plane_tolerance) {
  Vector6 total = Vector6::Zero();
  for (const PlanarContact& c : contacts) {
    const Transform& m = c.plane_M_contact;
    if (std::abs(m.translation.z()) > plane_tolerance ||
        std::abs(1.0 - m.rotation(2, 2)) > plane_tolerance) {
      PlanarPoint p;
      p.status = PlanarPointStatus::NotCoplanar;
      return p;
    }
    total += m.actForce(c.wrench);
  }
  return centerOfPressure(total, min_normal_force);
}

}  // namespace hierarch
