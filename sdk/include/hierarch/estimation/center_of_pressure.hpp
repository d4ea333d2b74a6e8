#pragma once
// Centre of pressure (CoP), foot rotation indicator (FRI) and global CoP of
// planar contacts (Nori et al. 2015, §2 and appendix B; Goswami 1999).
//
// A contact plane is given by a frame: the plane is its x-y plane and +z its
// normal, pointing from the ground into the body (a supporting force has a
// positive z component). Wrenches are [force; moment about the frame origin]
// in the frame's axes; the points returned are in the same frame, z = 0.
#include <vector>

#include "hierarch/spatial/transform.hpp"

namespace hierarch {

enum class PlanarPointStatus {
  Ok,
  NoNormalForce,  ///< Normal force <= the threshold: the point is undefined.
  NotCoplanar,    ///< Global CoP: a contact frame is not in the common plane.
};

struct PlanarPoint {
  PlanarPointStatus status = PlanarPointStatus::NoNormalForce;
  Vector3 point = Vector3::Zero();  ///< Plane-frame coordinates (z = 0); zero unless Ok.
  bool ok() const { return status == PlanarPointStatus::Ok; }
};

/// Zero tipping-moment point of a wrench on the plane: the point where the
/// moment's tangential (x, y) components vanish,
///   p = (-tau_y / f_z, tau_x / f_z, 0).
/// For the contact wrench of a unilateral contact this is the CoP (it lies in
/// the convex hull of the contact area). NoNormalForce when f_z <= min_normal_force.
PlanarPoint centerOfPressure(const Vector6& contact_wrench, double min_normal_force = 0.0);

/// Goswami's foot rotation indicator. `non_contact_wrench` is the total wrench
/// on the foot from everything but the ground (the leg at the ankle, the foot's
/// weight), at the plane frame; the FRI is the zero tipping-moment point of the
/// ground reaction that would keep the foot at rest, -non_contact_wrench. It may
/// lie outside the sole: then no unilateral contact can keep the foot at rest
/// and the foot rotates about the sole's edge. Equals the CoP while the foot is
/// at rest. NoNormalForce when the required normal force is <= min_normal_force.
PlanarPoint footRotationIndicator(const Vector6& non_contact_wrench,
                                  double min_normal_force = 0.0);

/// A contact wrench in its own frame, and the pose of that frame in the plane frame.
struct PlanarContact {
  Transform plane_M_contact;
  Vector6 wrench = Vector6::Zero();
};

/// Global CoP of several contacts (the CoP of their summed wrench) in the plane
/// frame. NotCoplanar when a contact frame's origin is farther than
/// plane_tolerance from the plane or its z axis is not the plane normal
/// (|1 - z_c . z| > plane_tolerance).
PlanarPoint globalCenterOfPressure(const std::vector<PlanarContact>& contacts,
                                   double min_normal_force = 0.0,
                                   double plane_tolerance = 1e-9);

/// An axis-aligned rectangle of the plane (a sole), for inside tests.
struct PlanarRectangle {
  double x_min = 0.0, x_max = 0.0, y_min = 0.0, y_max = 0.0;
  bool contains(const Vector3& p, double margin = 0.0) const {
    return p.x() >= x_min - margin && p.x() <= x_max + margin && p.y() >= y_min - margin &&
           p.y() <= y_max + margin;
  }
};

}  // namespace hierarch
